#!/bin/bash
# Best throughput of several builds of the throughput example, runs interleaved so that the
# machine's state (other jobs, clock) weighs on all of them alike:
#
#   bash bench/interleave.sh [-n RUNS] [-t THREADS] [-x NX] [-s STEPS] BIN...
#
# BIN: a `throughput` example binary (cargo build --release -p research --example throughput; copy
# target/release/examples/throughput aside before rebuilding the other version). Prints, per
# binary, the best particle-steps/s over RUNS runs.
set -eu
runs=5 threads=1 nx=121 steps=200
while getopts "n:t:x:s:" o; do
    case $o in
        n) runs=$OPTARG ;; t) threads=$OPTARG ;; x) nx=$OPTARG ;; s) steps=$OPTARG ;;
        *) echo "usage: $0 [-n RUNS] [-t THREADS] [-x NX] [-s STEPS] BIN..." >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-n RUNS] [-t THREADS] [-x NX] [-s STEPS] BIN..." >&2; exit 2; }
for _ in $(seq "$runs"); do
    for b in "$@"; do
        echo "$b $("$b" "$nx" "$steps" "$threads" | sed -n 's/.*: \([0-9.e+]*\) particle-steps.*/\1/p')"
    done
done | awk '{ if (!($1 in best) || $2 + 0 > best[$1] + 0) best[$1] = $2 }
            END { for (b in best) printf "%s %s particle-steps/s (best of '"$runs"')\n", b, best[b] }'
