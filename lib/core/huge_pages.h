// silclip — large arrays on transparent huge pages, where the system grants them for the asking
// (Linux, THP "madvise" mode; elsewhere, or without the advice, the pages are ordinary ones).
//
// The advice is given before the pages are first touched, so the kernel backs the range with
// 2 MiB pages from the start: a million-face forest's 250 MB stream is touched at a few thousand
// scattered records per view, one TLB miss each on 4 KiB pages, and filled or read back from a
// file with one page fault per 2 MiB instead of per 4 KiB — on this machine's virtualised page
// faults, most of the time a large cache entry takes to read (docs/benchmarks.md, "Extraction at
// a million faces", "Opening a model: cold and cached"). Only the aligned 2 MiB pieces inside an
// allocation are advised.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace silclip {

// Advises [p, p + bytes) as far as it covers whole aligned 2 MiB pieces; advice only, never fails.
inline void advise_huge_pages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(p), end = begin + bytes;
  const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1), last = end & ~(kHuge - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
  (void)p, (void)bytes;
#endif
}

// Sizes v to n value-initialised elements, its storage advised before it is first touched.
template <typename T>
void resize_on_huge_pages(std::vector<T>& v, std::size_t n) {
  v.clear();
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n);
}

// The same for a string of n bytes ('\0').
inline void resize_on_huge_pages(std::string& s, std::size_t n) {
  s.clear();
  s.reserve(n);
  advise_huge_pages(&s[0], n);
  s.resize(n);
}

}  // namespace silclip
