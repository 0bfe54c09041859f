#!/usr/bin/env bash
# Runs the release binaries on an emulated Haswell (AVX2, no AVX-512): dispatch must pick
# avx2, refuse avx512bw, and produce the same bytes as the scalar reference. Any AVX-512
# instruction outside the avx512bw kernel would stop the emulated run with SIGILL.
set -euo pipefail
build=${1:-build/release}
qemu="qemu-x86_64 -cpu Haswell-v4"
bin=$build/bin/ewhflex
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

info=$($qemu "$bin" info)
echo "$info"
grep -q "selected: avx2" <<<"$info" || { echo "FAIL: avx2 not selected on Haswell"; exit 1; }
if $qemu "$bin" run --arch avx512bw --heaters 64 --out "$tmp/x" -q --no-plots 2>"$tmp/err"; then
    echo "FAIL: --arch avx512bw accepted on Haswell"; exit 1
fi
grep -q "does not support" "$tmp/err" || { cat "$tmp/err"; echo "FAIL: unclear message"; exit 1; }

args=(run data/scenarios/paper.toml --heaters 700 --months 2,8 -q --no-plots)
$qemu "$bin" "${args[@]}" --out "$tmp/emulated"
"$bin" "${args[@]}" --arch reference --out "$tmp/native"
for f in profiles flexibility subaggregates; do
    cmp "$tmp/emulated/$f.csv" "$tmp/native/$f.csv"
done
$qemu "$build/bin/ewhflex_tests" --gtest_filter='*Kernel*:*Bitwise*:*Philox*' --gtest_brief=1
echo "qemu Haswell: avx2 selected, avx512bw refused, outputs identical to the reference"
