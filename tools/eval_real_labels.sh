#!/usr/bin/env bash
# Scores detect on the hand-labelled real scans of datasets/real_labels (KITTI object and raw
# scans, the PJLab intersection, the nuScenes sweep; see its README.md): detect on each scan, then one pooled eval
# per method. None of these scans is in the shipped model's training data.
# usage: tools/eval_real_labels.sh [BUILD_DIR] [OUT_DIR] [detect options...]
#   real data: $LANDMARKER_DATA or ../shared/data; scans whose cloud is missing are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${1:-build}"
OUT="${2:-$BUILD_DIR/real_labels_eval}"
shift $(( $# < 2 ? $# : 2 ))
LM="$BUILD_DIR/landmarker"
DATA="${LANDMARKER_DATA:-../shared/data}"
[[ -x "$LM" ]] || { echo "build first: $LM not found" >&2; exit 2; }
mkdir -p "$OUT"

for method in rules forest; do
  args=()
  for truth in datasets/real_labels/*.json; do
    name="$(basename "$truth" .json)"
    cloud="$(sed -n 's/^ *"cloud": *"\([^"]*\)".*/\1/p' "$truth")"
    if [[ ! -f "$DATA/$cloud" ]]; then
      echo "note: $DATA/$cloud not found, skipping $name" >&2
      continue
    fi
    "$LM" detect --map "$DATA/$cloud" --output "$OUT/$method/$name" --method "$method" \
      --quiet --progress none "$@" > /dev/null
    args+=(--landmarks "$OUT/$method/$name/landmarks.json" --ground-truth "$truth")
  done
  [[ ${#args[@]} -gt 0 ]] || { echo "no labelled scan found under $DATA" >&2; exit 2; }
  echo "== $method ($(( ${#args[@]} / 4 )) scans)"
  "$LM" eval "${args[@]}" --classes pole,tree --quiet
  "$LM" eval "${args[@]}" --classes pole,tree --json --quiet > "$OUT/$method.eval.json"
done
