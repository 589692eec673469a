#!/usr/bin/env bash
# plot_joint.sh TREE LOCATOR OUT.png [SECONDS]: runs a memory-stick tree with
# --trace joints=..., and plots one joint's command against its measured angle
# (degrees over virtual time). Needs gnuplot (Debian: gnuplot-nox); used for
# the pictures in docs/, not by the build or the tests.
set -euo pipefail
[[ $# -ge 3 ]] || { echo "usage: $0 TREE LOCATOR OUT.png [SECONDS]" >&2; exit 1; }
tree=$1 locator=$2 out=$3 seconds=${4:-8}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
robot=${AIBO_BUILD_DIR:-$root/build}/bin/aibo-robot
command -v gnuplot >/dev/null || { echo "gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 1; }
csv=$(mktemp)
trap 'rm -f "$csv" "$csv.dat"' EXIT
"$robot" "$tree" --duration "$seconds" --trace "joints=$csv" >/dev/null
awk -F, -v loc="$locator" '$2 == loc { printf "%s %.4f %.4f\n", $1, $3 * 180e-6 / 3.14159265, $4 * 180e-6 / 3.14159265 }' \
    "$csv" > "$csv.dat"
[[ -s $csv.dat ]] || { echo "no samples for $locator in the trace" >&2; exit 1; }
gnuplot <<GP
set terminal pngcairo size 900,420 font "sans,10"
set output "$out"
set title "$locator: command and measured angle (aibo-robot --trace joints=...)"
set xlabel "virtual time [s]"
set ylabel "angle [deg]"
set grid
set key bottom left
plot "$csv.dat" using 1:2 with lines lw 2 title "command", \
     "$csv.dat" using 1:3 with lines lw 2 dt 2 title "measured"
GP
echo "wrote $out"
