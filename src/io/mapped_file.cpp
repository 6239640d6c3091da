#include "io/mapped_file.h"

#include "landmarker/core/error.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace landmarker::io_detail {
namespace {

class FdCloser {
 public:
  explicit FdCloser(int fd) : fd_(fd) {}
  ~FdCloser() { close(fd_); }
  FdCloser(const FdCloser&) = delete;
  FdCloser& operator=(const FdCloser&) = delete;

 private:
  int fd_;
};

// data() of an empty file: a valid pointer, so that readers may form data() + offset (UB on
// nullptr, found by fuzzing) before their size checks refuse the file.
const std::uint8_t kEmpty[1] = {0};
// Pipes and devices are read into memory; bound it so that /dev/zero cannot run forever.
constexpr std::size_t kMaxStreamBytes = std::size_t{1} << 30;

}  // namespace

MappedFile::MappedFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  const int fd = open(name.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    if (err == ENOENT) throw InputError(name, "no such file");
    throw InputError(name, fmt::format("cannot open: {}", std::strerror(err)));
  }
  FdCloser closer(fd);
  struct stat st {};
  if (fstat(fd, &st) != 0)
    throw InputError(name, fmt::format("cannot stat: {}", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) throw InputError(name, "is a folder, expected a file");
  if (S_ISREG(st.st_mode)) {
    size_ = static_cast<std::size_t>(st.st_size);
    if (size_ == 0) {
      data_ = kEmpty;
      return;
    }
    void* p = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      madvise(p, size_, MADV_SEQUENTIAL);
      mapping_ = p;
      data_ = static_cast<const std::uint8_t*>(p);
      return;
    }
  }
  // Not mappable (a pipe, a character device, or mmap refused): read it all.
  copy_.clear();
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const ssize_t n = read(fd, buffer, sizeof(buffer));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(name, fmt::format("read error: {}", std::strerror(errno)));
    }
    if (n == 0) break;
    copy_.insert(copy_.end(), buffer, buffer + n);
    if (copy_.size() > kMaxStreamBytes) {
      throw InputError(name, "not a regular file and larger than 1 GiB (endless device?)");
    }
  }
  data_ = copy_.empty() ? kEmpty : copy_.data();
  size_ = copy_.size();
}

MappedFile::~MappedFile() {
  if (mapping_) munmap(mapping_, size_);
}

}  // namespace landmarker::io_detail
