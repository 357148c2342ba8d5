#!/bin/bash
# Throughput of meniscus on the lecture's contact-angle case, and of the reference program
# on the same case when its binary is given, with the ratio.
#
#   bash bench/compare.sh                       # nx = 121, meniscus only
#   nx=60 threads=1 bash bench/compare.sh
#   REF_LMP=/path/to/lmp_linux REF_CASE_DIR=/path/to/lammps-sph-multiphase/examples/USER/sph/contact_angle \
#       bash bench/compare.sh                   # also the reference (its own droplet.lmp, same nx)
#
# Both programs print LAMMPS's "Loop time of T on P procs ... for N steps with M atoms";
# particle-steps/s = N·M/T. The reference's build is not part of this repository.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
nx=${nx:-121}
icase=${icase:-2}
threads=${threads:-}
. "$here/../examples/meniscus.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# particle-steps/s from the last "Loop time" line of a log
rate() {
    awk '/^Loop time of/ { t = $4; for (i = 1; i <= NF; i++) { if ($i == "for") n = $(i+1); if ($i == "with") m = $(i+1) } }
         END { if (t > 0) printf "%.4g %s %s %s\n", n * m / t, t, n, m; else print "none" }' "$1"
}

cp "$here"/../examples/contact_angle/*.lmp "$work"/
(cd "$work" && "$lmp" ${threads:+--threads $threads} -in droplet.lmp -var nx "$nx" -var icase "$icase" \
    -var dname out -var image none -log none > meniscus.out)
read -r ours t n m < <(rate "$work/meniscus.out")
echo "meniscus:  $ours particle-steps/s ($n steps × $m particles in $t s, ${threads:-all} threads)"

if [ -n "${REF_LMP:-}" ]; then
    : "${REF_CASE_DIR:?set REF_CASE_DIR to the contact_angle example directory of the reference}"
    mkdir -p "$work/ref" && cp -r "$REF_CASE_DIR"/. "$work/ref/"
    chmod +x "$work/ref"/*.sh 2>/dev/null || true
    # its droplet.lmp includes ${ndim}-image.lmp (a 3000×3000 image every 100 steps, 27 MB
    # each); an empty none-image.lmp switches that off, as -var image none does for ours
    : > "$work/ref/none-image.lmp"
    (cd "$work/ref" && mkdir -p data && "$REF_LMP" -in droplet.lmp -var icase "$icase" -var dname data \
        -var nx "$nx" -var ndim none > ref.out)
    read -r ref rt rn ratoms < <(rate "$work/ref/ref.out")
    echo "reference: $ref particle-steps/s ($rn steps × $ratoms particles in $rt s)"
    awk -v a="$ours" -v b="$ref" 'BEGIN { printf "ratio:     %.1f×\n", a / b }'
fi
