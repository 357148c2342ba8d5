#!/bin/bash
# Boiling with fix phase_change, run with meniscus: a vapour bubble growing on a heated wall
# (wall.lmp) and one growing in superheated liquid against Scriven's law (superheated.lmp).
#   bash run.sh                           # both: wall nx = 40 (across the box), superheated nx = 20 (across R_end)
#   case=superheated nx=40 bash run.sh    # one case, finer
#   model=latent bash run.sh              # another model of fix phase_change
#   capillary=0 front=0 bash run.sh       # model enthalpy without its regularisation (superheated)
#   lmp=/path/to/meniscus bash run.sh
set -eu
here=$(cd "$(dirname "$0")" && pwd)
cases=${case:-wall superheated}
model=${model:-enthalpy}
. "$here/../meniscus.sh"
cd "$here"
for c in $cases; do
    case $c in
    wall)
        n=${nx:-40}
        st=0.5
        lambda=$(awk -v st="$st" -f lambda.awk)
        d=data-wall-nx$n-$model
        mkdir -p "$d"
        "$lmp" -in wall.lmp -var nx "$n" -var model "$model" -var lambda "$lambda" -var dname "$d" \
            -log none | grep '^wall:\|^Total wall time'
        "$lmp" plot "$d/radius.dat" --x 1 --y 2,3,4 \
            --labels "R (half disc of the vapour area),H (height),H of the 1-D Stefan law" \
            --xlabel "t" --ylabel "size" --title "bubble on a heated wall, nx = $n, model $model" \
            -o "$d/radius.png" > /dev/null
        "$lmp" render "$d"/dump*.dat -o "$d/bubble.gif" > /dev/null
        "$lmp" render "$d"/dump*.dat --color c_T --map bluered -o "$d/temperature.png" > /dev/null
        # the contact angle through the vapour per frame (Young's law: 120 degrees at rest)
        if "$lmp" analyze contact-angle "$d"/dump*.dat > "$d/angle.dat" 2> /dev/null; then
            echo "wall: contact angle at the last frame (circle fit, 2 atan(2H/W)): $(awk '$1 ~ /^[0-9]+$/ { a = $2 " " $3 } END { print a }' "$d/angle.dat") degrees"
        fi
        ;;
    superheated)
        n=${nx:-20}
        ja=0.5
        beta=$(awk -v ja="$ja" -f beta.awk)
        # the regularisation of model enthalpy (none for the other models)
        if [ "$model" = enthalpy ]; then cap=${capillary:-0.05} fr=${front:-0.17}; else cap=0 fr=0; fi
        reach=${reach:-1.01}
        d=data-superheated-nx$n-$model
        [ "$model" = enthalpy ] && [ "$cap" = 0 ] && [ "$fr" = 0 ] && d=$d-plain
        mkdir -p "$d"
        "$lmp" -in superheated.lmp -var nx "$n" -var model "$model" -var ja "$ja" -var beta "$beta" \
            -var capillary "$cap" -var front "$fr" -var reach "$reach" \
            -var dname "$d" -log none | grep '^superheated:\|^Total wall time'
        awk '$1 ~ /^[0-9.]+$/ { e = 100 * ($2 - $3) / $3; if (e < 0) e = -e; if (e > worst) { worst = e; at = $1 } }
             END { printf "superheated: largest |R - R_law|/R_law %.1f %% (at t = %.3f)\n", worst, at }' "$d/radius.dat"
        "$lmp" plot "$d/radius.dat" --x 1 --y 2,3 \
            --labels "R from the vapour area,Scriven: 2 beta sqrt(alpha t)" \
            --xlabel "t (since the seed)" --ylabel "R" \
            --title "bubble in superheated liquid, Ja = $ja, nx = $n, model $model" \
            -o "$d/radius.png" > /dev/null
        "$lmp" render "$d"/dump*.dat -o "$d/bubble.gif" > /dev/null
        "$lmp" render "$d"/dump*.dat --color c_T --map bluered -o "$d/temperature.png" > /dev/null
        ;;
    *)
        echo "run.sh: unknown case '$c' (wall or superheated)" >&2
        exit 1
        ;;
    esac
    echo "outputs in $here/$d:"
    echo "  radius.dat (t and the sizes), radius.png (against the law), bubble.gif (particles by type), temperature.png (last frame by T), dump*.dat"
done
