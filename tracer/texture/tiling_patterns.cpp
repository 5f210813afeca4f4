// The tiling pattern: POV-Ray 3.7's 27 plane tilings of x-z (pattern.cpp, tiling_pattern and
// its helpers by J. Grimbert; Penrose tilings by C. Lipka). Each tiling folds the point into a
// small fundamental region by translations, mirrors and rotations, then measures how far it
// lies inside its tile: a tiling of one tile kind runs from 0 (tile centre) to 1 (edge); with
// k kinds, kind i takes [i/k, (i+1)/k]. The exact folds, offsets and the small constants that
// keep kinds apart are POV-Ray's (docs/textures.md, "tiling").
#include <algorithm>
#include <array>
#include <cmath>

#include "tracer/texture/pattern_funcs.hpp"
#include "tracer/texture/constants.hpp"

namespace pov::tex {

namespace {

// The constants POV-Ray writes out in decimal (kept in the same precision).
constexpr double kR3 = 1.7320508075688772935274463415059;    // sqrt 3
constexpr double kR3h = 0.86602540378443864676372317075294;  // sqrt 3 / 2
constexpr double kR2 = 1.4142135623730950488016887242097;    // sqrt 2
constexpr double kR2h = 0.70710678118654752440084436210485;  // sqrt 2 / 2

constexpr double kSin18 = 0.30901699437494742410229341718282;
constexpr double kSin36 = 0.58778525229247312916870595463907;
constexpr double kSin54 = 0.80901699437494742410229341718282;
constexpr double kSin72 = 0.95105651629515357211643933337938;
constexpr double kSin108 = kSin72, kSin144 = kSin36, kSin162 = kSin18;
constexpr double kCos18 = kSin72, kCos36 = kSin54, kCos54 = kSin36, kCos72 = kSin18;
constexpr double kCos108 = -kCos72, kCos144 = -kCos36, kCos162 = -kCos18;
constexpr double kTan18 = 0.32491969623290632615587141221513;
constexpr double kTan36 = 0.72654252800536088589546675748062;
constexpr double kTan54 = 1.3763819204711735382072095819109;
constexpr double kTan72 = 3.0776835371752534025702905760369;
constexpr double kTan126 = -kTan54, kTan144 = -kTan36, kTan162 = -kTan18;
constexpr double kPhi = 1.6180339887498948482045868343656;
constexpr double kInvPhi = 0.61803398874989484820458683436564;
constexpr double kPhi2 = 2.6180339887498948482045868343656;      // phi squared
constexpr double kInvPhi2 = 0.38196601125010515179541316563436;  // 1 / phi squared
constexpr double kTileEps = 1e-6;

double tile_wrap(double v, double period) { return v - period * std::floor(v / period); }
double max3(double a, double b, double c) { return std::max(std::max(a, b), c); }
// 2 |v - 1/2|: 0 on a unit tile's middle line, 1 on its edges.
double centre_dist(double v) { return 2.0 * std::abs(v - 0.5); }
// 2 (max(|v|, 1/2) - 1/2): the long side of a 2x1 tile centred on 0.
double long_dist(double v) { return 2.0 * (std::max(std::abs(v), 0.5) - 0.5); }

// A point of a strip of unit equilateral triangles (x in [0,1), z in [0, sqrt 3)) folded onto
// one half triangle; `kind` flips between up and down triangles. Returns the inside distance.
// POV-Ray's plain triangle tiling does not flip the kind on the x = 0 line; the others do.
double triangle_cell(double x, double z, int& kind, bool flip_on_axis) {
    if (z > kR3h) {
        z = kR3 - z;
        kind = 1 - kind;
    }
    if (x > 0.5) x = 1.0 - x;
    if (x != 0.0) {
        if (z / x > kR3) {
            z = kR3h - z;
            x = 0.5 - x;
            kind = 1 - kind;
        }
    } else {
        z = kR3h - z;
        x = 0.5;
        if (flip_on_axis) kind = 1 - kind;
    }
    return std::max(1.0 - (z * 2 * kR3), 1.0 - ((kR3 * x - z) * kR3));
}

// The last folds of the lozenge (60-degree rhombus) tiling, shared with the rhombus tiling.
double lozenge_cell(double x, double z) {
    if ((2.0 * z) > kR3h) {
        z = kR3h - z;
        x = 1.5 - x;
    }
    if (x > 0.75) x -= 1.0;
    if (x != 0.0 && z / x > kR3) {
        z = kR3h - z;
        x = 0.5 - x;
    }
    return std::max(1.0 - (z * 4.0 * kR3 / 3.0), 1.0 - (std::abs(kR3 * x - z) * kR3 * 2.0 / 3.0));
}

// For the tilings of rectangles and squares read from a grid of unit cells: per cell, the
// offset back to its tile's reference corner and the tile kind.
struct CellShift {
    double dx, dz, kind;
};

double tile_square(double x, double z) {
    return std::max(centre_dist(tile_wrap(std::abs(x), 1.0)), centre_dist(tile_wrap(std::abs(z), 1.0)));
}

double tile_hexagon(double x, double z) {
    x = tile_wrap(x + 0.5, 3.0);
    z = tile_wrap(z, kR3);
    if (z > kR3h) z = kR3 - z;
    if (x > 1.5) {
        x -= 1.5;
        z = kR3h - z;
    }
    if ((kR3 * x + z) < kR3h) {
        x = 0.5 - x;
        z = kR3h - z;
    }
    if (x > 1.0) x = 2.0 - x;
    const double a = std::max(1.0 - (z / kR3h), 1.0 - (((kR3 * x + z - kR3h)) / kR3));
    return std::clamp(a, 0.0, 1.0);
}

double tile_triangle(double x, double z) {
    int kind = 0;
    const double d = triangle_cell(x - std::floor(x), tile_wrap(z, kR3), kind, false);
    return kind / 2.0 + 0.5 * d;
}

double tile_lozenge(double x, double z) {
    x -= std::floor(x);
    z = tile_wrap(z, kR3);
    if (z > kR3h) {
        z -= kR3h;
        x += 0.5;
    }
    return lozenge_cell(x, z);
}

double tile_rhombus(double x, double z) {
    int kind = 0;
    x = tile_wrap(x + 0.5, 3.0);
    z = tile_wrap(z, kR3);
    if (z > kR3h) {
        z = kR3 - z;
        kind = 2 - kind;
    }
    if (x > 1.5) {
        x -= 1.5;
        z = kR3h - z;
        kind = 2 - kind;
    }
    if (x < 0.5) {
        x = 1.0 - x;
        kind = 2 - kind;
    }
    x -= 0.5;
    if (x == 0.0 || z / x > kR3) {  // the upright rhombus: turned onto the right-hand one
        const double nx = (x / 2.0) + (z * kR3h);
        const double nz = (z / 2.0) - (x * kR3h);
        x = nx;
        z = nz;
        kind = 1;
    }
    const double a = lozenge_cell(x, z) / 3.0 + kind / 3.0;
    return std::clamp(a, 0.0, 1.0);
}

// A 4x4 grid of 2x1 rectangles (tiling 6) or of pairs of them (tiling 18).
double rect_grid(double x, double z, const std::array<CellShift, 16>& cells, bool pair) {
    x = tile_wrap(x, 4.0);
    z = tile_wrap(z, 4.0);
    const int idx = int(x) + int(z) * 4;
    double kind = 1.0;
    if (idx >= 0 && idx < 16) {
        x -= cells[idx].dx;
        z -= cells[idx].dz;
        kind = cells[idx].kind;
    }
    if (kind == 1.0) {
        x = centre_dist(x);
        z = long_dist(z);
    } else {
        x = long_dist(x);
        z = centre_dist(z);
    }
    return pair ? std::abs((std::max(x, z) + kind) / 2.0) : std::abs(std::max(x, z) / 2.0 + kind / 2);
}

double tile_rectangle(double x, double z) {
    static constexpr std::array<CellShift, 16> cells = {{
        {0, 1, 1}, {2, 0, 0}, {2, 0, 0}, {3, 0, 1}, {0, 1, 1}, {1, 2, 1}, {3, 1, 0}, {3, 1, 0},
        {0, 2, 0}, {1, 2, 1}, {2, 3, 1}, {4, 2, 0}, {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 4, 1},
    }};
    return rect_grid(x, z, cells, false);
}

double tile_rectangle_pair(double x, double z) {
    static constexpr std::array<CellShift, 16> cells = {{
        {0, 1, 1}, {1, 1, 1}, {3, 0, 0}, {3, 0, 0}, {0, 1, 1}, {1, 1, 1}, {3, 1, 0}, {3, 1, 0},
        {1, 2, 0}, {1, 2, 0}, {2, 3, 1}, {3, 3, 1}, {1, 3, 0}, {1, 3, 0}, {2, 3, 1}, {3, 3, 1},
    }};
    return rect_grid(x, z, cells, true);
}

double tile_octa_square(double x, double z) {
    constexpr double period = kR2 + 1.0;
    z = std::abs(tile_wrap(z, period) - (kR2h + 0.5));
    x = std::abs(tile_wrap(x, period) - (kR2h + 0.5));
    if (z > x) std::swap(x, z);
    if ((x + z) < kR2h) return (x + z) / kR2;  // the square
    const double d1 = 1.0 - z;
    const double d2 = (kR2 + kR2h - (x + z)) / kR2;
    return std::max(0.500000000001, std::max(d1, d2));
}

double tile_square_triangle(double x, double z) {
    int kind = 0;
    x -= std::floor(x);
    z = tile_wrap(z, 2.0 + kR3);
    if (z > kR3h + 1.0) {
        z -= kR3h + 1.0;
        x += (x > 0.5) ? -0.5 : 0.5;
    }
    if (x > 0.5) x = 1.0 - x;
    z -= 1.0;
    if (z > 0.0) {  // a triangle
        if (x != 0.0) {
            if (z / x > kR3) {
                z = kR3h - z;
                x = 0.5 - x;
                kind = 1 - kind;
            }
        } else {
            z = kR3h - z;
            x = 0.5;
            kind = 1 - kind;
        }
        const double d = std::max(1.0 - (2 * z * kR3), 1.0 - ((kR3 * x - z) * kR3));
        return (kind + d) / 3.0;
    }
    if (z < -0.5) z = -1.0 - z;  // the square
    if (x > 0.5) x = 1.0 - x;
    const double d1 = std::min(2 + 2 * kR3 * std::abs(x), 3.0);
    const double d2 = std::min(2 + 2 * kR3 * std::abs(z), 3.0);
    return (5.0000001 - std::min(d1, d2)) / 3.0;
}

double tile_hexa_triangle(double x, double z) {
    int kind = 0;
    x = tile_wrap(x + 0.5, 2.0);
    z = tile_wrap(z, 2.0 * kR3);
    if (z > kR3) {
        z -= kR3;
        x += (x < 1.0) ? 1.0 : -1.0;
    }
    if (z > kR3h) {
        z = kR3 - z;
        kind = 1 - kind;
    }
    if (x > 1.0) x = 2.0 - x;
    if ((kR3 * x + z) < kR3h) {  // a triangle
        const double d1 = 1.0 - (z * 2 * kR3);
        const double d2 = 1.0 + ((kR3 * x + z) - kR3h) * kR3;
        return (kind + std::max(d1, d2)) / 3.0;
    }
    const double d1 = 2 + 2 * (z * kR3);  // the hexagon
    const double d2 = 2 + 2 * ((kR3 * x + z - kR3h)) * kR3h;
    return std::max(5.0 - std::min(d1, d2), 2.0000001) / 3.0;
}

double tile_square_offset(double x, double z) {
    z = tile_wrap(z, 2.0);
    if (z > 1.0) {
        x += 0.5;
        z -= 1.0;
    }
    x -= std::floor(x);
    return std::max(centre_dist(x), centre_dist(z));
}

// A 3x3 block: a unit square with four 2x1 rectangles around it (tilings 11 and 12).
double square_rect_block(double x, double z) {
    static constexpr std::array<CellShift, 9> cells = {{
        {0, 1, 2}, {2, 0, 1}, {2, 0, 1}, {0, 1, 2}, {1, 1, 0}, {2, 2, 2}, {1, 2, 1}, {1, 2, 1}, {2, 2, 2},
    }};
    const int idx = int(x) + int(z) * 3;
    double kind = 2.0;
    if (idx >= 0 && idx < 9) {
        x -= cells[idx].dx;
        z -= cells[idx].dz;
        kind = cells[idx].kind;
    }
    if (kind == 1.0) {
        x = long_dist(x);
        z = centre_dist(z);
    } else if (kind == 2.0) {
        x = centre_dist(x);
        z = long_dist(z);
    } else {
        x = centre_dist(x);
        z = centre_dist(z);
    }
    return (std::max(x, z) + kind) / 3.0;
}

double tile_square_rectangle(double x, double z) { return square_rect_block(tile_wrap(x, 3.0), tile_wrap(z, 3.0)); }

double tile_rectangle_square(double x, double z) {
    return square_rect_block(std::abs(tile_wrap(x, 6.0) - 3.0), std::abs(tile_wrap(z, 6.0) - 3.0));
}

// Tilings 13 and 14: a square with four surrounding pieces, on a grid turned by sqrt 2. With
// `five`, the pieces on each side of the square's axes get their own kinds.
double square_internal(double x, double z, bool five) {
    x = tile_wrap(x * kR2, 4.0) - 2.0;
    const int mx = x < 0 ? 1 : 0;
    x = std::abs(x);
    z = tile_wrap(z * kR2, 4.0) - 2.0;
    const int mz = z < 0 ? 2 : 3;
    z = std::abs(z);
    const double kx = five ? mx : 2.0, kz = five ? mz : 1.0;  // the kinds of the two piece groups
    const double div = five ? 5.0 : 3.0;
    // One piece's inside distance: from its outer edge (along `a`) or its diagonal.
    auto piece = [&](double a, double diag, double k) { return (std::max(std::abs(1.5 - a) * 2.0, diag) + k) / div; };
    switch (int(x) + int(z) * 2) {
        case 0: {
            const double a = std::max(x - 0.5, 0.0) * 2.0, b = std::max(z - 0.5, 0.0) * 2.0;
            return five ? (4.000001 + std::max(a, b)) / 5.0 : std::max(a, b) / 3.0;
        }
        case 1: {
            if (!five) {
                double a = (2.0 + std::abs(1.5 - x) * 2.0) / 3.0;
                if (z > 0.5) a = std::max(a, (3.0 - kR2 * std::abs(x - z)) / 3.0);
                return a;
            }
            double a = std::abs(1.5 - x) * 2.0;
            if (z > 0.5) a = std::max(a, 1.0 - kR2 * std::abs(x - z));
            return (a + kx) / 5.0;
        }
        case 2: {
            if (!five) {
                double a = (1.0 + std::abs(1.5 - z) * 2.0) / 3.0;
                if (x > 0.5) a = std::max(a, (2.0 - kR2 * std::abs(x - z)) / 3.0);
                return a;
            }
            double a = std::abs(1.5 - z) * 2.0;
            if (x > 0.5) a = std::max(a, 1.0 - kR2 * std::abs(x - z));
            return (a + kz) / 5.0;
        }
        case 3:
            if (!five) {
                if (x > z) return std::max((2.0 + std::abs(1.5 - x) * 2.0) / 3.0, (3.0 - kR2 * std::abs(z - x)) / 3.0);
                return std::max((1.0 + std::abs(1.5 - z) * 2.0) / 3.0, (2.0 - kR2 * std::abs(x - z)) / 3.0);
            }
            if (x > z) return piece(x, 1.0 - kR2 * std::abs(z - x), kx);
            return piece(z, 1.0 - kR2 * std::abs(x - z), kz);
        default: return 0.0;
    }
}

double tile_square_double(double x, double z) {
    constexpr double big = 0.50000001;  // the 2x2 squares' kind
    static constexpr std::array<CellShift, 25> cells = {{
        {0, 0, 0}, {2, 0, big}, {2, 0, big}, {4, 1, big}, {4, 1, big},
        {1, 2, big}, {1, 2, big}, {2, 1, 0}, {4, 1, big}, {4, 1, big},
        {1, 2, big}, {1, 2, big}, {3, 3, big}, {3, 3, big}, {4, 2, 0},
        {0, 4, big}, {1, 3, 0}, {3, 3, big}, {3, 3, big}, {5, 4, big},
        {0, 4, big}, {2, 5, big}, {2, 5, big}, {3, 4, 0}, {5, 4, big},
    }};
    x = tile_wrap(x, 5.0);
    z = tile_wrap(z, 5.0);
    const int idx = int(x) + int(z) * 5;
    double kind = big;
    if (idx >= 0 && idx < 25) {
        x -= cells[idx].dx;
        z -= cells[idx].dz;
        kind = cells[idx].kind;
    }
    if (kind != 0.0) {
        x = long_dist(x);
        z = long_dist(z);
    } else {
        x = centre_dist(x);
        z = centre_dist(z);
    }
    return std::abs(std::max(x, z) / 2.0 + kind);
}

// Tilings 16 and 17: hexagons, squares and triangles. With `six`, each square and triangle
// orientation is its own kind (1 hexagon, 3 squares, 2 triangles).
double hexa_square_triangle(double x, double z, bool six) {
    int mir_x = 0, mir_z = 0, rot = 0;
    x = tile_wrap(x + 0.5, 3.0 + kR3);
    z -= 2.0 * (1.0 + kR3) * std::floor(z / ((kR3 + 1.0) * 2.0));
    if (x > (kR3h + 1.5)) {
        x -= (kR3h + 1.5);
        z += (z < kR3 + 1.0) ? (kR3h + 0.5) : (-1 * (kR3h + 0.5));
    }
    if (z > (kR3 + 1.0)) z -= kR3 + 1.0;
    if (z > (0.5 + kR3h)) {
        z = kR3 + 1.0 - z;
        mir_z = 1 - mir_z;
    }
    if (x > (1.0 + kR3h)) {
        x = kR3 + 2.0 - x;
        mir_x = 1 - mir_x;
    }
    if (((kR3 * x + z) < (kR3h + 2.0)) && (x < 0.5 + kR3h)) {
        // a triangle or square of the lower left: turned by 60 degrees about the block's middle
        z -= 0.5 + kR3h;
        x -= 1.0 + kR3h;
        const double nx = (x / 2.0) - (z * kR3h);
        const double nz = (z / 2.0) + (x * kR3h);
        z = nz + 0.5 + kR3h;
        x = nx + 1.0 + kR3h;
        rot = 1 - rot;
        if (z < 0) z *= -1;
        if (x > (1.0 + kR3h)) {
            x = kR3 + 2.0 - x;
            mir_x = 1 - mir_x;
            mir_z = 1 - mir_z;
        }
    }
    if (!((kR3 * x + z) < (kR3h + 2.0)) && !(z < 0.5)) {  // the hexagon
        z = std::abs(z - 0.5);
        x = std::abs(x - kR3h);
        const double d1 = 2 * z * kR3;
        const double d2 = ((kR3 * x + z)) * kR3 - 1.5;
        if (six) return std::max(6.0 - std::min(d1, d2), 5.000001) / 6.0;
        return std::max(3.0 - std::min(d1, d2), 2.0000001) / 3.0;
    }
    if (!(z < 0.5)) return 0.0;
    if (x > kR3h + 0.5) {  // a square
        x -= kR3h + 0.5;
        z -= 0.5;
        const double d1 = std::max(1.0 + z * 2 * kR3, 0.0);
        const double d2 = std::max(1.0 - x * 2 * kR3, 0.0);
        if (six) return (std::max(d1, d2) + rot * (1.000001 + ((mir_x + mir_z) % 2))) / 6.0;
        return std::max(d1, d2) / 3.0;
    }
    x = std::abs(x - (kR3h + 0.5));  // a triangle
    const double d2 = ((kR3 * z + x)) * kR3 + 0.5;
    const double d1 = 2.0 - (x * 2.0 * kR3);
    if (six) return (((rot + mir_x) % 2 ? 2.0 : 3.0) + std::max(d1, d2)) / 6.0;
    return std::max(d1, d2) / 3.0;
}

// Tilings 19 and 20: hexagons in rows of triangles, each row shifted half a unit to the right
// (19) or to the left (20).
double hexa_tri_shifted(double x, double z, bool right) {
    int row = int(z / kR3h);
    row /= 3;
    if (z < 0) row -= 1;
    x += right ? row / 2.0 : -(row / 2.0);
    z = tile_wrap(z, 3 * kR3h);
    x = tile_wrap(x + 7.0, 7.0);
    if (right) {
        if ((x > 4.5) && (z > kR3)) { x -= 4.5; z -= kR3h; }
        if ((x > 5.0) && (z < kR3h)) { x -= 5; z += kR3; }
        if ((x > 2.5) && (z < kR3)) { x -= 2.5; z += kR3h; }
    } else {
        if ((x > 2.0) && (z < kR3h)) { x -= 2.0; z += kR3; }
        if ((x > 4.5) && (z < kR3)) { x -= 4.5; z += kR3h; }
        if ((x > 2.5) && (z > kR3)) { x -= 2.5; z -= kR3h; }
    }
    int kind = 0;
    int band = int(z / kR3h);
    if (band == 2) {
        band = 1;
        z = 2 * kR3 - z;
        kind = 1 - kind;
    }
    if (!band || (x > 2.0) || ((z + kR3 * x < kR3) || (kR3 * x - z > kR3))) {
        const double d = triangle_cell(x - 1.0 * std::floor(x / 1.0), tile_wrap(z, kR3), kind, true);
        return (kind + d) / 3.0;
    }
    z -= kR3h;  // the hexagon
    if (x > 1.0) x = 2.0 - x;
    const double d1 = 2 + 2 * (z * kR3);
    const double d2 = 2 + 2 * ((kR3 * x + z - kR3h)) * kR3h;
    return std::max(5.0 - std::min(d1, d2), 2.000001) / 3.0;
}

double tile_square_tri(double x, double z) {
    int mirrored = 0, beta = 0, kind = 0;
    x = tile_wrap(x, 1.0 + kR3);
    z = tile_wrap(z, 1.0 + kR3);
    if (z > 0.5 + kR3h) {
        z = 1.0 + kR3 - z;
        mirrored = 1 - mirrored;
    }
    if (x > 0.5 + kR3h) {
        x = 1.0 + kR3 - x;
        mirrored = 1 - mirrored;
        beta = 1;
    }
    const int xflop = (2.0 * x + (kR3 - 1.0) * 2.0 * z / (kR3 + 1.0) > (kR3)) ? 1 : 0;
    const int zflop = (2.0 * z * kR3 + (kR3 - 3.0) * 2.0 * x / (kR3 + 1.0) > (kR3)) ? 1 : 0;
    switch (xflop + 2 * zflop) {
        case 0: kind = 2 * beta; break;
        case 1: {
            kind = beta ? 1 + 2 * mirrored : 3 - 2 * mirrored;
            const double t = x;
            x = z;
            z = kR3h + 0.5 - t;
            break;
        }
        case 2: {
            kind = beta ? 3 - 2 * mirrored : 1 + 2 * mirrored;
            const double t = z;
            z = x;
            x = kR3h + 0.5 - t;
            break;
        }
        default:
            kind = beta ? 0 : 2;
            x = kR3h + 0.5 - x;
            z = kR3h + 0.5 - z;
            break;
    }
    if (x == 0.0) z = 0.0;
    double s = (z * 2 * kR3) - kR3 + x * 2;
    if (s < 0) {  // a triangle
        const double d1 = -1.5 / kR3 * s;
        const double d2 = 2.0 * x * kR3;
        return (kind + 1.0 - std::min(d1, d2)) / 6.0;
    }
    s = std::min(s * (1.5 / kR3), 1.0);  // a square
    if (mirrored) return std::min(std::max((-s + 6.0) / 6.0, 5.000001 / 6.0), 1.0);
    return std::max(std::min((-s + 5.0) / 6.0, 5.0 / 6.0), 4.000001 / 6.0);
}

double tile_dodeca_tri(double x, double z) {
    int toggle = 0;
    x = tile_wrap(x, 2.0 + kR3);
    z = tile_wrap(z, 3.0 + 2.0 * kR3);
    if (z > kR3 + 1.5) {
        z -= kR3 + 1.5;
        x += (x < (1.0 + kR3h) ? 1.0 : -1.0) * (1.0 + kR3h);
    }
    if (x > 1.0 + kR3h) x = 2.0 + kR3 - x;
    if (z > 1.0 + kR3h) {
        z = 2.0 + kR3 - z;
        toggle = 1 - toggle;
    }
    double d2 = x - kR3h - 0.5 + z * kR3;
    if (d2 < 0.0) {
        const double tx = x, tz = z;
        x = (1.0 + kR3) / 4.0 + 0.5 * tx - kR3h * tz;
        z = (3.0 + kR3) / 4.0 - kR3h * tx - 0.5 * tz;
        d2 *= -1.0;
    }
    const double d1 = z * 3.0;
    const double d3 = (z - kR3h - 0.5 + x * kR3) * kR3;
    d2 *= kR3;
    const double d4 = x * 3.0;
    if (d3 < 0.0) return (std::max(d3, -1.0) + (1 + toggle)) / 3.0;  // a triangle
    const double m = std::min({d1, d2, d3, d4, 1.0});                // the dodecagon
    return (3.0000001 - m) / 3.0;
}

// Tilings 23 and 24: dodecagons, hexagons and squares; with `five`, the two square
// orientations are kinds of their own.
double dodeca_hex(double x, double z, bool five) {
    int mir_x = 0, mir_z = 0;
    x = tile_wrap(x, 3.0 + kR3);
    z = tile_wrap(z, 3.0 + 3.0 * kR3);
    if (z > 1.5 * kR3 + 1.5) {
        z -= 1.5 * kR3 + 1.5;
        x += (x < (1.5 + kR3h) ? 1.0 : -1.0) * (1.5 + kR3h);
    }
    if (x > 1.5 + kR3h) {
        x = 3.0 + kR3 - x;
        mir_x = 1 - mir_x;
    }
    if (z > 1.0 + kR3) {
        z = 2.0 + 2.0 * kR3 - z;
        mir_z = 1 - mir_z;
    }
    if (x - kR3h - 1.5 + z * kR3 < 0.0) {
        const double tx = x, tz = z;
        x = (3.0 + kR3) / 4.0 + 0.5 * tx - kR3h * tz;
        z = (3.0 + 3.0 * kR3) / 4.0 - kR3h * tx - 0.5 * tz;
    }
    double d2 = x - kR3h - 2.5 + z * kR3;
    double d1 = (z * 2.0) - kR3;
    double d3 = z - 1.5 * kR3 - 0.5 + x * kR3;
    double d4 = (x - 0.5) * 2.0;
    const double div = five ? 5.0 : 3.0;
    if (d2 >= 0.0 && d1 >= 0.0 && d3 >= 0.0 && d4 >= 0.0) {  // the dodecagon
        const double m = std::min({d1, d2, d3, d4, 1.0});
        return ((five ? 5.000001 : 3.000001) - m) / div;
    }
    double d5 = 2 * z - 2 * kR3 - 1.0;
    if (d5 >= 0) return (2.0 - std::min(d5, -d4)) / div;  // the upright square
    double d6 = kR3 * x - z - kR3h + 0.5;
    double d7 = d6 - 2.0;
    switch ((d6 >= 0 ? 0 : 1) + (d7 >= 0.0 ? 2 : 0)) {
        case 1:  // the left hexagon
            return (1.0 - std::min({-d6, -d3, -d5, 1.0})) / div;
        case 2:  // the bottom hexagon
            return (1.0 - std::min({d7, -d1, 1.0})) / div;
        default: {  // the slanted square
            const double m = std::min({d6, -d2, -d7});
            return (five ? (mir_z + mir_x) % 2 + 3.0 - m : 2.0 - m) / div;
        }
    }
}

// ---- Penrose tilings (25-27) -------------------------------------------------------------
// The point is brought to the first of the tiling's ten mirror-symmetric sectors, scaled down
// to a tile a fixed number of deflations from the centre, then deflated step by step into
// kites and darts (or rhombs, or P1's pentagons, stars, boats and diamonds).

double penrose_halfdart(double x, double z, int depth, bool rhombs);

double penrose_halfkite(double x, double z, int depth, bool rhombs) {
    z = std::abs(z);
    if (depth > 0) {
        if (z < (x - kInvPhi) * kTan144) return penrose_halfdart(x * kPhi, z * kPhi, depth - 1, rhombs);
        x -= kCos36;
        z -= kSin36;
        const double rx = x * kCos108 - z * kSin108;
        const double rz = z * kCos108 + x * kSin108;
        return penrose_halfkite(rx * kPhi, rz * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        if (z < (x - kInvPhi) * kTan72) {
            const double d1 = std::abs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
            const double d2 = std::abs(kSin108 * (x - 1) - kCos108 * z) * 5.55;
            return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTileEps);
        }
        const double d1 = std::abs(z) * 5.55;
        const double d2 = std::abs(kSin72 * (x - kInvPhi) - kCos72 * z) * 5.55;
        return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTileEps);
    }
    const double d1 = std::abs(kSin36 * x - kCos36 * z) * 4.46;
    const double d2 = std::abs(kSin108 * (x - 1) - kCos108 * z) * 4.46;
    return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTileEps);
}

double penrose_halfdart(double x, double z, int depth, bool rhombs) {
    z = std::abs(z);
    if (depth > 0) {
        if (z < (x - kInvPhi) * (-kTan72)) {  // tan 108
            const double rx = x * kCos36 + z * kSin36;
            const double rz = z * kCos36 - x * kSin36;
            return penrose_halfkite(rx * kPhi, rz * kPhi, depth - 1, rhombs);
        }
        x -= 1;
        const double rx = x * kCos144 + z * kSin144;
        const double rz = z * kCos144 - x * kSin144;
        return penrose_halfdart(rx * kPhi, rz * kPhi, depth - 1, rhombs);
    }
    if (rhombs) {
        const double d1 = std::abs(kSin36 * x - kCos36 * z) * 5.55;
        const double d2 = std::abs(kSin144 * (x - 1) - kCos144 * z) * 5.55;
        return std::min(max3(0.5 - d1 / 2, 0.5 - d2 / 2, 0.0), 0.5 - kTileEps);
    }
    const double d1 = std::abs(z) * 4.46;
    const double d2 = std::abs(kSin144 * (x - 1) - kCos144 * z) * 4.46;
    return max3(1.0 - d1 / 2, 1.0 - d2 / 2, 0.5 + kTileEps);
}

// Folds (x, z) into the sector 0..36 degrees of a five-fold mirror symmetry; r = |(x, z)|.
void pentagon_fold(double& x, double& z, double r) {
    z = std::abs(z);
    if (x < r * kCos36) {
        const bool far = x < r * kCos108;
        const double s = far ? kSin144 : kSin72, c = far ? kCos144 : kCos72;
        const double rx = x * c + z * s;
        const double rz = z * c - x * s;
        x = rx;
        z = std::abs(rz);
    }
}
void pentagon_fold(double& x, double& z) { pentagon_fold(x, z, std::sqrt(x * x + z * z)); }

double penrose(double x, double z, bool rhombs) {
    const double r = std::sqrt(x * x + z * z);
    if (r <= kEps) return 1.0;
    pentagon_fold(x, z, r);
    if (rhombs) {
        x *= kInvPhi;
        z *= kInvPhi;
    }
    const double dist = std::abs(kSin108 * x - kCos108 * z) / kCos18;
    int depth = std::max(0, int(std::ceil(std::log(dist) / std::log(kPhi2))));
    x *= std::pow(kInvPhi2, depth);
    z *= std::pow(kInvPhi2, depth);
    if (depth % 2) {
        const double rx = x * kCos36 + z * kSin36;
        const double rz = z * kCos36 - x * kSin36;
        x = rx;
        z = std::abs(rz);
    }
    return penrose_halfkite(x, z, depth * 2, rhombs);
}

// P1: pentagons of three orientations, stars, boats and diamonds, kinds 0..5 of six.
double p1_pentagon1(double x, double z, int depth);
double p1_pentagon2(double x, double z, int depth, bool in_quad);
double p1_pentagon3(double x, double z, int depth, bool in_wedge);
double p1_star(double x, double z, int depth);
double p1_boat(double x, double z, int depth, bool in_wedge);
double p1_diamond(double x, double z, int depth, bool side_a);

double p1_pentagon_dist(double x) { return std::abs(x - 0.5 / kTan36) * 5.55 * kInvPhi; }
// The value of kind k (0..5) from an edge distance, kept inside its sixth.
double p1_kind(int k, double d) {
    const double lo = k == 0 ? 0.0 : k / 6.0 + kTileEps;
    return std::min(std::max((k + 1) / 6.0 - d / 6, lo), (k + 1) / 6.0 - kTileEps);
}

double p1_pentagon1(double x, double z, int depth) {
    z = std::abs(z);
    pentagon_fold(x, z);
    if (depth > 0) {
        if (z < (x - 0.5 / kTan36) * kTan54 + 0.5) {
            const double rx = x - 0.5 / kTan36 - kInvPhi * 0.5 * kCos72 / kSin36;
            return p1_pentagon2(rx * kPhi, z * kPhi, depth - 1, false);
        }
        const double rx = x * kCos36 + z * kSin36;
        const double rz = z * kCos36 - x * kSin36;
        return p1_star(rx * kPhi, rz * kPhi, depth - 1);
    }
    return p1_kind(0, p1_pentagon_dist(x));
}

double p1_pentagon2(double x, double z, int depth, bool in_quad) {
    z = std::abs(z);
    if (depth > 0) {
        if (in_quad) {
            if (z < (x - kInvPhi2 * 0.5 / kSin36) * kTan54)
                return p1_pentagon1((x - 0.5 / kSin36) * kPhi, z * kPhi, depth - 1);
            if (z < (x - kInvPhi2 * 0.5 / kSin36) * kTan162) return p1_diamond(-x * kPhi, z * kPhi, depth - 1, true);
            const double rx = x * kCos108 - z * kSin108 + kInvPhi * 0.5 / kSin36;
            const double rz = z * kCos108 + x * kSin108;
            return p1_pentagon2(rx * kPhi, rz * kPhi, depth - 1, true);
        }
        if (z < (x + 0.5 / kSin36) * kTan18) {
            const double rx = x + 0.5 / kSin36 - kInvPhi2 * 0.5 / kSin36;
            return p1_diamond(rx * kPhi, z * kPhi, depth - 1, false);
        }
        const double rx = -(x * kCos36 + z * kSin36) - kCos72 * 0.5 / kSin36;
        const double rz = (z * kCos36 - x * kSin36) - kSin72 * 0.5 / kSin36;
        return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, false);
    }
    pentagon_fold(x, z);
    return p1_kind(1, p1_pentagon_dist(x));
}

double p1_pentagon3(double x, double z, int depth, bool in_wedge) {
    z = std::abs(z);
    if (depth > 0) {
        if (in_wedge && (x > kInvPhi2 * 0.5 * kCos72 / kSin36)) {
            const double rx = -(x - kInvPhi2 * 0.5 * kCos72 / kSin36 - kInvPhi * 0.5 / kTan36);
            return p1_pentagon2(rx * kPhi, z * kPhi, depth - 1, true);
        }
        if (!in_wedge && (x < 0.5 * kCos108 / kSin36)) {
            const double rx = x * kCos144 + z * kSin144 - 0.5 / kSin36;
            const double rz = z * kCos144 - x * kSin144;
            return p1_pentagon2(rx * kPhi, rz * kPhi, depth - 1, false);
        }
        if (!in_wedge && (z > (x - kInvPhi2 * 0.5 / kSin36) * kTan126)) {
            const double rx = -(x * kCos36 - z * kSin36) - kCos72 * 0.5 / kSin36;
            const double rz = (z * kCos36 + x * kSin36) - kSin72 * 0.5 / kSin36;
            return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, false);
        }
        return p1_boat(x * kPhi, z * kPhi, depth - 1, in_wedge);
    }
    pentagon_fold(x, z);
    return p1_kind(2, p1_pentagon_dist(x));
}

double p1_star(double x, double z, int depth) {
    z = std::abs(z);
    if (depth > 0) {
        if (x < kInvPhi * 0.5 / kTan36) return p1_pentagon1(x * kPhi, z * kPhi, depth - 1);
        return p1_pentagon3(-(x - kInvPhi / kTan36) * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = std::abs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInvPhi;
    return p1_kind(3, d);
}

double p1_boat(double x, double z, int depth, bool in_wedge) {
    z = std::abs(z);
    if (depth > 0) {
        if (in_wedge && (x > kPhi * 0.5 * kCos108 / kSin36)) return p1_pentagon1(-x * kPhi, z * kPhi, depth - 1);
        double rx = x, rz = z;
        if (!in_wedge) {
            rx = x * kCos72 - z * kSin72;
            rz = z * kCos72 + x * kSin72;
        }
        rx += 0.5 / kSin36;
        return p1_pentagon3(rx * kPhi, rz * kPhi, depth - 1, true);
    }
    const double d1 = std::abs(x - kInvPhi * 0.5 * kCos72 / kSin36) * 5.55 * kInvPhi;
    x = -x;
    pentagon_fold(x, z);
    const double d2 = std::abs(kSin162 * (x - kPhi * 0.5 / kSin36) - kCos162 * z) * 5.55 * kInvPhi;
    return std::min(max3(5.0 / 6 - d1 / 6, 5.0 / 6 - d2 / 6, 4.0 / 6 + kTileEps), 5.0 / 6 - kTileEps);
}

double p1_diamond(double x, double z, int depth, bool side_a) {
    z = std::abs(z);
    if (depth > 0) {
        if (side_a) return p1_pentagon1(x * kPhi, z * kPhi, depth - 1);
        return p1_pentagon3(x * kPhi, z * kPhi, depth - 1, true);
    }
    const double d = std::abs(kSin18 * (x + kInvPhi * 0.5 / kSin36) - kCos18 * z) * 5.55 * kInvPhi;
    return p1_kind(5, d);
}

double penrose1(double x, double z) {
    const double r = std::sqrt(x * x + z * z);
    if (r <= kEps) return 1.0;
    pentagon_fold(x, z, r);
    const double dist = x * 2 * kTan36;
    const int depth = std::max(0, int(std::ceil(std::log(dist) / std::log(kPhi2 * kPhi2))));
    x *= std::pow(kInvPhi2 * kInvPhi2, depth);
    z *= std::pow(kInvPhi2 * kInvPhi2, depth);
    return p1_pentagon1(x, z, depth * 4);
}

}  // namespace

double raw_tiling(const Vec3& p, const PatternEval& pat) {
    const double x = p.x, z = p.z;
    switch (pat.tiling) {
        case 2: return tile_hexagon(x, z);
        case 3: return tile_triangle(x, z);
        case 4: return tile_lozenge(x, z);
        case 5: return tile_rhombus(x, z);
        case 6: return tile_rectangle(x, z);
        case 7: return tile_octa_square(x, z);
        case 8: return tile_square_triangle(x, z);
        case 9: return tile_hexa_triangle(x, z);
        case 10: return tile_square_offset(x, z);
        case 11: return tile_square_rectangle(x, z);
        case 12: return tile_rectangle_square(x, z);
        case 13: return square_internal(x, z, false);
        case 14: return square_internal(x, z, true);
        case 15: return tile_square_double(x, z);
        case 16: return hexa_square_triangle(x, z, false);
        case 17: return hexa_square_triangle(x, z, true);
        case 18: return tile_rectangle_pair(x, z);
        case 19: return hexa_tri_shifted(x, z, true);
        case 20: return hexa_tri_shifted(x, z, false);
        case 21: return tile_square_tri(x, z);
        case 22: return tile_dodeca_tri(x, z);
        case 23: return dodeca_hex(x, z, false);
        case 24: return dodeca_hex(x, z, true);
        case 25: return penrose1(x, z);
        case 26: return penrose(x, z, false);
        case 27: return penrose(x, z, true);
        default: return tile_square(x, z);
    }
}

}  // namespace pov::tex
