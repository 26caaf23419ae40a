#!/bin/sh
# The smallest configuration (preset cortex-m0plus-small, docs/footprint.md "Leaving features
# out") built beside a cortex-m0plus build: its fw_int8_128 must run its maps under QEMU as the
# host reference does (target.int8_128) and its library code must stay within the preset's
# limit (target.library_footprint, TOPOGRID_LIBRARY_LIMIT_BYTES).
#
#   tests/target/check-smallest.sh SOURCE_DIR BUILD_DIR
set -u
root=$1 build=$2
mkdir -p "$build"
cd "$root" || exit 1
if ! cmake --preset cortex-m0plus-small -B "$build" >"$build/configure.log" 2>&1; then
  cat "$build/configure.log"
  exit 1
fi
if ! cmake --build "$build" --target fw_int8_128 int8_128_reference -j2 >"$build/build.log" 2>&1; then
  tail -n 30 "$build/build.log"
  exit 1
fi
ctest --test-dir "$build" -R '^target\.(int8_128|library_footprint)$' --output-on-failure --no-tests=error >"$build/ctest.log" 2>&1
rc=$?
cat "$build/ctest.log"
[ "$rc" -eq 0 ] && grep -q '100% tests passed, 0 tests failed out of 2' "$build/ctest.log"
