#!/usr/bin/env bash
# Installs the Debian packages sailcone needs to build, test and plot, only those missing.
# Debian 12, as root (or with sudo available). --test-peers adds what only the tests use.
set -euo pipefail

packages=(
  g++ cmake make ninja-build  # ninja: the presets' generator (compiles a target while its dependencies link)
  libeigen3-dev libnlopt-cxx-dev libfmt-dev nlohmann-json3-dev
  libmatio-dev pkg-config   # linear.mat (sailcone linearize)
  libssl-dev                # OpenSSL's libcrypto: the manifests' SHA-256
  libxxhash-dev             # xxHash: the config hash and the trade records' seals
  libtbb-dev                # oneTBB: the one parallel loop (Monte Carlo, trade, its outputs)
  libgnuplot-iostream-dev gnuplot-nox
  libboost-dev libboost-iostreams-dev
  libcli11-dev libgtest-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin  # trade studies across MPI ranks (release preset)
  clang libclang-rt-14-dev   # the libFuzzer targets (preset fuzz)
  clang-format clang-tidy    # the house style (.clang-format) and the lint in CI (.clang-tidy)
  doxygen                    # the API reference (target docs)
  python3-dev pybind11-dev   # the Python module (python/)
  python3-numpy python3-pytest python3-matplotlib python3-pandas  # its tests and examples
  python3-pil                # the PNG-versus-SVG figure test (Pillow)
  python3-nbclient python3-ipykernel  # the notebooks of examples/notebooks, run headless in CI
  python3-mypy               # the type stubs, checked on the examples (mypy --strict)
  chromium                   # the report's browser test (headless)
)

# The test peers, only for the test suite (--test-peers): GNU Octave with its control package
# checks linear.mat's models (eig, damp, margin) against sailcone's own numbers.
if [ "${1:-}" = "--test-peers" ]; then
  packages+=(octave octave-control)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
"${sudo_cmd[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
