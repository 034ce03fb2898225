#include "heap_pages.hpp"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MEO_OWN_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define MEO_OWN_MALLOC 0
#endif
#endif
#ifndef MEO_OWN_MALLOC
#define MEO_OWN_MALLOC 1
#endif

namespace meo::cli {

void keep_heap_on_huge_pages() {
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE) && MEO_OWN_MALLOC
  // Blocks up to 32 MB come from the heap (not one mmap each, whose pages are faulted in again on
  // every allocation), and up to 64 MB freed at its top stays there.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_TOP_PAD, 4 << 20);
  // Grow the heap by 16 MB now, and ask for huge pages over the 2 MB-aligned part of what was added.
  // Only address space: a page is backed when first touched. `volatile`: the pair may not be
  // dropped by the compiler.
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile grow = std::malloc(std::size_t{12} << 20);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t start = (before + kHuge - 1) & ~(kHuge - 1), end = after & ~(kHuge - 1);
  if (grow != nullptr && end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
  // The freed block goes back to the heap's top, and the next blocks would be carved from where it
  // began, below `start`, on small pages. A block that fills the gap up to `start` is kept (never
  // touched past its header: address space, not memory), so that they begin on the huge pages.
  const auto at = reinterpret_cast<std::uintptr_t>(grow);
  std::free(grow);
  if (grow != nullptr && start > at + 64 && start - at < kHuge) {
    [[maybe_unused]] static void* volatile gap = nullptr;
    gap = std::malloc(static_cast<std::size_t>(start - at - 32));
  }
#endif
}

}  // namespace meo::cli
