// RenderScene: flattening, push-down of textures/interiors/flags, and the ray queries.
#include "tracer/geometry/render_scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "tracer/geometry/bvh.hpp"
#include "tracer/geometry/csg_tree.hpp"
#include "tracer/geometry/mesh.hpp"
#include "tracer/geometry/scene_builder.hpp"

namespace pov::trace {

struct RenderScene::Impl {
    BuiltScene built;
    Bvh bvh;                     // over the finite solids
    std::vector<int> bvh_solid;  // bvh primitive -> solid index
    std::vector<int> unbounded;  // solids tested on every ray
};

RenderScene::RenderScene(const Scene& scene) : scene_(scene), impl_(std::make_unique<Impl>()) {
    build_scene(scene, impl_->built);
    std::vector<AABB> boxes;
    const auto& solids = impl_->built.solids;
    for (std::size_t i = 0; i < solids.size(); ++i) {
        const Solid& s = solids[i];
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
    }
    return true;
}

// The crossings of one solid with tmin < t < tmax, in increasing t, passed to `f`
// (which returns false to stop).
template <class F>
bool solid_crossings(const BuiltScene& bs, int si, const Ray& ray, const RaySlab& slab, double tmin,
                     double tmax, F&& f) {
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

void fill_hit(const BuiltScene& bs, const Ray& ray, const Candidate& c, SurfaceHit& hit) {
    const Leaf& l = *c.b.leaf;
    hit.t = c.t;
    hit.point = ray.origin + c.t * ray.dir;
    const Vec3 op = l.obj_point(hit.point);
    Vec2 uv(0.0);
    Vec3 n = l.normal3 * shape_normal(l.shape, op, c.b.part, uv);
    Vec3 g = l.normal3 * shape_geometric_normal(l.shape, op, c.b.part);
    const double nl = glm::length(n), gl = glm::length(g);
    n = nl > 0.0 ? n / nl : Vec3(0.0, 1.0, 0.0);
    g = gl > 0.0 ? g / gl : n;
    if (c.b.flip) {
        n = -n;
        g = -g;
    }
    hit.normal = n;
    hit.geometric_normal = g;
    hit.uv = uv;
    hit.info = l.info_for(c.b.part);
    l.corner_infos(c.b.part, op, hit);
    hit.solid_id = bs.solids[std::size_t(c.solid)].id;
    // A sheet has no inside; call it "entering" when the ray meets its front (normal) side.
    hit.entering = c.sheet ? glm::dot(ray.dir, g) < 0.0 : c.entering;
    hit.surface_only = c.sheet;
}

}  // namespace

bool RenderScene::closest_hit(const Ray& ray, double tmin, double tmax, RayKind kind, SurfaceHit& hit) const {
    const BuiltScene& bs = impl_->built;
    const RaySlab slab(ray.origin, ray.dir);
    // Coincident surfaces of different solids (the same t within the CSG coincidence
    // tolerance, see spans.hpp): the first-written solid wins, whatever the rounding and
    // the BVH order, so a face shared by two objects shows one of them, not noise.
    Candidate best;
    best.t = tmax;
    auto tol = [](double t) { return 1e-9 * std::max(1.0, std::abs(t)); };
    auto limit = [&] { return best.solid < 0 ? tmax : std::min(tmax, best.t + tol(best.t)); };
    auto test = [&](int si) {
        const Solid& s = bs.solids[std::size_t(si)];
        if (!visible_to(s.info->flags, kind)) return true;
        solid_crossings(bs, si, ray, slab, tmin, limit(), [&](const Candidate& c) {
            if (best.solid < 0) {
                if (c.t < best.t) best = c;
            } else if (c.t < best.t - tol(best.t)) {
                best = c;
            } else if (c.t <= best.t + tol(best.t) && c.solid < best.solid) {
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
                                      const std::function<bool(const SurfaceHit&)>& visit) const {
    const BuiltScene& bs = impl_->built;
    const RaySlab slab(ray.origin, ray.dir);
    auto test = [&](int si) {
        const Solid& s = bs.solids[std::size_t(si)];
        if (s.info->flags.no_shadow) return true;
        return solid_crossings(bs, si, ray, slab, tmin, tmax, [&](const Candidate& c) {
            SurfaceHit h;
            fill_hit(bs, ray, c, h);
            return visit(h);
        });
    };
    for (int si : impl_->unbounded)
        if (!test(si)) return false;
    double thi = tmax;
    return impl_->bvh.traverse(slab, tmin, thi, [&](int prim) { return test(impl_->bvh_solid[std::size_t(prim)]); });
}

std::vector<RenderScene::Containing> RenderScene::containing(const Vec3& p) const {
    std::vector<Containing> out;
    const BuiltScene& bs = impl_->built;
    for (const Solid& s : bs.solids) {
        if (s.empty) continue;
        if (s.finite && !(p.x >= s.box.lo.x && p.x <= s.box.hi.x && p.y >= s.box.lo.y && p.y <= s.box.hi.y &&
                          p.z >= s.box.lo.z && p.z <= s.box.hi.z))
            continue;
        if (bs.tree.inside(s.node, p)) out.push_back({s.id, s.info});
    }
    return out;
}

}  // namespace pov::trace
