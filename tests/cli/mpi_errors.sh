#!/usr/bin/env bash
# Bad input under mpirun (docs/scale-out.md, "Errors under mpirun"): every rank checks the
# inputs and --out before simulating and the ranks agree on the outcome, so the message is
# printed once (by rank 0), every rank exits 2 and nothing calls MPI_Abort (no abort banner).
# The same for a bad sweep case, a bad option, and an --out that only rank 0 checks.
# Usage: mpi_errors.sh EWHFLEX MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
data=$(cd "$(dirname "$bin")/../data" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
launch=("$mpiexec" --oversubscribe --allow-run-as-root)
sed "s#@DATA@#$data#" "$(dirname "$0")/cases/base.toml" > "$tmp/base.toml"
sed 's/^cooled_share = .*/cooled_share = 2/' "$tmp/base.toml" > "$tmp/bad.toml"
printf 'scenario = "base.toml"\n[axes]\n"room.cooled_share" = [0.3, 2]\n' > "$tmp/sweep.toml"
printf 'scenario = "base.toml"\n[axes]\n"run.seed" = [1, 2]\n' > "$tmp/good.toml"
touch "$tmp/a-file"

# LABEL WORD RANKS ARGS...: exit 2, WORD in exactly one line, no MPI_Abort banner.
once() {
    local label=$1 word=$2 ranks=$3
    shift 3
    local status=0
    "${launch[@]}" -n "$ranks" "$bin" "$@" > "$tmp/out" 2>&1 || status=$?
    [[ $status -eq 2 ]] || fail "$label: exit status $status: $(cat "$tmp/out")"
    local count
    count=$(grep -c -- "$word" "$tmp/out" || true)
    [[ $count -eq 1 ]] || fail "$label: the message $count times: $(cat "$tmp/out")"
    ! grep -q "MPI_ABORT" "$tmp/out" || fail "$label: MPI_Abort was called: $(cat "$tmp/out")"
    echo "mpi errors: $label under -n $ranks: one message, exit 2"
}
once "bad scenario" "cooled_share = 2 is out of range" 4 run "$tmp/bad.toml" --out "$tmp/o1" -q
once "bad scenario" "cooled_share = 2 is out of range" 2 run "$tmp/bad.toml" --out "$tmp/o2" -q
once "bad sweep case" "case 1 (room.cooled_share = 2)" 4 sweep "$tmp/sweep.toml" --out "$tmp/o3" -q
once "bad option" "--heaters: run.heaters = 'abc'" 4 run "$tmp/base.toml" --heaters abc --out "$tmp/o4"
once "--out a file (rank 0's check)" "not a directory" 4 run "$tmp/base.toml" --out "$tmp/a-file" -q
once "sweep --out a file (rank 0's check)" "not a directory" 3 sweep "$tmp/good.toml" --out "$tmp/a-file" -q
[[ ! -e $tmp/o1 && ! -e $tmp/o3 ]] || fail "an output folder was created"
