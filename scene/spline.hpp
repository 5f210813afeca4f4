#pragma once
// POV-Ray 3.7's SDL `spline { ... }`: a list of (t, value) entries kept sorted by t, each value
// up to five components, interpolated by one of four rules. Used as an SDL value (`S(t)`) and
// as a vector function (`function { spline { ... } }`). The rules, including how each behaves
// outside its range and with too few entries, are described in docs/functions.md ("Splines").
#include <array>
#include <vector>

namespace pov {

struct Spline {
    enum class Kind : unsigned char { Linear, Quadratic, Cubic, Natural };  // cubic = Catmull-Rom
    struct Entry {
        double t = 0.0;
        std::array<double, 5> v{0, 0, 0, 0, 0};
    };

    Kind kind = Kind::Linear;
    std::vector<Entry> entries;  // sorted by t, no two with the same t
    int terms = 2;               // components a call returns: 2 to 5 (the widest entry, at least 2)

    // Adds an entry in order. An entry at a t already present replaces that entry's value,
    // except at the current last t, where POV-Ray 3.7 keeps the old value.
    void insert(double t, const std::array<double, 5>& v);
    // Natural splines: computes the second derivatives at the entries. Call after the last
    // insert() or change of kind; eval() of a natural spline works without it, only slower.
    void prepare();
    // The value at t (all five components; the first `terms` are meaningful).
    void eval(double t, double out[5]) const;

private:
    std::vector<std::array<double, 5>> second_;  // natural: second derivative at each entry
    void natural_seconds(std::vector<std::array<double, 5>>& out) const;
};

}  // namespace pov
