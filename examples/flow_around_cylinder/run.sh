#!/bin/bash
# Flow through a periodic array of cylinders (Morris, Fox & Zhu 1997, Fig. 6), run with
# meniscus: the steady velocity profiles against Morris's finite-element solution.
#   bash run.sh                  # nx = 51 particles across the cell (Morris's resolution)
#   nx=102 bash run.sh           # twice as fine (about 16 times the work)
#   c=1.154e-3 bash run.sh       # another sound speed (Morris's is 5.77e-4 m/s)
#   transport=P bash run.sh      # the fluid advected by the transport velocity of background P (Pa)
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-51}
c=${c:-5.77e-4}
transport=${transport:-0}
dname=${dname:-data-nx${nx}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in cylinder.lmp -var nx "$nx" -var c "$c" -var transport "$transport" -var dname "$dname" -log none \
    | grep '^cylinder:\|^Total wall time'

# The last running average of each line (y in units of L = 0.1 m), then the SPH profile
# interpolated linearly (periodic in y) at each finite-element point; the error is given
# relative to the largest finite-element velocity of that line.
profile() {
    awk '/^#/ { next } NF == 2 { n = 0; next } NF == 4 { y[n] = $2 * 0.1; v[n] = $4; n++ }
         END { for (k = 0; k < n; k++) printf "%g %g\n", y[k], v[k] }' "$1"
}
compare() {
    awk -v name="$3" 'BEGIN { m = 0 } /^#/ { next }
         FNR == NR { n++; y[n] = $1; v[n] = $2; next }
         { fy[m] = $1; fv[m] = $2; if ($2 > top) top = $2; m++ }
         END {
             # the bins wrap round: one period-shifted copy of the last and first bin
             L = 0.1; y[0] = y[n] - L; v[0] = v[n]; y[n + 1] = y[1] + L; v[n + 1] = v[1]
             for (k = 0; k < m; k++) {
                 for (j = 0; j <= n; j++) if (y[j] <= fy[k] && fy[k] <= y[j + 1]) break
                 s = v[j] + (v[j + 1] - v[j]) * (fy[k] - y[j]) / (y[j + 1] - y[j])
                 e = (s - fv[k]) / top; sum += e * e; if (e < 0) e = -e; if (e > worst) worst = e
             }
             printf "cylinder: %s: rms difference %.2f %%, largest %.2f %% of the largest FEM velocity %.4g m/s\n",
                 name, 100 * sqrt(sum / m), 100 * worst, top
         }' "$1" "$2"
}
profile "$dname/through.av" > "$dname/through.dat"
profile "$dname/between.av" > "$dname/between.dat"
compare "$dname/through.dat" morris1997_fig6_through.dat "through the cylinder (x = L/2)"
compare "$dname/between.dat" morris1997_fig6_between.dat "between cylinders (x = L)"
"$lmp" plot "$dname/through.dat" --x 1 --y 2 --also "$dname/between.dat" \
    --also morris1997_fig6_through.dat --also morris1997_fig6_between.dat \
    --labels "SPH through the cylinder,SPH between cylinders,FEM through,FEM between" \
    --xlabel "y (m)" --ylabel "vx (m/s)" --title "flow past a cylinder array, nx = $nx" \
    -o "$dname/profiles.png" > /dev/null
"$lmp" render "$dname"/dump*.dat --color vx --map bluewhitered -o "$dname/flow.gif" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  through.dat, between.dat (y, vx), profiles.png (against the finite elements), flow.gif, dump*.dat"
