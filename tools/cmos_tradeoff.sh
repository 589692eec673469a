#!/usr/bin/env bash
# cmos_tradeoff.sh [CSV] [OUT.png]: runs bench's cmos_tradeoff on one core
# (milliseconds of CPU per frame against the mean absolute Y error to the full
# model, per preset and per line-exposure band count) and charts it with
# gnuplot. Defaults: docs/data/cmos_tradeoff.csv, docs/images/cmos_tradeoff.png.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
csv=${1:-$root/docs/data/cmos_tradeoff.csv}
out=${2:-$root/docs/images/cmos_tradeoff.png}
tool=${AIBO_BUILD_DIR:-$root/build}/bench/cmos_tradeoff
command -v gnuplot >/dev/null || { echo "gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 1; }
[[ -n ${CMOS_TRADEOFF_PLOT_ONLY:-} ]] || taskset -c 0 "$tool" "$csv"
dat=$(mktemp)
trap 'rm -f "$dat"*' EXIT
# One gnuplot block per series: band counts at each pan rate, presets apart.
for rate in 0.10 0.30; do
    awk -F, -v r="$rate" '$1 == r && $2 == "full_bands" { print $4, $5, $3 }' "$csv" > "$dat.bands$rate"
done
awk -F, 'NR > 1 && $2 != "full_bands" { printf "%s %s \"%s %s/%s\"\n", $4, $5, $2, $1, $3 }' "$csv" > "$dat.presets"
gnuplot <<GP
set terminal pngcairo size 900,520 font "sans,10" noenhanced
set output "$out"
set title "CMOS model: speed against accuracy (one core; error against the full model, one band per row)"
set xlabel "CPU per frame [ms], fastest of 61 (synthetic scene rendered per band + the model)"
set ylabel "mean |Y - Y_full| + 0.01 [levels] (log)"
set logscale y
set grid
set key top center
set xrange [0.3:1.45]
plot "$dat.bands0.10" using 1:(\$2+0.01):3 with linespoints pt 7 title "full, bands 1..288, pan 0.1 deg/ms", \
     "$dat.bands0.10" using 1:(\$2+0.01):3 with labels offset 1.2,0.5 font ",8" notitle, \
     "$dat.bands0.30" using 1:(\$2+0.01):3 with linespoints pt 5 title "full, bands 1..288, pan 0.3 deg/ms", \
     "$dat.bands0.30" using 1:(\$2+0.01):3 with labels offset 1.2,0.5 font ",8" notitle, \
     "$dat.presets" using 1:(\$2+0.01) with points pt 9 ps 1.5 title "presets (auto bands)", \
     "$dat.presets" using 1:(\$2+0.01):3 with labels offset 0,-0.9 font ",8" notitle
GP
echo "wrote $out"
