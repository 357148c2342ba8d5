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
if [ -z "${lmp:-}" ]; then
    lmp=$here/../../target/release/meniscus
    # build the program on first use (a fresh clone has none)
    if [ ! -x "$lmp" ] || [ -n "$(find "$here/../../crates" -newer "$lmp" -name '*.rs' -print -quit 2>/dev/null)" ]; then
        (cd "$here/../.." && cargo build --release -p meniscus --quiet)
    fi
fi
if [ ! -x "$lmp" ]; then
    echo "run.sh: no meniscus binary at $lmp (set lmp=...)" >&2
    exit 1
fi
cd "$here"
mkdir -p "$dname"
"$lmp" -in droplet.lmp -var icase "$icase" -var dname "$dname" -var nx "$nx" -log none

# pictures and numbers: an animation, the contact angle per frame, and plots
"$lmp" render "$dname"/dump*.dat -o "$dname/droplet.gif" > /dev/null
"$lmp" render "$dname"/dump*.dat -o "$dname/final.png" > /dev/null
"$lmp" analyze contact-angle "$dname"/dump*.dat > "$dname/angle.dat"
"$lmp" plot "$dname/angle.dat" --x 1 --y 2,3 --labels "circle fit,2 atan(2H/W)" \
    --xlabel "step" --ylabel "contact angle (degrees)" --title "contact angle, case $icase, nx = $nx" \
    -o "$dname/angle.png" > /dev/null
"$lmp" plot "$dname/rg.dat" --x 1 --y 2 --xlabel "time" --ylabel "radius of gyration" \
    --title "droplet shape, case $icase, nx = $nx" -o "$dname/rg.png" > /dev/null
echo
tail -n 1 "$dname/angle.dat"
echo "outputs in $here/$dname:"
echo "  dump*.dat (every 100 steps; OVITO/VMD read them), rg.dat (time, Rg, aspect), droplet.dat (initial state)"
echo "  droplet.gif (animation), final.png (last frame), angle.dat + angle.png (contact angle per frame), rg.png"
