#include "tracer/geometry/csg_tree.hpp"

#include <algorithm>

#include "tracer/geometry/mesh.hpp"

namespace pov::trace {

const SurfaceInfo* Leaf::info_for(int part) const {
    if (!face_info.empty()) {
        if (const auto* m = std::get_if<MeshShape>(&shape)) {
            const int t = m->mesh->face_texture(part);
            if (t >= 0 && std::size_t(t) < face_info.size()) return face_info[std::size_t(t)];
        }
    }
    return info;
}

void Leaf::corner_infos(int part, const Vec3& op, SurfaceHit& hit) const {
    hit.corner_count = 0;
    if (face_info.empty()) return;
    const auto* m = std::get_if<MeshShape>(&shape);
    int tex[3];
    if (m == nullptr || !m->mesh->corner_textures(part, tex)) return;
    const Vec3 w = m->mesh->barycentric(part, op);
    for (int k = 0; k < 3; ++k) {
        const int t = tex[k];
        hit.corner_info[k] = (t >= 0 && std::size_t(t) < face_info.size()) ? face_info[std::size_t(t)] : info;
        // Clamped: a hit on an edge may round to a slightly negative weight.
        hit.corner_weight[k] = std::max(0.0, w[k]);
    }
    const double sum = hit.corner_weight[0] + hit.corner_weight[1] + hit.corner_weight[2];
    for (double& x : hit.corner_weight) x = sum > 0.0 ? x / sum : 1.0 / 3.0;
    hit.corner_count = 3;
}

namespace {
// The extent of a node's crossings so far (spans and sheets), widened by twice the
// coincidence tolerance at each end: an operand whose box the line meets only outside it
// cannot change them (see the operators' loops in CsgTree::evaluate).
void crossing_window(const Hits& h, double& lo, double& hi) {
    lo = kInf;
    hi = -kInf;
    if (!h.spans.empty()) {
        lo = h.spans[0].t0;
        hi = h.spans[h.spans.size() - 1].t1;
    }
    if (!h.sheets.empty()) {
        lo = std::min(lo, h.sheets[0].t);
        hi = std::max(hi, h.sheets[h.sheets.size() - 1].t);
    }
    lo -= 2.0 * coincidence_tolerance(lo);
    hi += 2.0 * coincidence_tolerance(hi);
}

// out := out op child for a union or merge node (the plain and the wide loop). An empty
// operand leaves the spans as they are once the sweep would (no zero-length span, no
// rounding-size gap) and keeps every sheet; likewise an empty result so far: the operand's
// spans and sheets are the result.
void combine_union_operand(NodeKind kind, Hits& out, Hits& child, double wlo, double whi) {
    if (child.spans.empty() && child.sheets.empty() && spans_settled(out.spans)) return;
    if (out.spans.empty() && out.sheets.empty() && spans_settled(child.spans)) {
        std::swap(out, child);
        return;
    }
    if (kind == NodeKind::Union) combine_union(out, child, wlo, whi);
    else combine_merge(out, child);
}
}  // namespace

// box_met: the caller's slab test found the line meeting this node's box within some
// [lo, hi]; the whole-line test (the same products and comparisons, with a wider window)
// would then pass too, so it is skipped.
void CsgTree::evaluate(int index, const Ray& ray, const RaySlab& slab, double wlo, double whi, Hits& out,
                       bool box_met) const {
    const Node& n = nodes[std::size_t(index)];
    out.clear();
    // A whole-line box test: spans outside [wlo, whi] still matter for classification.
    if (n.empty || (n.finite && !box_met && slab.enter(n.box, -kInf, kInf) == kInf)) return;
    switch (n.kind) {
    case NodeKind::Leaf: {
        const Leaf& l = *n.leaf;
        shape_hits(l.shape, &l, l.obj_point(ray.origin), l.obj_vector(ray.dir), wlo, whi, out);
        break;
    }
    case NodeKind::Union:
    case NodeKind::Merge: {
        if (n.wide >= 0) {
            evaluate_wide(n, ray, slab, wlo, whi, out);
            break;
        }
        Hits child;
        bool first = true;
        for (int c : n.children) {
            if (first) {
                evaluate(c, ray, slab, wlo, whi, out);
                first = false;
                continue;
            }
            evaluate(c, ray, slab, wlo, whi, child);
            combine_union_operand(n.kind, out, child, wlo, whi);
        }
        break;
    }
    case NodeKind::Intersection:
    case NodeKind::Difference: {
        if (n.wide >= 0) {
            evaluate_wide(n, ray, slab, wlo, whi, out);
            break;
        }
        // Early out: an empty first operand (or empty intersection operand) empties the node.
        Hits child;
        bool first = true;
        for (int c : n.children) {
            if (first) {
                evaluate(c, ray, slab, wlo, whi, out);
                first = false;
                if (out.spans.empty() && out.sheets.empty()) break;
                continue;
            }
            // An operand whose box the line meets only away from the result so far (by
            // more than the coincidence tolerance) cannot change it: an intersection is
            // then empty; a difference keeps its spans if the sweep would keep them as
            // they are (spans_settled) - its sheets are kept inside !child in any case.
            const Node& cn = nodes[std::size_t(c)];
            bool met = false;  // the line meets c's box near the result so far
            if (cn.finite && !cn.empty) {
                double lo, hi;
                crossing_window(out, lo, hi);
                met = slab.enter(cn.box, lo, hi) != kInf;
                if (!met) {
                    if (n.kind == NodeKind::Intersection) {
                        out.clear();
                        break;
                    }
                    if (spans_settled(out.spans)) continue;
                }
            }
            evaluate(c, ray, slab, wlo, whi, child, met);
            if (n.kind == NodeKind::Difference) {
                if (child.spans.empty() && child.sheets.empty()) continue;
                combine_difference(out, child);
            } else if (child.spans.empty() && child.sheets.empty()) {
                out.clear();
                break;
            } else {
                combine_intersection(out, child);
            }
            if (out.spans.empty() && out.sheets.empty()) break;
        }
        break;
    }
    }
    if (n.inverse) complement(out);
    if (!n.clips.empty()) {
        Hits clip;
        for (int c : n.clips) {
            if (out.spans.empty() && out.sheets.empty()) break;
            evaluate(c, ray, slab, -kInf, kInf, clip);
            apply_clip(out, clip);
        }
    }
}

// evaluate() of a wide union, merge or difference: the same operations in the same order as
// the plain loop, but operands are taken from the node's BVH. An operand the BVH does not
// offer has a box away from the line (union, merge) or from the spans so far (difference), so
// the plain loop would combine the result with no spans of it; that leaves the result as it
// is when it is settled (spans_settled), and then the operand is skipped. When it is not (a
// rounding-thin span or gap the sweep would remove), the operands are taken one by one, as
// in the plain loop, until it is settled again.
void CsgTree::evaluate_wide(const Node& n, const Ray& ray, const RaySlab& slab, double wlo, double whi,
                            Hits& out) const {
    const WideNode& w = wide[std::size_t(n.wide)];
    const bool diff = n.kind == NodeKind::Difference;
    std::size_t k = 0;  // next position in n.children
    if (diff) {
        evaluate(n.children[0], ray, slab, wlo, whi, out);
        if (out.spans.empty() && out.sheets.empty()) return;
        k = 1;
    } else {
        out.clear();
    }
    // Window of the candidates: the whole line for a union; for a difference the extent of
    // the minuend's crossings (later operands only shrink it), widened as the plain loop does.
    double lo = -kInf, hi = kInf;
    if (diff) crossing_window(out, lo, hi);
    thread_local std::vector<int> scratch;
    std::vector<int> cand;
    cand.swap(scratch);  // reuse the thread's buffer (evaluate_wide may nest)
    cand.clear();
    cand.insert(cand.end(), w.unbounded.begin(), w.unbounded.end());
    double thi = hi;
    w.bvh.traverse(slab, lo, thi, [&](int prim) {
        cand.push_back(w.position[std::size_t(prim)]);
        return true;
    });
    std::sort(cand.begin(), cand.end());
    Hits child;
    bool have_out = diff;  // a union's result starts with its first operand's hits
    std::size_t ci = 0;
    while (k < n.children.size()) {
        if (spans_settled(out.spans)) {
            while (ci < cand.size() && std::size_t(cand[ci]) < k) ++ci;
            if (ci == cand.size()) break;
            k = std::size_t(cand[ci]);
        }
        const int c = n.children[k];
        ++k;
        if (!have_out) {
            have_out = true;
            if (k == 1) {  // the first operand: its hits are the result so far
                evaluate(c, ray, slab, wlo, whi, out);
                continue;
            }
            // the operands before it were skipped: the plain loop's result is empty here
        }
        if (!diff) {
            evaluate(c, ray, slab, wlo, whi, child);
            combine_union_operand(n.kind, out, child, wlo, whi);
            continue;
        }
        // The plain difference loop's step, unchanged.
        const Node& cn = nodes[std::size_t(c)];
        bool met = false;
        if (cn.finite && !cn.empty) {
            double dlo, dhi;
            crossing_window(out, dlo, dhi);
            met = slab.enter(cn.box, dlo, dhi) != kInf;
            if (!met && spans_settled(out.spans)) continue;
        }
        evaluate(c, ray, slab, wlo, whi, child, met);
        if (child.spans.empty() && child.sheets.empty()) continue;
        combine_difference(out, child);
        if (out.spans.empty() && out.sheets.empty()) break;
    }
    cand.swap(scratch);
}

bool CsgTree::inside(int index, const Vec3& p) const {
    const Node& n = nodes[std::size_t(index)];
    // The box bounds the final volume (after inverse and clips).
    if (n.empty) return false;
    if (n.finite && !(p.x >= n.box.lo.x && p.x <= n.box.hi.x && p.y >= n.box.lo.y && p.y <= n.box.hi.y &&
                      p.z >= n.box.lo.z && p.z <= n.box.hi.z))
        return false;
    bool in = false;
    switch (n.kind) {
        case NodeKind::Leaf: in = shape_inside(n.leaf->shape, n.leaf->obj_point(p)); break;
        case NodeKind::Union:
        case NodeKind::Merge:
            for (int c : n.children)
                if (inside(c, p)) {
                    in = true;
                    break;
                }
            break;
        case NodeKind::Intersection:
            in = !n.children.empty();
            for (int c : n.children)
                if (!inside(c, p)) {
                    in = false;
                    break;
                }
            break;
        case NodeKind::Difference:
            in = !n.children.empty() && inside(n.children[0], p);
            for (std::size_t i = 1; in && i < n.children.size(); ++i)
                if (inside(n.children[i], p)) in = false;
            break;
        }
    if (n.inverse) in = !in;
    for (int c : n.clips)
        if (in && !inside(c, p)) in = false;
    return in;
}

// Half-spaces (world space) that contain the volume of node `index` (of its complement if
// `complemented`): a plane's, and through intersections, differences and the complement of a
// union those of the operands. Any subset of the true constraints is safe: their polytope
// holds the volume.
void CsgTree::collect_halfspaces(int index, bool complemented, std::vector<HalfSpace>& out) const {
    const Node& n = nodes[std::size_t(index)];
    // the volume is (inverse ? !X : X) * clips: its complement is convex only without clips
    if (complemented && !n.clips.empty()) return;
    for (int c : n.clips) collect_halfspaces(c, false, out);
    const bool flip = complemented != n.inverse;  // wanted: the complement of X
    switch (n.kind) {
    case NodeKind::Leaf:
        if (const auto* pl = std::get_if<PlaneShape>(&n.leaf->shape)) {
            // n.p_obj <= d with p_obj = inv3 p + inv_t
            const Vec3 nw = n.leaf->normal3 * pl->n;
            const double dw = pl->d - glm::dot(pl->n, n.leaf->inv_t);
            out.push_back(flip ? HalfSpace{-nw, -dw} : HalfSpace{nw, dw});
        }
        break;
    case NodeKind::Intersection:
        if (!flip)
            for (int c : n.children) collect_halfspaces(c, false, out);
        break;
    case NodeKind::Difference:
        if (!flip)
            for (std::size_t k = 0; k < n.children.size(); ++k) collect_halfspaces(n.children[k], k > 0, out);
        break;
    case NodeKind::Union:
    case NodeKind::Merge:
        if (flip)  // !(A + B) = !A * !B
            for (int c : n.children) collect_halfspaces(c, true, out);
        break;
    }
}

// Bounds (docs/povray-3.7.md §1, §8): union/merge = union of child boxes; intersection = intersection of
// the non-inverted children's boxes; difference = the first operand's box; inverse = infinite;
// clipped_by intersects with the clip objects' boxes.
void CsgTree::compute_bounds(int index) {
    Node& n = nodes[std::size_t(index)];
    AABB b;
    switch (n.kind) {
    case NodeKind::Leaf:
        b = shape_bounds(n.leaf->shape);
        if (!b.infinite()) b = transform_box(b, n.leaf->to_world);
        else b = AABB::everything();
        break;
    case NodeKind::Union:
    case NodeKind::Merge:
        for (int c : n.children) {
            compute_bounds(c);
            b.extend(nodes[std::size_t(c)].box);
        }
        break;
    case NodeKind::Intersection:
        b = AABB::everything();
        for (int c : n.children) {
            compute_bounds(c);
            b = intersect(b, nodes[std::size_t(c)].box);
        }
        break;
    case NodeKind::Difference:
        for (int c : n.children) compute_bounds(c);
        b = n.children.empty() ? AABB{} : nodes[std::size_t(n.children[0])].box;
        break;
    }
    if (n.inverse) b = AABB::everything();
    for (int c : n.clips) {
        compute_bounds(c);
        b = intersect(b, nodes[std::size_t(c)].box);
    }
    // Better than POV-Ray: planes among the operands cut the box down to their polytope's
    // (an intersection of planes alone, a prism, is bounded instead of infinite).
    if (n.kind != NodeKind::Leaf || !n.clips.empty()) {
        std::vector<HalfSpace> hs;
        collect_halfspaces(index, false, hs);
        if (!hs.empty()) b = halfspace_bounds(hs, b);
    }
    if (b.empty()) {
        n.box = b;
        n.finite = true;
        n.empty = true;  // nothing to hit
        return;
    }
    n.finite = !b.infinite();
    n.box = n.finite ? padded(b) : b;
    build_wide(index);
}

void CsgTree::build_wide(int index) {
    Node& n = nodes[std::size_t(index)];
    n.wide = -1;
    const bool diff = n.kind == NodeKind::Difference;
    if (!(n.kind == NodeKind::Union || n.kind == NodeKind::Merge || diff)) return;
    if (n.children.size() < kWideChildren) return;
    WideNode w;
    std::vector<AABB> boxes;
    for (std::size_t k = diff ? 1 : 0; k < n.children.size(); ++k) {
        const Node& c = nodes[std::size_t(n.children[k])];
        if (c.empty) continue;  // no crossings: the plain loop combines nothing for it either
        if (!c.finite) {
            w.unbounded.push_back(int(k));
            continue;
        }
        boxes.push_back(c.box);
        w.position.push_back(int(k));
    }
    w.bvh.build(boxes, 2);
    n.wide = int(wide.size());
    wide.push_back(std::move(w));
}

AABB transform_box(const AABB& b, const Transform& t) {
    if (b.empty()) return b;
    if (t.identity) return b;
    AABB r;
    for (int i = 0; i < 8; ++i) {
        const Vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
        r.extend(t.point(c));
    }
    return r;
}

}  // namespace pov::trace
