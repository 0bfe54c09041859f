#!/usr/bin/env bash
# Quick start, part 2 (and CI): install what is missing, build and run every test: the
# release suite, the AVX2 path on an emulated Haswell CPU (no AVX-512), the whole suite under
# AddressSanitizer + UBSan, the parallel tests under ThreadSanitizer, static analysis, a
# short fuzz run of every input loader, and the NEON kernel of an aarch64 cross build under
# qemu. EWHFLEX_QUICK=1 runs only the release suite.
set -euo pipefail
cd "$(dirname "$0")/.."
EWHFLEX_SETUP_AARCH64=1 bash tools/setup.sh
jobs=$(nproc)
# Each stage's wall time is printed when it ends (README, "CI stages").
current="" started=$SECONDS
stage_done() {
    [[ -n $current ]] || return 0
    local t=$((SECONDS - started))
    printf '==== %s: %d min %02d s\n' "$current" $((t / 60)) $((t % 60))
}
stage() {
    stage_done
    current=$* started=$SECONDS
    printf '\n==== %s ====\n' "$*"
}
trap stage_done EXIT

stage "release build and tests"
cmake --preset release >/dev/null
cmake --build --preset release -j"$jobs"
ctest --preset release -j"$jobs"
[[ "${EWHFLEX_QUICK:-0}" == 1 ]] && exit 0

stage "AVX2 kernel on an emulated Haswell (qemu-x86_64 -cpu Haswell-v4): no AVX-512 leaks"
bash tests/qemu_haswell.sh build/release

# The sanitizer builds are single-process (EWHFLEX_MPI=OFF in their presets): OpenMPI's own
# allocations would be reported as leaks, and the rank-count tests run in the release suite.
stage "AddressSanitizer + UndefinedBehaviorSanitizer"
cmake --preset asan-ubsan >/dev/null
cmake --build --preset asan-ubsan -j"$jobs"
ctest --preset asan-ubsan -j"$jobs"

stage "ThreadSanitizer on the parallel tests"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j"$jobs" --target ewhflex_tests
TSAN_OPTIONS="halt_on_error=1 suppressions=$PWD/tests/tsan.supp" ./build/tsan/bin/ewhflex_tests --gtest_filter='Threads/ThreadCount.BitIdenticalToOneThread/2threads:Threads/ThreadCount.BitIdenticalToOneThread/3threads:Profiles/QuarterPercentile.*/0:ConditionList.EventRunsAreParallelAndCached:DispatchController.ABidOfZeroIsTheBaseByTheBit'

stage "static analysis (cppcheck) of engine/ and kernels/"
bash tools/static-analysis.sh

stage "fuzz smoke (${EWHFLEX_FUZZ_SECONDS:-60} s per harness)"
bash tests/fuzz/build_and_run.sh "${EWHFLEX_FUZZ_SECONDS:-60}"

stage "aarch64 cross build: the NEON kernel against the reference under qemu-aarch64"
bash tools/cross-aarch64.sh
