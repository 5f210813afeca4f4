#pragma once
// A binary BVH over finite boxes: binned SAH build (Wald 2007), flat depth-first nodes
// (left child follows its parent), ordered front-to-back traversal with an explicit stack.
#include <cstdint>
#include <vector>

#include "tracer/geometry/aabb.hpp"

namespace pov::trace {

struct BvhNode {
    AABB box;
    int index = 0;  // inner: right child; leaf: first entry in Bvh::order
    int count = 0;  // 0 for inner nodes
};

class Bvh {
public:
    // boxes must be finite and non-empty. Leaves hold at most `max_leaf` entries.
    void build(const std::vector<AABB>& boxes, int max_leaf = 4);
    bool empty() const { return nodes_.empty(); }
    const std::vector<int>& order() const { return order_; }
    AABB bounds() const { return nodes_.empty() ? AABB{} : nodes_[0].box; }

    // Calls visit(prim) for every primitive whose box the segment [tlo, thi] enters,
    // nearest boxes first. visit may lower thi (closest-hit queries); it returns false to stop.
    // Returns false if stopped.
    template <class F>
    bool traverse(const RaySlab& ray, double tlo, double& thi, F&& visit) const {
        if (nodes_.empty()) return true;
        int stack[64];
        double stack_t[64];
        int sp = 0;
        int node = 0;
        double tn = ray.enter(nodes_[0].box, tlo, thi);
        if (tn == kInf) return true;
        for (;;) {
            const BvhNode& n = nodes_[std::size_t(node)];
            if (tn <= thi) {
                if (n.count > 0) {
                    for (int i = 0; i < n.count; ++i)
                        if (!visit(order_[std::size_t(n.index + i)])) return false;
                } else {
                    const int l = node + 1, r = n.index;
                    const double tl = ray.enter(nodes_[std::size_t(l)].box, tlo, thi);
                    const double tr = ray.enter(nodes_[std::size_t(r)].box, tlo, thi);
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

private:
    int build_node(const std::vector<AABB>& boxes, const std::vector<Vec3>& centers, int begin, int end,
                   int max_leaf, int depth);
    std::vector<BvhNode> nodes_;
    std::vector<int> order_;
};

}  // namespace pov::trace
