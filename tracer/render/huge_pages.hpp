#pragma once
// An allocator for the renderer's whole-image buffers (tens of MB at 1280x960): blocks of
// 2 MiB and more come from mmap with MADV_HUGEPAGE, so first touching them costs one page
// fault per 2 MiB instead of one per 4 KiB (measured: ~21,000 faults and 0.15 s of system
// time per 1280x960 render with 4 KiB pages). Smaller blocks use operator new. Where the
// kernel gives no huge pages (transparent_hugepage = never) this is plain mmap.
#include <sys/mman.h>

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>

namespace pov::trace {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t kHuge = std::size_t(2) << 20;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    static std::size_t mapped_size(std::size_t bytes) { return (bytes + kHuge - 1) / kHuge * kHuge; }

    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T)) throw std::bad_alloc();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHuge) return static_cast<T*>(::operator new(bytes));
        void* p = ::mmap(nullptr, mapped_size(bytes), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        ::madvise(p, mapped_size(bytes), MADV_HUGEPAGE);  // advice only: failure is harmless
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kHuge) ::operator delete(p);
        else ::munmap(p, mapped_size(bytes));
    }
    // Elements are default-initialised, not value-initialised: resize(n) of a vector of
    // doubles or glm vectors leaves them unwritten (mmap'd pages are zero already; the user
    // writes every element), so the pages are touched once, by the writer, not by a memset.
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... A>
    void construct(U* p, A&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<A>(args)...);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const { return true; }
};

}  // namespace pov::trace
