#pragma once
// Large output buffers are advised to use transparent huge pages before their first touch:
// a 10M-point cloud is ~200 MB of fresh memory, and faulting it in 4 KiB pages dominated the
// read time (on the development VM a 4 KiB first-touch fault costs ~30 us: 160 MB took 1.2 s
// with 4 KiB pages and 0.05-0.4 s with huge pages). Small buffers are left alone.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace landmarker::io_detail {

/// madvise(MADV_HUGEPAGE) on the whole pages inside [data, data + bytes) when bytes >= 4 MiB.
void AdviseHugePages(const void* data, std::size_t bytes);

/// v.reserve(n) and advise the new storage; call before the elements are written.
template <class T>
void ReserveHuge(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  AdviseHugePages(v.data(), n * sizeof(T));
}

/// An uninitialised byte buffer (one spare byte, so that zero sizes are valid), advised.
inline std::unique_ptr<std::uint8_t[]> AllocateBuffer(std::size_t bytes) {
  std::unique_ptr<std::uint8_t[]> buffer(new std::uint8_t[bytes + 1]);
  AdviseHugePages(buffer.get(), bytes);
  return buffer;
}

}  // namespace landmarker::io_detail
