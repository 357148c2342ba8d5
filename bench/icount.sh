#!/bin/bash
# Instructions per step of throughput example binaries, counted by callgrind: repeatable on a
# loaded machine, where wall-clock figures move by 2x (A/B decisions; confirm with
# interleave.sh when the machine is quiet).
#
#   bash bench/icount.sh [-x NX] [-s STEPS] [-c CASE] BIN...
#
# CASE: empty for the lecture's 2-D case, `sphere` for 3-D square_to_sphere. Each binary runs
# its set-up and 10 warm-up steps, then STEPS steps (1 thread); the same run with 0 steps is
# subtracted, so the figure is the steps' own, rebuilds included. Prints instructions per step
# and per particle-step, and the run's `state` fingerprint (equal bits give equal ones).
set -eu
nx=121 steps=20 case=
while getopts "x:s:c:" o; do
    case $o in
        x) nx=$OPTARG ;; s) steps=$OPTARG ;; c) case=$OPTARG ;;
        *) echo "usage: $0 [-x NX] [-s STEPS] [-c CASE] BIN..." >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-x NX] [-s STEPS] [-c CASE] BIN..." >&2; exit 2; }
command -v valgrind >/dev/null || { echo "$0: needs valgrind" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
count() { # BIN STEPS -> "instructions N state"
    valgrind --tool=callgrind --callgrind-out-file="$tmp/out" "$1" "$nx" "$2" 1 0.1 $case \
        >"$tmp/line" 2>"$tmp/log"
    echo "$(sed -n 's/.*refs: *//p' "$tmp/log" | tr -d ,) $(sed -n 's/.* N \([0-9]*\) .*/\1/p' "$tmp/line") $(sed -n 's/.*state //p' "$tmp/line")"
}
for b in "$@"; do
    read -r full n state <<<"$(count "$b" "$steps")"
    read -r zero _ _ <<<"$(count "$b" 0)"
    awk -v b="$b" -v f="$full" -v z="$zero" -v s="$steps" -v n="$n" -v st="$state" \
        'BEGIN { d = (f - z) / s; printf "%s %.4g instructions/step, %.0f per particle-step, state %s\n", b, d, d / n, st }'
done
