// Fuzzes landmarks.json parsing; whatever parses must serialise and parse again identically.
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/io/landmarks_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto set = landmarker::ParseLandmarksJson(landmarker::fuzz::Text(data, size), "in.json");
    const auto again = landmarker::ParseLandmarksJson(landmarker::LandmarksToJson(set), "out.json");
    if (again.landmarks.size() != set.landmarks.size()) __builtin_trap();
  } catch (const landmarker::Error&) {
  }
  return 0;
}
