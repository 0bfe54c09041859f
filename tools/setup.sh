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
)
# Optional extras used by the test suite when present (qemu for the AVX2-only CPU test,
# clang for the sanitizer/fuzz builds).
if [[ "${EWHFLEX_SETUP_EXTRAS:-1}" == 1 ]]; then
  packages+=(qemu-user clang libclang-rt-14-dev)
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
