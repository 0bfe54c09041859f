#!/usr/bin/env bash
# `mpirun -n K ewhflex run` writes the same CSV bytes as the standalone run, for K = 1..4
# (docs/scale-out.md): with more types than ranks, with one area whose few types the ranks
# share block by block, with activation events (types one after the other, each type's
# blocks over every rank) and, for K = 1..3, with dispatches (each rank its own, gathered
# into rank 0); and the paper's case under 2 and 3 ranks writes its pinned bytes.
# Usage: mpi_identical.sh EWHFLEX MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
here=$(cd "$(dirname "$0")" && pwd)
data=$(cd "$(dirname "$bin")/../data" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# --oversubscribe: more ranks than the CI machine's cores; --allow-run-as-root: CI containers.
launch=("$mpiexec" --oversubscribe --allow-run-as-root)
check() {
    local name=$1
    shift
    "$bin" run -q --no-plots "$@" --out "$tmp/$name-alone"
    for k in ${ranks:-1 2 3 4}; do
        "${launch[@]}" -n "$k" "$bin" run -q --no-plots --threads 1 "$@" --out "$tmp/$name-$k"
        grep -q "\"ranks\": $k," "$tmp/$name-$k/run.json" || {
            echo "$name: run.json of $k ranks does not say \"ranks\": $k"
            exit 1
        }
        for f in "$tmp/$name-alone"/*.csv; do
            cmp "$f" "$tmp/$name-$k/$(basename "$f")"
        done
        echo "$name: $k ranks byte-identical to the standalone run ($(cd "$tmp/$name-alone" && echo *.csv))"
    done
}
check types --heaters 700 --months 2,8
check blocks --areas Sicily --heaters 300 --months 8
# A small events scenario: four starts, one window, a short horizon; the data paths made
# absolute so that the file can live in the temporary folder.
sed -e 's/^start_step_min = 60 .*/start_step_min = 360/' -e 's/^windows_min = \[60, 240\]/windows_min = [60]/' \
    -e 's/^horizon_min = 720/horizon_min = 120/' -e "s|\"\.\./|\"$data/|" \
    "$data/scenarios/activation.toml" >"$tmp/events.toml"
check events "$tmp/events.toml" --areas Sicily --heaters 300 --months 8
test -s "$tmp/events-alone/events.csv" && test -s "$tmp/events-alone/activation.csv"
# A small dispatch scenario (docs/model.md §20-§22): products.toml with starts every 6 hours,
# four of its products, two measured days (the day of the smallest firm MW is kept, whichever
# rank ran it), each rank computing its own dispatches whole; under 1, 2 and 3 ranks.
sed -e 's/^start_step_min = 60 .*/start_step_min = 360/' -e 's/^measured_days = 1 .*/measured_days = 2/' \
    -e 's/^t0min_profiles = 500000 .*/t0min_profiles = 20000/' \
    -e 's/^products = \[.*/products = ["uvam_evening", "uvam_afternoon_downward",/' \
    -e 's/^            "uvam_evening_downward".*/            "afrr_block", "fcr"]/' \
    -e "s|\"\.\./|\"$data/|" "$data/scenarios/products.toml" >"$tmp/dispatch.toml"
ranks="1 2 3" check dispatch "$tmp/dispatch.toml" --areas Sicily --heaters 200 --months 8
for f in dispatch.csv dispatch_minutes.csv products.csv battery_check.csv; do
    test -s "$tmp/dispatch-alone/$f"
done
# Both measured days are reported: the selection of the day crosses the ranks' units.
cut -d, -f21 "$tmp/dispatch-alone/dispatch.csv" | LC_ALL=C sort -u | tr '\n' ' ' | grep -q "0 1 measured_day"
# The paper's case at full N under mpirun: the bytes cli_paper_bytes pins.
for k in 2 3; do
    "${launch[@]}" -n "$k" "$bin" run -q --no-plots --threads 1 --out "$tmp/paper-$k"
    (cd "$tmp/paper-$k" && sha256sum --check --strict --quiet "$here/paper_case.sha256")
    echo "paper: $k ranks write the pinned bytes"
done
