#pragma once
/// @file
/// Allocation of the front end's few large blocks (the arena's blocks, the
/// tables of declarations, elements and bonds) on transparent huge pages.
/// A 10^5-element model touches about 200 MB for the first time; in 4 KiB
/// pages that is some 50 000 page faults, which cost a cold `bondc check`
/// more than its computation. A block of at least kHugePage bytes is taken
/// 2 MiB-aligned and advised MADV_HUGEPAGE (effective when the kernel's
/// transparent_hugepage setting is `madvise` or `always`), so that each
/// fault maps 2 MiB. Smaller requests are plain malloc, so small models pay
/// nothing.

#include <cstddef>
#include <new>

namespace bondc {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// `size` bytes aligned for any object; huge-page backed from kHugePage up.
/// Throws std::bad_alloc. Release with release_block(p).
void* allocate_block(std::size_t size);
void release_block(void* p) noexcept;

/// A std::allocator replacement for vectors that grow large: their
/// buffers come from allocate_block.
template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static_assert(alignof(T) <= alignof(std::max_align_t));
  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_block(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t) noexcept { release_block(p); }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace bondc
