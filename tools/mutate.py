#!/usr/bin/python3
"""Mutation testing: plant each bug of tools/mutants.txt, one at a time, in a scratch clone
of the repository's committed HEAD, build the test suite there and run it. A mutant is
killed when the suite fails (or times out), survives when it passes, and is invalid when it
does not build. The suite is the GoogleTest binary, and for a mutant of the Python package
(python/) the pytest suite (ctest python_module); with --ctest REGEX, the ctests it matches judge every mutant (the
command-line tests and the pytest suite see the C++ mutants too). Not part of CI: run it before resolving an issue that touches the model
(docs/testing.md keeps the last score and the survivors).

    nice -n 10 tools/mutate.py                 # every mutant
    tools/mutate.py --only 54-60,3 --keep      # some of them in this order, keep the clone
    tools/mutate.py --check                    # which mutants still apply to the working tree

A mutant whose text no longer occurs exactly once (the code it targets has changed) is
reported as *stale* and skipped; the others still run.

One clone and one build folder serve every mutant: each mutant is applied, built
incrementally (ccache turns the rebuild after each revert into cache hits) and reverted.
Standard library only.
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TEST_TARGET = "ewhflex_tests"
# A mutant of the Python package (python/) cannot be seen by the GoogleTest binary: it is
# judged by the package's pytest suite (ctest python_module), built with what it imports.
PYTHON_TARGETS = ("ewhflex", "ewhflex_python")
PYTHON_TEST = "python_module"


def is_python(m):
    return m.file.startswith("python/")


class Mutant:
    def __init__(self, number, fields, line):
        missing = [k for k in ("file", "find", "repl", "why") if k not in fields]
        if missing:
            raise SystemExit(f"mutants list, block at line {line}: missing {', '.join(missing)}")
        self.number = number
        self.file = fields["file"]
        self.find = fields["find"].replace("\\n", "\n")
        self.repl = fields["repl"].replace("\\n", "\n")
        self.why = fields["why"]
        self.equivalent = self.why.startswith("equivalent")


def read_mutants(path):
    mutants, fields, start = [], {}, 0
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n") + [""]
    for number, line in enumerate(lines, start=1):
        if line.startswith("#"):
            continue
        if not line.strip():
            if fields:
                mutants.append(Mutant(len(mutants) + 1, fields, start))
                fields = {}
            continue
        key, sep, value = line.partition(": ")
        if not sep or key not in ("file", "find", "repl", "why"):
            raise SystemExit(f"{path}:{number}: expected 'file|find|repl|why: ...'")
        if not fields:
            start = number
        fields[key] = value
    return mutants


def parse_numbers(spec, count):
    """'7,3,54-60' -> [7, 3, 54, ..., 60], in the order given (the cheap ones first, say);
    every number must name a mutant."""
    wanted = []
    for part in spec.split(","):
        first, dash, last = part.strip().partition("-")
        try:
            lo, hi = int(first), int(last if dash else first)
        except ValueError:
            raise SystemExit(f"--only: '{part}' is not a number or a range N-M")
        if not 1 <= lo <= hi <= count:
            raise SystemExit(f"--only: '{part}' is outside the list's mutants 1-{count}")
        wanted += [n for n in range(lo, hi + 1) if n not in wanted]
    return wanted


def applicability(m, root):
    """None when the mutant's text occurs once in its file under root, else why not."""
    path = os.path.join(root, m.file)
    if not os.path.isfile(path):
        return "stale: the file does not exist"
    with open(path, encoding="utf-8") as f:
        count = f.read().count(m.find)
    if count == 1:
        return None
    return "stale: the text is absent" if count == 0 else f"stale: the text occurs {count} times"


def run(cmd, cwd, log, timeout=None, env=None):
    """Runs cmd, appending its output to log; returns (exit code, seconds, output)."""
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, env=env, text=True, errors="replace")
        code, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        partial = e.stdout or ""
        code = "timeout"
        out = partial.decode(errors="replace") if isinstance(partial, bytes) else partial
    with open(log, "a", encoding="utf-8") as f:
        f.write(f"$ {' '.join(cmd)}\n{out}\n")
    return code, time.monotonic() - t0, out


def prepare_clone(work, log):
    src = os.path.join(work, "src")
    head = subprocess.run(["git", "-C", ROOT, "rev-parse", "HEAD"], check=True,
                          stdout=subprocess.PIPE, text=True).stdout.strip()
    if not os.path.isdir(os.path.join(src, ".git")):
        os.makedirs(work, exist_ok=True)
        subprocess.run(["git", "clone", "--quiet", "--no-checkout", ROOT, src], check=True)
    subprocess.run(["git", "-C", src, "fetch", "--quiet", ROOT, head], check=True)
    subprocess.run(["git", "-C", src, "checkout", "--quiet", "--force", "--detach", head],
                   check=True)
    subprocess.run(["git", "-C", src, "clean", "--quiet", "-fdx", "-e", "build/"], check=True)
    build = os.path.join(src, "build", "mutate")
    env = dict(os.environ, CCACHE_BASEDIR=src)
    code, _, _ = run(["cmake", "-S", src, "-B", build, "-G", "Ninja",
                      "-DCMAKE_BUILD_TYPE=Release", "-DEWHFLEX_BUILD_BENCH=OFF",
                      "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"], src, log, env=env)
    if code != 0:
        raise SystemExit(f"configure failed; see {log}")
    return src, build, head, env


def build_and_test(src, build, env, jobs, timeout, gtest_filter, log, python=False,
                   ctest_regex=""):
    """Returns ("invalid" | "killed" | "survived", detail, seconds): the GoogleTest suite, or
    with `python` the pytest suite, or with `ctest_regex` the ctests it matches (GoogleTest
    cases, command-line and Python tests alike)."""
    if ctest_regex:
        targets = (TEST_TARGET, *PYTHON_TARGETS)
    else:
        targets = PYTHON_TARGETS if python else (TEST_TARGET,)
    code, build_s, out = run(["cmake", "--build", build, "-j", str(jobs), "--target", *targets],
                             src, log, env=env)
    if code != 0:
        return "invalid", "does not build", build_s
    if ctest_regex:
        cmd = ["ctest", "--test-dir", build, "-R", ctest_regex, "-j", str(jobs),
               "--output-on-failure"]
    elif python:
        cmd = ["ctest", "--test-dir", build, "-R", f"^{PYTHON_TEST}$", "--output-on-failure"]
    else:
        cmd = [os.path.join(build, "bin", TEST_TARGET), "--gtest_fail_fast", "--gtest_brief=1"]
        if gtest_filter:
            cmd.append(f"--gtest_filter={gtest_filter}")
    code, test_s, out = run(cmd, src, log, timeout=timeout, env=env)
    if code == 0:
        return "survived", "", build_s + test_s
    if code == "timeout":
        return "killed", "timeout", build_s + test_s
    failed = re.findall(r"^(?:\[  FAILED  \] (\S+)|FAILED (\S+)|\s*\d+ - (\S+) \()", out,
                        re.MULTILINE)
    detail = next((g for pair in failed for g in pair if g), f"exit {code}")
    return "killed", detail, build_s + test_s


def write_table(path, results, head):
    """The results so far as a Markdown table (docs/testing.md), rewritten after every mutant
    so that a run stopped early keeps what it has measured."""
    counts = {s: sum(1 for _, status, _ in results if status == s)
              for s in ("killed", "survived", "invalid", "stale")}
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"killed {counts['killed']} of {counts['killed'] + counts['survived']} scored "
                f"mutants, {counts['survived']} survived, {counts['invalid']} invalid, "
                f"{counts['stale']} stale, at {head[:12]}\n\n"
                "| # | file | result | first failing test | mutant |\n|---|---|---|---|---|\n")
        for m, status, detail in sorted(results, key=lambda r: r[0].number):
            f.write(f"| {m.number} | `{m.file}` | {status} | {detail or '–'} | {m.why} |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--list", default=os.path.join(ROOT, "tools", "mutants.txt"))
    ap.add_argument("--work", default=os.path.join(tempfile.gettempdir(), "ewhflex-mutate"),
                    help="scratch folder for the clone, its build and the log")
    ap.add_argument("--only",
                    help="mutant numbers and ranges (1-based), run in this order: 7,3,54-60")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=int, default=900, help="seconds per test run")
    ap.add_argument("--gtest-filter", default="", help="a focused subset of the suite")
    ap.add_argument("--ctest", default="",
                    help="judge every mutant by the ctests this regex matches instead (the "
                         "GoogleTest cases, the command-line tests and python_module alike; "
                         "what --gtest-filter cannot reach)")
    ap.add_argument("--keep", action="store_true", help="keep the clone (faster next run)")
    ap.add_argument("--check", action="store_true",
                    help="only say which mutants apply to the working tree (no clone, no build)")
    args = ap.parse_args()

    mutants = read_mutants(args.list)
    if args.only:
        mutants = [mutants[n - 1] for n in parse_numbers(args.only, len(mutants))]
    if args.check:
        stale = 0
        for m in mutants:
            problem = applicability(m, ROOT)
            stale += problem is not None
            print(f"{m.number:3d} {problem or 'applies':32s} {m.file}: {m.why}")
        print(f"\n{len(mutants) - stale} of {len(mutants)} mutants apply, {stale} stale")
        return 1 if stale else 0
    started = time.monotonic()
    os.makedirs(args.work, exist_ok=True)
    log = os.path.join(args.work, "mutate.log")
    open(log, "w").close()
    src, build, head, env = prepare_clone(args.work, log)
    print(f"clone of {head[:12]} in {src}; log {log}; table {args.work}/results.md", flush=True)

    # A mutant whose text is not there exactly once targets code that has changed: it is
    # reported and skipped, so that one edit does not stop the whole run.
    stale = {}
    for m in mutants:
        problem = applicability(m, src)
        if problem:
            stale[m.number] = problem
            print(f"{m.number:3d} {problem}  {m.file}: {m.why}", flush=True)

    # With --ctest one selection judges every mutant: one baseline.
    suites = {is_python(m) and not args.ctest for m in mutants if m.number not in stale}
    for python in sorted(suites):
        status, detail, seconds = build_and_test(src, build, env, args.jobs, args.timeout,
                                                 args.gtest_filter, log, python,
                                                 args.ctest)
        if status != "survived":
            raise SystemExit(f"the unmutated suite does not pass ({detail}); see {log}")
        suite = f"ctest -R {args.ctest}" if args.ctest else "pytest" if python else "GoogleTest"
        print(f"baseline passes ({suite}, {seconds:.0f} s)",
              flush=True)

    results = [(m, "stale", stale[m.number][len("stale: "):]) for m in mutants
               if m.number in stale]
    table = os.path.join(args.work, "results.md")
    write_table(table, results, head)
    for m in mutants:
        if m.number in stale:
            continue
        path = os.path.join(src, m.file)
        with open(path, encoding="utf-8") as f:
            original = f.read()
        try:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original.replace(m.find, m.repl, 1))
            status, detail, seconds = build_and_test(src, build, env, args.jobs, args.timeout,
                                                     args.gtest_filter, log, is_python(m),
                                                     args.ctest)
        finally:
            with open(path, "w", encoding="utf-8") as f:
                f.write(original)
        results.append((m, status, detail))
        write_table(table, results, head)
        print(f"{m.number:3d} {status:8s} {seconds:5.0f} s  {m.file}: {m.why}"
              + (f"  [{detail}]" if detail else ""), flush=True)

    killed = sum(1 for _, s, _ in results if s == "killed")
    survived = [(m, d) for m, s, d in results if s == "survived"]
    invalid = sum(1 for _, s, _ in results if s == "invalid")
    scored = killed + len(survived)
    minutes = (time.monotonic() - started) / 60
    print(f"\nkilled {killed} / {scored} ({100.0 * killed / max(scored, 1):.0f} %), survived "
          f"{len(survived)}, invalid {invalid}, stale {len(stale)}, of {len(results)} mutants "
          f"at {head[:12]} in {minutes:.0f} min")
    for m, _ in survived:
        print(f"  survived {m.number}: {m.file}: {m.why}")
    for number, problem in sorted(stale.items()):
        print(f"  {problem} (mutant {number}): fix its find text in {args.list}")
    if not args.keep:
        shutil.rmtree(src, ignore_errors=True)  # the log stays
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
