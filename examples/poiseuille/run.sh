#!/bin/bash
# Reverse Poiseuille flow (Morris et al. 1997 parameters), run with meniscus.
#   bash run.sh                  # ny = 30 particle rows across the periodic strip (two channels)
#   ny=18 bash run.sh            # coarser (keep ny = 2 mod 4 so a row sits at each peak)
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
ny=${ny:-30}
nx=${nx:-5}
dname=${dname:-data-ny${ny}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in poiseuille.lmp -var ny "$ny" -var nx "$nx" -var dname "$dname" -log none \
    | grep '^poiseuille:\|^Total wall time'

# the averaged profile beside the steady solution v = F/(2 nu) y (L - y) in each half
# (L = 1e-3, F = 1e-4, nu = 1e-6; reduced y of vx.av times Ly = 2L)
awk 'BEGIN { L = 1e-3; F = 1e-4; nu = 1e-6; print "# y vx_sph vx_steady" }
     /^#/ || NF < 4 { next }
     { y = $2 * 2 * L
       v = (y < L) ? F / (2 * nu) * y * (L - y) : -F / (2 * nu) * (y - L) * (2 * L - y)
       printf "%g %g %g\n", y, $4, v
       if ($4 > peak) peak = $4 }
     END { printf "poiseuille: peak of the averaged profile %g, steady peak F L^2/(8 nu) = %g\n", peak, F * L * L / (8 * nu) > "/dev/stderr" }' \
    "$dname/vx.av" > "$dname/profile.dat"
"$lmp" plot "$dname/profile.dat" --x 1 --y 2,3 --labels "SPH (t = 0.5 ... 1 s),steady Poiseuille" \
    --xlabel "y (m)" --ylabel "vx (m/s)" --title "reverse Poiseuille flow, ny = $ny" \
    -o "$dname/profile.png" > /dev/null
"$lmp" render "$dname"/dump*.dat --color vx --map bluewhitered -o "$dname/flow.gif" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  vx.av (fix ave/spatial, one bin per particle row), profile.dat (y, SPH, steady), dump*.dat, log.lammps"
echo "  profile.png (profile against the steady solution), flow.gif (particles coloured by vx)"
