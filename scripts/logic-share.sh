#!/usr/bin/env bash
# Where the logic of the machine (rtl/codi_machine.v and its tiles, rtl/codi_tile.v) goes:
# synthesizes the machine at SIZE with Yosys, flattened, down to generic gates (synth up to
# LUT mapping, then techmap: AND, OR, XOR, MUX, ... each of one or two inputs, or a 2:1
# multiplexer), counts the gates by the RTL line each came from (Yosys keeps the source
# location), and sums them by part of the rule: growth, signaling, the logic they share (the
# command select of the sent and next-state planes, the receive logic, the decodes), and the
# host interface (gene writes, load, inject and clamp bits, the idle hold, the readout, the
# command registers, the tile wiring). Prints a Markdown table. Used by scripts/fpga.sh; LUT
# mapping then merges gates across parts, so these are shares of the logic before mapping.
# Usage: scripts/logic-share.sh SIZE [WORKDIR]
set -euo pipefail
cd "$(dirname "$0")/.."
size=${1:?usage: scripts/logic-share.sh SIZE [WORKDIR]}
[[ "$size" =~ ^([1-9][0-9]?)x([1-9][0-9]?)x([1-9][0-9]?)$ ]] ||
  { echo "logic-share.sh: size '$size' is not XxYxZ" >&2; exit 2; }
dir=${2:-build/fpga}
mkdir -p "$dir"
read -r x y z <<<"${size//x/ }"
netlist="$dir/gates_$size.v"
yosys -q -l "$dir/gates_$size.log" -p "read_verilog -I$PWD/rtl $PWD/rtl/codi_machine.v $PWD/rtl/codi_tile.v; chparam -set X $x -set Y $y -set Z $z codi_machine; hierarchy -top codi_machine; flatten; rename -top codi_machine; synth -top codi_machine -run :fine; opt -full; techmap; opt -fast; opt_clean; write_verilog -noexpr $netlist" >/dev/null 2>&1 ||
  { echo "logic-share.sh: yosys failed at $size (log: $dir/gates_$size.log)" >&2; exit 1; }

# The part of the rule each RTL line belongs to, from the section headers and case labels.
awk '
  FNR == 1                            { sec = "host"; label = ""; fn = "" }
  /\/\/ The cell rule.s decodes/       { sec = "shared" }
  /\/\/ One register block per word/   { sec = "host" }
  /\/\/ What each cell sends/          { sec = "send" }
  /\/\/ What each cell receives/       { sec = "shared" }
  /\/\/ Next state: type and gate/     { sec = "morph" }
  /\/\/ Next state: signal and counter/ { sec = "signal" }
  /\/\/ Readout  \/\//                 { sec = "host" }
  /^ *(OP_[A-Z]+|default):/ { label = $1; sub(/:$/, "", label) }
  /^ *function .*(xor3|maj3|count6|gate_is)\(/ { fn = "signaling" }
  /^ *function .*blank_of\(/ { fn = "growth" }
  /\/\/ (Command and config|Cell state)/ { sec = "host" }
  {
    part = "host"
    if (fn != "") part = fn
    else if ($0 ~ /^ *case \(op_[qi]\)/ && (sec == "send" || sec == "morph" || sec == "signal")) part = "shared"
    else if (sec == "shared") part = "shared"
    else if (sec == "send") part = (label == "OP_GROW") ? "growth" : (label == "OP_SIGNAL") ? "signaling" : "host"
    else if (sec == "morph") part = (label == "OP_GROW") ? "growth" : "host"
    else if (sec == "signal") part = (label == "OP_SIGNAL") ? "signaling" : "host"
    print FILENAME ":" FNR, part
    if ($0 ~ /^ *endfunction/) fn = ""
  }' rtl/codi_tile.v rtl/codi_rule.vh rtl/codi_machine.v >"$dir/parts.txt"

# One line per gate: the RTL file and line it came from (none when Yosys kept none): the
# tile's line, where a flattened gate names both its tile's instance and the line in the tile.
awk '/^ *\(\* .*src = / { src = "none"; if (match($0, /codi_tile\.v:[0-9]+/) || match($0, /codi_rule\.vh:[0-9]+/) || match($0, /codi_machine\.v:[0-9]+/)) src = "rtl/" substr($0, RSTART, RLENGTH); next }
     /^ *\\\$_(AND|OR|XOR|NOT|MUX|ANDNOT|ORNOT|NAND|NOR|XNOR)_ / { print src }
     /;$/ { src = "none" }' "$netlist" >"$dir/gate_lines.txt"
awk -v size="$size" '
  NR == FNR { part[$1] = $2; next }
  { p = ($1 in part) ? part[$1] : "host"; n[p]++; total++ }
  END {
    if (total == 0) { print "logic-share.sh: no gates found" > "/dev/stderr"; exit 1 }
    names["growth"] = "growth (what a cell sends and becomes while growing)"
    names["signaling"] = "signaling (what a cell sends, the dendrite and neuron update)"
    names["shared"] = "shared by both (the command select of the sent and next-state planes, receive, decodes)"
    names["host"] = "host interface (gene writes, load, inject and clamp bits, idle hold, readout, commands)"
    print "| part of the RTL (" size ") | gates | share |"
    print "|---|---|---|"
    split("growth signaling shared host", order, " ")
    for (i = 1; i <= 4; i++) printf "| %s | %d | %.0f%% |\n", names[order[i]], n[order[i]], 100 * n[order[i]] / total
    printf "| all | %d | |\n", total
  }' "$dir/parts.txt" "$dir/gate_lines.txt"
