#!/usr/bin/env bash
# Under mpirun, with something to reduce (docs/scale-out.md): a small case whose every
# reduced count is non-zero — a low base set-point and a high demand give cold episodes in
# every operating condition, sub-aggregate type and event — is checked for that first; then
# `mpirun -n K ewhflex run` for K = 2, 3 must write the standalone run's bytes in every table,
# the same run.json but for the rank and thread counts, the same summary on stdout and, on
# stderr, one progress report (not one per rank) ending at its total. A count left out of
# the reduction, or a rank that prints or writes what only rank 0 may, fails here where a
# case with all-zero tallies passes. Then a two-case sweep of the same scenario under 2 ranks
# against the standalone sweep.
# Usage: mpi_reduced.sh EWHFLEX MPIEXEC
set -euo pipefail
bin=$1
mpiexec=$2
data=$(cd "$(dirname "$bin")/../data" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
launch=("$mpiexec" --oversubscribe --allow-run-as-root)

cat >"$tmp/cold.toml" <<EOF
[run]
seed = 7
heaters = 320
t0min_profiles = 2000
warmup_days = 1
measured_days = 1
months = [1]
areas = ["Sicily"]
[thermal]
desired_temp_c = 45.0
base_setpoint_c = 50.0
max_temp_c = 75.0
deadband_c = 5.0
[demand]
daily_volume_l = 260.0
draw_duration_min = [1, 10]
draw_flow_lpm = [4.0, 12.0]
[activation]
directions = ["up", "down"]
start_min = [420, 1140]
windows_min = [60]
horizon_min = 90
ramp_min = 10
release_min = 5
[data]
classes = "$data/ewh_classes.csv"
areas = "$data/areas.csv"
ambient = "$data/ambient_zone_month_hour.csv"
cold_water = "$data/cold_water_monthly.csv"
hot_water_share = "$data/hot_water/en12831_3_zero_01_05.csv"
EOF

run() {  # run NAME [launcher...]: stdout and stderr kept beside the output folder
    local name=$1
    shift
    "$@" "$bin" run --no-plots --threads 1 "$tmp/cold.toml" --out "$tmp/$name" \
        >"$tmp/$name.out" 2>"$tmp/$name.err"
}
run alone
# Every reduced quantity is non-zero: the cold-episode shares of every operating condition,
# of every sub-aggregate type in every condition, and of every event and its base.
/usr/bin/python3 - "$tmp/alone" <<'EOF'
import csv, sys
folder = sys.argv[1]
def rows(name):
    with open(f"{folder}/{name}") as f:
        return list(csv.DictReader(f))
zero = []
for r in rows("energy.csv"):
    if float(r["cold_episode_share"]) <= 0:
        zero.append(f"energy.csv {r['operating_condition']}")
for r in rows("subaggregates.csv"):
    for c in ("cold_share_base", "cold_share_max", "cold_share_min"):
        if float(r[c]) <= 0:
            zero.append(f"subaggregates.csv {r['zone']}/{r['class']} {c}")
events = rows("events.csv")
assert len(events) == 4, len(events)
for r in events:
    for c in ("cold_share_base", "cold_share_event"):
        if float(r[c]) <= 0:
            zero.append(f"events.csv {r['direction']} {r['start_min']} {c}")
if zero:
    sys.exit("mpi_reduced: the case must have cold episodes everywhere; zero: " + ", ".join(zero))
print(f"cold episodes in every condition, {len(rows('subaggregates.csv'))} types and 4 events")
EOF

# run.json without what says how the job ran.
job_free() {
    /usr/bin/python3 -c '
import json, sys
j = json.load(open(sys.argv[1]))
for k in ("ranks", "threads", "threads_requested", "wall_seconds"):
    j.pop(k)
print(json.dumps(j, sort_keys=True))' "$1"
}
# Timings ("12.3 s", "~4 s left"), the launch line's rank count and the output folder
# (OUT) removed.
untimed() {
    sed -E -e "s|$2|OUT|g" -e 's/[0-9]+(\.[0-9]+)? s\b/T s/g' \
        -e 's/, [0-9]+ threads( per rank, [0-9]+ ranks)?,/, threads,/' "$1"
}
for k in 2 3; do
    run "k$k" "${launch[@]}" -n "$k"
    for f in "$tmp/alone"/*.csv; do cmp "$f" "$tmp/k$k/$(basename "$f")"; done
    test "$(cd "$tmp/alone" && ls)" = "$(cd "$tmp/k$k" && ls)"
    grep -q "\"ranks\": $k," "$tmp/k$k/run.json"
    diff <(job_free "$tmp/alone/run.json") <(job_free "$tmp/k$k/run.json")
    diff <(untimed "$tmp/alone.out" "$tmp/alone") <(untimed "$tmp/k$k.out" "$tmp/k$k")
    grep -q "per rank, $k ranks" "$tmp/k$k.err"
    # One progress report, by rank 0, counting up to its own total.
    test "$(grep -c '^ewhflex: ' "$tmp/k$k.err")" -eq 1
    last=$(grep '^simulations ' "$tmp/k$k.err" | tail -n 1 | sed -E 's/^simulations ([0-9]+)\/([0-9]+),.*/\1 \2/')
    read -r done total <<<"$last"
    test "$done" -eq "$total"
    test "$(grep -c "^simulations $total/$total," "$tmp/k$k.err")" -eq 1
    echo "cold case: $k ranks write the standalone bytes, run.json, summary and one progress report"
done

# A sweep of two cases of the same scenario (the seed swept) under 2 ranks: every file the
# standalone sweep writes, with its bytes, and each case reported once.
cat >"$tmp/sweep.toml" <<EOF
scenario = "$tmp/cold.toml"
[axes]
"run.seed" = [7, 8]
EOF
"$bin" sweep "$tmp/sweep.toml" --no-plots --threads 1 --out "$tmp/sweep-alone" 2>"$tmp/sweep-alone.err" >/dev/null
"${launch[@]}" -n 2 "$bin" sweep "$tmp/sweep.toml" --no-plots --threads 1 --out "$tmp/sweep-k2" \
    2>"$tmp/sweep-k2.err" >/dev/null
files=$(cd "$tmp/sweep-alone" && find . -name '*.csv' | sort)
test "$files" = "$(cd "$tmp/sweep-k2" && find . -name '*.csv' | sort)"
for f in $files; do cmp "$tmp/sweep-alone/$f" "$tmp/sweep-k2/$f"; done
test -s "$tmp/sweep-alone/cases/0001/events.csv"
# The sweep announced and each case reported once, by rank 0 alone.
for err in sweep-alone sweep-k2; do
    test "$(grep -c '^ewhflex sweep: 2 cases' "$tmp/$err.err")" -eq 1
    test "$(grep -c '^case [12]/2 done (run.seed = [78])' "$tmp/$err.err")" -eq 2
done
echo "cold sweep: 2 ranks write the standalone sweep's bytes"
