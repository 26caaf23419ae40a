#!/usr/bin/env bash
# Static analysis of the firmware code (core/skeleton, core/graph): cppcheck and clang-tidy
# with the checked-in .clang-tidy. Exit status 1 on any finding, 0 when both are clean.
#
#   tests/analysis.sh [BUILD_DIR]    BUILD_DIR holds compile_commands.json (configured here,
#                                    default build/analysis, when it has none)
# Needs cppcheck and clang-tidy (Debian: apt-get install cppcheck clang-tidy).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/analysis}
cd "$root"
for tool in cppcheck clang-tidy; do
  command -v $tool >/dev/null || { echo "analysis: $tool not found (apt-get install -y $tool)"; exit 1; }
done
if [[ ! -f $build/compile_commands.json ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >"$build.configure.log" 2>&1 ||
    { tail -n 20 "$build.configure.log"; exit 1; }
fi
mapfile -t sources < <(find core/skeleton/src core/graph/src -name '*.cpp' | sort)
failed=0

echo "=== cppcheck $(cppcheck --version | cut -d' ' -f2) on ${#sources[@]} files"
# warning, performance, portability: bugs, not style. Suppressions (with their reasons) live
# in tests/cppcheck-suppressions.txt.
if ! cppcheck --enable=warning,performance,portability --std=c++17 --language=c++ --inline-suppr \
     --suppressions-list=tests/cppcheck-suppressions.txt --error-exitcode=1 -q \
     -DTOPOGRID_VARIANT_PORTABLE=1 -DTOPOGRID_VARIANT_ARM_DSP=0 -DTOPOGRID_VARIANT_SSE2=1 -DTOPOGRID_VARIANT_AVX2=1 \
     -I core/skeleton/include -I core/skeleton/internal -I core/skeleton/src -I core/graph/include "${sources[@]}"; then
  echo "cppcheck: findings above"; failed=1
else
  echo "cppcheck: no findings"
fi

# clang-tidy needs each file's real flags: the files this build compiles (a variant for another
# processor, such as the Cortex-M DSP one, is checked by the compiler of its target).
mapfile -t compiled < <(for f in "${sources[@]}"; do grep -q "\"file\": \"$root/$f\"" "$build/compile_commands.json" && echo "$f"; done)
echo "=== clang-tidy $(clang-tidy --version | sed -nE 's/.*version ([0-9.]+).*/\1/p' | head -n 1) on ${#compiled[@]} files"
out=$(clang-tidy -p "$build" --quiet "${compiled[@]}" 2>&1)
if grep -qE '(warning|error):' <<<"$out"; then
  grep -E -A3 '(warning|error):' <<<"$out"; echo "clang-tidy: findings above"; failed=1
else
  echo "clang-tidy: no findings"
fi
exit $failed
