#!/usr/bin/env bash
# Every shell example of the README, the tutorial and the simulation and periodic-response
# how-tos runs as written: each ```sh block is run
# with bash (-e: every command must succeed) in a scratch directory that sees the repository's
# analysis/ and templates/, with `sailcone` the binary under test. The set-up blocks (the two
# commands, which install and build) are the only ones skipped.
#   bash tests/docs/examples_test.sh SAILCONE_BINARY SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
work=$3
rm -rf "$work"
mkdir -p "$work/bin" "$work/run"
ln -s "$bin" "$work/bin/sailcone"
ln -s "$src/analysis" "$work/run/analysis"
ln -s "$src/templates" "$work/run/templates"
python3 - "$src" "$work/blocks" <<'PY'
import os, re, sys
src, out = sys.argv[1], sys.argv[2]
os.makedirs(out)
n = 0
for page in ("README.md", "docs/tutorial.md", "docs/how-to/simulate.md", "docs/how-to/periodic-responses.md"):
    text = open(os.path.join(src, page)).read()
    for m in re.finditer(r"^```sh\n(.*?)^```", text, re.S | re.M):
        block = m.group(1)
        if "scripts/" in block:
            continue  # the set-up commands
        n += 1
        line = text[: m.start()].count("\n") + 1
        with open(os.path.join(out, f"{n:02d}.sh"), "w") as f:
            f.write(f"# {page}:{line}\n{block}")
print(f"{n} example blocks")
PY
count=0
for b in "$work"/blocks/*.sh; do
  where=$(head -1 "$b")
  echo "== ${where#\# }"
  if ! (cd "$work/run" && PATH="$work/bin:$PATH" bash -euo pipefail "$b" > "$b.out" 2> "$b.err"); then
    echo "FAIL: the example at ${where#\# } did not run:"
    cat "$b"
    echo "-- stderr:"
    tail -20 "$b.err"
    exit 1
  fi
  count=$((count + 1))
done
if [ "$count" -lt 8 ]; then
  echo "FAIL: only $count example blocks found"
  exit 1
fi
echo "PASS: $count example blocks ran"
