#!/bin/bash
# Mutation fuzzing of the meniscus binary on the example scripts (stable Rust, no
# cargo-fuzz): every mutant runs with a time and an address-space limit and is classified
# (exit 0, FILE:LINE:COL error, unlocated error, panic, hang, signal); findings land in
# $out with their stderr.
#   bash bench/fuzz.sh                 # 600 s
#   secs=60 seed=7 bash bench/fuzz.sh
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${secs:-600}
seed=${seed:-7}
out=${out:-$root/target/fuzz-out}
cd "$root"
cargo build -q -p meniscus --bin meniscus --example fuzz
target=${CARGO_TARGET_DIR:-$root/target}
"$target/debug/examples/fuzz" --bin "$target/debug/meniscus" --secs "$secs" --seed "$seed" \
    --out "$out" examples/*/*.lmp
