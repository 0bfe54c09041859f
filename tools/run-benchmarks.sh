#!/usr/bin/env bash
# Runs the Google Benchmark binaries of the release build and writes a Markdown table to
# docs/benchmarks.md (raw JSON next to it in build/release/benchmarks/). Usage:
#   tools/run-benchmarks.sh [--quick]      (--quick: kernels and generation only; without it
#   also whole runs and the dispatch's candidate pass beside an event condition)
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/release
out=$build/benchmarks
mkdir -p "$out"
"$build/bin/bench_kernels" --benchmark_repetitions=5 --benchmark_min_time=0.5 \
    --benchmark_report_aggregates_only=true --benchmark_format=json >"$out/kernels.json"
if [[ "${1:-}" != --quick ]]; then
    "$build/bin/bench_runs" --benchmark_format=json >"$out/runs.json"
    "$build/bin/bench_dispatch" --benchmark_format=json >"$out/dispatch.json"
fi
python3 - "$out" docs/benchmarks.md <<'PY'
import json, os, sys, platform, datetime
out, target = sys.argv[1], sys.argv[2]
rows = []
for name in ("kernels.json", "runs.json", "dispatch.json"):
    path = os.path.join(out, name)
    if not os.path.exists(path):
        continue
    with open(path) as f:
        data = json.load(f)
    for b in data["benchmarks"]:
        if b.get("aggregate_name", "median") != "median":
            continue
        counters = {k: v for k, v in b.items()
                    if k in ("heater_minutes_per_s", "ns_per_heater_minute", "ns_per_heater_day")}
        label = b.get("label", "")
        if "candidate_passes_per_dispatch" in b:
            label += f", {b['candidate_passes_per_dispatch']:.2f} candidate passes/dispatch"
        rows.append((b["run_name"] if "run_name" in b else b["name"], label,
                     b["real_time"], b["cpu_time"], b["time_unit"], counters))
# The reference's run of the same benchmark and arguments, the kernel's own aside:
# step_day/<kernel>/kernel:i/conditions:n, event_day/<kernel>/kernel:i/ramp:r,
# transition_day/<kernel>/i.
def args(name):
    parts = name.split("/")
    rest = [p for p in parts[2:] if not p.startswith("kernel:") and not p.isdigit()]
    return parts[0] + "/" + "/".join(rest)
ref = {args(r[0]): r[5].get("ns_per_heater_minute") for r in rows if r[1] == "reference"}
lines = ["# Benchmarks", "",
         f"Written by `tools/run-benchmarks.sh` on {datetime.date.today()} ({platform.node()}, "
         f"{os.cpu_count()} cores). Medians of 5 repetitions for the kernels; one run for whole runs.",
         "", "| benchmark | kernel | real | CPU | heater-minutes/s | ns/heater-minute | ns/heater-day | vs reference |",
         "|---|---|---|---|---|---|---|---|"]
for name, label, real, cpu, unit, c in rows:
    hm = c.get("heater_minutes_per_s")
    nhm = c.get("ns_per_heater_minute")
    ratio = ""
    if nhm and ref.get(args(name)):
        ratio = f"{ref[args(name)] / nhm:.1f}x"
    lines.append(f"| {name} | {label} | {real:.4g} {unit} | {cpu:.4g} {unit} | "
                 f"{hm / 1e9:.3g} G/s | " if hm else f"| {name} | {label} | {real:.4g} {unit} | {cpu:.4g} {unit} | | ")
    lines[-1] += (f"{nhm * 1e9:.3f} | " if nhm else " | ") + \
                 (f"{c['ns_per_heater_day'] * 1e9:.0f} | " if c.get("ns_per_heater_day") else " | ") + ratio + " |"
with open(target, "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
