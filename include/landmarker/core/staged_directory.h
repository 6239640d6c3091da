#pragma once
// An output folder that appears all at once: everything is written into a hidden sibling and
// renamed into place by Commit(), so a failed or interrupted run leaves no partial folder.

#include <filesystem>

namespace landmarker {

class StagedDirectory {
 public:
  /// Throws a usage error if `target` exists and is not an empty folder (unless `overwrite`).
  StagedDirectory(std::filesystem::path target, bool overwrite);
  ~StagedDirectory();  ///< removes the staging folder unless committed
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }
  /// Moves the staging folder to the target (replacing an old one when overwriting).
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool overwrite_ = false;
  bool committed_ = false;
};

}  // namespace landmarker
