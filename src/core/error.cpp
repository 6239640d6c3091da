#include "landmarker/core/error.h"

#include <fmt/format.h>

namespace landmarker {

Error InputError(std::string_view file, std::string_view problem) {
  return Error(ErrorKind::kInput, fmt::format("{}: {}", file, problem));
}

Error IoError(std::string_view file, std::string_view problem) {
  return Error(ErrorKind::kIo, fmt::format("{}: {}", file, problem));
}

Error ConfigError(std::string_view message) { return Error(ErrorKind::kConfig, std::string(message)); }

Error UsageError(std::string_view message) { return Error(ErrorKind::kUsage, std::string(message)); }

}  // namespace landmarker
