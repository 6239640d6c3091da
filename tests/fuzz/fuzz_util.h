#pragma once
// Shared by the libFuzzer targets: the input as text, and as a file for readers that only take a
// path. Only landmarker::Error may leave a parser; anything else (a std::out_of_range, a YAML or
// JSON library exception) escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace landmarker::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A per-process scratch folder under $LANDMARKER_FUZZ_TMP (tools/fuzz.sh sets it to a folder in
/// /dev/shm that it removes afterwards), else the temp folder.
inline const std::filesystem::path& ScratchFolder() {
  static const std::filesystem::path folder = [] {
    const char* env = std::getenv("LANDMARKER_FUZZ_TMP");
    const std::filesystem::path base =
        env && *env ? std::filesystem::path(env) : std::filesystem::temp_directory_path();
    auto dir = base / ("landmarker-fuzz-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
  return folder;
}

/// Writes the input to ScratchFolder()/name (overwritten on every run) and returns its path.
inline std::filesystem::path WriteInput(const std::uint8_t* data, std::size_t size,
                                        const std::string& name) {
  const auto path = ScratchFolder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace landmarker::fuzz

#include "landmarker/core/log.h"

// Readers log dropped points and shifted origins; at fuzzing speed that is noise.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  landmarker::SetLogLevel(landmarker::LogLevel::kSilent);
  return 0;
}
