#!/bin/bash
# The sessile-droplet case of the lecture, run with meniscus.
#   bash run.sh                 # nx = 121, case 2 (acute angle)
#   nx=40 icase=1 bash run.sh   # coarser, obtuse angle
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-121}
icase=${icase:-2}
dname=${dname:-data-wall-nx${nx}-case${icase}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in droplet.lmp -var icase "$icase" -var dname "$dname" -var nx "$nx" -log none

# pictures and numbers: an animation, the contact angle per frame, and plots
"$lmp" render "$dname"/dump*.dat -o "$dname/droplet.gif" > /dev/null
"$lmp" render "$dname"/dump*.dat -o "$dname/final.png" > /dev/null
if "$lmp" analyze contact-angle "$dname"/dump*.dat > "$dname/angle.dat"; then
    "$lmp" plot "$dname/angle.dat" --x 1 --y 2,3 --labels "circle fit,2 atan(2H/W)" \
        --xlabel "step" --ylabel "contact angle (degrees)" --title "contact angle, case $icase, nx = $nx" \
        -o "$dname/angle.png" > /dev/null
else
    echo "run.sh: no contact angle measured (the droplet is too small at nx = $nx)" >> "$dname/angle.dat"
fi
"$lmp" plot "$dname/rg.dat" --x 1 --y 2 --xlabel "time" --ylabel "radius of gyration" \
    --title "droplet shape, case $icase, nx = $nx" -o "$dname/rg.png" > /dev/null
echo
grep -E '^# (mean over|still moving)' "$dname/angle.dat" || tail -n 1 "$dname/angle.dat"
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  dump*.dat (every 100 steps; OVITO/VMD read them), rg.dat (time, Rg, aspect), droplet.dat (initial state)"
echo "  droplet.gif (animation), final.png (last frame), angle.dat + angle.png (contact angle per frame), rg.png"
