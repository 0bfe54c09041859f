#!/usr/bin/env bash
# SIGTERM, SIGINT and SIGHUP during a run or a sweep (tools/stop_signals.hpp): the process
# ends by that signal (exit status 128 + signal), and the --out folder keeps neither the lock
# file nor a staging folder; a folder the run created is removed, an existing one keeps what it
# held. Usage: signals.sh EWHFLEX
set -euo pipefail
bin=$1
data=$(cd "$(dirname "$bin")/../data" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
long=(--heaters 400000 --areas Sicily --months 2 --threads 2 --no-plots -q)
declare -A number=([TERM]=15 [INT]=2 [HUP]=1)

# Waits until the run holds its folder (the lock file exists), then signals it.
stop_when_locked() {  # PID FOLDER SIGNAL
    for _ in $(seq 200); do [[ -e $2/.ewhflex.lock ]] && break; sleep 0.05; done
    [[ -e $2/.ewhflex.lock ]] || fail "$3: the run never locked $2"
    sleep 0.3
    kill "-$3" "$1"
}

for sig in TERM INT HUP; do
    # A folder the run creates: gone afterwards.
    "$bin" run "${long[@]}" --out "$tmp/new-$sig" 2> "$tmp/err" &
    pid=$!
    stop_when_locked "$pid" "$tmp/new-$sig" "$sig"
    status=0
    wait "$pid" || status=$?
    [[ $status -eq $((128 + ${number[$sig]})) ]] || fail "$sig: exit status $status"
    [[ ! -e $tmp/new-$sig ]] || fail "$sig: left $(ls -A "$tmp/new-$sig")"
    grep -q "stopped by SIG$sig" "$tmp/err" || fail "$sig: no message: $(cat "$tmp/err")"
    # An existing folder with an unrelated file: only that file remains.
    mkdir "$tmp/old-$sig"
    echo keep > "$tmp/old-$sig/notes.txt"
    "$bin" run "${long[@]}" --out "$tmp/old-$sig" 2> /dev/null &
    pid=$!
    stop_when_locked "$pid" "$tmp/old-$sig" "$sig"
    status=0
    wait "$pid" || status=$?
    [[ $status -eq $((128 + ${number[$sig]})) ]] || fail "$sig (existing): exit status $status"
    [[ $(ls -A "$tmp/old-$sig") == notes.txt ]] || fail "$sig: left $(ls -A "$tmp/old-$sig")"
    echo "signals: SIG$sig during a run cleans up and exits $status"
done

# The process dies by the signal itself, as a parent's waitpid() sees it (a shell stops its
# loop on a child killed by SIGINT), not by exit(128 + signal), which $? cannot tell apart.
python=$(command -v /usr/bin/python3 || command -v python3)
"$python" - "$bin" "$tmp/by-signal" "${long[@]}" <<'PY' || fail "SIGTERM: not ended by the signal"
import os, signal, subprocess, sys, time
binary, out, *args = sys.argv[1:]
p = subprocess.Popen([binary, "run", *args, "--out", out], stdin=subprocess.DEVNULL,
                     stderr=subprocess.DEVNULL)
for _ in range(200):
    if os.path.exists(os.path.join(out, ".ewhflex.lock")):
        break
    time.sleep(0.05)
time.sleep(0.3)
p.send_signal(signal.SIGTERM)
rc = p.wait()
if rc != -signal.SIGTERM:
    sys.exit(f"ended with returncode {rc}, expected {-signal.SIGTERM} (killed by SIGTERM)")
PY
echo "signals: a stopped run ends by its signal (waitpid sees SIGTERM)"

# A sweep stopped by SIGTERM: no lock or staging anywhere under its folder.
cat > "$tmp/sweep.toml" <<TOML
scenario = "$data/scenarios/paper.toml"
[set]
"run.areas" = ["Sicily"]
"run.months" = [2]
[axes]
"run.seed" = [1, 2, 3]
TOML
"$bin" sweep "$tmp/sweep.toml" --heaters 400000 --threads 2 --no-plots -q --out "$tmp/sweep" \
    2> "$tmp/err" &
pid=$!
stop_when_locked "$pid" "$tmp/sweep" TERM
status=0
wait "$pid" || status=$?
[[ $status -eq 143 ]] || fail "sweep: exit status $status: $(cat "$tmp/err")"
left=$(find "$tmp/sweep" -name '.ewhflex*')
[[ -z $left ]] || fail "sweep: left $left"
grep -q "Run the same command again to resume" "$tmp/err" || fail "sweep: $(cat "$tmp/err")"
echo "signals: SIGTERM during a sweep cleans up and exits 143"
