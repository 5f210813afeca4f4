#pragma once
// The media a ray is inside, innermost last. Driven by the geometry's exact crossing facts
// (SurfaceHit::solid_id / entering) instead of POV-Ray's pointer guessing; eta follows
// facts section 2: medium before the surface over medium after it.
#include <cstddef>

#include "scene/texture.hpp"

namespace pov::trace {

inline double ior_of(const Interior* in) {
    // ior 0 in the file means "the atmosphere's", and the atmosphere is 1.0.
    return (in == nullptr || in->ior == 0.0) ? 1.0 : in->ior;
}

class InteriorStack {
public:
    struct Entry {
        int solid_id = -1;
        const Interior* interior = nullptr;
    };
    static constexpr std::size_t kCapacity = 24;

    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }
    const Entry& operator[](std::size_t i) const { return e_[i]; }

    bool contains(int solid_id) const { return find(solid_id) < n_; }
    // ior of the innermost medium (1 = atmosphere).
    double current_ior() const { return n_ == 0 ? 1.0 : ior_of(e_[n_ - 1].interior); }

    void push(int solid_id, const Interior* in) {
        if (n_ < kCapacity) e_[n_++] = {solid_id, in};  // deeper nesting than 24 is ignored
    }
    bool remove(int solid_id) {
        const std::size_t i = find(solid_id);
        if (i >= n_) return false;
        for (std::size_t j = i + 1; j < n_; ++j) e_[j - 1] = e_[j];
        --n_;
        return true;
    }

    // Crosses the surface of `solid_id`: entering pushes it, leaving removes it wherever it
    // is. Returns eta = n_before / n_after. Leaving a solid the stack does not know (a ray
    // that started inside something `containing` missed) is treated as leaving it into the
    // current medium.
    double cross(int solid_id, const Interior* in, bool entering) {
        const double before = current_ior();
        if (entering) {
            push(solid_id, in);
            return before / ior_of(in);
        }
        if (!remove(solid_id)) return ior_of(in) / before;
        return before / current_ior();
    }

private:
    std::size_t find(int solid_id) const {
        for (std::size_t i = n_; i-- > 0;)
            if (e_[i].solid_id == solid_id) return i;
        return n_;
    }
    Entry e_[kCapacity];
    std::size_t n_ = 0;
};

}  // namespace pov::trace
