#!/bin/sh
# The rules of issue 2, checked on the built archives: no soft-float helper, no heap, no
# exception machinery may be needed by the core (or the graph module).
#   check-symbols.sh NM ARCHIVE...
# Exits 1 and names the symbol and the archive when one is found, 0 otherwise.
set -u
nm=$1
shift
forbidden='^(__aeabi_[fd].*|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sdt]f[23]|__(fix|fixuns|float|floatun)[sdt]i[sdt]f?|__extend.*f2|__trunc.*f2|malloc|free|calloc|realloc|_sbrk|_sbrk_r|_Zn[wa][jm].*|_Zd[la]Pv.*|__cxa_.*|_Unwind_.*|__gxx_personality_v0)$'
status=0
for archive in "$@"; do
  bad=$("$nm" -u "$archive" | awk '$1 == "U" {print $2}' | grep -E "$forbidden" | sort -u)
  if [ -n "$bad" ]; then
    echo "FAIL: $archive needs forbidden symbols:"
    echo "$bad" | sed 's/^/  /'
    status=1
  else
    echo "ok: $archive ($("$nm" -u "$archive" | awk '$1 == "U" {print $2}' | sort -u | tr '\n' ' '))"
  fi
done
exit $status
