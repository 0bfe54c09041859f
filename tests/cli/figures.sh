#!/usr/bin/env bash
# The plotter is started before the simulation and told to draw once the tables are written
# (tools/plotter.hpp): a small run draws its figures; the plotter is told to draw only after
# the tables are complete; a plotter that dies at once is the run's error with its message
# (no SIGPIPE crash), also under -q; a run killed during its simulation leaves no plotter
# drawing.
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
small=(--heaters 2048 --areas Sicily --months 2)

# 1. The real plotter draws the run's figures.
"$bin" run -q "${small[@]}" --out "$tmp/drawn"
for f in flex_up_Sicily.png flex_down_Sicily.png profiles_Sicily.png setpoints_Sicily.png index.md; do
    [[ -s $tmp/drawn/figures/$f ]] || fail "figures/$f not drawn"
done

# A stand-in plotter that records how it was started and what it was told.
cat > "$tmp/record.py" <<'PY'
import sys, os
log = os.environ["PLOT_LOG"]
with open(log, "w") as f:
    f.write(" ".join(sys.argv[2:]) + "\n")
    f.flush()
    f.write("told: " + (sys.stdin.readline().strip() or "<end of input>") + "\n")
sys.exit(int(os.environ.get("PLOT_EXIT", "0")))
PY

# 2. It is started with --wait and told "draw N" after the tables are complete.
PLOT_LOG=$tmp/log2 EWHFLEX_PLOTTER=$tmp/record.py "$bin" run -q "${small[@]}" --threads 2 \
    --out "$tmp/told"
grep -q -- "--wait" "$tmp/log2" || fail "plotter not started with --wait: $(cat "$tmp/log2")"
grep -qx "told: draw 2" "$tmp/log2" || fail "plotter not told to draw: $(cat "$tmp/log2")"

# 3. A plotter that fails: the run's error (exit 1) naming its exit status and showing its own
#    message, with and without -q; the tables are complete.
cat > "$tmp/dies.py" <<'PY'
import sys
print("dies.py: cannot draw today", file=sys.stderr)
sys.exit(5)
PY
for quiet in "" -q; do
    status=0
    EWHFLEX_PLOTTER=$tmp/dies.py "$bin" run $quiet "${small[@]}" --out "$tmp/dies$quiet" \
        2> "$tmp/err3" > /dev/null || status=$?
    [[ $status -eq 1 ]] || fail "a failing plotter gave exit status $status ($quiet): $(cat "$tmp/err3")"
    grep -q "error: figures not drawn .*exit status 5" "$tmp/err3" ||
        fail "no error ($quiet): $(cat "$tmp/err3")"
    grep -q "dies.py: cannot draw today" "$tmp/err3" ||
        fail "the plotter's message is not shown ($quiet): $(cat "$tmp/err3")"
    [[ -s $tmp/dies$quiet/profiles.csv ]] || fail "tables missing after a failing plotter"
done

# 4. A run killed during its simulation ends the waiting plotter: it sees the end of its
#    input and draws nothing.
PLOT_LOG=$tmp/log4 EWHFLEX_PLOTTER=$tmp/record.py "$bin" run -q --heaters 400000 \
    --out "$tmp/killed" &
run=$!
for _ in $(seq 100); do [[ -s $tmp/log4 ]] && break; sleep 0.1; done
[[ -s $tmp/log4 ]] || fail "plotter not started during the simulation"
kill -TERM "$run"
wait "$run" && fail "a killed run reported success"
for _ in $(seq 50); do grep -q "^told:" "$tmp/log4" && break; sleep 0.1; done
grep -qx "told: <end of input>" "$tmp/log4" || fail "plotter not ended: $(cat "$tmp/log4")"
[[ ! -e $tmp/killed/figures ]] || fail "figures drawn for a killed run"
# 5. A figures folder reached through a symbolic link is checked through the link: the run
#    draws into the folder it names.
mkdir -p "$tmp/linked" "$tmp/elsewhere"
ln -s "$tmp/elsewhere" "$tmp/linked/figures"
PLOT_LOG=$tmp/log5 EWHFLEX_PLOTTER=$tmp/record.py "$bin" run -q "${small[@]}" --out "$tmp/linked" \
    2> "$tmp/err5" || fail "a figures link to a folder refused: $(cat "$tmp/err5")"
grep -q "^told: draw" "$tmp/log5" || fail "plotter not told to draw: $(cat "$tmp/log5")"
echo "figures: ok"
