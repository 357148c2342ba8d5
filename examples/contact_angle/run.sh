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
lmp=${lmp:-$here/../../target/release/meniscus}
if [ ! -x "$lmp" ]; then
    echo "run.sh: no meniscus binary at $lmp (build it with: cargo build --release -p meniscus, or set lmp=...)" >&2
    exit 1
fi
cd "$here"
mkdir -p "$dname"
"$lmp" -in droplet.lmp -var icase "$icase" -var dname "$dname" -var nx "$nx" -log none
echo "outputs in $here/$dname: log.lammps, dump*.dat (every 100 steps), rg.dat (time, Rg, aspect), droplet.dat (initial state)"
