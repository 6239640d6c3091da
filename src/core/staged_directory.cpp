#include "landmarker/core/staged_directory.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <unistd.h>

namespace landmarker {
namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(fs::path target, bool overwrite)
    : target_(std::move(target)), overwrite_(overwrite) {
  std::error_code ec;
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" -> "out"
  if (fs::exists(target_, ec)) {
    if (!fs::is_directory(target_, ec)) {
      throw UsageError(fmt::format("{}: exists and is not a folder", target_.string()));
    }
    if (!overwrite_ && !fs::is_empty(target_, ec)) {
      throw UsageError(fmt::format("{}: folder exists and is not empty (use --overwrite to replace it)",
                                   target_.string()));
    }
  }
  const fs::path parent = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec) throw IoError(parent.string(), "cannot create folder: " + ec.message());
  staging_ = parent / fmt::format(".{}.staging-{}", target_.filename().string(), getpid());
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw IoError(staging_.string(), "cannot create folder: " + ec.message());
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDirectory::Commit() {
  if (committed_) return;
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_, ec)) {
    if (fs::is_empty(target_, ec)) {
      fs::remove(target_, ec);
    } else {
      old = target_.parent_path() / fmt::format(".{}.old-{}", target_.filename().string(), getpid());
      fs::rename(target_, old, ec);
      if (ec) throw IoError(target_.string(), "cannot move the old folder away: " + ec.message());
    }
  }
  fs::rename(staging_, target_, ec);
  if (ec) throw IoError(target_.string(), "cannot move the output into place: " + ec.message());
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace landmarker
