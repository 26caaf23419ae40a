#!/usr/bin/env bash
# Installs the Debian packages a part of topogrid needs, only those missing.
#   toolchains/install-deps.sh [base] [cross] [fpga] [lint] [analysis] [bench] [python] [wasm] [web-test]
#                                                                                  (default: base)
#   base      host build, tests and the command line
#   cross     arm-none-eabi and riscv64-unknown-elf compilers, QEMU for the target tests
#   fpga      Verilator, Yosys, nextpnr-ice40 and icestorm for hls/
#   lint      cppcheck and clang-tidy: tests/analysis.sh, the static analysis of core/
#   analysis  lint, and clang (sanitizers, libFuzzer) and valgrind
#   bench     the peers and plotting of the host benchmark (Debian's python3 packages)
#   python    the Python package (python/): pybind11, pip/setuptools for the offline install, pytest
#   wasm      the web page's module (preset wasm, web/): emscripten, node and npm (npm ci fetches
#             web/package-lock.json's packages from the npm registry)
#   web-test  the page's browser test (tests/web/browser_test.mjs): Debian's chromium headless shell
set -euo pipefail

declare -A profile=(
  [base]="cmake make g++ pkg-config python3 python3-networkx cpputest libyaml-cpp-dev nlohmann-json3-dev libpng-dev libcli11-dev libcairo2-dev"
  [cross]="gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib picolibc-arm-none-eabi qemu-system-arm qemu-system-misc gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf"
  [fpga]="verilator yosys nextpnr-ice40 fpga-icestorm fpga-icestorm-chipdb"
  [lint]="clang-tidy cppcheck"
  [analysis]="clang libclang-rt-14-dev clang-tidy cppcheck valgrind"
  [python]="python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pip python3-setuptools python3-wheel python3-pytest python3-networkx python3-matplotlib python3-pil"
  [bench]="python3-numpy python3-scipy python3-opencv python3-skimage python3-matplotlib python3-networkx"
  [wasm]="emscripten nodejs npm"
  [web-test]="chromium-headless-shell nodejs npm"
)

wanted=()
for p in "${@:-base}"; do
  [[ -n "${profile[$p]:-}" ]] || { echo "install-deps: unknown profile '$p'" >&2; exit 2; }
  wanted+=(${profile[$p]})
done

missing=()
for pkg in "${wanted[@]}"; do
  # A node from elsewhere (NodeSource's nodejs package) brings its own npm and conflicts with Debian's.
  [[ $pkg == npm ]] && command -v npm >/dev/null && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
# apt holds a global lock: wait for another install to finish rather than fail at once.
for attempt in 1 2 3 4 5 6; do
  if "${sudo_cmd[@]}" apt-get update -qq && DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" \
       apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
    exit 0
  fi
  echo "install-deps: apt-get failed (attempt $attempt), retrying in 20 s" >&2
  sleep 20
done
echo "install-deps: could not install ${missing[*]}" >&2
exit 1
