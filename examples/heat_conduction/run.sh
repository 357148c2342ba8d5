#!/bin/bash
# Heat conduction between two halves of a strip, run with meniscus.
#   bash run.sh                 # nx = 100 particles across 1 m, t = 4 s
#   nx=200 bash run.sh          # finer (h = 2 dx follows)
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-100}
t_end=${t_end:-4.0}
dname=${dname:-data-nx${nx}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in heat.lmp -var nx "$nx" -var t_end "$t_end" -var dname "$dname" -log none \
    | grep '^heat_conduction:\|^Total wall time'

# the final profile along x (one value per column of particles) beside the exact erf profile;
# awk has no erf, so it uses the Abramowitz-Stegun 7.1.26 formula (error below 1.5e-7)
awk -v t="$t_end" -v nx="$nx" '
     function erf(z,  s, k) { s = z < 0 ? -1 : 1; z = z < 0 ? -z : z; k = 1 / (1 + 0.3275911 * z)
         return s * (1 - k * (0.254829592 + k * (-0.284496736 + k * (1.421413741 + k * (-1.453152027 + k * 1.061405429)))) * exp(-z * z)) }
     BEGIN { print "# x e_sph e_exact"; x0 = 0.5 - 0.5 / nx; ell = sqrt(4e-4 * t) }
     /^ITEM: ATOMS/ { atoms = 1; next }
     atoms && NF == 3 && !seen[$2]++ { printf "%g %g %g\n", $2, $3, 1.5 + 0.5 * erf(($2 - x0) / ell) }' \
    "$dname/final.dat" | sort -g > "$dname/profile.dat"
awk '!/^#/ { d = $2 - $3; if (d < 0) d = -d; if (d > m) { m = d; xm = $1 } }
     END { printf "heat_conduction: largest |e_sph - e_exact| = %.4f (%.2f %% of the jump 1) at x = %g\n", m, 100 * m, xm }' \
    "$dname/profile.dat"
"$lmp" plot "$dname/profile.dat" --x 1 --y 2,3 --labels "SPH,1.5 + 0.5 erf((x - x0)/sqrt(4Dt))" \
    --xlabel "x (m)" --ylabel "e" --title "heat conduction at t = $t_end s, nx = $nx" \
    -o "$dname/profile.png" > /dev/null
"$lmp" render "$dname"/dump*.dat --color c_e --map bluered -o "$dname/heat.gif" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  final.dat (id x e at t = $t_end), profile.dat (x, SPH, exact), dump*.dat (every 20 steps), log.lammps"
echo "  profile.png (profile against the erf solution), heat.gif (particles coloured by e)"
