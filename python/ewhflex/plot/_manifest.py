"""The check of an ewhflex output folder against its manifest.json, the one implementation
that the plotter (ewhflex.plot, tools/plot.py) and Result.read() / SweepResult.read() share.

The engine writes manifest.json last, after every file of the run (or sweep) is in place,
listing each with its SHA-256 (engine/output/output_dir.hpp); it removes it first when it replaces
the files. So a folder is one complete run exactly when its manifest is there, parses, and
every listed file has its listed SHA-256. Pure Python (hashlib, json): the plotter loads
this package without the compiled engine.
"""

import hashlib
import json
import os

MANIFEST = "manifest.json"
# What a stray file is: an output-like file of the folder that the manifest does not list.
_OUTPUT_SUFFIXES = (".csv", ".json")


def _listed_files(folder):
    """[(name, sha256)] of manifest.json; raises ValueError saying what is wrong with it."""
    with open(os.path.join(folder, MANIFEST), "rb") as f:
        manifest = json.loads(f.read().decode("utf-8"))
    if not isinstance(manifest, dict) or not isinstance(manifest.get("files"), list):
        raise ValueError("it has no list of files")
    listed = []
    for entry in manifest["files"]:
        name = entry.get("name") if isinstance(entry, dict) else None
        sha = entry.get("sha256") if isinstance(entry, dict) else None
        if not isinstance(name, str) or not isinstance(sha, str):
            raise ValueError(f"entry {entry!r} is not a name and a sha256")
        if name in ("", ".", "..") or "/" in name or os.sep in name:
            raise ValueError(f"entry {name!r} names a file outside the folder")
        listed.append((name, sha))
    return listed


def manifest_problem(folder, *, require=True, strays=True):
    """Why `folder` is not one complete run as its manifest.json describes, as (path of the
    file at fault, what is wrong), or None when it is.

    require: a folder without manifest.json is a problem (otherwise it passes unchecked).
    strays: a *.csv or *.json file of the folder that the manifest does not list (left by
    another run, or put there by hand) is a problem.
    """
    path = os.path.join(folder, MANIFEST)
    if not os.path.lexists(path):
        if not require:
            return None
        return (path, "not found: the folder is not a finished ewhflex output folder (a run is "
                      "writing it or was interrupted, or ewhflex did not write it); expected the "
                      "manifest.json that a run writes last")
    try:
        listed = _listed_files(folder)
    except (OSError, UnicodeDecodeError, ValueError, AttributeError) as e:
        return (path, f"is not an ewhflex manifest ({e}); expected the manifest.json that a run "
                      "writes last")
    for name, sha in listed:
        file = os.path.join(folder, name)
        try:
            with open(file, "rb") as f:
                actual = hashlib.sha256(f.read()).hexdigest()
        except OSError as e:
            return (file, f"is listed in manifest.json but cannot be read ({e.strerror}); "
                          "expected every file of the run (a run is writing the folder, or it "
                          "was interrupted)")
        if actual != sha:
            return (file, "does not match manifest.json (its SHA-256 differs: the file was "
                          "edited, or the folder mixes the files of two runs, e.g. a run "
                          "interrupted while it replaced them); expected the file the run wrote")
    if strays:
        names = {name for name, _ in listed} | {MANIFEST}
        for name in sorted(os.listdir(folder)):
            if (name.endswith(_OUTPUT_SUFFIXES) and name not in names
                    and os.path.isfile(os.path.join(folder, name))):
                return (os.path.join(folder, name),
                        "is not listed in manifest.json (left by another run, or added by "
                        "hand); expected only the files of one run")
    return None


def listed_names(folder):
    """The names manifest.json lists, in its order (the order the engine wrote them)."""
    return [name for name, _ in _listed_files(folder)]
