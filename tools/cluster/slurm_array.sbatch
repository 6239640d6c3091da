#!/bin/bash
# Label many drives on a Slurm cluster: one array task per shard, no coordination needed.
#   sbatch --export=ALL,MANIFEST=drives.txt,OUT=/shared/landmarker_out tools/cluster/slurm_array.sbatch
# Each task runs `landmarker batch --shard auto`, which reads SLURM_ARRAY_TASK_ID/_MIN/_COUNT and
# takes drives i with i % COUNT == ID - MIN. Re-submitting skips drives that are already DONE, so
# a failed or pre-empted task is simply re-run. Size --mem from the per-drive peak memory in
# OUT/batch_summary.shard*.json (see the README's "Scaling out" section).
#SBATCH --job-name=landmarker
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=landmarker_%A_%a.log
set -euo pipefail

MANIFEST="${MANIFEST:?set MANIFEST to the drive list}"
OUT="${OUT:?set OUT to the output folder on a shared file system}"
LANDMARKER="${LANDMARKER:-landmarker}"
JOBS="${JOBS:-1}"   # drives at the same time inside one task (each uses up to 2 cores)

"$LANDMARKER" batch --manifest "$MANIFEST" --output "$OUT" --shard auto --jobs "$JOBS" \
  --progress plain ${CONFIG:+--config "$CONFIG"}

# When every task has finished, merge the per-drive COCO files into one dataset, e.g. with a
# dependent job:  sbatch --dependency=afterok:<array job id> --wrap \
#   "landmarker merge-coco $OUT/*/coco/*.json --output $OUT/merged_coco.json"
