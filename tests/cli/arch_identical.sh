#!/usr/bin/env bash
# `ewhflex run --arch reference` and every other kernel this CPU has write byte-identical
# CSVs (the scalar reference and the SIMD kernels are one computation). Unavailable kernels
# are reported as skipped.
set -euo pipefail
bin=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(run --heaters 700 --months 2,8 -q --no-plots)
"$bin" "${args[@]}" --arch reference --out "$tmp/reference"
# Every kernel this build compiled, as `ewhflex info` lists them ("  NAME: compiled, ...").
mapfile -t kernels < <("$bin" info | sed -n 's/^  \([a-z0-9]*\): compiled.*/\1/p' | grep -vx reference)
for arch in "${kernels[@]}"; do
    if ! "$bin" "${args[@]}" --arch "$arch" --out "$tmp/$arch" 2>"$tmp/err"; then
        grep -q "does not support" "$tmp/err" && { echo "skipped $arch: $(cat "$tmp/err")"; continue; }
        cat "$tmp/err"; exit 1
    fi
    for f in "$tmp/reference"/*.csv; do
        cmp "$f" "$tmp/$arch/$(basename "$f")"
    done
    echo "$arch: byte-identical to the reference"
done
