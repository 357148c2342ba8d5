#!/bin/bash
# The wetting table of record (docs/wetting.md, "Table of record"): every row's droplet from a
# cap at Young's angle, at each resolution asked for, and the table in Markdown.
#
#   bash bench/wetting-table.sh [-j JOBS] [-o DIR] [NX...]      (default: 60 121)
#
# Runs `wetting_scan` for each row and NX, JOBS runs at a time on one thread each (default 2),
# keeps each run's output in DIR (default a temporary folder), then prints one line per row:
# the fitted angle (mean ± sd over t ∈ [T/2, T]) per NX and, for the largest NX, u_max /
# u_rms / Ca. nx = 241 takes 5–15 minutes a run on one core of the project's machine.
set -eu
jobs=2 out=
while getopts "j:o:" o; do
    case $o in
        j) jobs=$OPTARG ;; o) out=$OPTARG ;;
        *) echo "usage: $0 [-j JOBS] [-o DIR] [NX...]" >&2; exit 2 ;;
    esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || set -- 60 121
[ -n "$out" ] || { out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; }
mkdir -p "$out"
root=$(cd "$(dirname "$0")/.." && pwd)
(cd "$root" && cargo build --release -q -p research --example wetting_scan)
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$root/$target ;; esac
bin=$target/release/examples/wetting_scan

# key | Young | model | ARGS at nx = 60 | at 121 | at 241
rows='c2|60|α 1, 1, 0.5 (lecture case 2), c = 10 (14.14 at 241)|t=0.6 dw=0.5 start=cap samples=24|t=0.6 dw=0.5 start=cap samples=24|t=0.6 dw=0.5 c=14.14 start=cap samples=24
c1|120|α 1, 1, 1.5 (lecture case 1), c = 10 (14.14 at 241)|t=0.6 dw=1.5 start=cap samples=24|t=0.6 dw=1.5 start=cap samples=24|t=0.5 dw=1.5 c=14.14 start=cap samples=20
90|90|θ input 90°, c = 10 (auto at 241)|t=0.6 theta=90 start=cap samples=24|t=0.6 theta=90 start=cap samples=24|t=0.4 theta=90 start=cap c=auto samples=16
20|20|θ input, r = 0.12, c = auto|t=0.6 theta=20 r=0.12 start=cap c=auto samples=24|t=0.6 theta=20 r=0.12 start=cap c=auto samples=24|t=0.6 theta=20 r=0.12 start=cap c=auto samples=24
30|30|θ input, c = auto|t=0.6 theta=30 start=cap c=auto samples=24|t=0.4 theta=30 start=cap c=auto samples=16|t=0.4 theta=30 start=cap c=auto samples=16
a30|30|α 0.5, 0.5, 0.067, c = auto|t=0.4 gd=0.5 gw=0.5 dw=0.0669873 start=cap c=auto samples=16|t=0.4 gd=0.5 gw=0.5 dw=0.0669873 start=cap c=auto samples=16|t=0.4 gd=0.5 gw=0.5 dw=0.0669873 start=cap c=auto samples=16
45|45|θ input, c = auto|t=0.6 theta=45 start=cap c=auto samples=24|t=0.4 theta=45 start=cap c=auto samples=16|t=0.4 theta=45 start=cap c=auto samples=16
135|135|θ input, c = auto|t=0.6 theta=135 start=cap c=auto samples=24|t=0.4 theta=135 start=cap c=auto samples=16|t=0.4 theta=135 start=cap c=auto samples=16
150|150|θ input, r = 0.3, c = auto|t=0.6 theta=150 r=0.3 start=cap c=auto samples=24|t=0.4 theta=150 r=0.3 start=cap c=auto samples=16|t=0.4 theta=150 r=0.3 start=cap c=auto samples=16
a150|150|α 0.5, 0.5, 0.933, r = 0.3, c = auto|t=0.6 gd=0.5 gw=0.5 dw=0.9330127 r=0.3 start=cap c=auto samples=24|t=0.6 gd=0.5 gw=0.5 dw=0.9330127 r=0.3 start=cap c=auto samples=24|t=0.4 gd=0.5 gw=0.5 dw=0.9330127 r=0.3 start=cap c=auto samples=16
160|160|θ input, r = 0.3, c = auto|t=0.6 theta=160 r=0.3 start=cap c=auto samples=24|t=0.4 theta=160 r=0.3 start=cap c=auto samples=16|t=0.4 theta=160 r=0.3 start=cap c=auto samples=16'

args_for() { # NX FIELDS...: the ARGS column of that resolution (nx = 60 for coarser, 241 for finer)
    local nx=$1; shift
    if [ "$nx" -le 90 ]; then echo "$4"; elif [ "$nx" -le 180 ]; then echo "$5"; else echo "$6"; fi
}
while IFS='|' read -r key young model a60 a121 a241; do
    for nx in "$@"; do
        while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
        args=$(args_for "$nx" "$key" "$young" "$model" "$a60" "$a121" "$a241")
        # shellcheck disable=SC2086
        RAYON_NUM_THREADS=1 "$bin" nx="$nx" $args > "$out/$key.$nx.txt" 2>&1 &
    done
done <<< "$rows"
wait

last=${*: -1}
printf '| model | Young |'; for nx in "$@"; do printf ' nx = %s |' "$nx"; done
printf ' u_max / u_rms / Ca at %s |\n|---|---|' "$last"; for _ in "$@"; do printf -- '---|'; done; echo '---|'
while IFS='|' read -r key young model _; do
    printf '| %s | %s° |' "$model" "$young"
    for nx in "$@"; do
        r=$(grep -h '^RESULT' "$out/$key.$nx.txt" || true)
        if [ -z "$r" ]; then printf ' failed (%s) |' "$out/$key.$nx.txt"; continue; fi
        printf ' %s |' "$(sed -n 's/.* fit=\([^ ]*\) .*/\1/p' <<< "$r")"
        [ "$nx" = "$last" ] && sed -n 's|.* u_max=\([^ ]*\) .* u_rms=\([^ ]*\) Ca=\([^ ]*\) .*| \1 / \2 / \3 \||p' <<< "$r" | tr -d '\n'
    done
    echo
done <<< "$rows"
