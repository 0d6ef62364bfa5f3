#include "support/huge_pages.h"

#include <sys/mman.h>

#include <cstdlib>

namespace bondc {

void* allocate_block(std::size_t size) {
  void* p = nullptr;
  if (size < kHugePage) {
    p = std::malloc(size ? size : 1);
  } else {
    std::size_t rounded = (size + kHugePage - 1) / kHugePage * kHugePage;
    p = std::aligned_alloc(kHugePage, rounded);
    // Only advice: without transparent huge pages the block is ordinary memory.
    if (p) madvise(p, rounded, MADV_HUGEPAGE);
  }
  if (!p) throw std::bad_alloc();
  return p;
}

void release_block(void* p) noexcept { std::free(p); }

}  // namespace bondc
