#!/bin/bash
# The machine's own limit on 2-thread scaling, next to the program's:
#
#   bash bench/ceiling.sh [-n ROUNDS] [-x NX] [-s STEPS] BIN
#
# BIN: a `throughput` example binary. Each round runs BIN on 1 thread alone, then two
# 1-thread copies at the same time, then BIN on 2 threads, and prints the four figures and
# the CPU time shares of /proc/stat during the round (nice = niced jobs, steal = the host).
# If each concurrent copy is X % slower than one alone, two threads can at best reach
# 2(1 − X) times one thread on this machine at that time.
set -eu
rounds=5 nx=121 steps=200
while getopts "n:x:s:" o; do
    case $o in
        n) rounds=$OPTARG ;; x) nx=$OPTARG ;; s) steps=$OPTARG ;;
        *) echo "usage: $0 [-n ROUNDS] [-x NX] [-s STEPS] BIN" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: $0 [-n ROUNDS] [-x NX] [-s STEPS] BIN" >&2; exit 2; }
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rate() { "$bin" "$nx" "$steps" "$1" | sed -n 's/.*: \([0-9.e+]*\) particle-steps.*/\1/p'; }
for _ in $(seq "$rounds"); do
    read -r _ u1 n1 s1 i1 w1 q1 sq1 st1 _ < /proc/stat
    alone=$(rate 1)
    rate 1 > "$tmp/a" & rate 1 > "$tmp/b" & wait
    two=$(rate 2)
    read -r _ u2 n2 s2 i2 w2 q2 sq2 st2 _ < /proc/stat
    t=$(( (u2-u1)+(n2-n1)+(s2-s1)+(i2-i1)+(w2-w1)+(q2-q1)+(sq2-sq1)+(st2-st1) ))
    awk -v a="$alone" -v c1="$(cat "$tmp/a")" -v c2="$(cat "$tmp/b")" -v two="$two" \
        -v u=$((u2-u1)) -v n=$((n2-n1)) -v st=$((st2-st1)) -v t=$t 'BEGIN {
        printf "alone %.3e  concurrent %.3e %.3e (ceiling 2 t/1 t %.2f)  2 threads %.3e (%.2f)  user %.0f%% nice %.0f%% steal %.0f%%\n",
            a, c1, c2, (c1 + c2) / a, two, two / a, 100*u/t, 100*n/t, 100*st/t }'
done
