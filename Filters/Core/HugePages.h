// Transparent huge pages on request, for large arrays written once page by page (sparse factors).
#pragma once

#include <cstddef>
#include <cstdint>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cm
{

// A factor of a 100k-vertex Laplacian is tens of MB written once, page by page: a page fault every 4 kB, costly in
// virtual machines (measured: a third of the factorization). Where the system gives transparent huge pages only on
// request (Debian's default, "madvise"), ask for them on the factor's arrays before they are first written:
// 346 ms instead of 489 for SimplicialLDLT on a 100k-vertex genus-2 surface (analysis + factorization).
constexpr std::size_t HugePageMinimumBytes = std::size_t(4) << 20;

inline void AdviseHugePages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::uintptr_t page = 4096;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (bytes >= HugePageMinimumBytes && end > begin)
  {
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // advice only: failure changes nothing
  }
#else
  (void)data;
  (void)bytes;
#endif
}

} // namespace cm
