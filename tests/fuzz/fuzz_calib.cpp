// Fuzzes the KITTI calibration text parser and its typed getters (sizes, rotations).
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/calib_file.h"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  landmarker::CalibFile calib;
  try {
    calib = landmarker::CalibFile::Parse(landmarker::fuzz::Text(data, size), "calib.txt");
  } catch (const landmarker::Error&) {
    return 0;
  }
  // Every getter on every key a reader asks for: each either returns or throws our Error.
  const char* keys[] = {"R", "T", "Tr", "P0", "P2", "P_rect_00", "R_rect_00", "R0_rect",
                        "K_00", "S_rect_02", "Tr_velo_to_cam", "D_00"};
  for (const char* key : keys) {
    try { calib.Numbers(key, 12); } catch (const landmarker::Error&) {}
    try { calib.Matrix3x4(key); } catch (const landmarker::Error&) {}
    try { calib.Matrix3x3(key); } catch (const landmarker::Error&) {}
    try { calib.Vector3(key); } catch (const landmarker::Error&) {}
    try { calib.Rotation(key); } catch (const landmarker::Error&) {}
    try { calib.Transform3x4(key); } catch (const landmarker::Error&) {}
  }
  try { calib.Transform("R", "T"); } catch (const landmarker::Error&) {}
  return 0;
}
