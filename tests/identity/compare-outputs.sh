#!/usr/bin/env bash
# Byte-for-byte comparison of two builds of the topogrid command on the bundled maps and on the
# two 4000x4000 benchmark maps (bench/host/make-big-maps.py): every layout or speed commit must
# leave these outputs as they were (docs/design.md, "How the core is organised").
#   tests/identity/compare-outputs.sh OLD_TOPOGRID NEW_TOPOGRID [BIG_MAP_DIR]
# The graph JSON (generator fields dropped: the version and the variant level that ran may
# differ), node-link, GraphML and the vEDM dump of each case are compared with cmp; the script
# prints one line per difference and exits non-zero if there is any.
set -uo pipefail
old=$1 new=$2 big=${3:-}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d /tmp/topogrid-identity.XXXXXX)
trap 'rm -rf "$work"' EXIT
cases=()
for yaml in "$here"/tests/data/maps/*.yaml; do
  cases+=("$yaml|-r 0.2" "$yaml|--px -r 5" "$yaml|--px -r 3 --leaves paper" "$yaml|--px -r 4 --keep largest"
          "$yaml|--px -r 4 --egvg 12 --keep all" "$yaml|--px -r 4 --all-occupied --unknown free")
done
if [[ -n $big ]]; then
  for map in "$big"/real-*.pgm "$big"/maze-*.pgm; do
    [[ -f $map ]] && cases+=("$map|--robot-radius 5" "$map|--robot-radius 5 --keep all")
  done
fi
differ=0 n=0
run() {  # binary out-prefix map options...
  local bin=$1 out=$2 map=$3; shift 3
  "$bin" "$map" "$@" -o "$out.json" --nodelink "$out.nl.json" --graphml "$out.graphml" \
    --dump-vedm "$out.vedm" 2>"$out.err" >/dev/null
  echo "rc $?" >>"$out.err"
  # drop the fields that name the program: its version and the variant level it ran
  [[ -f $out.json ]] && sed -i -E 's/"generator":"[^"]*"(,"simd":"[^"]*")?/"generator":""/' "$out.json"
  [[ -f $out.nl.json ]] && sed -i -E 's/"generator": ?"[^"]*"//g; s/"simd": ?"[^"]*",?//g' "$out.nl.json"
  [[ -f $out.graphml ]] && sed -i -E 's/topogrid [0-9][0-9.]*//g; /key="simd"|"simd"/d' "$out.graphml"
  # stderr: the defaults note and warnings, without --time lines
  sed -i -E '/^topogrid [0-9]/d' "$out.err"
}
for c in "${cases[@]}"; do
  map=${c%%|*} opts=${c#*|}
  n=$((n + 1))
  read -r -a args <<<"$opts"
  run "$old" "$work/old" "$map" "${args[@]}"
  run "$new" "$work/new" "$map" "${args[@]}"
  for ext in json nl.json graphml vedm err; do
    if [[ -f $work/old.$ext || -f $work/new.$ext ]] && ! cmp -s "$work/old.$ext" "$work/new.$ext"; then
      echo "differs: $(basename "$map") $opts ($ext)"
      differ=$((differ + 1))
    fi
  done
  rm -f "$work"/old.* "$work"/new.*
done
echo "compare-outputs: $n cases, $differ differences"
[[ $differ -eq 0 ]]
