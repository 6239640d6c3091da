#!/usr/bin/env bash
# Reproduces the shipped classifier config/models/default.yml.gz and its report
# config/models/default_report.txt from: twelve simulated drives of the default street (seeds
# 2-9 and 12-15, 100 frames, HDL-64E density; every 4th scan and the accumulated map of each
# drive, since detect runs on maps), six drives of the varied street datasets/street_varied.yaml
# (seeds 16-21: staked young trees and thick old trunks, as real streets have), the DALES
# objects and the SemanticKITTI seq 07 scans of the real data folder (each used only when
# present). Deterministic: the same inputs give the same model.
# usage: tools/train_default_model.sh [BUILD_DIR] [--output M.yml.gz] [--samples KIND:PATH]...
#                                     [--set section.key=value]...
#   (real data: $LANDMARKER_DATA or ../shared/data)
# --output writes the model (and M_report.txt beside it) elsewhere instead of replacing the
# shipped one; each --samples adds a source to the recipe, e.g. a corrected clusters.csv:
#   tools/train_default_model.sh build --output my.yml.gz --samples clusters:OUT/detect/clusters.csv
# and each --set goes to `landmarker train` (training, features and forest settings), e.g.
#   tools/train_default_model.sh build --output thin.yml.gz --set training.thinned_copies=1
set -euo pipefail
caller="$PWD"
from_caller() { if [[ "$1" == /* ]]; then echo "$1"; else echo "$caller/$1"; fi; }
cd "$(dirname "$0")/.."
BUILD_DIR=build
if [[ $# -gt 0 && "$1" != --* ]]; then BUILD_DIR="$1"; shift; fi
MODEL=config/models/default.yml.gz
extra=()
settings=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --output) [[ $# -ge 2 ]] || { echo "--output needs a file" >&2; exit 2; }; MODEL="$(from_caller "$2")"; shift 2 ;;
    --samples)
      [[ $# -ge 2 && "$2" == *:* ]] || { echo "--samples needs KIND:PATH" >&2; exit 2; }
      extra+=(--samples "${2%%:*}:$(from_caller "${2#*:}")"); shift 2 ;;
    --set)
      [[ $# -ge 2 && "$2" == *=* ]] || { echo "--set needs section.key=value" >&2; exit 2; }
      settings+=(--set "$2"); shift 2 ;;
    *) echo "unknown argument '$1' (usage: $0 [BUILD_DIR] [--output M.yml.gz] [--samples KIND:PATH]... [--set section.key=value]...)" >&2; exit 2 ;;
  esac
done
[[ "$MODEL" == *.yml.gz || "$MODEL" == *.yml ]] || { echo "--output must end in .yml.gz or .yml" >&2; exit 2; }
REPORT="${MODEL%.gz}"; REPORT="${REPORT%.yml}_report.txt"
LM="$BUILD_DIR/landmarker"
DATA="${LANDMARKER_DATA:-../shared/data}"
SIM_DIR="$BUILD_DIR/default_model_drives"
[[ -x "$LM" ]] || { echo "build first: $LM not found" >&2; exit 2; }

# Drives simulated by another version of the simulator are simulated again: a stamp of its
# sources and scene file sits next to them.
stamp="$(tools/simulator_stamp.sh)"
if [[ -d "$SIM_DIR" && "$(cat "$SIM_DIR/simulator_stamp" 2>/dev/null)" != "$stamp" ]]; then
  echo "note: $SIM_DIR was simulated by another simulator version, simulating again" >&2
  rm -rf "$SIM_DIR"
fi
mkdir -p "$SIM_DIR"
echo "$stamp" > "$SIM_DIR/simulator_stamp"

samples=()
# A simulated drive (simulated and mapped unless already there) as two sources: every 4th scan
# and the accumulated map. usage: add_drive DIR SEED SCENE_FILE
add_drive() {
  local drive="$1" seed="$2" scene="$3"
  if [[ ! -d "$drive" ]]; then
    "$LM" simulate --output "$drive" --seed "$seed" --frames 100 --quiet --progress none \
      --scene "$scene" --set sim.cameras.enabled=false --set sim.lidar.azimuth_steps=2083
  fi
  if [[ ! -f "$drive/map.pcd" ]]; then
    "$LM" build-map --input "$(ls -d "$drive"/*/*_sync | head -1)" --output "$drive/map.pcd" \
      --quiet --progress none > /dev/null
  fi
  samples+=(--samples "sim:$drive@4" --samples "map:$drive/map.pcd")
}
# Seeds 1, 10 and 11 are left out: they are the held-out test drives of the README.
for seed in 2 3 4 5 6 7 8 9 12 13 14 15; do
  add_drive "$SIM_DIR/sim$seed" "$seed" datasets/street_default.yaml
done
for seed in 16 17 18 19 20 21; do
  add_drive "$SIM_DIR/varied$seed" "$seed" datasets/street_varied.yaml
done
if [[ -d "$DATA/dales_objects" ]]; then
  samples+=(--samples "dales:$DATA/dales_objects")
else
  echo "note: $DATA/dales_objects not found, training without DALES" >&2
fi
if [[ -d "$DATA/semantickitti_seq07" ]]; then
  samples+=(--samples "scans:$DATA/semantickitti_seq07")
else
  echo "note: $DATA/semantickitti_seq07 not found, training without SemanticKITTI" >&2
fi

samples+=("${extra[@]}")

# The report goes to a file of its own beside the final one: two trainings at once (the shipped
# model and one with --output) shared one temporary file and wrote into each other's report.
tmp_report="$(mktemp "$REPORT.XXXXXX")"
trap 'rm -f "$tmp_report"' EXIT
"$LM" train --output "$MODEL" "${samples[@]}" "${settings[@]}" --cv 5 --progress none --quiet > "$tmp_report"
chmod 644 "$tmp_report"
mv "$tmp_report" "$REPORT"
cat "$REPORT"
