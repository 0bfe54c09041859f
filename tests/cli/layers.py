#!/usr/bin/env python3
"""The engine's layers (HACKING.md, "Layers") against the build and the code: the table's
folders and their "uses" are engine/CMakeLists.txt's ewhflex_layer() calls in the same order,
every use runs downward, every source file of a folder is compiled by its target, and every
#include "..." in engine/ names a header of its own folder, of a folder it may see (its uses
and theirs, transitively) or one of the kernels' two public headers.

usage: layers.py SOURCE_DIR"""
import re
import sys
from pathlib import Path

KERNEL_HEADERS = {"heater_block.hpp", "kernel_table.hpp"}


def hacking_table(root):
    text = (root / "HACKING.md").read_text()
    section = text.split("## Layers", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0].startswith("`"):
            uses = [u.strip() for u in cells[1].split(",") if u.strip()]
            rows.append((cells[0].strip("`"), uses))
    return rows


def cmake_layers(root):
    text = (root / "engine" / "CMakeLists.txt").read_text()
    layers = []
    for m in re.finditer(r"^ewhflex_layer\((\w+)([^)]*)\)", text, re.M):
        body = m.group(2).split()
        uses = body[body.index("USES") + 1 : body.index("SOURCES")] if "USES" in body else []
        sources = body[body.index("SOURCES") + 1 :]
        layers.append((m.group(1), uses, sources))
    return layers


def main():
    root = Path(sys.argv[1])
    engine = root / "engine"
    errors = []
    table = hacking_table(root)
    layers = cmake_layers(root)
    folders = sorted(p.name for p in engine.iterdir() if p.is_dir())
    if [n for n, _ in table] != [n for n, _, _ in layers]:
        errors.append(f"HACKING.md's layers {[n for n, _ in table]} are not engine/CMakeLists.txt's "
                      f"{[n for n, _, _ in layers]} (same folders, bottom first)")
    if sorted(n for n, _, _ in layers) != folders:
        errors.append(f"engine/'s folders {folders} are not the layers of engine/CMakeLists.txt")
    order = {n: i for i, (n, _, _) in enumerate(layers)}
    for (name, uses), (_, cmake_uses, _) in zip(table, layers):
        if uses != cmake_uses:
            errors.append(f"layer {name}: HACKING.md says it uses {uses}, CMake links {cmake_uses}")
    for name, uses, sources in layers:
        for u in uses:
            if u != "kernels" and order.get(u, len(order)) >= order[name]:
                errors.append(f"layer {name} uses {u}, which is not below it")
        compiled = {re.sub(r"\$<IF:[^,]*,([^,]*),([^>]*)>", r"\1", s) for s in sources}
        compiled |= {re.sub(r"\$<IF:[^,]*,([^,]*),([^>]*)>", r"\2", s) for s in sources}
        for cpp in sorted((engine / name).glob("*.cpp")):
            if cpp.name not in compiled:
                errors.append(f"engine/{name}/{cpp.name} is in no SOURCES of engine/CMakeLists.txt")

    uses_of = {n: u for n, u, _ in layers}

    def visible(name, seen=None):
        seen = set() if seen is None else seen
        for u in uses_of.get(name, []):
            if u not in seen:
                seen.add(u)
                visible(u, seen)
        return seen

    home = {f.name: f.parent.name for f in engine.glob("*/*.hpp")}
    for name in uses_of:
        allowed = visible(name) | {name}
        for f in sorted((engine / name).iterdir()):
            for line_no, line in enumerate(f.read_text().splitlines(), 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m:
                    continue
                header = m.group(1)
                where = home.get(header, "kernels" if header in KERNEL_HEADERS else None)
                if where is None:
                    errors.append(f"engine/{name}/{f.name}:{line_no}: {header} is no header of "
                                  "engine/ nor one of the kernels' two public headers")
                elif where not in allowed:
                    errors.append(f"engine/{name}/{f.name}:{line_no}: includes {header} of "
                                  f"{where}, which layer {name} may not see (it sees {sorted(allowed)})")
    for e in errors:
        print(e)
    if not errors:
        print(f"layers: {len(layers)} folders, every include runs downward")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
