#!/bin/sh
# Synthesizes hls/rtl/vedm_stream.sv (+ edge_readout.sv) for iCE40 (Yosys synth_ice40,
# nextpnr-ice40 with its default placer over SEEDS seeds, one after another) in a few
# configurations (top: hls/synth/vedm_fixed_top.sv, a fixed frame size) and writes the table of
# docs/hls.md between its two marker lines.
#
#   hls/synth/synth.sh [build-dir]        SEEDS="1 2 3 4 5" by default
#
# build-dir (default build/host) holds the Verilator testbenches of tests/hls; their measured
# clocks per frame (alone, and in a stream of frames) go into the table. Work files go to
# build-dir/synth; per seed the nextpnr log (its critical path report) stays there, summarized
# in build-dir/synth/critical.txt (hls/synth/critical_paths.sh).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/host}
seeds=${SEEDS:-1 2 3 4 5}
work=$build/synth
mkdir -p "$work"
rtl="$root/hls/rtl/vedm_stream.sv $root/hls/rtl/edge_readout.sv $root/hls/synth/vedm_fixed_top.sv"
doc=$root/docs/hls.md

# name device package W H CW BANKS EDGE yosys-options
configs="up5k_128_spram_b2_e1 up5k sg48 128 128 8 2 1 -spram_-dsp
up5k_128_spram_b2_e0 up5k sg48 128 128 8 2 0 -spram_-dsp
up5k_64_bram_b1_e0 up5k sg48 64 64 8 1 0 -dsp
hx8k_64_bram_b1_e0 hx8k ct256 64 64 8 1 0 _
hx8k_64_bram_b1_e1 hx8k ct256 64 64 8 1 1 _"

count() {  # count CELL-REGEX stat-file: sum of the cells whose name matches
  awk -v re="$1" '$1 ~ re && $2 ~ /^[0-9]+$/ { n += $2 } END { print n + 0 }' "$2"
}

echo "$configs" | while read -r name dev pkg w h cw banks edge yopts; do
  yopts=$(echo "$yopts" | tr '_' ' ')
  echo "== $name" >&2
  yosys -q -l "$work/$name.yosys.log" -p "read_verilog -sv $rtl; \
    chparam -set W $w -set H $h -set CW $cw -set BANKS $banks -set EDGE $edge vedm_fixed_top; \
    synth_ice40 $yopts -top vedm_fixed_top -json $work/$name.json; tee -q -o $work/$name.stat stat"
  fmaxes=""
  for seed in $seeds; do
    nextpnr-ice40 --"$dev" --package "$pkg" --json "$work/$name.json" --asc "$work/$name.s$seed.asc" \
      --freq 24 --timing-allow-fail --pcf-allow-unconstrained --seed "$seed" -l "$work/$name.s$seed.pnr.log" \
      > /dev/null 2>&1 || echo "nextpnr failed for $name seed $seed (see $work/$name.s$seed.pnr.log)" >&2
    f=$(grep "Max frequency for clock *'clk" "$work/$name.s$seed.pnr.log" | tail -1 | sed 's/.*: \([0-9.]*\) MHz.*/\1/')
    echo "   seed $seed: $f MHz" >&2
    fmaxes="$fmaxes $f"
  done
  stats=$(echo "$fmaxes" | tr ' ' '\n' | grep . | sort -n | awk '{ a[NR] = $1 } END { printf "%s %s %s", a[1], a[int((NR + 1) / 2)], a[NR] }')
  fmin=$(echo "$stats" | cut -d' ' -f1); fmed=$(echo "$stats" | cut -d' ' -f2); fmx=$(echo "$stats" | cut -d' ' -f3)
  luts=$(count '^SB_LUT4$' "$work/$name.stat")
  ffs=$(count '^SB_DFF' "$work/$name.stat")
  brams=$(count '^SB_RAM40_4K' "$work/$name.stat")
  sprams=$(count '^SB_SPRAM256KA$' "$work/$name.stat")
  dsps=$(count '^SB_MAC16$' "$work/$name.stat")
  lcs=$(grep -m1 'ICESTORM_LC:' "$work/$name.s1.pnr.log" | sed 's/.*ICESTORM_LC: *\([0-9]*\)\/ *\([0-9]*\).*/\1\/\2/')
  tb=$(ls "$build"/bin/tb_vedm_rtl_${w}x${h}_cw*_b${banks}_e${edge} 2> /dev/null | head -1)  # clocks: W, H, BANKS, EDGE
  alone="-"; streamed="-"
  if [ -n "$tb" ] && [ -x "$tb" ]; then
    out=$("$tb" "$root/tests/data/maps")
    alone=$(echo "$out" | sed -n 's/^full .* alone: \([0-9]*\) cycles.*/\1/p')
    streamed=$(echo "$out" | sed -n 's/^full .* in a stream: \([0-9]*\) cycles.*/\1/p')
  fi
  fps="-"
  if [ "$streamed" != "-" ]; then
    fps=$(awk -v c="$streamed" -v f="$fmed" 'BEGIN { printf "%.0f", f * 1e6 / c }')
  fi
  step5=$([ "$edge" = 1 ] && echo yes || echo no)
  echo "| $dev $pkg | ${w}x${h} | $cw | $banks | $step5 | $luts | $lcs | $ffs | $brams | $sprams | $dsps | $fmin / **$fmed** / $fmx | $alone | $streamed | $fps |"
done > "$work/rows.md"

{
  echo "| device | frame | coord bits | frame stores | step 5 | SB_LUT4 | logic cells | flip-flops | BRAM (4 Kbit) | SPRAM | DSP | fmax MHz min / **median** / max (seeds $(echo $seeds | tr ' ' ',')) | clocks per frame alone | clocks per frame in a stream | frames/s in a stream at the median fmax |"
  echo "| --- | --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
  cat "$work/rows.md"
} > "$work/table.md"

if [ -f "$doc" ] && grep -q '<!-- synth table begin -->' "$doc"; then
  awk -v table="$work/table.md" '
    /<!-- synth table begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
    /<!-- synth table end -->/ { skip = 0 }
    !skip { print }' "$doc" > "$work/hls.md.new"
  mv "$work/hls.md.new" "$doc"
  echo "table written into $doc" >&2
fi
cat "$work/table.md"
"$root/hls/synth/critical_paths.sh" "$build" > /dev/null  # build-dir/synth/critical.txt
