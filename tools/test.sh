#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite with CTest.
# Real-data tests read ../shared/data (or $LANDMARKER_DATA) and skip when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build}"

bash tools/build.sh "$BUILD_DIR"
DATA="${LANDMARKER_DATA:-$(pwd)/../shared/data}"
if [[ -d "$DATA" ]]; then
  echo "[test] real data: $DATA"
else
  echo "[test] real data not found at $DATA: real-data tests will be skipped"
fi
echo "[test] running the test suite"
cd "$BUILD_DIR"
ctest --output-on-failure -j "${LANDMARKER_JOBS:-$(nproc)}" --timeout 900
echo "[test] all tests passed"
