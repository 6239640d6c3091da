#include "landmarker/core/atomic_file.h"

#include "landmarker/core/error.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <sstream>

namespace landmarker {
namespace fs = std::filesystem;
namespace {

std::atomic<unsigned> g_counter{0};

fs::path TempSibling(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  return dir / fmt::format(".{}.tmp-{}-{}{}", target.stem().string(), getpid(), g_counter++,
                           target.extension().string());
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), temp_(TempSibling(target_)) {
  std::error_code ec;
  // A device or pipe (/dev/null, /dev/full, /dev/stdout) is written in place: renaming a
  // temporary file over it would replace the device node (and, as root, succeed). temp_ ==
  // target_ marks this mode; nothing is then removed or renamed.
  const fs::file_status status = fs::status(target_, ec);
  if (!ec && fs::exists(status)) {
    if (fs::is_directory(status)) throw IoError(target_.string(), "is a folder, expected a file");
    if (!fs::is_regular_file(status)) {
      temp_ = target_;
      return;
    }
  }
  ec.clear();
  if (target_.has_parent_path()) fs::create_directories(target_.parent_path(), ec);
  if (ec) throw IoError(target_.parent_path().string(), "cannot create folder: " + ec.message());
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (stream_.is_open()) stream_.close();
  if (temp_ == target_) return;  // a device: never remove it
  std::error_code ec;
  fs::remove(temp_, ec);
}

std::ofstream& AtomicFile::stream() {
  if (!stream_.is_open()) {
    stream_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!stream_) throw IoError(target_.string(), fmt::format("cannot write: {}", std::strerror(errno)));
  }
  return stream_;
}

void AtomicFile::Commit() {
  if (committed_) return;
  if (stream_.is_open()) {
    stream_.flush();
    const bool ok = static_cast<bool>(stream_);
    stream_.close();
    if (!ok || stream_.fail()) {
      throw IoError(target_.string(), "write failed (disk full or not writable)");
    }
  }
  std::error_code ec;
  if (temp_ == target_) {
    committed_ = true;
    return;
  }
  if (!fs::exists(temp_, ec)) throw IoError(target_.string(), "nothing was written");
  fs::rename(temp_, target_, ec);
  if (ec) throw IoError(target_.string(), "cannot move into place: " + ec.message());
  committed_ = true;
}

void WriteFileAtomic(const fs::path& path, std::string_view content) {
  AtomicFile file(path);
  file.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  file.Commit();
}

std::string ReadFileToString(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path.string(), "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path.string(), "is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), fmt::format("cannot open: {}", std::strerror(errno)));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "read error");
  return buffer.str();
}

}  // namespace landmarker
