#!/usr/bin/env bash
# Installs the Debian 12 packages landmarker needs, if any are missing. Safe to re-run.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libpcl-dev libopencv-dev libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libgeographiclib-dev
  libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy
  parallel  # GNU parallel: the README's scaling-out one-liner, tested in tests/pipeline
)
if [[ "${LANDMARKER_FUZZ:-0}" == "1" ]]; then PACKAGES+=(clang libclang-rt-14-dev libomp-14-dev); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "[setup] all ${#PACKAGES[@]} packages are installed"
  exit 0
fi

echo "[setup] installing ${#missing[@]} missing packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "[setup] need root (or sudo) to install packages" >&2; exit 1; }
  SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "[setup] done"
