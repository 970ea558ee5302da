#!/usr/bin/env bash
# The design report in a real browser: `sailcone report` on a config with a case, a simulation
# and a trade section; headless Chromium loads report.html from disk with the network off,
# every inlined figure must be drawn (the page's own check, read from the DOM after its script
# ran), the console must stay silent, nothing may be fetched, and a screenshot is taken.
#   bash tests/report/browser_test.sh SAILCONE_BINARY SOURCE_DIR WORK_DIR [PYTHON]
# Exit 77 (CTest: skipped) only when Chromium is not installed.
set -euo pipefail
bin=$1
src=$2
work=$3
python=${4:-python3}  # with Pillow, for the figures' ink
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIPPED: Chromium is not installed (Debian package 'chromium', installed by scripts/install-deps.sh);"
  echo "         the report's browser test did not run."
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
# One config with all three parts: the simulation template's case and simulation, the trade
# template's trade section.
python3 - "$src/templates/simulation.json" "$src/templates/trade.json" "$work/design.json" <<'PY'
import json, sys
sim = json.load(open(sys.argv[1]))
trade = json.load(open(sys.argv[2]))
sim["description"] = "Browser test: the paper's design with its Fig. 7 acquisition and a trade study"
sim["trade"] = trade["trade"]
sim["environment"] = trade["environment"]  # a trade over altitude needs the atmosphere model
json.dump(sim, open(sys.argv[3], "w"), indent=1)
PY
"$bin" report "$work/design.json" --out "$work/report" --threads 2 > "$work/report.txt"
cat "$work/report.txt"
page="$work/report/report.html"
# Self-contained: no element that loads anything (the SVG namespaces are names, not requests).
if grep -Eiq '<(link|img|iframe|object|embed)\b|<script[^>]+src=|url\([^#]|@import|(src|href)="(https?:|//)' "$page"; then
  echo "FAIL: report.html refers to an external resource:"
  grep -Eion '<(link|img|iframe|object|embed)\b|<script[^>]+src=|url\([^#]|@import|(src|href)="(https?:|//)' "$page" | head
  exit 1
fi
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$work/profile" --window-size=1300,2400)
timeout 120 "$chromium" "${flags[@]}" --enable-logging=stderr --v=0 --virtual-time-budget=5000 \
  --dump-dom "file://$page" > "$work/dom.html" 2> "$work/console.txt"
figures=$(grep -o 'data-figures="[0-9]*"' "$work/dom.html" | grep -o '[0-9]*' || true)
drawn=$(grep -o 'data-figures-drawn="[0-9]*"' "$work/dom.html" | grep -o '[0-9]*' || true)
echo "figures inlined: ${figures:-?}, drawn by the browser: ${drawn:-?}"
if [ -z "$figures" ] || [ -z "$drawn" ] || [ "$figures" -lt 8 ] || [ "$drawn" != "$figures" ]; then
  echo "FAIL: not every figure was drawn"
  exit 1
fi
if grep -q 'CONSOLE' "$work/console.txt"; then
  echo "FAIL: the page wrote to the console:"
  grep 'CONSOLE' "$work/console.txt" | head
  exit 1
fi
# The whole page in one screenshot (as tall as the page, within Chromium's limit), then every
# figure's box in it must hold ink: a figure drawn blank (an SVG that parses but shows nothing)
# has a size, so the page's own count does not see it.
height=$(grep -o 'data-page-height="[0-9]*"' "$work/dom.html" | grep -o '[0-9]*' || echo 2400)
[ "$height" -gt 16000 ] && height=16000
shot_flags=("${flags[@]/--window-size=1300,2400/--window-size=1300,$height}")
timeout 120 "$chromium" "${shot_flags[@]}" --hide-scrollbars --screenshot="$work/report.png" "file://$page" 2> /dev/null
size=$(stat -c %s "$work/report.png")
echo "screenshot: $work/report.png ($size bytes, 1300 x $height)"
if [ "$size" -lt 20000 ]; then
  echo "FAIL: the screenshot is nearly empty"
  exit 1
fi
rects=$(grep -o 'data-figure-rects="[0-9,;.-]*"' "$work/dom.html" | sed 's/.*="//; s/"$//')
"$python" - "$work/report.png" "$rects" <<'PY' || exit 1
import sys
try:
    from PIL import Image
except ImportError:
    print("note: Pillow (python3-pil) missing: the figures' ink was not checked")
    sys.exit(0)
shot = Image.open(sys.argv[1]).convert("L")
blank = 0
checked = 0
for k, r in enumerate(filter(None, sys.argv[2].split(";"))):
    x, y, w, h = (int(float(v)) for v in r.split(","))
    if y + h > shot.height:
        continue  # below the screenshot's limit
    box = shot.crop((x, y, x + w, y + h))
    ink = sum(1 for v in box.getdata() if v < 200) / max(1, w * h)
    checked += 1
    if ink < 0.005:
        blank += 1
        print(f"FAIL: figure {k + 1} ({w} x {h} at {x},{y}) is blank: {100 * ink:.2f} % ink")
print(f"figures checked for ink in the screenshot: {checked}, blank: {blank}")
sys.exit(1 if blank or checked == 0 else 0)
PY
echo "PASS"
