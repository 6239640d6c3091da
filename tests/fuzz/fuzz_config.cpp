// Fuzzes the YAML configuration loader: any text applied on top of the defaults, then the
// cross-field checks, then printing the result back.
#include "fuzz_util.h"
#include "landmarker/config/config.h"
#include "landmarker/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  landmarker::Config config;
  try {
    landmarker::ApplyConfigYaml(config, landmarker::fuzz::Text(data, size), "config.yaml");
    (void)config.Check();
    (void)landmarker::ConfigToYaml(config, false);
  } catch (const landmarker::Error&) {
  }
  return 0;
}
