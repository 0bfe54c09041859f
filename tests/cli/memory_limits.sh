#!/usr/bin/env bash
# The memory check counts the process's own limits (engine/model/memory_estimate.hpp): under
# `ulimit -v` a run that cannot fit is refused before its simulation (exit 2, nothing in
# --out), with the limit by name and the largest part of the estimate; the same run fits
# without the limit; a std::bad_alloc that happens anyway is exit 2, "memory ran out".
# Usage: memory_limits.sh EWHFLEX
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

# 4. Memory that runs out anyway (here reading a 2-million-row areas table, before any estimate
#    can be made) is exit 2 with "memory ran out" and what to reduce, not an internal error.
mkdir "$tmp/data"
cp -r "$data"/. "$tmp/data"
awk 'BEGIN { for (i = 0; i < 2000000; ++i) printf "Area%d,1,100,0,0,0,0\n", i }' \
    >> "$tmp/data/areas.csv"
sed "s#@DATA@#$tmp/data#" "$base" > "$tmp/huge.toml"
status=0
(ulimit -v 200000; "$bin" run "$tmp/huge.toml" "${common[@]}" --out "$tmp/huge") \
    2> "$tmp/err4" || status=$?
[[ $status -eq 2 ]] || fail "bad_alloc: exit status $status: $(cat "$tmp/err4")"
grep -qF "memory ran out (std::bad_alloc); expected smaller data tables" "$tmp/err4" ||
    fail "bad_alloc: $(cat "$tmp/err4")"
! grep -q "internal error" "$tmp/err4" || fail "bad_alloc reported as internal: $(cat "$tmp/err4")"
[[ ! -e $tmp/huge ]] || fail "bad_alloc: --out created"
echo "memory: bad_alloc reported: $(cut -c1-120 "$tmp/err4")"
