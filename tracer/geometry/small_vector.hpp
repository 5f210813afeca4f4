#pragma once
// A vector with inline storage for the first N elements: span lists along one ray are
// almost always tiny, so the hot path never touches the heap.
#include <cstddef>
#include <vector>

namespace pov::trace {

template <class T, std::size_t N>
class SmallVec {
public:
    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }
    T* data() { return heap_.empty() ? inline_ : heap_.data(); }
    const T* data() const { return heap_.empty() ? inline_ : heap_.data(); }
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
        if (heap_.empty()) {
            if (n_ < N) {
                inline_[n_++] = v;
                return;
            }
            heap_.assign(inline_, inline_ + n_);
        }
        if (heap_.size() > n_) heap_.resize(n_);
        heap_.push_back(v);
        ++n_;
    }
    void truncate(std::size_t n) {
        if (n >= n_) return;
        if (!heap_.empty()) {
            if (n <= N) {
                for (std::size_t i = 0; i < n; ++i) inline_[i] = heap_[i];
                heap_.clear();
            } else {
                heap_.resize(n);
            }
        }
        n_ = n;
    }

private:
    T inline_[N]{};
    std::vector<T> heap_;  // holds all elements once N is exceeded
    std::size_t n_ = 0;
};

}  // namespace pov::trace
