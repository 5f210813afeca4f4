#pragma once
// The media a ray is inside, innermost last, with POV-Ray 3.7's bookkeeping (docs/povray-3.7.md
// §1, §2): a medium is identified by its Interior object, which CSG children
// without their own interior share with their parent. Crossing a surface toggles that
// medium on the list; eta is the ior before the surface over the ior after it.
// Matching POV-Ray here matters: a union of overlapping glass spheres shows its inner
// surfaces (each one reads as leaving the shared medium), unlike a merge.
#include <cstddef>
#include <cstdint>

#include "scene/texture.hpp"

namespace pov::trace {

inline double ior_of(const Interior* in) {
    // ior 0 in the file means "the atmosphere's", and the atmosphere is 1.0.
    return (in == nullptr || in->ior == 0.0) ? 1.0 : in->ior;
}

// The identity of the medium behind a crossing. Solids without an interior of their own
// share one default Interior in the render scene, but in POV-Ray each such object has its
// own: an interior equal to the defaults is therefore identified by its solid instead.
inline uint64_t medium_key(int solid_id, const Interior* in) {
    const Interior d;
    const bool is_default = in == nullptr ||
        (in->ior == d.ior && in->fade_distance == d.fade_distance &&
         in->fade_power == d.fade_power && in->fade_color == d.fade_color &&
         in->caustics == d.caustics && in->dispersion == d.dispersion && in->media.empty());
    if (is_default) return (uint64_t(uint32_t(solid_id)) << 1) | 1u;  // pointers are even
    return uint64_t(reinterpret_cast<uintptr_t>(in));
}

class InteriorStack {
public:
    // No default member initializers: only the first size() entries are ever read, and
    // stacks are copied for every shadow ray through glass and every refracted ray, so
    // construction and copies touch just those (a full 24-entry copy was most of the cost).
    struct Entry {
        uint64_t key;
        const Interior* interior;
        bool hollow;  // the object's `hollow` flag (fog and atmosphere only on all-hollow rays)
    };
    static constexpr std::size_t kCapacity = 24;

    InteriorStack() = default;
    InteriorStack(const InteriorStack& o) : n_(o.n_) {
        for (std::size_t i = 0; i < n_; ++i) e_[i] = o.e_[i];
    }
    InteriorStack& operator=(const InteriorStack& o) {
        n_ = o.n_;
        for (std::size_t i = 0; i < n_; ++i) e_[i] = o.e_[i];
        return *this;
    }

    std::size_t size() const { return n_; }
    bool empty() const { return n_ == 0; }
    const Entry& operator[](std::size_t i) const { return e_[i]; }

    bool contains(uint64_t key) const { return find(key) < n_; }
    // ior of the innermost medium (1 = atmosphere).
    double current_ior() const { return n_ == 0 ? 1.0 : ior_of(e_[n_ - 1].interior); }

    void push(uint64_t key, const Interior* in, bool hollow = false) {
        if (n_ < kCapacity) e_[n_++] = {key, in, hollow};  // deeper nesting than 24 is ignored
    }
    // POV-Ray's IsHollowRay: outside every object, or inside hollow ones only.
    bool all_hollow() const {
        for (std::size_t i = 0; i < n_; ++i)
            if (!e_[i].hollow) return false;
        return true;
    }
    bool remove(uint64_t key) {
        const std::size_t i = find(key);
        if (i >= n_) return false;
        for (std::size_t j = i + 1; j < n_; ++j) e_[j - 1] = e_[j];
        --n_;
        return true;
    }

    // Crosses a surface of the medium `key`; returns eta = n_before / n_after.
    //  - innermost: leaving it, into the next medium out (or the atmosphere);
    //  - elsewhere on the list: leaving an overlap, the medium does not change (eta 1);
    //  - not on the list: entering it from the current medium.
    double cross(uint64_t key, const Interior* in, bool hollow = false) {
        const double n = ior_of(in);
        if (n_ > 0 && e_[n_ - 1].key == key) {
            --n_;
            return n / current_ior();
        }
        if (remove(key)) return 1.0;
        const double before = current_ior();
        push(key, in, hollow);
        return before / n;
    }

    // POV-Ray's ComputeRelativeIOR for Fresnel reflection: ior beyond / ior here, except
    // that leaving a medium with others on the list gives ior(innermost) / ior(medium),
    // which is exactly 1 when it is the innermost (no Fresnel reflection from glass into
    // the water around it). Kept for pixel compatibility.
    double fresnel_ratio(uint64_t key, const Interior* in) const {
        const double n = ior_of(in);
        if (n_ == 0) return n;
        if (contains(key)) return n_ == 1 ? 1.0 / n : current_ior() / n;
        return n / current_ior();
    }

private:
    std::size_t find(uint64_t key) const {
        for (std::size_t i = n_; i-- > 0;)
            if (e_[i].key == key) return i;
        return n_;
    }
    Entry e_[kCapacity];
    std::size_t n_ = 0;
};

}  // namespace pov::trace
