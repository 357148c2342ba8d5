#!/bin/bash
# The ideal-gas shock tube (Riemann problem), run with meniscus.
#   bash run.sh                       # x from -100 to 150, t = 20
#   t_end=10 bash run.sh
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
t_end=${t_end:-20}
xlo=${xlo:--100}
xhi=${xhi:-150}
dname=${dname:-data-t${t_end}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in shock.lmp -var t_end "$t_end" -var xlo "$xlo" -var xhi "$xhi" -var dname "$dname" \
    -log none | grep '^shock_tube:\|^Total wall time'

# the final state as a table sorted by x: x, rho, vx, e per unit mass, pressure (gamma - 1) rho e/m
awk 'BEGIN { print "# x rho vx u p" }
     /^ITEM: ATOMS/ { atoms = 1; next }
     atoms && NF == 7 { printf "%g %g %g %g %g\n", $3, $4, $5, $6 / $7, 0.4 * $4 * $6 / $7 }' \
    "$dname/final.dat" | sort -g > "$dname/profile.dat"
# the plateaus: means over the particles well inside each star region
awk -v t="$t_end" '!/^#/ { x = $1
       if (x > -0.1 * t && x < 0.4 * t) { nl++; rl += $2; pl += $5 }
       if (x > 0.8 * t && x < 1.35 * t) { nr++; rr += $2; pr += $5 }
       if (x > -0.1 * t && x < 1.35 * t) { nu++; u += $3 } }
     END { printf "shock_tube: measured plateaus rho*L = %.4f rho*R = %.4f u* = %.4f p* = %.4f\n",
                  rl / nl, rr / nr, u / nu, (pl + pr) / (nl + nr) }' "$dname/profile.dat"
"$lmp" plot "$dname/profile.dat" --x 1 --y 2,3,5 --labels "density,velocity,pressure" \
    --xlabel "x" --ylabel "rho, u, p" --title "shock tube at t = $t_end (exact: 0.5939, 0.3964, 0.5856, 0.4821)" \
    -o "$dname/profile.png" > /dev/null
"$lmp" render "$dname"/dump*.dat --color c_rho -o "$dname/tube.gif" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  final.dat (id type x rho vx e mass at t = $t_end), profile.dat (x rho vx u p), dump*.dat (every 50 steps), log.lammps"
echo "  profile.png (density, velocity, pressure against x), tube.gif (particles coloured by density)"
