#include "tracer/geometry/scene_builder.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "tracer/function/program.hpp"
#include "tracer/geometry/bicubic_patch.hpp"
#include "tracer/geometry/isosurface.hpp"
#include "tracer/geometry/mesh.hpp"
#include "tracer/geometry/parametric.hpp"
#include "tracer/geometry/polynomial.hpp"

namespace pov::trace {

namespace {

struct Inherit {
    std::shared_ptr<const Texture> texture, interior_texture;
    std::shared_ptr<const Interior> interior;
    ObjectFlags flags;
    const Object* photon_target = nullptr;  // the outermost photon target around (docs/photons.md)
};

// Facts §1: a child keeps what it has and takes the parent's texture/interior otherwise;
// flags set on a parent apply to every child.
Inherit resolve(const Object& o, const Inherit& parent) {
    Inherit r;
    r.texture = o.texture ? o.texture : parent.texture;
    r.interior_texture = o.interior_texture ? o.interior_texture : parent.interior_texture;
    r.interior = o.interior ? o.interior : parent.interior;
    r.flags.no_shadow = o.flags.no_shadow || parent.flags.no_shadow;
    r.flags.no_image = o.flags.no_image || parent.flags.no_image;
    r.flags.no_reflection = o.flags.no_reflection || parent.flags.no_reflection;
    r.flags.hollow = o.flags.hollow || parent.flags.hollow;
    r.flags.double_illuminate = o.flags.double_illuminate || parent.flags.double_illuminate;
    r.flags.no_radiosity = o.flags.no_radiosity || parent.flags.no_radiosity;
    r.flags.radiosity_importance =
        o.flags.radiosity_importance >= 0.0f ? o.flags.radiosity_importance : parent.flags.radiosity_importance;
    // Photon flags: POV-Ray promotes a parent's target, pass_through, collect off and any
    // refraction/reflection it wrote to every child.
    r.flags.photons = o.flags.photons;
    const ObjectPhotons& pp = parent.flags.photons;
    if (pp.target) {
        r.flags.photons.target = true;
        r.flags.photons.spacing_mult = pp.spacing_mult;
    }
    if (pp.pass_through) r.flags.photons.pass_through = true;
    if (pp.refraction != PhotonSwitch::Unset) r.flags.photons.refraction = pp.refraction;
    if (pp.reflection != PhotonSwitch::Unset) r.flags.photons.reflection = pp.reflection;
    if (!pp.collect) r.flags.photons.collect = false;
    r.photon_target = parent.photon_target ? parent.photon_target : (o.flags.photons.target ? &o : nullptr);
    r.flags.light_group = o.flags.light_group >= 0 ? o.flags.light_group : parent.flags.light_group;
    r.flags.global_lights = parent.flags.global_lights >= 0 ? parent.flags.global_lights : o.flags.global_lights;
    return r;
}

// The affine map from a canonical frustum (0 <= z <= 1, unit radius scale) to the shape.
Transform canonical_frame(const Vec3& base, const Vec3& cap, double radius) {
    const Vec3 axis = cap - base;
    const double len = glm::length(axis);
    const Vec3 w = axis / len;
    const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
    const Vec3 u = glm::normalize(glm::cross(helper, w));
    const Vec3 v = glm::cross(w, u);
    Transform t;
    t.m = Mat4(Vec4(u * radius, 0.0), Vec4(v * radius, 0.0), Vec4(w * len, 0.0), Vec4(base, 1.0));
    Mat4 inv(1.0);
    // rows of the inverse: u/r, v/r, w/len
    for (int c = 0; c < 3; ++c) {
        inv[c][0] = u[c] / radius;
        inv[c][1] = v[c] / radius;
        inv[c][2] = w[c] / len;
    }
    inv[3] = Vec4(-glm::dot(u, base) / radius, -glm::dot(v, base) / radius, -glm::dot(w, base) / len, 1.0);
    t.inv = inv;
    t.identity = false;
    return t;
}

PolygonShape make_polygon(const Polygon& poly, const SourceLoc& where) {
    const auto& pts = poly.points;
    if (pts.size() < 3) throw SceneError(where, "polygon needs at least 3 points");
    std::vector<std::pair<Vec3, Vec3>> edges;
    Vec3 first_normal(0.0);
    std::size_t i = 0;
    bool first_outline = true;
    while (i < pts.size()) {
        const Vec3 start = pts[i];
        std::size_t j = i;
        bool closed = false;
        while (j + 1 < pts.size()) {
            edges.emplace_back(pts[j], pts[j + 1]);
            ++j;
            if (pts[j] == start) {
                closed = true;
                break;
            }
        }
        if (!closed && pts[j] != start) edges.emplace_back(pts[j], start);  // POV closes it (with a warning)
        if (first_outline) {
            for (const auto& e : edges) first_normal += glm::cross(e.first, e.second);  // Newell
            first_outline = false;
        }
        i = j + 1;
    }
    Vec3 n = first_normal;
    if (glm::dot(n, n) == 0.0)
        for (const auto& e : edges) n += glm::cross(e.first, e.second);
    const double len = glm::length(n);
    if (!(len > 0.0)) throw SceneError(where, "degenerate polygon (all points on a line)");
    PolygonShape s;
    s.n = n / len;
    s.d = glm::dot(s.n, pts[0]);
    const Vec3 an = glm::abs(s.n);
    const int az = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    s.ax = (az + 1) % 3;
    s.ay = (az + 2) % 3;
    for (const auto& e : edges) {
        s.a.emplace_back(e.first[s.ax], e.first[s.ay]);
        s.b.emplace_back(e.second[s.ax], e.second[s.ay]);
    }
    return s;
}

// A box with one zero extent, e.g. a wall written box { <-10,0,-10>, <10,8,-10> }. POV-Ray's
// slab test (source/backend/shape/boxes.cpp, Box::Intersect) gives the flat slab's one
// crossing as both entry and exit, so the ray hits the plane inside the rectangle from either
// side, and Box::Inside is inclusive on it. Here it is the rectangle as a thin surface (a sheet,
// enclosing no volume): the sheet rules of the CSG operators keep and drop its crossings
// exactly where POV-Ray's inside tests keep and drop the flat box's hits (see README, "Where
// povtrace decides differently").
PolygonShape flat_box_face(const Vec3& lo, const Vec3& hi, const SourceLoc& where) {
    const int k = lo.x == hi.x ? 0 : lo.y == hi.y ? 1 : 2;  // the flat axis
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    Polygon rect;
    Vec3 p = lo;
    rect.points.push_back(p);
    p[a] = hi[a];
    rect.points.push_back(p);
    p[b] = hi[b];
    rect.points.push_back(p);
    p[a] = lo[a];
    rect.points.push_back(p);
    rect.points.push_back(lo);
    return make_polygon(rect, where);
}

template <class... F>
struct Overload : F... {
    using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

// What a shape as written becomes for the tracer: a render shape in its own frame (the map
// from the shape's canonical space to its object space, folded into the leaf transform), or
// nothing when it is degenerate without volume or surface. One overload per alternative of
// Geometry (a missing one does not compile); meshes and CSG are built by the Builder.
struct LeafSpec {
    std::optional<Shape> shape;
    Transform frame;
};

LeafSpec to_render(const Sphere& s, const SourceLoc&) { return {SphereShape{s.center, s.radius}, {}}; }

LeafSpec to_render(const Box& b, const SourceLoc& where) {
    const Vec3 lo = glm::min(b.corner1, b.corner2), hi = glm::max(b.corner1, b.corner2);
    const int flat = int(lo.x == hi.x) + int(lo.y == hi.y) + int(lo.z == hi.z);
    if (flat == 0) return {BoxShape{lo, hi}, {}};
    // No ray meets a box flat in two or three axes (a segment or a point).
    if (flat > 1) return {};
    return {flat_box_face(lo, hi, where), {}};
}

LeafSpec to_render(const Plane& p, const SourceLoc& where) {
    if (glm::dot(p.normal, p.normal) == 0.0) throw SceneError(where, "degenerate plane normal");
    // POV-Ray normalises the normal and keeps the distance: plane{<0,2,0>, 1} is y = 1
    // (checked against POV-Ray 3.7).
    return {PlaneShape{glm::normalize(p.normal), p.distance}, {}};
}

LeafSpec to_render(const Cylinder& c, const SourceLoc& where) {
    if (c.base == c.cap) throw SceneError(where, "degenerate cylinder: base point = cap point");
    if (c.radius == 0.0) return {};
    return {ConeShape{1.0, 1.0, c.open}, canonical_frame(c.base, c.cap, std::abs(c.radius))};
}

LeafSpec to_render(const Cone& c, const SourceLoc& where) {
    if (c.base == c.cap) throw SceneError(where, "degenerate cone: base point = cap point");
    const double m = std::max(std::abs(c.base_radius), std::abs(c.cap_radius));
    if (m == 0.0) return {};
    return {ConeShape{std::abs(c.base_radius) / m, std::abs(c.cap_radius) / m, c.open},
            canonical_frame(c.base, c.cap, m)};
}

LeafSpec to_render(const Torus& t, const SourceLoc&) {
    if (!(t.major > 0.0) || !(t.minor > 0.0)) return {};
    return {TorusShape{t.major, t.minor}, {}};
}

LeafSpec to_render(const Disc& d, const SourceLoc& where) {
    const double len = glm::length(d.normal);
    if (!(len > 0.0)) throw SceneError(where, "degenerate disc normal");
    return {DiscShape{d.center, d.normal / len, d.radius * d.radius, d.hole_radius * d.hole_radius}, {}};
}

LeafSpec to_render(const Triangle& t, const SourceLoc&) {
    TriangleShape s;
    for (int i = 0; i < 3; ++i) s.p[i] = t.p[i];
    return {s, {}};
}

LeafSpec to_render(const SmoothTriangle& t, const SourceLoc&) {
    TriangleShape s;
    for (int i = 0; i < 3; ++i) {
        s.p[i] = t.p[i];
        s.n[i] = t.n[i];
    }
    s.smooth = true;
    return {s, {}};
}

LeafSpec to_render(const Polygon& p, const SourceLoc& where) { return {make_polygon(p, where), {}}; }

LeafSpec to_render(const Quadric& q, const SourceLoc&) {
    return {make_quadric(q.squares, q.mixed, q.linear, q.constant), {}};
}

LeafSpec to_render(const Poly& p, const SourceLoc& where) {
    if (p.order > kMaxPolyDegree) throw SceneError(where, "polynomial of an order above " + std::to_string(kMaxPolyDegree));
    PolyShape s;
    s.order = p.order;
    for (const PolyTerm& t : p.terms) s.terms.push_back(PolyTerm3{t.i, t.j, t.k, t.c});
    return {s, {}};
}

LeafSpec to_render(const Superellipsoid& s, const SourceLoc&) { return {make_superellipsoid(s.e, s.n), {}}; }

LeafSpec to_render(const Sor& s, const SourceLoc&) { return {make_sor(s.points, s.open), {}}; }

LeafSpec to_render(const Glyph& g, const SourceLoc&) {
    if (!g.outline || g.outline->segments.empty() || g.depth == 0.0) return {};
    return {GlyphShape{make_glyph(g.outline, g.depth)}, {}};
}

// The scene's noise generator, for the functions compiled while this thread builds a scene.
thread_local int t_noise_generator = 2;

LeafSpec to_render(const Isosurface& s, const SourceLoc& where) {
    if (!s.function) throw SceneError(where, "isosurface without a function");
    IsosurfaceShape r;
    fn::CompileOptions o;
    o.noise_generator = t_noise_generator;
    try {
        r.f = fn::compile(*s.function, o);
    } catch (const std::runtime_error& e) {
        throw SceneError(where, e.what());
    }
    r.threshold = s.threshold;
    r.accuracy = s.accuracy;
    r.max_gradient = s.max_gradient;
    r.sphere = s.sphere_container;
    r.open = s.open;
    r.lo = s.box_lo;
    r.hi = s.box_hi;
    r.c = s.center;
    r.r = s.radius;
    r.stats = std::make_shared<IsosurfaceStats>();
    r.stats->max_gradient = s.max_gradient;
    r.stats->evaluate = s.evaluate;
    r.max_trace = s.max_trace;
    r.all_intersections = s.all_intersections;
    r.lone = true;  // until build_node finds it in a CSG
    return {r, {}};
}

LeafSpec to_render(const Parametric& s, const SourceLoc& where) {
    auto d = std::make_shared<ParametricData>();
    fn::CompileOptions o;
    o.noise_generator = t_noise_generator;
    for (int k = 0; k < 3; ++k) {
        if (!s.f[k]) throw SceneError(where, "parametric without its three functions");
        try {
            d->f[k] = fn::compile(*s.f[k], o);
        } catch (const std::runtime_error& e) {
            throw SceneError(where, e.what());
        }
    }
    d->uv_lo = s.uv_lo;
    d->uv_hi = s.uv_hi;
    d->sphere = s.sphere_container;
    d->lo = s.box_lo;
    d->hi = s.box_hi;
    d->c = s.center;
    d->r = s.radius;
    d->accuracy = s.accuracy;
    d->max_gradient = s.max_gradient;
    d->precompute_depth = s.precompute_depth;
    for (int k = 0; k < 3; ++k) d->precompute[k] = s.precompute[k];
    d->build_precompute();
    return {ParametricShape{d}, {}};
}

LeafSpec to_render(const HeightField& h, const SourceLoc&) {
    if (h.w < 2 || h.h < 2 || !h.heights) return {};
    // grid units -> the unit box: POV-Ray's scale <1/(w-1), 1/65536, 1/(h-1)>
    Transform frame = Transform::scale(Vec3(1.0 / (h.w - 1), 1.0 / 65536.0, 1.0 / (h.h - 1)));
    return {HeightFieldShape{make_height_field(h.w, h.h, *h.heights, h.water_level, h.smooth)}, frame};
}

LeafSpec to_render(const Blob& b, const SourceLoc& where) {
    if (b.components.empty()) throw SceneError(where, "a blob needs at least one component");
    auto els = std::make_shared<std::vector<BlobElement>>();
    AABB box;
    for (const BlobComponent& c : b.components) {
        const double r2 = c.radius * c.radius, s = c.strength;
        BlobElement e;
        e.r2 = r2;
        e.c0 = r2 > 0.0 ? s / (r2 * r2) : 0.0;
        e.c1 = r2 > 0.0 ? -2.0 * s / r2 : 0.0;
        e.c2 = s;
        const glm::dmat3 tinv(c.transform.inv);
        const Vec3 tinv_t(c.transform.inv[3]);
        std::vector<Vec3> centres;
        if (!c.cylinder) {
            e.kind = BlobElement::Sphere;
            e.m = tinv;
            e.m_t = tinv_t - c.a;
            els->push_back(e);
            centres.push_back(Vec3(0.0));
        } else {
            const Vec3 axis = c.b - c.a;
            const double len = glm::length(axis);
            if (!(len > 1e-10)) throw SceneError(where, "degenerate cylindrical component in blob");
            const Vec3 w = axis / len;
            const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
            const Vec3 u = glm::normalize(glm::cross(helper, w)), v = glm::cross(w, u);
            const glm::dmat3 Rt = glm::transpose(glm::dmat3(u, v, w));
            e.kind = BlobElement::Cylinder;
            e.len = len;
            e.m = Rt * tinv;
            e.m_t = Rt * (tinv_t - c.a);
            els->push_back(e);
            BlobElement cap = e;
            cap.kind = BlobElement::BaseCap;
            els->push_back(cap);
            cap.kind = BlobElement::ApexCap;
            cap.m_t = e.m_t - Vec3(0.0, 0.0, len);
            els->push_back(cap);
            centres.push_back(Vec3(0.0));
            centres.push_back(Vec3(0.0, 0.0, len));
        }
        // the element's region in blob space: the image of balls of radius r
        const glm::dmat3 A = glm::inverse(e.m);
        for (const Vec3& lc : centres) {
            const Vec3 cc = A * (lc - e.m_t);
            Vec3 ext;
            for (int i = 0; i < 3; ++i)
                ext[i] = std::abs(c.radius) * std::sqrt(A[0][i] * A[0][i] + A[1][i] * A[1][i] + A[2][i] * A[2][i]);
            box.extend(cc - ext);
            box.extend(cc + ext);
        }
    }
    BlobShape shape;
    shape.elements = els;
    shape.threshold = b.threshold;
    shape.box = padded(box);
    return {shape, {}};
}

LeafSpec to_render(const SphereSweep& s, const SourceLoc&) {
    return {make_sphere_sweep(int(s.spline), s.centers, s.radii), {}};
}

LeafSpec to_render(const Ovus& o, const SourceLoc&) { return {make_ovus(o.bottom, o.top), {}}; }

LeafSpec to_render(const JuliaFractal& f, const SourceLoc&) {
    JuliaShape j;
    j.c = f.c;
    j.hypercomplex = f.hypercomplex;
    j.func = int(f.func);
    j.exponent = f.exponent;
    j.max_iteration = f.max_iteration;
    j.step = f.step;
    j.slice = f.slice;
    j.slice_dist = f.slice_dist;
    // POV-Ray's bound and escape radius (fractal.cpp, Compute_BBox; docs/shapes.md)
    double r = 4.0;
    j.exit_value = 16.0;
    if (!f.hypercomplex) {
        r = std::min(2.0, 1.0 + std::sqrt(glm::dot(f.c, f.c)) + 1e-8);
        j.exit_value = r * r + 1e-8;
    }
    j.radius2 = r * r;
    j.lone = true;  // until build_node finds it in a CSG
    return {j, {}};
}

namespace {
// One segment of a prism or lathe outline starting at point i (POV-Ray's splines: quadratic and
// cubic interpolate P[i+1]..P[i+2], the others shaping the tangents; Bezier through P[i]..P[i+3]).
CurveSeg curve_segment(SplineType t, const std::vector<Vec2>& P, std::size_t i, bool bezier_reversed) {
    CurveSeg c;
    switch (t) {
    case SplineType::Linear:
        c.degree = 1;
        c.C = P[i + 1] - P[i];
        c.D = P[i];
        c.p0 = P[i];
        c.p1 = P[i + 1];
        break;
    case SplineType::Quadratic:
        c.degree = 2;
        c.B = 0.5 * P[i] - P[i + 1] + 0.5 * P[i + 2];
        c.C = -0.5 * P[i] + 0.5 * P[i + 2];
        c.D = P[i + 1];
        c.p0 = P[i + 1];
        c.p1 = P[i + 2];
        break;
    case SplineType::Cubic:
        c.A = -0.5 * P[i] + 1.5 * P[i + 1] - 1.5 * P[i + 2] + 0.5 * P[i + 3];
        c.B = P[i] - 2.5 * P[i + 1] + 2.0 * P[i + 2] - 0.5 * P[i + 3];
        c.C = -0.5 * P[i] + 0.5 * P[i + 2];
        c.D = P[i + 1];
        c.p0 = P[i + 1];
        c.p1 = P[i + 2];
        break;
    case SplineType::Bezier: {
        // prism: s = 0 at P[i+3]; lathe: s = 0 at P[i]
        const Vec2 a = bezier_reversed ? P[i + 3] : P[i], b = bezier_reversed ? P[i + 2] : P[i + 1],
                   cc = bezier_reversed ? P[i + 1] : P[i + 2], e = bezier_reversed ? P[i] : P[i + 3];
        c.A = e - 3.0 * cc + 3.0 * b - a;
        c.B = 3.0 * cc - 6.0 * b + 3.0 * a;
        c.C = 3.0 * b - 3.0 * a;
        c.D = a;
        c.p0 = a;
        c.p1 = e;
        break;
    }
    }
    return c;
}

// The extent of a segment: its ends and the extrema of each coordinate inside.
void extend_by_segment(const CurveSeg& c, Vec2& lo, Vec2& hi) {
    auto add = [&](const Vec2& q) {
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
    };
    add(c.p0);
    add(c.p1);
    for (int k = 0; k < 2; ++k) {
        const double qa = 3.0 * c.A[k], qb = 2.0 * c.B[k], qc = c.C[k];
        double r[2];
        int n = 0;
        if (qa != 0.0) {
            const double disc = qb * qb - 4.0 * qa * qc;
            if (disc >= 0.0) {
                r[n++] = (-qb + std::sqrt(disc)) / (2.0 * qa);
                r[n++] = (-qb - std::sqrt(disc)) / (2.0 * qa);
            }
        } else if (qb != 0.0) {
            r[n++] = -qc / qb;
        }
        for (int j = 0; j < n; ++j)
            if (r[j] > 0.0 && r[j] < 1.0) add(c.at(r[j]));
    }
}
}  // namespace

LeafSpec to_render(const Prism& pr, const SourceLoc& where) {
    if (pr.degenerate) return {};
    const std::vector<Vec2>& P = pr.points;
    const std::size_t n = P.size();
    PrismShape s;
    s.h1 = pr.h1;
    s.h2 = pr.h2;
    s.conic = pr.conic;
    s.open = pr.open;
    // POV-Ray's walk over the points (Compute_Prism): a sub-outline ends where its first point
    // comes back, and the next one starts after it
    Vec2 first = pr.spline == SplineType::Linear ? P[0] : P[std::min<std::size_t>(1, n - 1)];
    constexpr double eps = 1e-10;
    auto same = [&](const Vec2& a, const Vec2& b) { return std::abs(a.x - b.x) < eps && std::abs(a.y - b.y) < eps; };
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const std::size_t need = pr.spline == SplineType::Linear ? 1 : pr.spline == SplineType::Quadratic ? 2 : 3;
        if (i + need >= n) throw SceneError(where, "too few points in prism (an outline not closed, or control points missing)");
        s.segs.push_back(curve_segment(pr.spline, P, i, true));
        switch (pr.spline) {
        case SplineType::Linear:
            if (same(P[i + 1], first)) {
                ++i;
                if (i + 1 < n) first = P[i + 1];
            }
            break;
        case SplineType::Quadratic:
            if (same(P[i + 2], first)) {
                i += 2;
                if (i + 2 < n) first = P[i + 2];
            }
            break;
        case SplineType::Cubic:
            if (same(P[i + 2], first)) {
                i += 3;
                if (i + 2 < n) first = P[i + 2];
            }
            break;
        case SplineType::Bezier: i += 3; break;
        }
    }
    if (s.segs.empty()) return {};
    s.lo = Vec2(kInf);
    s.hi = Vec2(-kInf);
    for (CurveSeg& c : s.segs) {
        c.lo = Vec2(kInf);
        c.hi = Vec2(-kInf);
        extend_by_segment(c, c.lo, c.hi);
        s.lo = glm::min(s.lo, c.lo);
        s.hi = glm::max(s.hi, c.hi);
    }
    return {s, {}};
}

LeafSpec to_render(const Lathe& la, const SourceLoc&) {
    const std::vector<Vec2>& P = la.points;
    LatheShape s;
    std::size_t nseg = 0, step = 1;
    switch (la.spline) {
    case SplineType::Linear: nseg = P.size() - 1; break;
    case SplineType::Quadratic: nseg = P.size() - 2; break;
    case SplineType::Cubic: nseg = P.size() - 3; break;
    case SplineType::Bezier: nseg = P.size() / 4; step = 4; break;
    }
    Vec2 lo(kInf), hi(-kInf);
    for (std::size_t k = 0; k < nseg; ++k) {
        s.segs.push_back(curve_segment(la.spline, P, k * step, false));
        CurveSeg& c = s.segs.back();
        c.lo = Vec2(kInf);
        c.hi = Vec2(-kInf);
        extend_by_segment(c, c.lo, c.hi);
        lo = glm::min(lo, c.lo);
        hi = glm::max(hi, c.hi);
    }
    if (s.segs.empty()) return {};
    s.ymin = lo.y;
    s.ymax = hi.y;
    s.rmax = std::max(std::abs(lo.x), std::abs(hi.x));
    return {s, {}};
}

class Builder {
public:
    Builder(const Scene& scene, BuiltScene& out) : scene_(scene), out_(out) {
        out_.textures = std::make_unique<tex::TexturePool>(scene.settings.noise_generator, scene.settings.number_of_waves);
        auto pig = std::make_shared<Pigment>();  // default: solid black
        auto fin = std::make_shared<Finish>();
        out_.default_texture.layers.push_back(TextureLayer{pig, fin, nullptr});
    }

    void run() {
        t_noise_generator = scene_.settings.noise_generator;
        for (const Object& o : scene_.objects) flatten(o, Transform{}, Inherit{}, {}, {});
    }

private:
    const SurfaceInfo* make_info(const Inherit& r) {
        SurfaceInfo si;
        si.texture = r.texture ? r.texture.get() : &out_.default_texture;
        si.interior_texture = r.interior_texture.get();
        si.interior = r.interior ? r.interior.get() : &out_.default_interior;
        si.flags = r.flags;
        si.photon_target = r.photon_target;
        si.tex = out_.textures->texture(*si.texture);
        if (si.interior_texture) si.interior_tex = out_.textures->texture(*si.interior_texture);
        si.uses_uv = si.tex->uses_uv || (si.interior_tex && si.interior_tex->uses_uv);
        if (r.texture) out_.keep_alive.push_back(r.texture);
        if (r.interior_texture) out_.keep_alive.push_back(r.interior_texture);
        if (r.interior) out_.keep_alive.push_back(r.interior);
        out_.infos.push_back(si);
        return &out_.infos.back();
    }

    int add_node(Node n) {
        out_.tree.nodes.push_back(std::move(n));
        return int(out_.tree.nodes.size()) - 1;
    }

    int empty_node() {
        Node n;
        n.kind = NodeKind::Union;  // no children: no volume, no surface
        return add_node(std::move(n));
    }

    int leaf_node(Shape shape, const Transform& world, const Inherit& r) {
        Leaf& l = out_.tree.leaves.emplace_back();
        l.shape = std::move(shape);
        l.set_transform(world);
        if (auto* hf = std::get_if<HeightFieldShape>(&l.shape)) {  // smooth normals need the world map
            hf->to_world = l.normal3;
            hf->from_world = glm::inverse(l.normal3);
        }
        l.info = make_info(r);
        Node n;
        n.kind = NodeKind::Leaf;
        n.leaf = &l;
        return add_node(std::move(n));
    }

    int build_geometry(const Object& o, const Transform& world, const Inherit& r) {
        return std::visit(Overload{
                              [&](const Mesh& m) { return mesh_leaf(m, o, world, r); },
                              [&](const BicubicPatch& b) {  // POV-Ray's sub-patch triangles, a surface mesh
                                  return mesh_leaf(Mesh{tessellate_bicubic_patch(b)}, o, world, r);
                              },
                              [&](const Csg&) -> int { throw std::logic_error("CSG is built by build_node"); },
                              [&](const auto& g) {
                                  LeafSpec spec = to_render(g, o.where);
                                  if (!spec.shape) return empty_node();
                                  return leaf_node(std::move(*spec.shape), spec.frame.then(world), r);
                              },
                          },
                          o.geometry);
    }

    int mesh_leaf(const Mesh& m, const Object& o, const Transform& world, const Inherit& r) {
        if (!m.data || m.data->faces.empty()) return empty_node();
        auto& cached = out_.meshes[m.data.get()];
        if (!cached) {
            try {
                cached = std::make_shared<MeshAccel>(m.data);
            } catch (const std::out_of_range&) {
                throw SceneError(o.where, "mesh index out of range");
            }
        }
        const int idx = leaf_node(MeshShape{cached}, world, r);
        Leaf& l = out_.tree.leaves.back();
        for (const auto& tex : m.data->textures) {
            Inherit rr = r;
            if (tex) rr.texture = tex;
            l.face_info.push_back(make_info(rr));
        }
        return idx;
    }

    int build_node(const Object& o, const Transform& parent_world, const Inherit& parent) {
        const Inherit r = resolve(o, parent);
        const Transform world = o.transform.then(parent_world);
        int idx;
        const std::size_t first_leaf = out_.tree.leaves.size();
        if (const auto* csg = std::get_if<Csg>(&o.geometry)) {
            Node n;
            switch (csg->op) {
            case CsgOp::Union: n.kind = NodeKind::Union; break;
            case CsgOp::Merge: n.kind = NodeKind::Merge; break;
            case CsgOp::Intersection: n.kind = NodeKind::Intersection; break;
            case CsgOp::Difference: n.kind = NodeKind::Difference; break;
            }
            for (const Object& c : csg->children) n.children.push_back(build_node(c, world, r));
            idx = add_node(std::move(n));
        } else {
            idx = build_geometry(o, world, r);
        }
        // a julia_fractal or isosurface alone (not in a CSG, not clipped) answers POV-Ray's first-hit query
        const bool in_csg = std::holds_alternative<Csg>(o.geometry) || !o.clipped_by.empty() || o.inverse;
        for (std::size_t k = first_leaf; k < out_.tree.leaves.size(); ++k)
            if (auto* j = std::get_if<JuliaShape>(&out_.tree.leaves[k].shape)) j->lone = j->lone && !in_csg;
            else if (auto* i = std::get_if<IsosurfaceShape>(&out_.tree.leaves[k].shape)) i->lone = i->lone && !in_csg;
        std::vector<int> clips;
        const std::size_t first_clip_leaf = out_.tree.leaves.size();
        for (const Object& c : o.clipped_by) clips.push_back(build_node(c, world, Inherit{}));
        for (std::size_t k = first_clip_leaf; k < out_.tree.leaves.size(); ++k)
            if (auto* j = std::get_if<JuliaShape>(&out_.tree.leaves[k].shape)) j->lone = false;
            else if (auto* i = std::get_if<IsosurfaceShape>(&out_.tree.leaves[k].shape)) i->lone = false;
        Node& n = out_.tree.nodes[std::size_t(idx)];
        n.inverse = o.inverse;
        n.clips.insert(n.clips.end(), clips.begin(), clips.end());
        return idx;
    }

    // Top level: a union (not inverted) is split into its children, as POV-Ray does; its
    // clipped_by and bounded_by move down to every child (equivalent for a union).
    void flatten(const Object& o, const Transform& parent_world, const Inherit& parent, std::vector<int> clips,
                 std::vector<int> bounds) {
        const auto* csg = std::get_if<Csg>(&o.geometry);
        const Transform world = o.transform.then(parent_world);
        for (const Object& b : o.bounded_by) bounds.push_back(build_node(b, world, Inherit{}));
        if (csg && csg->op == CsgOp::Union && !o.inverse) {
            const Inherit r = resolve(o, parent);
            for (const Object& c : o.clipped_by) clips.push_back(build_node(c, world, Inherit{}));
            for (const Object& c : csg->children) flatten(c, world, r, clips, bounds);
            return;
        }
        const int node = build_node(o, parent_world, parent);
        Node& n = out_.tree.nodes[std::size_t(node)];
        n.clips.insert(n.clips.end(), clips.begin(), clips.end());
        out_.tree.compute_bounds(node);
        Solid s;
        s.node = node;
        s.id = int(out_.solids.size());
        s.info = make_info(resolve(o, parent));
        s.box = out_.tree.nodes[std::size_t(node)].box;
        s.empty = out_.tree.nodes[std::size_t(node)].empty;
        for (int b : bounds) {
            out_.tree.compute_bounds(b);
            if (out_.tree.nodes[std::size_t(b)].finite) s.box = intersect(s.box, out_.tree.nodes[std::size_t(b)].box);
        }
        s.bounds = std::move(bounds);
        if (s.box.empty()) s.empty = true;
        s.finite = !s.box.infinite();
        out_.solids.push_back(std::move(s));
    }

    const Scene& scene_;
    BuiltScene& out_;
};

}  // namespace

void build_scene(const Scene& scene, BuiltScene& out) { Builder(scene, out).run(); }

}  // namespace pov::trace
