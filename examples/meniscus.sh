# Sourced by the examples' run.sh: sets $lmp to the meniscus program. A given lmp=... is
# used as it is; otherwise the repository's release build (in $CARGO_TARGET_DIR when that is
# set), built (or rebuilt when a source file is newer) on first use, since a fresh clone has
# none.
if [ -z "${lmp:-}" ]; then
    root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
    target=${CARGO_TARGET_DIR:-$root/target}
    case $target in /*) ;; *) target=$root/$target ;; esac
    lmp=$target/release/meniscus
    if [ ! -x "$lmp" ] || [ -n "$(find "$root/crates" -newer "$lmp" -name '*.rs' -print -quit 2>/dev/null)" ]; then
        (cd "$root" && cargo build --release -p meniscus --quiet)
    fi
fi
if [ ! -x "$lmp" ]; then
    echo "run.sh: no meniscus binary at $lmp (set lmp=...)" >&2
    exit 1
fi
