#!/bin/bash
# Dam break: the surge front of a collapsing water column (width L, height 2L) against
# Martin & Moyce (1952) and Koshizuka & Oka (1996), run with meniscus.
#   bash run.sh                  # nx = 20 particles across the column
#   nx=40 bash run.sh            # finer
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-20}
dname=${dname:-data-nx${nx}}
. "$here/../meniscus.sh"
cd "$here"
mkdir -p "$dname"
"$lmp" -in dam_break.lmp -var nx "$nx" -var dname "$dname" -log none \
    | grep '^dam_break:\|^Total wall time'

# the front, interpolated linearly at each measured T up to 3, against the measurement
for ref in koshizuka_oka_1996 martin_moyce_1952; do
    awk -v ref="$ref" 'FNR == NR { if ($1 ~ /^[0-9.]+$/) { t[n] = $1; z[n] = $2; n++ } next }
         $1 ~ /^[0-9.]+$/ && $1 <= 3 {
             for (k = 1; k < n; k++) if (t[k - 1] <= $1 && $1 <= t[k]) {
                 s = z[k - 1] + (z[k] - z[k - 1]) * ($1 - t[k - 1]) / (t[k] - t[k - 1])
                 e = 100 * (s - $2) / $2; if (e < 0) e = -e; if (e > worst) worst = e
                 printf "dam_break: %s T = %.3f Z = %.3f, SPH %.3f (%+.1f %%)\n", ref, $1, $2, s, 100 * (s - $2) / $2 }
         }
         END { printf "dam_break: %s largest difference up to T = 3: %.1f %%\n", ref, worst }' \
        "$dname/front.dat" "$ref.dat"
done
"$lmp" plot "$dname/front.dat" --x 1 --y 2 --also koshizuka_oka_1996.dat --also martin_moyce_1952.dat \
    --labels "SPH nx = $nx,Koshizuka & Oka (1996),Martin & Moyce (1952)" \
    --xlabel "T = t sqrt(2g/L)" --ylabel "Z = x/L" --title "dam break: surge front" \
    -o "$dname/front.png" > /dev/null
"$lmp" render "$dname"/dump*.dat --color vx --map bluewhitered -o "$dname/collapse.gif" > /dev/null
case $dname in /*) out=$dname ;; *) out=$here/$dname ;; esac
echo "outputs in $out:"
echo "  front.dat (T, Z), front.png (against the measurements), collapse.gif (particles by vx), dump*.dat"
