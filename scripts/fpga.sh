#!/usr/bin/env bash
# The machine as FPGA hardware: synthesizes, places and routes rtl/codi_machine.v for an iCE40
# HX8K (Yosys synth_ice40, nextpnr-ice40, icepack), from the smallest cube up to the largest that
# fits, with nextpnr's Fmax and a bitstream for each; synthesizes it with Yosys synth_xilinx at
# 4x4x4, 5x5x5 and 8x8x8 and fits LUTs and flip-flops per cell; writes docs/fpga.md.
#
#   scripts/fpga.sh                 the whole study (about 6 minutes on 2 cores)
#   scripts/fpga.sh --check SIZE    one iCE40 build at SIZE (e.g. 2x2x2), no report: checks that
#                                   the flow works (the test command runs it)
#   options: --out DIR (build files; default build/fpga), --doc FILE (default docs/fpga.md),
#            --ice40 "SIZES" (cubes to try, smallest first; default 2x2x2 3x3x3 4x4x4 5x5x5),
#            --xilinx "SIZES" (default 4x4x4 5x5x5 8x8x8), --seed N (nextpnr's placer seed, 1)
# Needs yosys, nextpnr-ice40 and fpga-icestorm (scripts/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

out=build/fpga
doc=docs/fpga.md
ice40_sizes="2x2x2 3x3x3 4x4x4 5x5x5"
xilinx_sizes="4x4x4 5x5x5 8x8x8"
check=""
seed=1
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a directory}; shift 2 ;;
    --doc) doc=${2:?--doc needs a file}; shift 2 ;;
    --ice40) ice40_sizes=${2:?--ice40 needs sizes}; shift 2 ;;
    --xilinx) xilinx_sizes=${2:?--xilinx needs sizes}; shift 2 ;;
    --check) check=${2:?--check needs a size}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "fpga.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for tool in yosys nextpnr-ice40 icepack; do
  command -v "$tool" >/dev/null || { echo "fpga.sh: $tool not found (run scripts/setup.sh)" >&2; exit 1; }
done
valid_size() { [[ "$1" =~ ^([1-9][0-9]?)x([1-9][0-9]?)x([1-9][0-9]?)$ ]]; }
for s in $check $ice40_sizes $xilinx_sizes; do
  valid_size "$s" || { echo "fpga.sh: size '$s' is not XxYxZ (each 1..64)" >&2; exit 2; }
done
mkdir -p "$out"

# HX8K: 7680 logic cells (one 4-input LUT and one flip-flop each); the CT256 package, whose 206
# I/O pins take the host interface's ports (the pins are left to the placer).
hx8k_lcs=7680

dims() { echo "${1//x/ }"; }
cells_of() { local x y z; read -r x y z <<<"$(dims "$1")"; echo $((x * y * z)); }
# a / b with the given decimals.
ratio() { awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { printf "%.*f", d, a / b }'; }
# Sum of the counts of the cell types matching a pattern in a Yosys stat file.
count() { awk -v pat="$2" '$1 ~ pat && $2 ~ /^[0-9]+$/ { n += $2 } END { print n + 0 }' "$1"; }

# Yosys for one size and flow; writes $out/<flow>_<size>.{stat,json} and the log.
synthesize() {
  local flow=$1 size=$2 x y z extra=""
  read -r x y z <<<"$(dims "$size")"
  [ "$flow" = synth_ice40 ] && extra="-json $out/${flow}_${size}.json"
  local start=$SECONDS
  if ! yosys -q -l "$out/${flow}_${size}.log" -p "read_verilog -I$root/rtl $root/rtl/codi_machine.v $root/rtl/codi_tile.v; chparam -set X $x -set Y $y -set Z $z codi_machine; hierarchy -top codi_machine; flatten; rename -top codi_machine; $flow -top codi_machine $extra; check -assert; tee -q -o $out/${flow}_${size}.stat stat" >/dev/null 2>&1; then
    echo "fpga.sh: yosys $flow failed at $size (log: $out/${flow}_${size}.log)" >&2
    return 1
  fi
  echo $((SECONDS - start)) > "$out/${flow}_${size}.seconds"
}

# nextpnr-ice40 and icepack for one size; prints "fmax" (MHz) or "-" when it does not route.
place_and_route() {
  local size=$1 base="$out/synth_ice40_$1"
  if ! nextpnr-ice40 --hx8k --package ct256 --pcf-allow-unconstrained --freq 12 --seed "$seed" \
      --json "$base.json" --asc "$base.asc" --report "$base.report.json" >"$base.pnr.log" 2>&1; then
    echo "-"
    return 0
  fi
  icepack "$base.asc" "$base.bin"
  # "Max frequency for clock '...': 41.23 MHz (PASS at 12.00 MHz)": the last report is final.
  grep -o "Max frequency for clock '[^']*': [0-9.]* MHz" "$base.pnr.log" | tail -1 | awk '{print $(NF-1)}'
}

if [ -n "$check" ]; then
  synthesize synth_ice40 "$check"
  fmax=$(place_and_route "$check")
  stat="$out/synth_ice40_$check.stat"
  if [ "$fmax" = "-" ] || [ ! -s "$out/synth_ice40_$check.bin" ]; then
    echo "fpga.sh: nextpnr-ice40 did not place and route $check (log: $out/synth_ice40_$check.pnr.log)" >&2
    exit 1
  fi
  echo "$check: $(count "$stat" '^SB_LUT4$') LUT4, $(count "$stat" '^SB_DFF') flip-flops, Fmax $fmax MHz, bitstream $out/synth_ice40_$check.bin"
  exit 0
fi

cpu=$(awk -F: '/model name/ { sub(/^ */, "", $2); print $2; exit }' /proc/cpuinfo)
yosys_version=$(yosys -V | awk '{print $2}')
nextpnr_version="nextpnr-ice40 $(nextpnr-ice40 --version 2>&1 | head -1 | sed -n 's/.*(Version \(.*\)).*/\1/p')"

# iCE40: smallest first, until a size does not fit.
ice40_rows=""
largest=""
too_big=""
for size in $ice40_sizes; do
  if [ -n "$too_big" ]; then
    too_big="$too_big $size"
    continue
  fi
  echo "fpga.sh: iCE40 HX8K $size: synthesis" >&2
  synthesize synth_ice40 "$size"
  stat="$out/synth_ice40_$size.stat"
  n=$(cells_of "$size")
  luts=$(count "$stat" '^SB_LUT4$')
  ffs=$(count "$stat" '^SB_DFF')
  carries=$(count "$stat" '^SB_CARRY$')
  if [ "$luts" -gt "$hx8k_lcs" ] || [ "$ffs" -gt "$hx8k_lcs" ]; then
    too_big=$size
    ice40_rows+="| $size | $n | $luts | $ffs | $(ratio "$luts" "$n" 1) | does not fit ($luts LUTs > $hx8k_lcs) | - | - |"$'\n'
    continue
  fi
  echo "fpga.sh: iCE40 HX8K $size: place and route" >&2
  fmax=$(place_and_route "$size")
  if [ "$fmax" = "-" ]; then
    too_big=$size
    used=$(grep -o 'ICESTORM_LC: *[0-9]*/ *[0-9]* *[0-9]*%' "$out/synth_ice40_$size.pnr.log" | tail -1 | sed 's/ICESTORM_LC: *//; s/ *\/ */ of /; s/ *\([0-9]*%\)/ (\1)/')
    ice40_rows+="| $size | $n | $luts | $ffs | $(ratio "$luts" "$n" 1) | does not fit: needs ${used:-more than all} logic cells | - | - |"$'\n'
    continue
  fi
  lcs=$(grep -o '"ICESTORM_LC": {[^}]*}' "$out/synth_ice40_$size.report.json" | grep -o '"used": [0-9]*' | awk '{print $2}')
  largest=$size
  ice40_rows+="| $size | $n | $luts | $ffs | $(ratio "$luts" "$n" 1) | ${lcs:-?} of $hx8k_lcs logic cells, $carries carries | $fmax | $(ratio "$(awk -v f="$fmax" -v n="$n" 'BEGIN { print f * n }')" 1000 2) |"$'\n'
done

# Xilinx 7-series (synthesis only): LUTs and flip-flops against cells, fitted by least squares.
xilinx_rows=""
fit_points=""
for size in $xilinx_sizes; do
  echo "fpga.sh: Xilinx $size: synthesis" >&2
  synthesize synth_xilinx "$size"
  stat="$out/synth_xilinx_$size.stat"
  n=$(cells_of "$size")
  luts=$(count "$stat" '^LUT[1-6]$')
  ffs=$(count "$stat" '^FD')
  muxes=$(count "$stat" '^MUXF[78]$')
  secs=$(cat "$out/synth_xilinx_$size.seconds")
  fit_points+="$n $luts $ffs"$'\n'
  xilinx_rows+="| $size | $n | $luts | $ffs | $muxes | $(ratio "$luts" "$n" 1) | $(ratio "$ffs" "$n" 1) | $secs s |"$'\n'
done
fit=$(printf '%s' "$fit_points" | awk '
  { n[NR] = $1; l[NR] = $2; f[NR] = $3; sn += $1; sl += $2; sf += $3; snn += $1 * $1; snl += $1 * $2; snf += $1 * $3 }
  END {
    k = NR; d = k * snn - sn * sn
    if (k < 2 || d == 0) { print "-"; exit }
    bl = (k * snl - sn * sl) / d; al = (sl - bl * sn) / k
    bf = (k * snf - sn * sf) / d; af = (sf - bf * sn) / k
    printf "LUTs = %.1f x cells %+.0f; flip-flops = %.2f x cells %+.0f", bl, al, bf, af
  }')

# Where the logic goes, by part of the RTL (generic gates before LUT mapping).
share_size=${xilinx_sizes%% *}
echo "fpga.sh: logic by part of the RTL at $share_size" >&2
share=$(scripts/logic-share.sh "$share_size" "$out")

tmp="$doc.tmp.$$"
{
  echo "# The machine on FPGAs"
  echo
  echo "Written by \`scripts/fpga.sh\` on $(date -u +%Y-%m-%d) ($cpu; Yosys $yosys_version, $nextpnr_version)."
  echo "Every figure below is from that run; rerun the script to bring them up to date."
  echo
  echo "The design is \`rtl/codi_machine.v\` with its tiles (\`rtl/codi_tile.v\`, flattened) as the"
  echo "simulators run it: one CA step of the whole array per clock, the host interface of"
  echo "\`rtl/README.md\` (one command per clock, a"
  echo "three-stage registered readout), no reset on the cell registers. Cell updates per second"
  echo "are cells x Fmax: a signaling step per clock, as the host issues them back to back."
  echo
  echo "## iCE40 HX8K (Lattice; 7,680 logic cells; synth_ice40, nextpnr-ice40, icepack)"
  echo
  echo "| size | cells | LUT4 | flip-flops | LUT4 per cell | placed and routed | Fmax (MHz) | cell updates/s (G) |"
  echo "|---|---|---|---|---|---|---|---|"
  printf '%s' "$ice40_rows"
  echo
  if [ -n "$largest" ]; then
    echo "The largest cube that fits is **$largest**; its bitstream is \`$out/synth_ice40_$largest.bin\`."
  else
    echo "No size tried fits the HX8K."
  fi
  if [ -n "$too_big" ]; then
    echo "Sizes that do not fit: $too_big (and every larger one)."
  fi
  echo "nextpnr was asked for 12 MHz and places the ports on pins of its choosing (no pin"
  echo "constraints); Fmax is nextpnr's estimate after routing, placer seed $seed."
  echo
  echo "## Xilinx 7-series (synth_xilinx, synthesis only)"
  echo
  echo "| size | cells | LUTs (LUT1-6) | flip-flops | MUXF7/F8 | LUTs per cell | flip-flops per cell | synthesis time |"
  echo "|---|---|---|---|---|---|---|---|"
  printf '%s' "$xilinx_rows"
  echo
  echo "Least-squares fit over these sizes: $fit."
  echo
  echo "Where the logic goes: the gates of Yosys' generic synthesis before LUT mapping (every"
  echo "AND, OR, XOR, NOT and 2:1 multiplexer), by the RTL line each came from"
  echo "(\`scripts/logic-share.sh\`; LUT mapping then merges gates across these parts):"
  echo
  printf '%s\n' "$share"
  echo
  echo "Where the flip-flops go, per cell (from the RTL; synthesis keeps them all but the phantom"
  echo "cells' state): growth state 5 (type 2, gate 3), signaling state 5 (sig 1, counter 4), host"
  echo "interface 10 (gene 8, inject 1, clamp 1), plus the readout pipeline (10 per 64-cell word,"
  echo "10 per group of 64 words, 10 out) and the command registers (about 80)."
  echo
  echo "## Beside the CAM-Brain Machine"
  echo
  echo "| machine | cells | cell updates/s | per chip |"
  echo "|---|---|---|---|"
  echo "| CBM (ATR and Genobyte, 1999): 72 Xilinx XC6264 | modules of 13,824 held in RAM | 130 G | about 1.8 G |"
  echo "| CBM design of 1997: 2 modules of 4,096 cells at 12.8 MHz | 8,192 | 105 G | - |"
  echo "| XC6216 prototype: 64 CoDi cells placed and routed | 64 | not published | - |"
  if [ -n "$largest" ]; then
    n=$(cells_of "$largest")
    f=$(grep -F "| $largest |" <<<"$ice40_rows" | awk -F'|' '{gsub(/ /, "", $8); print $8}')
    g=$(ratio "$(awk -v f="$f" -v n="$n" 'BEGIN { print f * n }')" 1000 2)
    echo "| this RTL on one iCE40 HX8K, $largest | $n | $g G | $g G |"
  fi
  echo
  echo "The CBM's figures are the published ones (de Garis and colleagues, 1997-2000): it held"
  echo "its modules in RAM and updated them in its CA unit; how many cells its chips updated at"
  echo "once, and at what clock, is not published. One HX8K holds a few dozen cells of this"
  echo "design because every cell has its own copy of the rule in LUTs."
} >"$tmp"
mv "$tmp" "$doc"
echo "fpga.sh: wrote $doc" >&2
