#!/usr/bin/env bash
# `mpirun -n K ewhflex run` for K = 1..4 writes the same CSV bytes as the standalone run
# (docs/scale-out.md): once with more types than ranks, once with one area whose few types
# the ranks share block by block. Usage: mpi_identical.sh EWHFLEX MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# --oversubscribe: more ranks than the CI machine's cores; --allow-run-as-root: CI containers.
launch=("$mpiexec" --oversubscribe --allow-run-as-root)
check() {
    local name=$1
    shift
    "$bin" run -q --no-plots "$@" --out "$tmp/$name-alone"
    for k in 1 2 3 4; do
        "${launch[@]}" -n "$k" "$bin" run -q --no-plots --threads 1 "$@" --out "$tmp/$name-$k"
        grep -q "\"ranks\": $k," "$tmp/$name-$k/run.json" || {
            echo "$name: run.json of $k ranks does not say \"ranks\": $k"
            exit 1
        }
        for f in profiles flexibility subaggregates energy; do
            cmp "$tmp/$name-alone/$f.csv" "$tmp/$name-$k/$f.csv"
        done
        echo "$name: $k ranks byte-identical to the standalone run"
    done
}
check types --heaters 700 --months 2,8
check blocks --areas Sicily --heaters 300 --months 8
# Sweeps do not distribute yet: several ranks are refused, not left to write the same folders.
sweep_file=$(dirname "$bin")/../data/sweeps/$(ls "$(dirname "$bin")/../data/sweeps" | head -1)
if "${launch[@]}" -n 2 "$bin" sweep "$sweep_file" -q --no-plots --out "$tmp/sweep" 2>"$tmp/err"; then
    echo "sweep under 2 ranks was not refused"
    exit 1
fi
grep -q "sweeps do not distribute over MPI ranks yet" "$tmp/err"
test ! -e "$tmp/sweep"
echo "sweep under 2 ranks refused with a message"
