#!/usr/bin/env bash
# Installs the Debian 12 packages a stage needs (as root; with sudo otherwise), only if missing.
#   scripts/deps.sh demo   build tools + libpng (enough for the library and the demo)
#   scripts/deps.sh test   + GoogleTest, Google Benchmark, OpenCV, libyuv, Eigen, qemu-user,
#                            python3-numpy, python3-pytest, clang-format (the format check)
#   scripts/deps.sh clang  clang (the clang build stage; the test packages come from `test`)
#   scripts/deps.sh fuzz   clang + its sanitizer/libFuzzer runtime
#   scripts/deps.sh abi    libabigail (abidw, abidiff)
#   scripts/deps.sh aarch64  the arm64 cross toolchain, arm64 GoogleTest/Benchmark/libpng, qemu-user
#                            (adds the arm64 architecture to dpkg; apt may upgrade host packages
#                            so that their amd64 and arm64 versions match)
# When another apt/dpkg process holds the dpkg lock (unattended-upgrades on a fresh machine),
# every apt-get waits for it up to RVK_APT_LOCK_TIMEOUT seconds (default 600) instead of failing.
set -euo pipefail
stage=${1:-test}
pkgs=(build-essential cmake pkg-config libpng-dev libeigen3-dev)
case "$stage" in
  demo) ;;
  test) pkgs+=(libgtest-dev libbenchmark-dev libopencv-dev libyuv-dev qemu-user python3-numpy python3-pytest
               python3-venv python3-pip python3-wheel binutils clang-format) ;;
  clang) pkgs=(clang) ;;
  fuzz) pkgs=(clang libclang-rt-14-dev) ;;
  abi) pkgs=(abigail-tools) ;;
  aarch64)
    pkgs=(crossbuild-essential-arm64 qemu-user libgtest-dev:arm64 libbenchmark-dev:arm64 libpng-dev:arm64)
    dpkg --print-foreign-architectures | grep -qx arm64 || {
      [ "$(id -u)" -eq 0 ] && dpkg --add-architecture arm64 || sudo dpkg --add-architecture arm64; } ;;
  *) echo "unknown stage $stage" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "Installing: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
lock=(-o DPkg::Lock::Timeout="${RVK_APT_LOCK_TIMEOUT:-600}")
$SUDO apt-get "${lock[@]}" update -qq
$SUDO apt-get "${lock[@]}" install -y -qq --no-install-recommends "${missing[@]}"
