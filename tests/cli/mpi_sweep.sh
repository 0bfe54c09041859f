#!/usr/bin/env bash
# `mpirun -n K ewhflex sweep` (docs/scale-out.md, "Sweeps"): for K = 1, 2, 3 every case folder
# and combined table has the standalone sweep's bytes; a job whose rank 1 is killed (kill -9)
# after the first case is finished ends with the resume message, keeps only complete case
# folders, and the same command run again ends with the same bytes.
# Usage: mpi_sweep.sh EWHFLEX MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
data=$(cd "$(dirname "$bin")/../data" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
launch=("$mpiexec" --oversubscribe --allow-run-as-root)
sweep=("$data/sweeps/sensitivity.toml" --no-plots --heaters 2000)  # 6 cases
# Every CSV of the sweep (combined tables and case folders) equal to the standalone one's.
same_bytes() {
    local files
    files=$(cd "$tmp/alone" && find . -name '*.csv' | sort)
    test "$files" = "$(cd "$1" && find . -name '*.csv' | sort)"
    for f in $files; do cmp "$tmp/alone/$f" "$1/$f"; done
}
"$bin" sweep "${sweep[@]}" -q --out "$tmp/alone"
for k in 1 2 3; do
    "${launch[@]}" -n "$k" "$bin" sweep "${sweep[@]}" -q --threads 1 --out "$tmp/k$k"
    same_bytes "$tmp/k$k"
    echo "sweep: $k ranks byte-identical to the standalone sweep"
done

"${launch[@]}" -n 3 "$bin" sweep "${sweep[@]}" --threads 1 --out "$tmp/killed" 2>"$tmp/err" &
job=$!
until compgen -G "$tmp/killed/cases/*/manifest.json" >/dev/null; do
    kill -0 "$job" 2>/dev/null || {
        echo "the sweep ended before its first case was finished"
        cat "$tmp/err"
        exit 1
    }
    sleep 0.1
done
killed=
for pid in $(pgrep -P "$job" || true); do
    if tr '\0' '\n' <"/proc/$pid/environ" 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=1; then
        kill -9 "$pid"
        killed=$pid
    fi
done
test -n "$killed" || {
    echo "rank 1 of the job was not found among mpirun's children"
    exit 1
}
if wait "$job"; then
    echo "the sweep succeeded although rank 1 was killed"
    exit 1
fi
grep -q "Run the same command again to resume" "$tmp/err" || {
    echo "no resume message after rank 1 was killed:"
    cat "$tmp/err"
    exit 1
}
finished=$(compgen -G "$tmp/killed/cases/*/manifest.json" | wc -l)
# The stop message counts finished cases that are there (rank 0 counts those it was told of:
# a case the killed rank finished just before it died may be on disk but not counted).
said=$(sed -nE "s|.*stopped[:;] ([0-9]+) of 6 cases are finished in $tmp/killed, .*|\1|p" "$tmp/err")
test -n "$said" && test "$said" -le "$finished" || {
    echo "the stop message does not count the $finished finished cases:"
    cat "$tmp/err"
    exit 1
}
test "$finished" -lt 6 || {
    echo "every case was finished before rank 1 was killed: nothing was resumed"
    exit 1
}
# A case folder without a manifest holds no result file (only the killed rank can leave one
# being written, and the rerun removes it).
for d in "$tmp/killed/cases"/*/; do
    test -e "$d/manifest.json" || test -z "$(find "$d" -name '*.csv' -not -path '*/.ewhflex-staging-*')"
done
"${launch[@]}" -n 3 "$bin" sweep "${sweep[@]}" --threads 1 --out "$tmp/killed" 2>"$tmp/err2"
test "$(grep -c "already done" "$tmp/err2")" -eq "$finished"
same_bytes "$tmp/killed"
test -z "$(find "$tmp/killed" -name '.ewhflex-staging-*')"
echo "sweep: rank 1 killed after $finished of 6 cases; the rerun skipped them and wrote the standalone bytes"
