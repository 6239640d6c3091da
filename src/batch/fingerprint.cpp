#include "landmarker/batch/batch.h"

#include "fingerprint.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

namespace landmarker {
namespace fs = std::filesystem;

std::uint64_t Fnv1a(std::string_view text, std::uint64_t hash) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

std::string HashHex(std::string_view text) { return fmt::format("{:016x}", Fnv1a(text)); }

std::string InputFingerprint(const fs::path& input) {
  std::vector<std::string> rows;
  std::error_code ec;
  auto describe = [&](const fs::path& file, const fs::path& relative) {
    const auto size = fs::file_size(file, ec);
    const auto time = fs::last_write_time(file, ec).time_since_epoch();
    rows.push_back(fmt::format("{}\t{}\t{}", relative.string(), ec ? 0 : size,
                               std::chrono::duration_cast<std::chrono::nanoseconds>(time).count()));
  };
  if (fs::is_directory(input, ec)) {
    for (auto it = fs::recursive_directory_iterator(input, fs::directory_options::follow_directory_symlink, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (it->is_regular_file(ec)) describe(it->path(), it->path().lexically_relative(input));
    }
  } else {
    describe(input, input.filename());
  }
  std::sort(rows.begin(), rows.end());
  std::uint64_t hash = kFnvOffset;
  for (const auto& row : rows) hash = Fnv1a(row + "\n", hash);
  return fmt::format("{:016x}-{}", hash, rows.size());
}

}  // namespace landmarker
