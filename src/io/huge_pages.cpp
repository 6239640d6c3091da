#include "io/huge_pages.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>

namespace landmarker::io_detail {

void AdviseHugePages(const void* data, std::size_t bytes) {
  constexpr std::size_t kMinBytes = std::size_t{4} << 20;
  if (!data || bytes < kMinBytes) return;
  const auto page = static_cast<std::uintptr_t>(sysconf(_SC_PAGESIZE));
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  if (end <= begin) return;
  // Advice only: failure (no THP support) just means 4 KiB pages.
  madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace landmarker::io_detail
