// SPDX-License-Identifier: GPL-3.0-or-later
// The allocator of the mesh's big arrays. Blocks of 2 MiB and more are aligned to 2 MiB and
// marked for transparent huge pages: a million-hex mesh touches some 70 MB, and taking that
// 4 KiB page by page costs more than the meshing itself on virtual machines. Elements are
// default-initialized, so resize() does not clear memory that is about to be written.
#ifndef SWEEP_MESHER_3_INTERNAL_BULK_ALLOCATOR_H
#define SWEEP_MESHER_3_INTERNAL_BULK_ALLOCATOR_H

#include <cstdlib>
#include <new>
#include <utility>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace Sweep_mesher_3 {
namespace internal {

template <class T>
struct Bulk_allocator {
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t(1) << 21;

  Bulk_allocator() = default;
  template <class U>
  Bulk_allocator(const Bulk_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < huge_page) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
    void* p = nullptr;
    if (posix_memalign(&p, huge_page, rounded) != 0) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure changes nothing but speed
#endif
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < huge_page) ::operator delete(p);
    else std::free(p);
  }

  template <class U>
  void construct(U* p) noexcept(noexcept(U())) { ::new (static_cast<void*>(p)) U; }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) { ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...); }

  template <class U>
  bool operator==(const Bulk_allocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const Bulk_allocator<U>&) const noexcept { return false; }
};

} // namespace internal

template <class T>
using Bulk_vector = std::vector<T, internal::Bulk_allocator<T>>;

} // namespace Sweep_mesher_3

#endif
