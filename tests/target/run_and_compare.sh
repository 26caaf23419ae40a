#!/bin/sh
# Runs one firmware image under QEMU and checks it against the host reference:
#   run_and_compare.sh EXPECTED TIMEOUT_S OUTPUT_LOG QEMU-COMMAND... ELF
# Passes only when QEMU exits 0 (the firmware's own status) within the timeout and the
# "case"/"result" lines equal the host's byte for byte. The full output is kept in OUTPUT_LOG
# (the footprint script reads its "measure" lines).
set -u
expected=$1 limit=$2 log=$3
shift 3
timeout "$limit" "$@" >"$log" 2>&1
rc=$?
cat "$log"
if [ "$rc" -ne 0 ]; then
  echo "FAIL: firmware exit status $rc (124 = timeout)"
  exit 1
fi
compared() { grep -E '^(case|result|graph) ' "$1"; }
if ! compared "$expected" >"$log.expected" || ! compared "$log" | diff -u "$log.expected" - ; then
  echo "FAIL: output differs from the host reference $expected"
  exit 1
fi
echo "same as the host reference: $(wc -l <"$log.expected") lines"
