// RenderScene: flattening, push-down of textures/interiors/flags, and the ray queries.
#include "tracer/geometry/render_scene.hpp"
#include "tracer/geometry/isosurface.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <type_traits>
#include <variant>

#include "tracer/geometry/bvh.hpp"
#include "tracer/geometry/csg_tree.hpp"
#include "tracer/geometry/mesh.hpp"
#include "tracer/geometry/scene_builder.hpp"
#include "tracer/geometry/shape_uv.hpp"
#include "tracer/geometry/spans.hpp"
#include "tracer/geometry/torus.hpp"

namespace pov::trace {

// Per-solid facts decided once, for the fast paths of the ray queries.
struct SolidFast {
    // A lone primitive (one leaf, no inverse, clipped_by or bounded_by): its crossings are
    // the shape's own, so CsgTree::evaluate and its box test (done by the BVH) are skipped.
    const Leaf* lone = nullptr;
    bool opaque = false;  // opaque for shadows (see RenderScene::shadow_hits)
    bool casts = false;   // casts shadows: not empty, no no_shadow
    BvhNode box;          // finite solids: the solid's box, for the shadow cache's test
};

struct RenderScene::Impl {
    BuiltScene built;
    Bvh bvh;                     // over the finite solids
    std::vector<int> bvh_solid;  // bvh primitive -> solid index
    std::vector<int> unbounded;  // solids tested on every ray
    std::vector<SolidFast> fast; // per solid

    // test(si) for the unbounded solids, then for the BVH's solids along the ray, until one
    // returns false (then false).
    template <class F>
    bool each_solid_along(const RaySlab& ray, double tmin, double tmax, F&& test) const {
        for (int si : unbounded)
            if (!test(si)) return false;
        double thi = tmax;
        return bvh.traverse(ray, tmin, thi, [&](int prim) { return test(bvh_solid[std::size_t(prim)]); });
    }
};

namespace {

// The shadow filter is a product over layers of (filter * colour + transmit): one layer
// opaque everywhere makes it black (tracer/texture/material.hpp, TextureEval::opaque).
bool texture_opaque(const tex::TextureEval* t) { return t != nullptr && t->opaque; }

bool info_opaque(const SurfaceInfo* i) {
    return i != nullptr && texture_opaque(i->tex) &&
           (i->interior_tex == nullptr || texture_opaque(i->interior_tex));
}

// Every surface of the node's volume; clipped_by surfaces are never shown, so skipped.
bool node_opaque(const CsgTree& tree, int index) {
    const Node& n = tree.nodes[std::size_t(index)];
    if (n.kind == NodeKind::Leaf) {
        if (!info_opaque(n.leaf->info)) return false;
        for (const SurfaceInfo* fi : n.leaf->face_info)
            if (!info_opaque(fi)) return false;
        return true;
    }
    for (int c : n.children)
        if (!node_opaque(tree, c)) return false;
    return true;
}

}  // namespace

RenderScene::RenderScene(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
    build_scene(scene, impl_->built);
    std::vector<AABB> boxes;
    const auto& solids = impl_->built.solids;
    const CsgTree& tree = impl_->built.tree;
    impl_->fast.resize(solids.size());
    for (std::size_t i = 0; i < solids.size(); ++i) {
        const Solid& s = solids[i];
        const Node& n = tree.nodes[std::size_t(s.node)];
        SolidFast& f = impl_->fast[i];
        if (n.kind == NodeKind::Leaf && !n.inverse && n.clips.empty() && s.bounds.empty() && !n.empty)
            f.lone = n.leaf;
        f.opaque = node_opaque(tree, s.node);
        f.casts = !s.empty && !s.info->flags.no_shadow;
        if (s.finite)
            for (int k = 0; k < 3; ++k) {
                f.box.b[k] = s.box.lo[k];
                f.box.b[3 + k] = s.box.hi[k];
            }
        if (s.empty) continue;
        if (s.finite) {
            boxes.push_back(s.box);
            impl_->bvh_solid.push_back(int(i));
        } else {
            impl_->unbounded.push_back(int(i));
        }
    }
    impl_->bvh.build(boxes, 2);
}

RenderScene::~RenderScene() = default;

size_t RenderScene::solid_count() const { return impl_->built.solids.size(); }

std::vector<std::string> RenderScene::end_of_render_warnings() const {
    std::vector<std::string> out;
    for (const Leaf& l : impl_->built.tree.leaves)
        if (const auto* iso = std::get_if<IsosurfaceShape>(&l.shape); iso && iso->stats) {
            std::string w = isosurface_gradient_warning(*iso->stats);
            if (!w.empty()) out.push_back(std::move(w));
        }
    return out;
}

bool RenderScene::bounds(Vec3& lo, Vec3& hi) const {
    AABB b;
    bool finite = true;
    for (const Solid& s : impl_->built.solids) {
        if (s.empty) continue;
        b.extend(s.box);
        finite = finite && s.finite;
    }
    lo = b.lo;
    hi = b.hi;
    return finite && !b.empty();
}

namespace {

struct Candidate {
    double t = kInf;
    Boundary b;
    int solid = -1;
    bool entering = true;
    bool sheet = false;
};

bool visible_to(const ObjectFlags& f, RayKind kind) {
    switch (kind) {
    case RayKind::Camera: return !f.no_image;
    case RayKind::Reflected: return !f.no_reflection;
    case RayKind::Refracted: return true;
    case RayKind::Shadow: return !f.no_shadow;
    case RayKind::Radiosity: return !f.no_radiosity;
    }
    return true;
}

static_assert(std::is_same_v<std::variant_alternative_t<0, Shape>, SphereShape> &&
                  std::is_same_v<std::variant_alternative_t<1, Shape>, BoxShape> &&
                  std::is_same_v<std::variant_alternative_t<2, Shape>, PlaneShape> &&
                  std::is_same_v<std::variant_alternative_t<4, Shape>, TorusShape>,
              "solid_crossings switches on these variant indices");

// What the caller of solid_crossings needs: every crossing; the nearest one only (a lone
// shape may then pass just its first crossing); or only whether one exists (f may then be
// called with a default Candidate).
enum class Want { All, Nearest, Any };

// Passes the visible crossings of solid `si` in `h` with tmin < t < tmax to `f`: span ends
// in increasing t (entries, then exits), then sheets. False if `f` stopped.
template <class F>
bool emit_crossings(const Hits& h, int si, double tmin, double tmax, F& f) {
    for (const Span& sp : h.spans) {
        if (sp.t0 >= tmax) break;
        if (sp.b0.leaf && sp.t0 > tmin && !f(Candidate{sp.t0, sp.b0, si, true, false})) return false;
        if (sp.b1.leaf && sp.t1 > tmin && sp.t1 < tmax && !f(Candidate{sp.t1, sp.b1, si, false, false}))
            return false;
    }
    for (const Sheet& sh : h.sheets)
        if (sh.b.leaf && sh.t > tmin && sh.t < tmax && !f(Candidate{sh.t, sh.b, si, true, true})) return false;
    return true;
}

// solid_crossings for every solid but the lone spheres, boxes and planes: kept out of line so
// that the fast path below stays small enough to inline into the ray queries' loops (this
// part's span lists made every call save and restore most registers). o, d: the ray in the
// lone primitive's object space (unused for CSG).
template <class F>
[[gnu::noinline]] bool general_crossings(const BuiltScene& bs, const SolidFast& fast, int si, const Ray& ray,
                                         const RaySlab& slab, const Vec3& o, const Vec3& d, double tmin,
                                         double tmax, Want want, F& f) {
    if (fast.lone != nullptr) {
        const Leaf& l = *fast.lone;
        if (want != Want::All) {
            // Surface meshes: the mesh BVH shrinks to the nearest hit or stops at the first.
            const auto* ms = std::get_if<MeshShape>(&l.shape);
            if (ms != nullptr && !ms->mesh->solid()) {
                if (want == Want::Any) return !ms->mesh->any(o, d, tmin, tmax) || f(Candidate{});
                double t;
                int tri;
                if (!ms->mesh->nearest(o, d, tmin, tmax, t, tri)) return true;
                if (t < tmax && t > tmin) return f(Candidate{t, Boundary{&l, tri, false}, si, true, true});
                if (t >= tmax) return true;
                // t == tmin exactly: the general path below drops shared-edge duplicates of
                // it exactly as before
            }
        }
        thread_local Hits lh;
        lh.clear();
        shape_hits(l.shape, &l, o, d, tmin, tmax, lh);
        return emit_crossings(lh, si, tmin, tmax, f);
    }
    const Solid& s = bs.solids[std::size_t(si)];
    for (int b : s.bounds) {
        // bounded_by: skip the solid unless the segment meets the bound's volume
        thread_local Hits bh;
        bs.tree.evaluate(b, ray, slab, -kInf, kInf, bh);
        bool meets = false;
        for (const Span& sp : bh.spans)
            if (sp.t1 > tmin && sp.t0 < tmax) meets = true;
        if (!meets) return true;
    }
    Hits h;
    bs.tree.evaluate(s.node, ray, slab, tmin, tmax, h);
    return emit_crossings(h, si, tmin, tmax, f);
}

// The crossings of one solid with tmin < t < tmax, in increasing t, passed to `f`
// (which returns false to stop).
template <class F>
inline bool solid_crossings(const BuiltScene& bs, const SolidFast& fast, int si, const Ray& ray,
                            const RaySlab& slab, double tmin, double tmax, Want want, F&& f) {
    if (fast.lone == nullptr) return general_crossings(bs, fast, si, ray, slab, ray.origin, ray.dir, tmin, tmax, want, f);
    // The shape's spans and sheets, read exactly as shape_hits + emit_crossings would (same
    // order, same tests); the commonest shapes straight from their roots, without a span list.
    const Leaf& l = *fast.lone;
    const Vec3 o = l.obj_point(ray.origin), d = l.obj_vector(ray.dir);
    // One volume span [t0, t1]; a null boundary is an infinite end.
    auto span = [&](double t0, const Leaf* l0, int p0, double t1, const Leaf* l1, int p1) {
        if (t0 >= tmax) return true;
        if (l0 && t0 > tmin && !f(Candidate{t0, Boundary{l0, p0, false}, si, true, false})) return false;
        if (l1 && t1 > tmin && t1 < tmax && !f(Candidate{t1, Boundary{l1, p1, false}, si, false, false}))
            return false;
        return true;
    };
    switch (l.shape.index()) {
    case 0: {  // SphereShape
        double t0, t1;
        if (!sphere_roots(*std::get_if<SphereShape>(&l.shape), o, d, t0, t1)) return true;
        return span(t0, &l, 0, t1, &l, 0);
    }
    case 1: {  // BoxShape
        double t0, t1;
        int f0, f1;
        if (!box_roots(*std::get_if<BoxShape>(&l.shape), o, d, t0, t1, f0, f1)) return true;
        return span(t0, &l, f0, t1, &l, f1);
    }
    case 2: {  // PlaneShape
        double t;
        bool leaving, inside_parallel;
        if (!plane_root(*std::get_if<PlaneShape>(&l.shape), o, d, t, leaving, inside_parallel)) return true;
        // span(-inf, t) when leaving, span(t, inf) when entering: either way the one crossing
        // is t, passed when tmin < t < tmax (without a branch on the ray's side, which shadow
        // rays of different lights flip unpredictably)
        if (!(t > tmin && t < tmax)) return true;
        return f(Candidate{t, Boundary{&l, 0, false}, si, !leaving, false});
    }
    case 4: {  // TorusShape: an any-hit test needs no roots, only whether one lies in (tmin, tmax)
        const TorusShape& ts = *std::get_if<TorusShape>(&l.shape);
        if (want == Want::Any) return !torus_crosses(ts, o, d, tmin, tmax) || f(Candidate{});
        if (want == Want::Nearest) {
            // the first crossing only, all closest_hit keeps of one solid (a second crossing
            // of the same torus within the coincidence tolerance of the first, which could
            // win the tie rule, needs a line tangent to the torus to within rounding)
            double t;
            bool entering;
            const int r = torus_nearest(ts, o, d, tmin, tmax, t, entering);
            if (r == 0) return true;
            if (r > 0) return f(Candidate{t, Boundary{&l, 0, false}, si, entering, false});
        }
        return general_crossings(bs, fast, si, ray, slab, o, d, tmin, tmax, want, f);
    }
    default: return general_crossings(bs, fast, si, ray, slab, o, d, tmin, tmax, want, f);
    }
}

// Coincident crossings of two solids: a surface the ray enters (or a sheet) beats a surface
// it leaves, so an opaque floor under glass or water is hit rather than passed through; among
// crossings of the same kind the first-written solid wins.
bool tie_wins(const Candidate& c, const Candidate& best) {
    if (c.entering != best.entering) return c.entering;
    return c.solid < best.solid;
}

// The shape's unit shading normal in world space at object point op (before any flip).
Vec3 unit_normal(const Leaf& l, const Vec3& op, int part, Vec2& uv) {
    const Vec3 n = l.normal3 * shape_normal(l.shape, op, part, uv);
    const double nl = glm::length(n);
    return nl > 0.0 ? n / nl : Vec3(0.0, 1.0, 0.0);
}

// The unit geometric normal (before any flip): shape_geometric_normal differs from
// shape_normal only for (smooth) triangles and meshes; `n` is unit_normal's result.
Vec3 unit_geometric_normal(const Leaf& l, const Vec3& op, int part, const Vec3& n) {
    if (!std::holds_alternative<TriangleShape>(l.shape) && !std::holds_alternative<MeshShape>(l.shape)) return n;
    const Vec3 g = l.normal3 * shape_geometric_normal(l.shape, op, part);
    const double gl = glm::length(g);
    return gl > 0.0 ? g / gl : n;
}

void fill_hit(const BuiltScene& bs, const Ray& ray, const Candidate& c, SurfaceHit& hit) {
    const Leaf& l = *c.b.leaf;
    hit.t = c.t;
    hit.point = ray.origin + c.t * ray.dir;
    const Vec3 op = l.obj_point(hit.point);
    Vec2 uv(0.0);
    Vec3 n = unit_normal(l, op, c.b.part, uv);
    Vec3 g = unit_geometric_normal(l, op, c.b.part, n);
    if (c.b.flip) {
        n = -n;
        g = -g;
    }
    hit.normal = n;
    hit.geometric_normal = g;
    hit.info = l.info_for(c.b.part);
    hit.uv = hit.info->uses_uv ? shape_uv(l.shape, op, c.b.part, hit.point) : uv;
    l.corner_infos(c.b.part, op, hit);
    hit.solid_id = bs.solids[std::size_t(c.solid)].id;
    // A sheet has no inside; call it "entering" when the ray meets its front (normal) side.
    hit.entering = c.sheet ? glm::dot(ray.dir, g) < 0.0 : c.entering;
    hit.surface_only = c.sheet;
}

// fill_hit's subset that shadow filtering reads (see RenderScene::shadow_hits): t, point,
// the shading normal, info, solid_id, entering and surface_only, computed exactly as
// fill_hit does; the geometric normal is the shading normal, no uv, no corner surfaces.
void fill_shadow_hit(const BuiltScene& bs, const Ray& ray, const Candidate& c, SurfaceHit& hit) {
    const Leaf& l = *c.b.leaf;
    hit.t = c.t;
    hit.point = ray.origin + c.t * ray.dir;
    const Vec3 op = l.obj_point(hit.point);
    Vec2 uv(0.0);
    const Vec3 n = unit_normal(l, op, c.b.part, uv);
    hit.normal = c.b.flip ? -n : n;
    hit.geometric_normal = hit.normal;
    hit.info = l.info_for(c.b.part);
    if (hit.info->uses_uv) hit.uv = shape_uv(l.shape, op, c.b.part, hit.point);
    hit.solid_id = bs.solids[std::size_t(c.solid)].id;
    if (c.sheet) {
        // the geometric normal decides a sheet's side, as in fill_hit
        const Vec3 g = unit_geometric_normal(l, op, c.b.part, n);
        hit.entering = glm::dot(ray.dir, c.b.flip ? -g : g) < 0.0;
    } else {
        hit.entering = c.entering;
    }
    hit.surface_only = c.sheet;
}

// Every crossing of solid `si` in (tmin, tmax) as a filled SurfaceHit, passed to `visit`
// (which returns false to stop). False if stopped.
template <class Visit>
bool visit_filled_crossings(const BuiltScene& bs, const SolidFast& fast, int si, const Ray& ray,
                            const RaySlab& slab, double tmin, double tmax, Visit& visit) {
    return solid_crossings(bs, fast, si, ray, slab, tmin, tmax, Want::All, [&](const Candidate& c) {
        SurfaceHit h;
        fill_hit(bs, ray, c, h);
        return visit(h);
    });
}

}  // namespace

bool RenderScene::closest_hit(const Ray& ray, double tmin, double tmax, RayKind kind, SurfaceHit& hit) const {
    const BuiltScene& bs = impl_->built;
    const RaySlab slab(ray.origin, ray.dir);
    // Coincident surfaces of different solids (the same t within the CSG coincidence
    // tolerance, see spans.hpp): tie_wins decides, whatever the rounding and the BVH
    // order, so a face shared by two objects shows one of them, not noise.
    Candidate best;
    best.t = tmax;
    auto limit = [&] { return best.solid < 0 ? tmax : std::min(tmax, best.t + coincidence_tolerance(best.t)); };
    auto test = [&](int si) {
        const Solid& s = bs.solids[std::size_t(si)];
        if (!visible_to(s.info->flags, kind)) return true;
        solid_crossings(bs, impl_->fast[std::size_t(si)], si, ray, slab, tmin, limit(), Want::Nearest, [&](const Candidate& c) {
            if (best.solid < 0) {
                if (c.t < best.t) best = c;
            } else if (c.t < best.t - coincidence_tolerance(best.t)) {
                best = c;
            } else if (c.t <= best.t + coincidence_tolerance(best.t) && tie_wins(c, best)) {
                best = c;
            }
            return true;
        });
        return true;
    };
    for (int si : impl_->unbounded) test(si);
    double thi = limit();
    impl_->bvh.traverse(slab, tmin, thi, [&](int prim) {
        test(impl_->bvh_solid[std::size_t(prim)]);
        thi = limit();
        return true;
    });
    if (best.solid < 0) return false;
    fill_hit(bs, ray, best, hit);
    return true;
}

bool RenderScene::for_each_shadow_hit(const Ray& ray, double tmin, double tmax,
                                      FunctionRef<bool(const SurfaceHit&)> visit) const {
    const BuiltScene& bs = impl_->built;
    const RaySlab slab(ray.origin, ray.dir);
    return impl_->each_solid_along(slab, tmin, tmax, [&](int si) {
        const Solid& s = bs.solids[std::size_t(si)];
        if (s.info->flags.no_shadow) return true;
        return visit_filled_crossings(bs, impl_->fast[std::size_t(si)], si, ray, slab, tmin, tmax, visit);
    });
}

bool RenderScene::opaque_for_shadows(int solid_id) const {
    return solid_id >= 0 && std::size_t(solid_id) < impl_->fast.size() && impl_->fast[std::size_t(solid_id)].opaque;
}

bool RenderScene::shadow_hits(const Ray& ray, double tmin, double tmax, FunctionRef<bool(const SurfaceHit&)> visit,
                              int* last_blocker) const {
    const BuiltScene& bs = impl_->built;
    const RaySlab slab(ray.origin, ray.dir);
    const BvhRay bray(slab);
    const auto& fast = impl_->fast;
    auto any = [](const Candidate&) { return false; };  // first crossing found: stop
    // The last blocker first: neighbouring shadow rays of one light mostly hit the same one.
    int cached = last_blocker ? *last_blocker : -1;
    if (cached >= 0 && (std::size_t(cached) >= fast.size() || !fast[std::size_t(cached)].opaque ||
                        !fast[std::size_t(cached)].casts))
        cached = -1;
    if (cached >= 0) {
        const Solid& s = bs.solids[std::size_t(cached)];
        if (!s.finite || bray.enter(fast[std::size_t(cached)].box, tmin, tmax) != kInf)
            if (!solid_crossings(bs, fast[std::size_t(cached)], cached, ray, slab, tmin, tmax, Want::Any, any)) return false;
    }
    return impl_->each_solid_along(slab, tmin, tmax, [&](int si) {
        const SolidFast& f = fast[std::size_t(si)];
        if (si == cached || !f.casts) return true;
        if (f.opaque) {
            if (solid_crossings(bs, f, si, ray, slab, tmin, tmax, Want::Any, any)) return true;
            if (last_blocker) *last_blocker = si;
            return false;
        }
        return solid_crossings(bs, f, si, ray, slab, tmin, tmax, Want::All, [&](const Candidate& c) {
            SurfaceHit h;
            fill_shadow_hit(bs, ray, c, h);
            return visit(h);
        });
    });
}

std::vector<RenderScene::Containing> RenderScene::containing(const Vec3& p) const {
    // Candidates: the unbounded solids and the bounded ones in BVH leaves holding p (an
    // orthographic or focal-blur camera asks this for every camera ray), in solid order.
    const BuiltScene& bs = impl_->built;
    SmallVec<int, 16> cand;
    for (int si : impl_->unbounded) cand.push_back(si);
    impl_->bvh.visit_containing(p, [&](int prim) { cand.push_back(impl_->bvh_solid[std::size_t(prim)]); });
    std::sort(cand.begin(), cand.end());
    std::vector<Containing> out;
    for (int si : cand) {
        const Solid& s = bs.solids[std::size_t(si)];
        if (s.empty) continue;
        if (s.finite && !(p.x >= s.box.lo.x && p.x <= s.box.hi.x && p.y >= s.box.lo.y && p.y <= s.box.hi.y &&
                          p.z >= s.box.lo.z && p.z <= s.box.hi.z))
            continue;
        if (bs.tree.inside(s.node, p)) out.push_back({s.id, s.info});
    }
    return out;
}

}  // namespace pov::trace
