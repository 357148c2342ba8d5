#!/bin/bash
# A square of phase 2 relaxing into a circle (ndim=3: a cube into a sphere), run with meniscus.
#   bash run.sh                    # nx = 40, 2-D, t = 0.5
#   nx=20 ndim=3 bash run.sh       # the cube, coarser
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-40}
ndim=${ndim:-2}
t_end=${t_end:-0.5}
dname=${dname:-data-nx${nx}-ndim${ndim}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in square.lmp -var nx "$nx" -var ndim "$ndim" -var t_end "$t_end" -var dname "$dname" \
    -log none | grep '^square_to_circle:\|^Total wall time'

# pictures: an animation by type, the last frame, Rg against time with the expected value
"$lmp" render "$dname"/dump*.dat -o "$dname/square.gif" > /dev/null
"$lmp" render "$dname"/dump*.dat -o "$dname/final.png" > /dev/null
"$lmp" plot "$dname/rg.dat" --x 1 --y 2,3 --labels "SPH,circle/sphere of equal size" \
    --xlabel "time (s)" --ylabel "radius of gyration (m)" \
    --title "square to circle, ndim = $ndim, nx = $nx" -o "$dname/rg.png" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  dump*.dat (every 100 steps; OVITO/VMD read them), rg.dat (time, Rg, expected Rg), log.lammps"
echo "  square.gif (animation), final.png (last frame), rg.png (Rg against time)"
