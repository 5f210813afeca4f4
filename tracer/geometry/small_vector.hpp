#pragma once
// A vector with inline storage for the first N elements: span lists along one ray are
// almost always tiny, so the hot path never touches the heap. For trivially copyable
// element types only: the inline storage is left uninitialised (a span list is made for
// every CSG node on every ray, and zeroing N elements each time showed in profiles), and
// copies move only the elements in use.
#include <cstddef>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace pov::trace {

template <class T, std::size_t N>
class SmallVec {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                  "SmallVec copies elements as bytes");

public:
    SmallVec() = default;
    SmallVec(const SmallVec& o) { copy_from(o); }
    SmallVec(SmallVec&& o) noexcept { move_from(o); }
    SmallVec& operator=(const SmallVec& o) {
        if (this != &o) copy_from(o);
        return *this;
    }
    SmallVec& operator=(SmallVec&& o) noexcept {
        if (this != &o) move_from(o);
        return *this;
    }

    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }
    T* data() { return heap_.empty() ? inline_data() : heap_.data(); }
    const T* data() const { return heap_.empty() ? inline_data() : heap_.data(); }
    T& operator[](std::size_t i) { return data()[i]; }
    const T& operator[](std::size_t i) const { return data()[i]; }
    T* begin() { return data(); }
    T* end() { return data() + n_; }
    const T* begin() const { return data(); }
    const T* end() const { return data() + n_; }
    T& back() { return data()[n_ - 1]; }
    const T& back() const { return data()[n_ - 1]; }
    void clear() {
        n_ = 0;
        heap_.clear();
    }
    void push_back(const T& v) {
        if (heap_.empty() && n_ < N) [[likely]] {
            ::new (static_cast<void*>(raw_ + n_ * sizeof(T))) T(v);
            ++n_;
            return;
        }
        push_back_heap(v);
    }
    void truncate(std::size_t n) {
        if (n >= n_) return;
        if (!heap_.empty()) {
            if (n <= N) {
                std::memcpy(raw_, heap_.data(), n * sizeof(T));
                heap_.clear();
            } else {
                heap_.resize(n);
            }
        }
        n_ = n;
    }

private:
    [[gnu::noinline]] void push_back_heap(const T& v) {
        if (heap_.empty()) heap_.assign(inline_data(), inline_data() + n_);
        if (heap_.size() > n_) heap_.resize(n_);
        heap_.push_back(v);
        ++n_;
    }
    // Invariant: heap_ is empty while the elements fit inline, else it holds all n_ of them.
    T* inline_data() { return std::launder(reinterpret_cast<T*>(raw_)); }
    const T* inline_data() const { return std::launder(reinterpret_cast<const T*>(raw_)); }
    // The whole inline buffer: a copy of fixed size compiles to a few vector moves, where
    // n_ * sizeof(T) bytes would be a call to memmove (it showed in CSG profiles). Bytes past
    // n_ are indeterminate and stay unused.
    void copy_inline(const SmallVec& o) { std::memcpy(raw_, o.raw_, sizeof raw_); }
    void copy_from(const SmallVec& o) {
        n_ = o.n_;
        if (o.heap_.empty()) {
            heap_.clear();
            copy_inline(o);
        } else {
            heap_ = o.heap_;
        }
    }
    void move_from(SmallVec& o) {
        n_ = o.n_;
        if (o.heap_.empty()) {
            heap_.clear();
            copy_inline(o);
        } else {
            heap_ = std::move(o.heap_);
            o.heap_.clear();
        }
        o.n_ = 0;
    }

    alignas(T) unsigned char raw_[N * sizeof(T)];
    std::vector<T> heap_;
    std::size_t n_ = 0;
};

}  // namespace pov::trace
