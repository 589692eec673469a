#!/usr/bin/env bash
# camera_tradeoff.sh [CSV] [OUT.png]: runs bench's camera_tradeoff on one core
# (the real OSMesa renderer, band by band, then the CMOS model and the
# filters: median CPU ms per frame against the error to the full model
# rendered one band per row, per preset and band count, head still and
# panning at 0.3 deg/ms) and charts it with gnuplot: mean absolute Y error on
# the left, the pink ball's centroid error on the right. Defaults:
# docs/data/camera_tradeoff.csv, docs/images/camera_tradeoff.png.
# CAMERA_TRADEOFF_PLOT_ONLY=1 redraws from the CSV without measuring.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
csv=${1:-$root/docs/data/camera_tradeoff.csv}
out=${2:-$root/docs/images/camera_tradeoff.png}
tool=${AIBO_BUILD_DIR:-$root/build}/bench/camera_tradeoff
command -v gnuplot >/dev/null || { echo "gnuplot is not installed (apt-get install gnuplot-nox)" >&2; exit 1; }
[[ -n ${CAMERA_TRADEOFF_PLOT_ONLY:-} ]] || taskset -c 0 "$tool" "$csv"
dat=$(mktemp)
trap 'rm -f "$dat"*' EXIT
# One block per preset and pan rate over the band counts (the reference's own
# point, error 0, is left out of the log scale); the presets' own plans apart.
for rate in 0.00 0.30; do
    for preset in ideal paper full; do
        awk -F, -v r="$rate" -v p="$preset" \
            '$1 == r && $2 == p && !($2 == "full" && $3 == 288 && r == "0.30") { print $4, $5, $6, $3 }' \
            "$csv" > "$dat.$preset$rate"
    done
done
awk -F, 'NR > 1 && $2 ~ /_auto$/ { sub(/_auto/, "", $2); printf "%s %s %s \"%s %s/%s\"\n", $4, $5, $6, $2, $1, $3 }' \
    "$csv" > "$dat.auto"
gnuplot <<GP
set terminal pngcairo size 1200,560 font "sans,10" noenhanced
set output "$out"
set multiplot layout 1,2 title "Whole camera frame with the real renderer: speed against accuracy (one core; reference: full model, one band per row)"
set xlabel "CPU per frame [ms], median of 15 (render per band + CMOS + multires + CDT)"
set logscale xy
set grid
set key top right font ",8"
set xrange [0.9:20]
set ylabel "mean |Y - Y_ref| + 0.01 [levels]"
plot "$dat.full0.30" using 1:(\$2+0.01) with linespoints pt 7 lc 1 title "full, pan 0.3, bands 1..144", \
     "$dat.full0.30" using 1:(\$2+0.01):4 with labels offset 0,0.8 font ",7" notitle, \
     "$dat.paper0.30" using 1:(\$2+0.01) with linespoints pt 5 lc 2 title "paper, pan 0.3", \
     "$dat.ideal0.30" using 1:(\$2+0.01) with linespoints pt 9 lc 3 title "ideal, pan 0.3", \
     "$dat.full0.00" using 1:(\$2+0.01) with linespoints pt 6 lc 1 dt 2 title "full, still", \
     "$dat.paper0.00" using 1:(\$2+0.01) with linespoints pt 4 lc 2 dt 2 title "paper, still", \
     "$dat.ideal0.00" using 1:(\$2+0.01) with linespoints pt 8 lc 3 dt 2 title "ideal, still", \
     "$dat.auto" using 1:(\$2+0.01) with points pt 3 ps 2 lc 7 title "preset's own band plan", \
     "$dat.auto" using 1:(\$2+0.01):4 with labels offset 0,-1 font ",7" notitle
set ylabel "ball centroid error + 0.01 [px]"
plot "$dat.full0.30" using 1:(\$3+0.01) with linespoints pt 7 lc 1 title "full, pan 0.3, bands 1..144", \
     "$dat.full0.30" using 1:(\$3+0.01):4 with labels offset 0,0.8 font ",7" notitle, \
     "$dat.paper0.30" using 1:(\$3+0.01) with linespoints pt 5 lc 2 title "paper, pan 0.3", \
     "$dat.ideal0.30" using 1:(\$3+0.01) with linespoints pt 9 lc 3 title "ideal, pan 0.3", \
     "$dat.full0.00" using 1:(\$3+0.01) with linespoints pt 6 lc 1 dt 2 title "full, still", \
     "$dat.paper0.00" using 1:(\$3+0.01) with linespoints pt 4 lc 2 dt 2 title "paper, still", \
     "$dat.ideal0.00" using 1:(\$3+0.01) with linespoints pt 8 lc 3 dt 2 title "ideal, still", \
     "$dat.auto" using 1:(\$3+0.01) with points pt 3 ps 2 lc 7 title "preset's own band plan", \
     "$dat.auto" using 1:(\$3+0.01):4 with labels offset 0,-1 font ",7" notitle
unset multiplot
GP
echo "wrote $out"
