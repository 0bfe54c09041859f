#!/usr/bin/env bash
# Installs the Debian packages ewhflex builds and tests with; installs only what is missing,
# so a second run does nothing. Run as root on Debian 12.
set -euo pipefail

packages=(
  cmake ninja-build g++ git
  libeigen3-dev libxsimd-dev libtbb-dev libbenchmark-dev libgtest-dev librandom123-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libboost-math-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pandas python3-xarray
  python3-netcdf4 python3-pytest python3-tqdm python3-scipy
)
# Optional extras used by the test suite when present (qemu for the AVX2-only CPU test,
# clang for the sanitizer/fuzz builds).
if [[ "${EWHFLEX_SETUP_EXTRAS:-1}" == 1 ]]; then
  packages+=(qemu-user clang libclang-rt-14-dev)
fi

# The aarch64 cross build of test-all.sh (tools/cross-aarch64.sh): Debian's cross compiler and
# the arm64 builds of the libraries with compiled parts (the header-only ones serve both).
if [[ "${EWHFLEX_SETUP_AARCH64:-0}" == 1 ]]; then
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    [[ $(id -u) -ne 0 ]] && SUDO="sudo" || SUDO=""
    $SUDO dpkg --add-architecture arm64
    $SUDO apt-get update -qq
  fi
  packages+=(g++-aarch64-linux-gnu qemu-user libxsimd-dev:arm64 libtbb-dev:arm64
             libtomlplusplus-dev:arm64 libfmt-dev:arm64 libgtest-dev:arm64 libboost-math-dev:arm64)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
