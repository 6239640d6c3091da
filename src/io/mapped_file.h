#pragma once
// A whole input file as one read-only byte range: memory-mapped for regular files (no copy, the
// page cache is the buffer), read into memory for anything else (pipes). Opening errors become
// InputError("PATH: problem") with the reason (missing, a folder, permission denied).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace landmarker::io_detail {

class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const std::uint8_t* data() const { return data_; }
  std::size_t size() const { return size_; }
  std::string_view view() const { return {reinterpret_cast<const char*>(data_), size_}; }

 private:
  const std::uint8_t* data_ = nullptr;
  std::size_t size_ = 0;
  void* mapping_ = nullptr;
  std::vector<std::uint8_t> copy_;
};

}  // namespace landmarker::io_detail
