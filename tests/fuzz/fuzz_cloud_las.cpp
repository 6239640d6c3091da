// Fuzzes the LAS reader through ReadCloudFile (format forced, so every input reaches it).
#include "fuzz_util.h"
#include "landmarker/core/error.h"
#include "landmarker/io/cloud_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = landmarker::fuzz::WriteInput(data, size, "input.las");
  landmarker::CloudReadOptions options;
  options.format = "las";
  try {
    const auto result = landmarker::ReadCloudFile(path, options);
    if (result.cloud.size() + result.invalid_points > result.points_in_file) __builtin_trap();
  } catch (const landmarker::Error&) {
  }
  return 0;
}
