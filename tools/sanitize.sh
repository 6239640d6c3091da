#!/usr/bin/env bash
# Builds the whole test suite with AddressSanitizer + UndefinedBehaviorSanitizer (-O1, line
# tables) in its own build folder and runs it with CTest; a sanitizer report fails its test.
# usage: tools/sanitize.sh [-R REGEX] [-E REGEX] [--targets "T1 T2 ..."] [--fuzz SECONDS]
#   -R/-E      passed to ctest (run only / exclude tests matching REGEX)
#   --targets  build only these targets and run the test_* binaries among them directly (what
#              .ci/run uses: the parsers' suites and the CLI bad-input matrix)
#   --fuzz S   afterwards run tools/fuzz.sh S (libFuzzer targets, clang) ; 0 = skip (default)
# env: BUILD_DIR (default build-asan), LANDMARKER_JOBS, SANITIZE_COMPILER=clang|gcc (default
# clang: with -gline-tables-only it compiles ~3.5x faster than gcc -O1 -g on this code base, which
# is what makes a sanitized build fit in CI; gcc uses -g1). Reports keep file:line either way.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${BUILD_DIR:-build-asan}"
CTEST_FILTER=()
TARGETS=""
FUZZ_SECONDS=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -R|-E) CTEST_FILTER+=("$1" "$2"); shift 2 ;;
    --fuzz) FUZZ_SECONDS="$2"; shift 2 ;;
    --targets) TARGETS="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "[sanitize] unknown argument '$1'" >&2; exit 2 ;;
  esac
done

COMPILER="${SANITIZE_COMPILER:-clang}"
case "$COMPILER" in
  clang) CC_BIN=clang; CXX_BIN=clang++; DEBUG_FLAGS="-O1 -gline-tables-only"
         LANDMARKER_FUZZ=1 bash tools/setup.sh ;;  # clang and its OpenMP runtime
  gcc) CC_BIN=gcc; CXX_BIN=g++; DEBUG_FLAGS="-O1 -g1"; bash tools/setup.sh ;;
  *) echo "[sanitize] SANITIZE_COMPILER must be clang or gcc" >&2; exit 2 ;;
esac
JOBS="${LANDMARKER_JOBS:-$(nproc)}"
start=$(date +%s)
if [[ ! -f "$BUILD_DIR/CMakeCache.txt" ]]; then
  echo "[sanitize] configuring $BUILD_DIR ($COMPILER, ASan+UBSan, $DEBUG_FLAGS)"
  # Debug so that CMake adds no -O3/-DNDEBUG of its own; asserts stay on.
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_C_COMPILER="$CC_BIN" -DCMAKE_CXX_COMPILER="$CXX_BIN" \
      -DCMAKE_C_FLAGS_DEBUG="$DEBUG_FLAGS" -DCMAKE_CXX_FLAGS_DEBUG="$DEBUG_FLAGS" \
      -DLANDMARKER_SANITIZE=address,undefined -DLANDMARKER_BUILD_BENCHMARKS=OFF
fi
echo "[sanitize] building in $BUILD_DIR with $JOBS jobs ${TARGETS:+(targets: $TARGETS)}"
# shellcheck disable=SC2086
cmake --build "$BUILD_DIR" -j "$JOBS" ${TARGETS:+--target $TARGETS}
built=$(date +%s)
echo "[sanitize] build took $((built - start)) s"

SUPP="$(pwd)/tools/sanitizers"
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:detect_odr_violation=2:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SUPP/ubsan.supp${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
# OpenMP's idle threads spin for a while after each region; under ASan that wastes both cores.
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
if [[ -n "$TARGETS" ]]; then
  for t in $TARGETS; do
    [[ "$t" == test_* ]] || continue
    echo "[sanitize] running $t"
    (cd "$BUILD_DIR" && "./tests/$t" --gtest_brief=1)
  done
else
  echo "[sanitize] running the test suite ${CTEST_FILTER[*]}"
  (cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS" --timeout 1800 "${CTEST_FILTER[@]}")
fi
done_tests=$(date +%s)
echo "[sanitize] tests took $((done_tests - built)) s; total $((done_tests - start)) s"

if [[ "$FUZZ_SECONDS" != "0" ]]; then
  bash tools/fuzz.sh "$FUZZ_SECONDS"
fi
echo "[sanitize] all sanitized tests passed"
