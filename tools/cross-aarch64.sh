#!/usr/bin/env bash
# The aarch64 stage of test-all.sh: cross-build the engine and its tests for 64-bit ARM with
# Debian's cross compiler and :arm64 packages (cmake/aarch64-linux-gnu.cmake), then run, under
# qemu-aarch64, the kernel bit-identity tests (the NEON kernel against the scalar reference,
# events' set-point transitions included) and a run and an activation-event run whose CSVs
# must equal the reference kernel's byte for byte.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/aarch64}
# oneTBB spins forever under qemu-user when the process may use two CPUs: pin it to one.
qemu=(taskset -c 0 qemu-aarch64 -L /usr/aarch64-linux-gnu)
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    --toolchain cmake/aarch64-linux-gnu.cmake -DEWHFLEX_BUILD_BENCH=OFF \
    -DEWHFLEX_BUILD_PYTHON=OFF -DEWHFLEX_MPI=OFF >/dev/null  # module and MPI: the host's
cmake --build "$build" -j"$(nproc)" --target ewhflex ewhflex_tests

info=$("${qemu[@]}" "$build/bin/ewhflex" info)
echo "$info"
grep -q "selected: neon64" <<<"$info" || { echo "FAIL: neon64 not selected on aarch64"; exit 1; }
"${qemu[@]}" "$build/bin/ewhflex_tests" --gtest_brief=1 \
    --gtest_filter='*KernelBitwise*/neon64:*PhiloxBatchKernel*/neon64:*FlowRowsKernel*/neon64:*SwitchingTiming*/neon64:*EventKernel*/neon64:*ControllerCodesKernel*/neon64'

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args=(run --heaters 256 --months 2 -q --no-plots --threads 1)
"${qemu[@]}" "$build/bin/ewhflex" "${args[@]}" --arch neon64 --out "$tmp/neon64"
"${qemu[@]}" "$build/bin/ewhflex" "${args[@]}" --arch reference --out "$tmp/reference"
for f in profiles flexibility subaggregates energy; do
    cmp "$tmp/reference/$f.csv" "$tmp/neon64/$f.csv"
done
# One staggered evening event of the activation scenario, its data paths made absolute.
sed -e '/^\[activation\]/,/^\[/{s|^start_step_min = .*|start_min = [1020]|;s|^windows_min = .*|windows_min = [60]|}' \
    -e 's|^horizon_min = .*|horizon_min = 120|' -e 's|^ramp_min = .*|ramp_min = 15|' \
    -e 's|^release_min = .*|release_min = 15|' -e "s|\"\\.\\./|\"$PWD/data/|" \
    data/scenarios/activation.toml >"$tmp/event.toml"
for arch in neon64 reference; do
    "${qemu[@]}" "$build/bin/ewhflex" "${args[@]}" "$tmp/event.toml" --arch $arch \
        --out "$tmp/event-$arch"
done
for f in events activation; do
    cmp "$tmp/event-reference/$f.csv" "$tmp/event-neon64/$f.csv"
done
echo "aarch64: neon64 selected, bit-identical to the scalar reference under qemu (events too)"
