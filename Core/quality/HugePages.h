/// \file HugePages.h
/// \brief Large arrays backed by huge pages where the OS offers them on request.
///
/// Arrays of tens of megabytes written once (quality results) or read at random (background
/// mesh records) pay for 4 KiB pages twice: one page fault per 4 KiB at first touch, and a TLB
/// miss on most random reads. On Linux with transparent huge pages in "madvise" mode,
/// madvise(MADV_HUGEPAGE) on the not yet touched range makes the kernel back it with 2 MiB
/// pages. Elsewhere these are plain resizes. Contents and results are unaffected.
#pragma once

#include <cstddef>
#include <vector>

namespace metricalign
{

/// Hint that [data, data + bytes) should use huge pages (only the whole 2 MiB pages inside).
void adviseHugePages(void* data, std::size_t bytes);

/// v.resize(n), with the new storage advised for huge pages before it is first written.
template <class T>
void resizeLarge(std::vector<T>& v, std::size_t n)
{
  if (n > v.capacity())
  {
    std::vector<T> fresh;
    fresh.reserve(n);
    adviseHugePages(fresh.data(), n * sizeof(T));
    fresh.assign(v.begin(), v.end());
    v.swap(fresh);
  }
  v.resize(n);
}

} // namespace metricalign
