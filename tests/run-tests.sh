#!/usr/bin/env bash
# The README's test command: installs what is missing, then builds and runs every test suite:
# host (Release), host-debug (ASan + UBSan), host-plain (steps 4 and 5 without their SSE2
# paths, as the targets without SIMD run them), the four bare-metal targets under QEMU, the
# static analysis of core/ (cppcheck, clang-tidy), the Python package (pytest) and the web page
# (wasm: emscripten, the firmware's hashes under node, the page in headless chromium).
#   tests/run-tests.sh            everything
#   tests/run-tests.sh host       only the listed presets (host host-debug cortex-m0plus ... python wasm)
set -uo pipefail
cd "$(dirname "$0")/.."

known=(host host-debug host-plain cortex-m0plus cortex-m4 cortex-m7 rv32 python wasm)
presets=("$@")
[[ ${#presets[@]} -gt 0 ]] || presets=("${known[@]}")
for preset in "${presets[@]}"; do
  if [[ " ${known[*]} " != *" $preset "* ]]; then
    sed -n '2,9s/^# \{0,1\}//p' "$0"
    [[ $preset == -h || $preset == --help ]] && exit 0
    echo "run-tests: unknown preset '$preset' (one of: ${known[*]})" >&2
    exit 2
  fi
done

# Only the packages the listed presets need (toolchains/install-deps.sh): host builds run the
# Verilator checks of hls/ (fpga); the host preset also runs the static analysis below (lint);
# the bare-metal presets need the cross compilers and QEMU (cross).
profiles=(base)
for preset in "${presets[@]}"; do
  case $preset in
    host) profiles+=(fpga lint) ;;
    host-*) profiles+=(fpga) ;;
    python) profiles+=(python) ;;
    wasm) profiles+=(wasm web-test) ;;
    *) profiles+=(cross) ;;
  esac
done
mapfile -t profiles < <(printf '%s\n' "${profiles[@]}" | awk '!seen[$0]++')
toolchains/install-deps.sh "${profiles[@]}" || exit 1

passed=0 failed=0 failed_presets=()

# The Python package (python/, docs/python.md): its pytest suite against the python preset's
# build (the extension and the command line it is compared with), then the README's install
# command into a scratch folder and an import from there.
run_python() {
  local log=build/python.log out rc n
  if ! { cmake --preset python && cmake --build --preset python; } >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "preset python: build FAILED (log: $log)"
    failed=$((failed + 1)); failed_presets+=("python:build")
    return
  fi
  out=$(TOPOGRID_CLI=build/python/bin/topogrid PYTHONPATH=build/python/python \
        /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests 2>&1)
  rc=$?
  echo "$out" | tail -n 60
  # pytest's last line: "N passed", "N failed", "N error(s)", comma-separated, in any mix.
  local summary
  summary=$(echo "$out" | grep -E '^=*[ ]*[0-9]+ (passed|failed|errors?)' | tail -n 1)
  n=$(echo "$summary" | sed -nE 's/(^|.*[^0-9])([0-9]+) passed.*/\2/p'); passed=$((passed + ${n:-0}))
  n=$(echo "$summary" | sed -nE 's/(^|.*[^0-9])([0-9]+) failed.*/\2/p'); failed=$((failed + ${n:-0}))
  n=$(echo "$summary" | sed -nE 's/(^|.*[^0-9])([0-9]+) errors?.*/\2/p'); failed=$((failed + ${n:-0}))
  if [[ $rc -ne 0 ]]; then
    [[ -n "$summary" ]] || failed=$((failed + 1))
    failed_presets+=("python")
  fi
  local site=build/python-site
  rm -rf "$site"
  if /usr/bin/python3 -m pip install -q --no-build-isolation --no-index --no-deps --target "$site" ./python \
       >>"$log" 2>&1 && PYTHONPATH="$site" /usr/bin/python3 -c "import topogrid, topogrid._core" >>"$log" 2>&1; then
    echo "python: pip install --no-build-isolation ./python: ok"
    passed=$((passed + 1))
  else
    tail -n 20 "$log"
    echo "python: pip install --no-build-isolation ./python FAILED (log: $log)"
    failed=$((failed + 1)); failed_presets+=("python:install")
  fi
}

for preset in "${presets[@]}"; do
  if [[ $preset == python ]]; then
    echo "=== preset python"
    mkdir -p build
    run_python
    continue
  fi
  echo "=== preset $preset"
  mkdir -p build
  log="build/$preset.log"
  # The browser test compares the page with the host's command line: that one target first.
  if [[ $preset == wasm ]] && ! { cmake --preset host && cmake --build build/host -j2 --target topogrid; } \
       >"build/wasm-cli.log" 2>&1; then
    tail -n 40 build/wasm-cli.log
    echo "preset wasm: the host's topogrid (the browser test's reference) FAILED (log: build/wasm-cli.log)"
    failed=$((failed + 1)); failed_presets+=("wasm:cli")
    continue
  fi
  if ! { cmake --preset "$preset" && cmake --build --preset "$preset"; } >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "preset $preset: build FAILED (log: $log)"
    failed=$((failed + 1)); failed_presets+=("$preset:build")
    continue
  fi
  out=$(ctest --test-dir "build/$preset" --output-on-failure 2>&1)
  rc=$?
  echo "$out" | tail -n 60
  p=$(echo "$out" | sed -nE 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2 \1/p' | tail -n 1)
  if [[ -n "$p" ]]; then
    read -r total bad <<<"$p"
    passed=$((passed + total - bad)); failed=$((failed + bad))
  elif [[ $rc -ne 0 ]]; then
    failed=$((failed + 1))
  fi
  [[ $rc -eq 0 ]] || failed_presets+=("$preset")
done

# Static analysis of core/ (cppcheck + clang-tidy, no finding allowed), on the host build's
# compile commands, whenever the host preset was part of this run.
if [[ " ${presets[*]} " == *" host "* ]]; then
  echo "=== static analysis"
  if bash tests/analysis.sh build/host; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1)); failed_presets+=("analysis")
  fi
fi

echo
[[ ${#failed_presets[@]} -eq 0 ]] || echo "failed: ${failed_presets[*]}"
echo "$passed passed, $failed failed"
[[ $failed -eq 0 && ${#failed_presets[@]} -eq 0 ]]
