// Counting replacements of the global operator new and delete (see memory_budget.hpp).
#include "scene/memory_budget.hpp"

#include <malloc.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <new>

namespace pov::memory {
namespace {
std::atomic<std::size_t> g_limit{0};
std::atomic<std::size_t> g_live{0};
std::atomic<std::size_t> g_peak{0};

void* counted(void* p) {
    if (p) {
        const std::size_t size = malloc_usable_size(p);
        const std::size_t now = g_live.fetch_add(size, std::memory_order_relaxed) + size;
        std::size_t peak = g_peak.load(std::memory_order_relaxed);
        while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
        }
    }
    return p;
}

// Would `n` more bytes pass the limit?
bool over(std::size_t n) {
    const std::size_t lim = g_limit.load(std::memory_order_relaxed);
    return lim != 0 && (n > lim || g_live.load(std::memory_order_relaxed) > lim - n);
}

void* allocate(std::size_t n, std::size_t align) {
    if (n == 0) n = 1;
    if (over(n)) return nullptr;
    void* p = nullptr;
    if (align <= alignof(std::max_align_t)) p = std::malloc(n);
    else if (posix_memalign(&p, align, n) != 0) p = nullptr;
    return counted(p);
}

void release(void* p) noexcept {
    if (!p) return;
    g_live.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
    std::free(p);
}

void* allocate_or_throw(std::size_t n, std::size_t align) {
    for (;;) {
        if (void* p = allocate(n, align)) return p;
        if (over(n == 0 ? 1 : n)) throw std::bad_alloc();  // the budget, not the system: no handler
        std::new_handler h = std::get_new_handler();
        if (!h) throw std::bad_alloc();
        h();
    }
}
}  // namespace

void set_limit(std::size_t bytes) { g_limit.store(bytes, std::memory_order_relaxed); }
std::size_t limit() { return g_limit.load(std::memory_order_relaxed); }
std::size_t live() { return g_live.load(std::memory_order_relaxed); }
std::size_t peak() { return g_peak.load(std::memory_order_relaxed); }

std::size_t default_limit() {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page <= 0) return 0;
    return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) / 2;
}

bool parse_size(const char* text, std::size_t& bytes) {
    if (!text || !*text) return false;
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (errno != 0 || end == text || *text == '-') return false;
    unsigned shift = 0;
    switch (*end) {
        case '\0': break;
        case 'k': case 'K': shift = 10; ++end; break;
        case 'm': case 'M': shift = 20; ++end; break;
        case 'g': case 'G': shift = 30; ++end; break;
        case 't': case 'T': shift = 40; ++end; break;
        default: return false;
    }
    if (*end == 'B' || *end == 'b') ++end;
    if (*end != '\0') return false;
    if (shift != 0 && v > (~0ull >> shift)) return false;
    bytes = static_cast<std::size_t>(v << shift);
    return true;
}

}  // namespace pov::memory

// ---- the replacements ---------------------------------------------------------------------
using pov::memory::allocate;
using pov::memory::allocate_or_throw;
using pov::memory::release;

void* operator new(std::size_t n) { return allocate_or_throw(n, 0); }
void* operator new[](std::size_t n) { return allocate_or_throw(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) { return allocate_or_throw(n, static_cast<std::size_t>(a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return allocate_or_throw(n, static_cast<std::size_t>(a)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n, 0); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocate(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return allocate(n, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { release(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { release(p); }
