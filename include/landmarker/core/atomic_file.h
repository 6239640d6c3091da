#pragma once
// Output files are written to a temporary sibling and renamed into place on Commit(), so a
// reader never sees a partial file and a failed run leaves nothing behind.

#include <filesystem>
#include <fstream>
#include <string_view>

namespace landmarker {

class AtomicFile {
 public:
  /// Creates the parent folder if needed; the temporary keeps the target's extension so
  /// libraries that pick an encoder by name (cv::imwrite) work on temp_path().
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  ///< removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// A binary stream on the temporary (opened on first use).
  std::ofstream& stream();
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// Flushes, checks for write errors (disk full) and renames; throws Error(kIo) on failure.
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream stream_;
  bool committed_ = false;
};

/// Writes `content` to `path` atomically.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);
/// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string ReadFileToString(const std::filesystem::path& path);

}  // namespace landmarker
