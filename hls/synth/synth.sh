#!/bin/sh
# Synthesizes hls/rtl/vedm_stream.sv for iCE40 (Yosys synth_ice40, nextpnr-ice40) in a few
# configurations (top: hls/synth/vedm_fixed_top.sv, a fixed frame size) and writes the table
# of docs/hls.md between its two marker lines.
#
#   hls/synth/synth.sh [build-dir]
#
# build-dir (default build/hls) holds the Verilator testbenches of tests/hls; their measured
# cycles per full frame go into the table. Work files go to build-dir/synth.
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build/hls}
work=$build/synth
mkdir -p "$work"
rtl="$root/hls/rtl/vedm_stream.sv $root/hls/synth/vedm_fixed_top.sv"
doc=$root/docs/hls.md

# name device package W H CW yosys-options nextpnr-freq
configs="up5k_128x128_cw8_spram up5k sg48 128 128 8 -spram_-dsp 12
up5k_64x64_cw8_bram up5k sg48 64 64 8 -dsp 12
hx8k_64x64_cw8_bram hx8k ct256 64 64 8 _ 24"

count() {  # count CELL-REGEX stat-file: sum of the cells whose name matches
  awk -v re="$1" '$1 ~ re && $2 ~ /^[0-9]+$/ { n += $2 } END { print n + 0 }' "$2"
}

rows=""
echo "$configs" | while read -r name dev pkg w h cw yopts freq; do
  yopts=$(echo "$yopts" | tr '_' ' ')
  echo "== $name" >&2
  yosys -q -l "$work/$name.yosys.log" -p "read_verilog -sv $rtl; \
    chparam -set W $w -set H $h -set CW $cw vedm_fixed_top; \
    synth_ice40 $yopts -top vedm_fixed_top -json $work/$name.json; tee -q -o $work/$name.stat stat"
  nextpnr-ice40 --"$dev" --package "$pkg" --json "$work/$name.json" --asc "$work/$name.asc" \
    --freq "$freq" --timing-allow-fail --pcf-allow-unconstrained --seed 1 -l "$work/$name.pnr.log" \
    > /dev/null 2>&1 || echo "nextpnr failed for $name (see $work/$name.pnr.log)" >&2
  luts=$(count '^SB_LUT4$' "$work/$name.stat")
  ffs=$(count '^SB_DFF' "$work/$name.stat")
  brams=$(count '^SB_RAM40_4K' "$work/$name.stat")
  sprams=$(count '^SB_SPRAM256KA$' "$work/$name.stat")
  dsps=$(count '^SB_MAC16$' "$work/$name.stat")
  fmax=$(grep "Max frequency for clock *'clk" "$work/$name.pnr.log" | tail -1 | sed 's/.*: \([0-9.]*\) MHz.*/\1/')
  lcs=$(grep -m1 'ICESTORM_LC:' "$work/$name.pnr.log" | sed 's/.*ICESTORM_LC: *\([0-9]*\)\/ *\([0-9]*\).*/\1\/\2/')
  tb=$(ls "$build"/bin/tb_vedm_rtl_${w}x${h}_cw* 2> /dev/null | head -1)  # cycles depend on W, H only
  cycles="(not simulated)"
  if [ -n "$tb" ] && [ -x "$tb" ]; then
    cycles=$("$tb" "$root/tests/data/maps" | sed -n 's/^full .*: \([0-9]*\) cycles.*/\1/p')
  fi
  frame_us="-"
  if [ -n "$fmax" ] && [ "$cycles" != "(not simulated)" ]; then
    frame_us=$(awk -v c="$cycles" -v f="$fmax" 'BEGIN { printf "%.0f", c / f }')
  fi
  echo "| $dev $pkg | ${w}x${h} | $cw | $luts | $lcs | $ffs | $brams x 4 Kbit | $sprams | $dsps | $fmax | $cycles | $frame_us |"
done > "$work/rows.md"

{
  echo "| device | frame | coord bits | SB_LUT4 | logic cells used | flip-flops | BRAM | SPRAM (256 Kbit) | DSP | fmax MHz (nextpnr) | cycles per frame (Verilator) | us per frame at fmax |"
  echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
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
