#!/usr/bin/env bash
# Prints a stamp of the simulator's sources and scene files: drives simulated under another stamp
# came from another simulator version and are simulated again by the scripts that reuse drives.
set -euo pipefail
cd "$(dirname "$0")/.."
cat src/sim/*.cpp src/sim/*.h include/landmarker/sim/*.h datasets/street_default.yaml \
  datasets/street_varied.yaml | sha256sum | cut -c1-16
