#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, simulates the built-in street
# drive (datasets/street_default.yaml, seed 1) and runs the whole pipeline on it
# (build-map -> detect -> label), then scores the detections against the simulator's ground truth.
# usage: tools/demo.sh [OUTPUT_DIR]            (default: build/demo)
#        tools/demo.sh --input DRIVE [OUTPUT_DIR]   the same pipeline on your own drive
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build}"
INPUT=""
if [[ "${1:-}" == "--input" ]]; then
  INPUT="$2"
  shift 2
fi
OUT="${1:-$BUILD_DIR/demo}"

bash tools/build.sh "$BUILD_DIR"
LM="$BUILD_DIR/landmarker"

if [[ -z "$INPUT" ]]; then
  SIM="$OUT/sim_drive"
  stamp="$(tools/simulator_stamp.sh)"
  if [[ -f "$SIM/ground_truth/landmarks.json" && "$(cat "$SIM/simulator_stamp" 2>/dev/null)" != "$stamp" ]]; then
    echo "[demo] $SIM was simulated by another simulator version, simulating again"
    rm -rf "$SIM"
  fi
  if [[ ! -f "$SIM/ground_truth/landmarks.json" ]]; then
    echo "[demo] simulating the default street drive into $SIM"
    "$LM" simulate --output "$SIM" --seed 1 --overwrite
    echo "$stamp" > "$SIM/simulator_stamp"
  else
    echo "[demo] reusing the simulated drive in $SIM"
  fi
  INPUT="$(ls -d "$SIM"/*/*_sync | head -n 1)"
fi

echo "[demo] running build-map -> detect -> label on $INPUT"
"$LM" run --input "$INPUT" --output "$OUT/run" --overwrite

if [[ -n "${SIM:-}" ]]; then
  echo "[demo] detections vs the simulator's ground truth (landmarks the map holds, matched within 1 m):"
  "$LM" eval --landmarks "$OUT/run/detect/landmarks.json" \
    --ground-truth "$SIM/ground_truth/landmarks.json" --observed-in "$OUT/run/map/map.pcd" --quiet
fi
echo "[demo] done:"
echo "  COCO per camera:  $OUT/run/coco/"
echo "  overlays:         $OUT/run/overlays/<camera>/*.png"
echo "  landmarks (3-D):  $OUT/run/detect/landmarks.json (and .geojson)"
echo "  summary:          $OUT/run/run_summary.json"
