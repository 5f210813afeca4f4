#include "tracer/geometry/bvh.hpp"

#include <algorithm>
#include <cmath>

namespace pov::trace {

void Bvh::build(const std::vector<AABB>& boxes, int max_leaf) {
    nodes_.clear();
    order_.resize(boxes.size());
    if (boxes.empty()) return;
    std::vector<Vec3> centers(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        order_[i] = int(i);
        centers[i] = boxes[i].center();
        // A box with an infinite or NaN side (a mesh vertex computed as 1/0) has no usable
        // centre: binning it would turn NaN into an int and sorting it breaks the ordering.
        // It is binned at the origin; its node boxes only widen (the node test lets NaN pass).
        for (int a = 0; a < 3; ++a)
            if (!std::isfinite(centers[i][a])) centers[i][a] = 0.0;
    }
    nodes_.reserve(2 * boxes.size());
    build_node(boxes, centers, 0, int(boxes.size()), max_leaf, 0);
}

// Binned SAH: 12 bins along the widest centroid axis; a leaf when splitting costs more
// than intersecting everything (traversal cost 1, primitive cost 1) or depth runs out.
int Bvh::build_node(const std::vector<AABB>& boxes, const std::vector<Vec3>& centers, int begin, int end,
                    int max_leaf, int depth) {
    const int me = int(nodes_.size());
    nodes_.push_back({});
    AABB box, cbox;
    for (int i = begin; i < end; ++i) {
        box.extend(boxes[std::size_t(order_[std::size_t(i)])]);
        cbox.extend(centers[std::size_t(order_[std::size_t(i)])]);
    }
    const AABB pb = padded(box);
    for (int i = 0; i < 3; ++i) {
        nodes_[std::size_t(me)].b[i] = pb.lo[i];
        nodes_[std::size_t(me)].b[3 + i] = pb.hi[i];
    }
    const int n = end - begin;
    auto make_leaf = [&] {
        nodes_[std::size_t(me)].index = begin;
        nodes_[std::size_t(me)].count = n;
        return me;
    };
    if (n <= 1 || depth >= 60) return make_leaf();

    const Vec3 ext = cbox.hi - cbox.lo;
    const int axis = (ext.x >= ext.y && ext.x >= ext.z) ? 0 : (ext.y >= ext.z ? 1 : 2);
    int mid = begin + n / 2;
    if (ext[axis] > 0.0) {
        constexpr int kBins = 12;
        AABB bin_box[kBins];
        int bin_count[kBins] = {};
        const double scale = kBins / ext[axis];
        auto bin_of = [&](int prim) {
            const int b = int((centers[std::size_t(prim)][axis] - cbox.lo[axis]) * scale);
            return std::clamp(b, 0, kBins - 1);
        };
        for (int i = begin; i < end; ++i) {
            const int p = order_[std::size_t(i)];
            const int b = bin_of(p);
            ++bin_count[b];
            bin_box[b].extend(boxes[std::size_t(p)]);
        }
        double right_area[kBins];
        int right_count[kBins];
        AABB acc;
        int cnt = 0;
        for (int b = kBins - 1; b > 0; --b) {
            acc.extend(bin_box[b]);
            cnt += bin_count[b];
            right_area[b] = acc.area();
            right_count[b] = cnt;
        }
        double best = kInf;
        int best_split = -1;
        acc = AABB{};
        cnt = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            acc.extend(bin_box[b]);
            cnt += bin_count[b];
            if (cnt == 0 || right_count[b + 1] == 0) continue;
            const double cost = acc.area() * cnt + right_area[b + 1] * right_count[b + 1];
            if (cost < best) {
                best = cost;
                best_split = b;
            }
        }
        const double leaf_cost = box.area() * n;
        if (best_split < 0 || (n <= max_leaf && best + box.area() >= leaf_cost)) {
            if (n <= max_leaf) return make_leaf();
        }
        bool median = best_split < 0;
        if (!median) {
            auto it = std::partition(order_.begin() + begin, order_.begin() + end,
                                     [&](int p) { return bin_of(p) <= best_split; });
            mid = int(it - order_.begin());
            median = (mid == begin || mid == end);
        }
        if (median) {
            mid = begin + n / 2;
            std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                             [&](int a, int b) { return centers[std::size_t(a)][axis] < centers[std::size_t(b)][axis]; });
        }
    } else if (n <= max_leaf) {
        return make_leaf();
    }
    build_node(boxes, centers, begin, mid, max_leaf, depth + 1);
    const int right = build_node(boxes, centers, mid, end, max_leaf, depth + 1);
    nodes_[std::size_t(me)].index = right;
    nodes_[std::size_t(me)].count = 0;
    return me;
}

}  // namespace pov::trace
