// Fuzzes the rig.yaml reader (schema, ${VAR} expansion, paths). Referenced files mostly do not
// exist, which the reader must report as an InputError like any other problem.
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/dataset/dataset_options.h"
#include "landmarker/dataset/rig.h"
#include "landmarker/geo/pose_options.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = landmarker::fuzz::WriteInput(data, size, "rig.yaml");
  try {
    landmarker::OpenRig(path, landmarker::DatasetOptions{}, landmarker::PoseOptions{});
  } catch (const landmarker::Error&) {
  }
  return 0;
}
