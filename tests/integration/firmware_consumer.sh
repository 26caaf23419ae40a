#!/bin/sh
# Builds a firmware consumer against an installed prefix from scratch, checks the image is a
# program (text > 1 KiB, the entry symbol defined: an empty image links with only a warning)
# and runs it in QEMU through examples/run_example.sh.
#   firmware_consumer.sh SOURCE BUILD EXPECTED TRIPLE ENTRY [cmake args...] -- QEMU COMMAND...
# Optional environment: RAM_ORIGIN (hex, as nm prints it) that __data_start must have;
# FLOAT_ABI=soft: the image must not use FPU registers for arguments.
set -eu
src=$1 build=$2 expected=$3 triple=$4 entry=$5
shift 5
args=""
while [ "$1" != "--" ]; do
  args="$args '$1'"
  shift
done
shift
here=$(dirname "$0")
rm -rf "$build"
eval cmake -S "'$src'" -B "'$build'" $args
cmake --build "$build"
elf=$build/firmware.elf
text=$("$triple-size" "$elf" | awk 'NR == 2 { print $1 }')
echo "firmware.elf: text $text bytes"
[ "$text" -gt 1024 ] || { echo "FAIL: text = $text bytes: an empty program"; exit 1; }
"$triple-nm" "$elf" | grep -q " T $entry\$" || { echo "FAIL: no entry symbol $entry"; exit 1; }
if [ -n "${RAM_ORIGIN:-}" ]; then
  got=$("$triple-nm" "$elf" | awk '$3 == "__data_start" { print $1 }')
  [ "$got" = "$RAM_ORIGIN" ] || { echo "FAIL: __data_start at $got, not $RAM_ORIGIN"; exit 1; }
  echo "RAM from the project's own memory.ld: __data_start at $got"
fi
if [ "${FLOAT_ABI:-}" = "soft" ]; then
  if "$triple-readelf" -A "$elf" | grep -q 'Tag_ABI_VFP_args: VFP registers'; then
    echo "FAIL: hard-float objects in a soft-float image"; exit 1
  fi
  echo "soft-float ABI: no VFP register arguments"
fi
sh "$here/../../examples/run_example.sh" "$build/firmware.qemu.log" "$expected" "$@" "$elf"
