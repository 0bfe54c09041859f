#!/usr/bin/env python3
"""`ewhflex battery DIR --year YEAR --out FILE` on hand-made run folders (docs/battery.md).

    python3 tests/cli/battery_export.py BUILD/bin/ewhflex DATA_DIR

Each folder holds a battery.csv whose every value names its area, month and hour, and the
manifest.json a run writes last. Checked: 8760 rows per area in a common and in a leap year,
the header, hour_of_year 1..8760 and the timestamps hour by hour (no 29 February), every
value that of its month's row for its hour of day (a January hour takes month 1), the units
unchanged (MW and MWh as battery.csv has them); and refused with exit 2 and a message naming
the file or option: months missing (named), a folder without manifest, a battery.csv edited
after the run, one the manifest does not list, a bad value (its line), --out inside the run
folder, a bad --year. A refused export leaves an existing --out as it was. Then the same on
real runs of a few heaters: all 12 months of Sicily exported value for value, and a run of
two months refused naming the ten it lacks. Python 3 standard library only.
"""

from __future__ import annotations

import calendar
import csv
import datetime
import hashlib
import json
import subprocess
import sys
import tempfile
from pathlib import Path

HEADER = ("area,month,hour,p_base_mw,u_up_mw,u_down_mw,e_up_mwh,e_down_mwh,alpha_per_h,"
          "p_base_lo_mw,p_base_hi_mw,u_up_lo_mw,u_up_hi_mw,u_down_lo_mw,u_down_hi_mw,"
          "e_up_lo_mwh,e_up_hi_mwh,e_down_lo_mwh,e_down_hi_mwh,u_up_refined_mw,u_down_refined_mw,"
          "e_up_refined_mwh,e_down_refined_mwh,u_up_refined_lo_mw,u_up_refined_hi_mw,"
          "u_down_refined_lo_mw,u_down_refined_hi_mw,e_up_refined_lo_mwh,e_up_refined_hi_mwh,"
          "e_down_refined_lo_mwh,e_down_refined_hi_mwh")
# The limits the export writes: the refined battery's (docs/model.md §22).
EXPORTED = ("u_up_refined_mw", "u_down_refined_mw", "e_up_refined_mwh", "e_down_refined_mwh")
VBAT_HEADER = ("area,hour_of_year,timestamp,upper_power,lower_power,upper_energy,lower_energy,"
               "base_power,alpha_per_h")
AREAS = ("Sicily", "Italy")


def values(area: int, month: int, hour: int) -> dict[str, float]:
    """Values that say where they come from: area, month and hour in their digits."""
    key = area * 10000 + month * 100 + hour
    return {"p_base_mw": key + 0.5, "u_up_mw": key + 0.25, "u_down_mw": key + 0.125,
            "e_up_mwh": key + 0.0625, "e_down_mwh": key + 0.03125,
            "u_up_refined_mw": key + 0.75, "u_down_refined_mw": key + 0.875,
            "e_up_refined_mwh": key + 0.9375, "e_down_refined_mwh": key + 0.96875,
            "alpha_per_h": 0.01 * month + 0.001 * area}


def write_run(folder: Path, months=range(1, 13), text: str | None = None, listed=True) -> Path:
    folder.mkdir(parents=True)
    if text is None:
        lines = [HEADER + ",later_column"]
        for a, area in enumerate(AREAS):
            for m in months:
                for h in range(24):
                    v = values(a, m, h)
                    main = [v[c] for c in HEADER.split(",")[3:9]]
                    refined = [f"{v[c]:.6f}" for c in EXPORTED]
                    lines.append(",".join([area, str(m), str(h)]
                                          + [f"{x:.6f}" for x in main] + ["0"] * 10 + refined
                                          + ["0"] * 8 + ["7"]))
        text = "\n".join(lines) + "\n"
    (folder / "battery.csv").write_text(text)
    files = [{"name": "battery.csv",
              "sha256": hashlib.sha256(text.encode()).hexdigest()}] if listed else []
    (folder / "manifest.json").write_text(json.dumps({"fingerprint": "", "files": files}))
    return folder


def export(exe: str, folder: Path, out: Path, year="2025"):
    return subprocess.run([exe, "battery", str(folder), "--year", str(year), "--out", str(out)],
                          capture_output=True, text=True)


def check_year(exe: str, tmp: Path, year: int) -> None:
    run = write_run(tmp / f"run{year}")
    out = tmp / f"vbat{year}.csv"
    p = export(exe, run, out, year)
    assert p.returncode == 0, p.stderr
    # The summary says a leap year (every 4th, not every 100th but every 400th) leaves 29
    # February out.
    assert ("a leap year" in p.stdout) == calendar.isleap(year), (year, p.stdout)
    with open(out, newline="") as f:
        rows = list(csv.reader(f))
    assert ",".join(rows[0]) == VBAT_HEADER, rows[0]
    body = rows[1:]
    assert len(body) == 8760 * len(AREAS), len(body)
    for a, area in enumerate(AREAS):
        mine = body[a * 8760:(a + 1) * 8760]
        assert all(r[0] == area for r in mine)
        t = datetime.datetime(year, 1, 1)
        for i, r in enumerate(mine):
            if t.month == 2 and t.day == 29:
                t += datetime.timedelta(days=1)
            assert int(r[1]) == i + 1, r
            assert r[2] == t.strftime("%Y-%m-%dT%H:00"), (r, t)
            v = values(a, t.month, t.hour)
            got = [float(x) for x in r[3:]]
            want = [v[c] for c in EXPORTED] + [v["p_base_mw"], v["alpha_per_h"]]
            assert all(abs(g - w) < 1e-6 for g, w in zip(got, want)), (r, want)
            t += datetime.timedelta(hours=1)
        assert t == datetime.datetime(year + 1, 1, 1), t
    # A January hour is month 1's row for that hour of day: 10:00 on 5 January of Sicily.
    assert body[4 * 24 + 10][3] == f"{values(0, 1, 10)['u_up_refined_mw']:.6f}"
    print(f"year {year}: {len(body)} rows, {len(AREAS)} areas")


def refused(exe: str, folder: Path, out: Path, *expected: str, year="2025") -> None:
    p = export(exe, folder, out, year)
    assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
    for e in expected:
        assert e in p.stderr, (e, p.stderr)
    print("refused:", p.stderr.strip())


def check_real_runs(exe: str, data: str, tmp: Path) -> None:
    def run(out: Path, months: str) -> None:
        p = subprocess.run([exe, "run", "--areas", "Sicily", "--months", months, "--heaters",
                            "64", "--no-plots", "-q", "--data-dir", data, "--out", str(out)],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    run(tmp / "year", ",".join(map(str, range(1, 13))))
    with open(tmp / "year" / "battery.csv", newline="") as f:
        battery = {(r["month"], r["hour"]): r for r in csv.DictReader(f)}
    out = tmp / "year.csv"
    p = export(exe, tmp / "year", out, 2025)
    assert p.returncode == 0, p.stderr
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8760
    for r in rows:
        month, hour = int(r["timestamp"][5:7]), int(r["timestamp"][11:13])
        b = battery[str(month), str(hour)]
        for vbat, column in (("upper_power", "u_up_refined_mw"),
                             ("lower_power", "u_down_refined_mw"),
                             ("upper_energy", "e_up_refined_mwh"),
                             ("lower_energy", "e_down_refined_mwh"),
                             ("base_power", "p_base_mw"), ("alpha_per_h", "alpha_per_h")):
            assert float(r[vbat]) == float(b[column]), (r, column, b[column])
    run(tmp / "two", "2,8")
    refused(exe, tmp / "two", tmp / "two.csv", "1 (January), 3 (March)", "12 (December)")
    print("real runs: 12 months exported, 2 months refused")


def main() -> int:
    exe = sys.argv[1]
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        check_year(exe, tmp, 2025)
        check_year(exe, tmp, 2024)  # leap: 29 February left out
        check_year(exe, tmp, 2100)  # not leap: a century
        check_year(exe, tmp, 2000)  # leap: a 400th year

        out = tmp / "kept.csv"
        out.write_text("before\n")
        refused(exe, write_run(tmp / "missing", months=[m for m in range(1, 12) if m != 3]),
                out, "battery.csv", "3 (March), 12 (December)")
        bare = tmp / "bare"
        bare.mkdir()
        refused(exe, bare, out, str(bare), "manifest.json")
        refused(exe, tmp / "nowhere", out, str(tmp / "nowhere"), "not found")
        refused(exe, out, tmp / "other.csv", str(out), "is not a folder")
        edited = write_run(tmp / "edited")
        with open(edited / "battery.csv", "a") as f:
            f.write("\n")
        refused(exe, edited, out, str(edited), "battery.csv does not match the manifest")
        refused(exe, write_run(tmp / "unlisted", listed=False), out,
                str(tmp / "unlisted" / "battery.csv"), "not among the files")
        bad = HEADER + "\nSicily,1,0,1,2,1,1,1,0.01" + ",0" * 10 + ",-2,1,1,1" + ",0" * 8 + "\n"
        refused(exe, write_run(tmp / "negative", text=bad), out,
                str(tmp / "negative" / "battery.csv") + ":2", "'-2'")
        short = HEADER + "\nSicily,1,0,1,2,1,1,1,0.01" + ",0" * 10 + ",2,1,1,1" + ",0" * 8 + "\n"
        refused(exe, write_run(tmp / "short", text=short), out, "hours 1, 2", "expected hours 0 to 23")
        good = write_run(tmp / "good")
        refused(exe, good, good / "vbat.csv", "--out", "inside the run folder")
        refused(exe, good, out, "--year", "'twenty'", year="twenty")
        assert out.read_text() == "before\n", "a refused export changed --out"
        assert not (good / "vbat.csv").exists()
        assert sorted(p.name for p in tmp.iterdir() if p.name.startswith(".")) == [], \
            "a temporary file was left"
        check_real_runs(exe, sys.argv[2], tmp)
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
