#pragma once
/// @file
/// A bump allocator for trees of many small nodes (the parser's expressions
/// and units): nodes are carved out of large blocks and released together
/// when the arena is destroyed, so a 10^5-element model costs a few hundred
/// allocations instead of several hundred thousand. Blocks double from
/// 64 KiB up to 2 MiB, from which on they are huge-page backed
/// (support/huge_pages.h). Only trivially destructible types are accepted,
/// since no destructor is ever run.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

#include "support/huge_pages.h"

namespace bondc {

class Arena {
 public:
  Arena() = default;
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;
  // A moved-from arena is empty (it must not keep carving the moved blocks).
  Arena(Arena&& other) noexcept
      : blocks_(std::move(other.blocks_)),
        next_(std::exchange(other.next_, nullptr)),
        left_(std::exchange(other.left_, 0)),
        block_size_(std::exchange(other.block_size_, 0)) {}
  Arena& operator=(Arena&& other) noexcept {
    blocks_ = std::move(other.blocks_);
    next_ = std::exchange(other.next_, nullptr);
    left_ = std::exchange(other.left_, 0);
    block_size_ = std::exchange(other.block_size_, 0);
    return *this;
  }

  /// A new T constructed from `args`; it lives as long as the arena.
  template <typename T, typename... Args>
  T* make(Args&&... args) {
    static_assert(std::is_trivially_destructible_v<T>, "the arena never runs destructors");
    return ::new (allocate(sizeof(T), alignof(T))) T(std::forward<Args>(args)...);
  }

  /// A copy of `items` that lives as long as the arena.
  template <typename T>
  std::span<T> copy(std::span<const T> items) {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
    if (items.empty()) return {};
    T* out = static_cast<T*>(allocate(items.size_bytes(), alignof(T)));
    std::uninitialized_copy(items.begin(), items.end(), out);
    return {out, items.size()};
  }

 private:
  static constexpr std::size_t kFirstBlockSize = std::size_t{64} << 10;

  struct Release {
    void operator()(std::byte* p) const noexcept { release_block(p); }
  };

  void* allocate(std::size_t size, std::size_t align) {
    void* p = next_;
    if (!std::align(align, size, p, left_)) {
      // A fresh block, large enough for an oversized request; the rest of
      // the current one is given up.
      std::size_t block = blocks_.empty() ? kFirstBlockSize : std::min(2 * block_size_, kHugePage);
      block_size_ = block;
      left_ = std::max(block, size + align);
      std::unique_ptr<std::byte[], Release> fresh(static_cast<std::byte*>(allocate_block(left_)));
      blocks_.push_back(std::move(fresh));
      p = blocks_.back().get();
      std::align(align, size, p, left_);
    }
    next_ = static_cast<std::byte*>(p) + size;
    left_ -= size;
    return p;
  }

  std::vector<std::unique_ptr<std::byte[], Release>> blocks_;
  std::byte* next_ = nullptr;
  std::size_t left_ = 0;
  std::size_t block_size_ = 0;  ///< of the last regular block
};

}  // namespace bondc
