// Fuzzes one OXTS line (30 numbers: lat lon alt roll pitch yaw ...).
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/kitti_raw.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    landmarker::ParseOxtsLine(landmarker::fuzz::Text(data, size), "oxts/data/0000000000.txt");
  } catch (const landmarker::Error&) {
  }
  return 0;
}
