#!/bin/bash
# Hysing et al. (2009) test case 1, the rising bubble, run with meniscus; the benchmark's
# circularity, centroid and rise velocity against time, and its three reference numbers.
#   bash run.sh                  # nx = 40 particles across the unit width
#   nx=80 bash run.sh            # finer
#   rest=0.003 bash run.sh       # the rest pressure in units of the liquid's rho c^2
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-40}
rest=${rest:-0.001}
t_end=${t_end:-3.0}
dname=${dname:-data-nx${nx}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
"$lmp" -in bubble.lmp -var nx "$nx" -var rest "$rest" -var t_end "$t_end" -var dname "$dname" -log none \
    | grep '^rising_bubble:\|^Total wall time'

# the benchmark quantities per dump frame (circularity from the colour field's 1/2 contour)
(cd "$here/../.." && cargo run --release --quiet -p research --example bubble_metrics -- dir="$out") \
    > "$dname/metrics.dat"
grep '^#' "$dname/metrics.dat" | tail -n 3
"$lmp" plot "$dname/metrics.dat" --x 1 --y 2 --also hysing2009_circularity.dat \
    --labels "SPH nx = $nx,Hysing et al. (2009): minimum" --xlabel "t" --ylabel "circularity" \
    --title "rising bubble: circularity" -o "$dname/circularity.png" > /dev/null
"$lmp" plot "$dname/centroid.dat" --x 1 --y 2 --also hysing2009_centroid.dat \
    --labels "SPH nx = $nx,Hysing et al. (2009): t = 3" --xlabel "t" --ylabel "centroid y_c" \
    --title "rising bubble: centroid" -o "$dname/centroid.png" > /dev/null
"$lmp" plot "$dname/centroid.dat" --x 1 --y 3 --also hysing2009_velocity.dat \
    --labels "SPH nx = $nx,Hysing et al. (2009): maximum" --xlabel "t" --ylabel "rise velocity v_c" \
    --title "rising bubble: rise velocity" -o "$dname/velocity.png" > /dev/null
"$lmp" render "$dname"/dump*.dat -o "$dname/bubble.gif" > /dev/null
echo "outputs in $out:"
echo "  centroid.dat (t, y_c, v_c every 0.01), metrics.dat (per frame: t, circularity, y_c, v_c, areas, clusters)"
echo "  circularity.png, centroid.png, velocity.png (against the reference values), bubble.gif, dump*.dat (every 0.05)"
