#!/usr/bin/env bash
# The README's test command: installs what is missing, then builds and runs every test suite:
# host (Release), host-debug (ASan + UBSan), the four bare-metal targets under QEMU, and the
# static analysis of core/ (cppcheck, clang-tidy).
#   tests/run-tests.sh            everything
#   tests/run-tests.sh host       only the listed presets (host host-debug cortex-m0plus ...)
set -uo pipefail
cd "$(dirname "$0")/.."

presets=("$@")
[[ ${#presets[@]} -gt 0 ]] || presets=(host host-debug cortex-m0plus cortex-m4 cortex-m7 rv32)

# Only the packages the listed presets need (toolchains/install-deps.sh): host builds run the
# Verilator checks of hls/ (fpga); the host preset also runs the static analysis below (lint);
# the bare-metal presets need the cross compilers and QEMU (cross).
profiles=(base)
for preset in "${presets[@]}"; do
  case $preset in
    host) profiles+=(fpga lint) ;;
    host-*) profiles+=(fpga) ;;
    *) profiles+=(cross) ;;
  esac
done
mapfile -t profiles < <(printf '%s\n' "${profiles[@]}" | awk '!seen[$0]++')
toolchains/install-deps.sh "${profiles[@]}" || exit 1

passed=0 failed=0 failed_presets=()
for preset in "${presets[@]}"; do
  echo "=== preset $preset"
  mkdir -p build
  log="build/$preset.log"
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
