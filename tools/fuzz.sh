#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/, clang + ASan + UBSan) in their own build folder and
# runs each for a bounded time, seeded from tests/fuzz/seeds/ and the real data in
# ../shared/data (linked at run time, never copied into the repository).
# usage: tools/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET...]
#   TARGET: e.g. cloud_pcd coco_rle (default: all fuzz_* targets)
# env: BUILD_DIR (default build-fuzz), LANDMARKER_DATA, LANDMARKER_JOBS.
# Crashes are saved as BUILD_DIR/artifacts/<target>-crash-*; the script fails if any target fails.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT="$(pwd)"
SECONDS_PER_TARGET="${1:-60}"
shift || true
BUILD_DIR="${BUILD_DIR:-build-fuzz}"
DATA="${LANDMARKER_DATA:-$ROOT/../shared/data}"
JOBS="${LANDMARKER_JOBS:-$(nproc)}"

LANDMARKER_FUZZ=1 bash tools/setup.sh
start=$(date +%s)
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  echo "[fuzz] configuring $BUILD_DIR (clang, libFuzzer, ASan+UBSan)"
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_C_FLAGS_DEBUG="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
      -DLANDMARKER_BUILD_FUZZERS=ON -DLANDMARKER_SANITIZE=address,undefined \
      -DLANDMARKER_BUILD_TESTS=OFF -DLANDMARKER_BUILD_BENCHMARKS=OFF
fi
echo "[fuzz] building the fuzz targets in $BUILD_DIR with $JOBS jobs"
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzzers
echo "[fuzz] build took $(( $(date +%s) - start )) s"

# Seed corpora: hand-written seeds plus links to real files (first max_len bytes are used).
SEEDS="$BUILD_DIR/seeds"
rm -rf "$SEEDS"
mkdir -p "$SEEDS"
link() {  # link TARGET FILE...
  local dir="$SEEDS/$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do [[ -f "$f" ]] && ln -sf "$(realpath "$f")" "$dir/$(echo "$f" | tr '/' '_')"; done
  return 0
}
for d in tests/fuzz/seeds/*/; do link "$(basename "$d")" "$d"*; done
shopt -s nullglob globstar
if [[ -d "$DATA" ]]; then
  echo "[fuzz] seeding from $DATA"
  link cloud_pcd "$DATA"/pcd_formats/**/*.pcd "$DATA"/pjlab_manual/*.pcd
  link cloud_ply "$DATA"/pcd_formats/**/*.ply
  link cloud_bin "$DATA"/kitti_object/training/velodyne/000000.bin
  link cloud_xyz "$DATA"/dales_objects/00{0,1,2}.xyz "$DATA"/dales_objects/30{0,1}.xyz
  link calib "$DATA"/kitti_raw/*/calib_*.txt "$DATA"/kitti_odometry/calib_*.txt \
      "$DATA"/kitti_object/training/calib/*.txt
  link oxts "$DATA"/kitti_raw/*/*/oxts/data/000000000{0,1}.txt
  link timestamps "$DATA"/kitti_raw/*/*/velodyne_points/timestamps*.txt \
      "$DATA"/kitti_raw/*/*/oxts/timestamps.txt
  link coco "$DATA"/coco_rle/*.json
  # coco_rle seeds: byte 0 = height, byte 1 = width, then the counts string.
  mkdir -p "$SEEDS/coco_rle"
  n=0
  while read -r h w counts _ && (( n < 64 )); do
    (( h < 256 && w < 256 )) || continue
    { printf "\\$(printf '%03o' "$h")\\$(printf '%03o' "$w")"; printf '%s' "$counts"; } \
        > "$SEEDS/coco_rle/ref$n"
    n=$((n + 1))
  done < <(grep -v '^#' "$DATA/coco_rle/reference_vectors.txt" 2>/dev/null || true)
else
  echo "[fuzz] $DATA not found: hand-written seeds only"
fi
link rig calib/*/rig.yaml
link config config/default.yaml
# A minimal LAS 1.2 file (point format 1, two points) as a LAS seed.
mkdir -p "$SEEDS/cloud_las"
python3 - "$SEEDS/cloud_las/two_points.las" <<'PY'
import struct, sys
h = bytearray(227)
h[0:4] = b"LASF"; h[24] = 1; h[25] = 2
struct.pack_into("<HIIBHI", h, 94, 227, 227, 0, 1, 28, 2)
struct.pack_into("<3d", h, 131, 0.01, 0.01, 0.01)
pts = b"".join(struct.pack("<3iHBBbBHd", x, y, z, 100, 0x11, 2, 0, 0, 0, 1.5) for x, y, z in
               [(100, 200, 300), (-5, 7, 1000)])
open(sys.argv[1], "wb").write(bytes(h) + pts)
PY

# Readers that need a path get the input as a file in RAM.
SCRATCH_BASE=/dev/shm; [[ -d $SCRATCH_BASE && -w $SCRATCH_BASE ]] || SCRATCH_BASE="${TMPDIR:-/tmp}"
export LANDMARKER_FUZZ_TMP="$(mktemp -d "$SCRATCH_BASE/landmarker-fuzz.XXXXXX")"
trap 'rm -rf "$LANDMARKER_FUZZ_TMP"' EXIT
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:detect_odr_violation=2${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$ROOT/tools/sanitizers/ubsan.supp${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$ROOT/tools/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
mkdir -p "$BUILD_DIR/artifacts" "$BUILD_DIR/corpus" "$BUILD_DIR/logs"
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for f in "$BUILD_DIR"/tests/fuzz/fuzz_*; do [[ -x "$f" ]] && targets+=("${f##*/fuzz_}"); done
fi
failed=()
for t in "${targets[@]}"; do
  bin="$BUILD_DIR/tests/fuzz/fuzz_$t"
  corpus="$BUILD_DIR/corpus/$t"
  mkdir -p "$corpus" "$SEEDS/$t"
  echo "[fuzz] $t: ${SECONDS_PER_TARGET} s"
  # -timeout: one input taking longer is a hang; -rss_limit_mb: a huge allocation is a bug.
  if "$bin" "$corpus" "$SEEDS/$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$BUILD_DIR/artifacts/$t-" > "$BUILD_DIR/logs/$t.log" 2>&1; then
    grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$BUILD_DIR/logs/$t.log" | tail -2 || true
  else
    echo "[fuzz] $t FAILED: see $BUILD_DIR/logs/$t.log and $BUILD_DIR/artifacts/"
    grep -E 'ERROR|SUMMARY|Test unit written' "$BUILD_DIR/logs/$t.log" | head -5 || true
    failed+=("$t")
  fi
done
echo "[fuzz] total $(( $(date +%s) - start )) s"
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "[fuzz] failing targets: ${failed[*]}"
  exit 1
fi
echo "[fuzz] no crash, hang or leak found"
