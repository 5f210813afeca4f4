#pragma once
// A binary BVH over finite boxes: binned SAH build (Wald 2007), flat depth-first nodes
// (left child follows its parent), ordered front-to-back traversal with an explicit stack.
#include <cstdint>
#include <vector>

#include "tracer/geometry/aabb.hpp"

namespace pov::trace {

struct BvhNode {
    // The padded box as lo.x, lo.y, lo.z, hi.x, hi.y, hi.z: the ray's direction signs pick
    // each axis' near and far side by index (BvhRay), so the test needs no swap.
    double b[6] = {kInf, kInf, kInf, -kInf, -kInf, -kInf};
    int index = 0;  // inner: right child; leaf: first entry in Bvh::order
    int count = 0;  // 0 for inner nodes
};

// Per-ray data of the node test: RaySlab's origin and reciprocals, and per axis the offset
// (0 or 3) of the near side in BvhNode::b. Node boxes are finite, so the near side's
// distance never exceeds the far side's and this gives RaySlab::enter's result bit for bit
// (same subtractions and products, same NaN rule: a NaN distance constrains nothing)
// without its data-dependent swaps. (The one exception, a subnormal direction component
// whose reciprocal is infinite with the origin exactly on a box side, can only widen a test.)
struct BvhRay {
    double ox, oy, oz, ix, iy, iz;
    int nx, ny, nz;  // index in BvhNode::b of each axis' near side (far side: 3 - n + 2 axis)
    explicit BvhRay(const RaySlab& s)
        : ox(s.o.x), oy(s.o.y), oz(s.o.z), ix(s.inv.x), iy(s.inv.y), iz(s.inv.z),
          nx(s.inv.x < 0.0 ? 3 : 0), ny(s.inv.y < 0.0 ? 4 : 1), nz(s.inv.z < 0.0 ? 5 : 2) {}
    double enter(const BvhNode& n, double tlo, double thi) const {
        const double* b = n.b;
        const double xn = (b[nx] - ox) * ix, xf = (b[3 - nx] - ox) * ix;
        const double yn = (b[ny] - oy) * iy, yf = (b[5 - ny] - oy) * iy;
        const double zn = (b[nz] - oz) * iz, zf = (b[7 - nz] - oz) * iz;
        tlo = xn > tlo ? xn : tlo;
        thi = xf < thi ? xf : thi;
        tlo = yn > tlo ? yn : tlo;
        thi = yf < thi ? yf : thi;
        tlo = zn > tlo ? zn : tlo;
        thi = zf < thi ? zf : thi;
        return tlo <= thi ? tlo : kInf;
    }
};

class Bvh {
public:
    // boxes should be finite and non-empty; a non-finite one (a degenerate primitive) is
    // accepted and only widens the nodes above it. Leaves hold at most `max_leaf` entries.
    void build(const std::vector<AABB>& boxes, int max_leaf = 4);
    bool empty() const { return nodes_.empty(); }
    const std::vector<int>& order() const { return order_; }
    AABB bounds() const {
        if (nodes_.empty()) return AABB{};
        const double* b = nodes_[0].b;
        return AABB{Vec3(b[0], b[1], b[2]), Vec3(b[3], b[4], b[5])};
    }

    // Calls visit(prim) for every primitive whose box the segment [tlo, thi] enters,
    // nearest boxes first. visit may lower thi (closest-hit queries); it returns false to stop.
    // Returns false if stopped.
    template <class F>
    bool traverse(const RaySlab& slab, double tlo, double& thi, F&& visit) const {
        if (nodes_.empty()) return true;
        return traverse(BvhRay(slab), tlo, thi, visit);
    }
    template <class F>
    bool traverse(const BvhRay& ray, double tlo, double& thi, F&& visit) const {
        if (nodes_.empty()) return true;
        int stack[64];
        double stack_t[64];
        int sp = 0;
        int node = 0;
        double tn = ray.enter(nodes_[0], tlo, thi);
        if (tn == kInf) return true;
        for (;;) {
            const BvhNode& n = nodes_[std::size_t(node)];
            if (tn <= thi) {
                if (n.count > 0) {
                    for (int i = 0; i < n.count; ++i)
                        if (!visit(order_[std::size_t(n.index + i)])) return false;
                } else {
                    const int l = node + 1, r = n.index;
                    const double tl = ray.enter(nodes_[std::size_t(l)], tlo, thi);
                    const double tr = ray.enter(nodes_[std::size_t(r)], tlo, thi);
                    if (tl != kInf && tr != kInf) {
                        const bool left_first = tl <= tr;
                        stack[sp] = left_first ? r : l;
                        stack_t[sp++] = left_first ? tr : tl;
                        node = left_first ? l : r;
                        tn = left_first ? tl : tr;
                        continue;
                    }
                    if (tl != kInf) {
                        node = l;
                        tn = tl;
                        continue;
                    }
                    if (tr != kInf) {
                        node = r;
                        tn = tr;
                        continue;
                    }
                }
            }
            if (sp == 0) return true;
            node = stack[--sp];
            tn = stack_t[sp];
        }
    }

    // Calls visit(prim) for every primitive in a leaf whose node boxes all hold p (the boxes
    // of the primitives themselves are not tested), in no particular order.
    template <class F>
    void visit_containing(const Vec3& p, F&& visit) const {
        if (nodes_.empty()) return;
        int stack[64];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            const BvhNode& n = nodes_[std::size_t(stack[--sp])];
            const double* b = n.b;
            if (!(p.x >= b[0] && p.y >= b[1] && p.z >= b[2] && p.x <= b[3] && p.y <= b[4] && p.z <= b[5])) continue;
            if (n.count > 0) {
                for (int i = 0; i < n.count; ++i) visit(order_[std::size_t(n.index + i)]);
            } else {
                stack[sp++] = n.index;
                stack[sp++] = int(&n - nodes_.data()) + 1;
            }
        }
    }

private:
    int build_node(const std::vector<AABB>& boxes, const std::vector<Vec3>& centers, int begin, int end,
                   int max_leaf, int depth);
    std::vector<BvhNode> nodes_;
    std::vector<int> order_;
};

}  // namespace pov::trace
