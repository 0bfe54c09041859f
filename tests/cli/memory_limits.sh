#!/usr/bin/env bash
# The memory check counts the process's own limits (engine/memory_estimate.hpp): under
# `ulimit -v` a run that cannot fit is refused before its simulation (exit 2, nothing in
# --out), with the limit by name and the largest part of the estimate; the same run fits
# without the limit. Usage: memory_limits.sh EWHFLEX
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
common=(--threads 2 --no-plots -q)
data=$(cd "$(dirname "$bin")/../data" && pwd)
base=$(dirname "$0")/cases/base.toml
sed "s#@DATA@#$data#; s/^heaters = 64\$/heaters = 6400\nreplicas = 1000/" "$base" \
    > "$tmp/replicas.toml"
grep -q '^replicas = 1000' "$tmp/replicas.toml" || fail "test setup: no heaters key to follow"

# 1. Refused under a 200 MB address-space limit, naming it and the replicas.
status=0
(ulimit -v 200000; "$bin" run "$tmp/replicas.toml" "${common[@]}" --out "$tmp/limited") \
    2> "$tmp/err" || status=$?
[[ $status -eq 2 ]] || fail "exit status $status under ulimit -v: $(cat "$tmp/err")"
for word in "GiB of memory" "RLIMIT_AS (ulimit -v)" "replica sets" "run.replicas"; do
    grep -qF "$word" "$tmp/err" || fail "message lacks '$word': $(cat "$tmp/err")"
done
[[ ! -e $tmp/limited ]] || fail "--out created although refused"
echo "memory: refused under ulimit -v: $(cut -c1-160 "$tmp/err")"

# 2. The same run without the limit passes the check (it is not refused by MemAvailable).
"$bin" run "$tmp/replicas.toml" "${common[@]}" --out "$tmp/free" 2> "$tmp/err2" ||
    fail "refused without a limit: $(cat "$tmp/err2")"
echo "memory: accepted without the limit"

# 3. Events dominate: an hourly start with four windows, named in the advice.
sed "s#@DATA@#$data#" "$base" > "$tmp/events.toml"
cat >> "$tmp/events.toml" <<TOML
[activation]
start_step_min = 1
windows_min = [60, 120, 180, 240]
horizon_min = 600
TOML
status=0
(ulimit -v 400000; "$bin" run "$tmp/events.toml" "${common[@]}" --out "$tmp/ev") \
    2> "$tmp/err3" || status=$?
[[ $status -eq 2 ]] || fail "events: exit status $status: $(cat "$tmp/err3")"
grep -qF "event tallies" "$tmp/err3" || fail "events not named: $(cat "$tmp/err3")"
echo "memory: events named: $(cut -c1-160 "$tmp/err3")"
