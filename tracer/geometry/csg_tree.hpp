#pragma once
// The prepared object tree: leaves (a shape with its world transform and surface info) and
// CSG nodes evaluated as interval lists along whole ray lines (see spans.hpp).
#include <deque>
#include <vector>

#include "tracer/geometry/bvh.hpp"
#include "tracer/geometry/halfspace_bounds.hpp"
#include "tracer/geometry/ray.hpp"
#include "tracer/geometry/shapes.hpp"

namespace pov::trace {

struct Leaf {
    Shape shape;
    Transform to_world;        // object -> world (includes any canonical shape frame)
    glm::dmat3 inv3{1.0};      // world -> object, linear part
    Vec3 inv_t{0.0};           // world -> object, translation
    glm::dmat3 normal3{1.0};   // inverse transpose: object normals -> world normals
    bool identity = true;
    const SurfaceInfo* info = nullptr;
    std::vector<const SurfaceInfo*> face_info;  // meshes: one per MeshData::textures entry

    void set_transform(const Transform& t) {
        to_world = t;
        identity = t.identity;
        inv3 = glm::dmat3(t.inv);
        inv_t = Vec3(t.inv[3]);
        normal3 = glm::transpose(glm::dmat3(t.inv));
    }
    Vec3 obj_point(const Vec3& p) const { return identity ? p : inv3 * p + inv_t; }
    Vec3 obj_vector(const Vec3& v) const { return identity ? v : inv3 * v; }
    const SurfaceInfo* info_for(int part) const;
    // Meshes with three textures on face `part`: fills the hit's corner surfaces and weights
    // at object-space point op (see SurfaceHit::corner_count); otherwise sets corner_count 0.
    void corner_infos(int part, const Vec3& op, SurfaceHit& hit) const;
};

// Operators. A union nested inside another CSG keeps, as POV-Ray does, the surfaces of one
// child that lie inside another child: its volume is the union of the children's, and those
// surfaces are inner crossings (see Sheet in spans.hpp) that the enclosing operators keep or
// drop by their inside rules; an inverse (or being subtracted) drops them, as POV-Ray's
// inverse turns the union into an intersection. A top-level union is split into separate
// solids first. Semantics that differ from POV-Ray on purpose (documented simplifications):
//  - inverse complements the volume and flips every surface normal (POV-Ray's De Morgan
//    morph gives the same volume); thin surfaces (sheets) are unchanged by inverse.
//  - difference {A B C} = A * !B * !C.
//  - bounded_by acts only on top-level solids (a cull of the whole solid); on objects nested
//    in CSG it is ignored, since a correct bound never changes the image.
enum class NodeKind { Leaf, Union, Merge, Intersection, Difference };

struct Node {
    NodeKind kind = NodeKind::Leaf;
    const Leaf* leaf = nullptr;
    std::vector<int> children;
    std::vector<int> clips;  // clipped_by objects (world space nodes)
    bool inverse = false;
    AABB box = AABB::everything();  // world bounds of this node's crossings (padded)
    bool finite = false;
    bool empty = false;  // the bounds prove the node has no volume and no surface
    int wide = -1;       // index into CsgTree::wide for unions, merges, differences of many children
};

// A BVH over the children of a wide union/merge (all children) or difference (the subtracted
// ones), so that a ray meets only the children along it instead of testing every child's box
// (a box minus 200 spheres: 200 box tests per ray before).
struct WideNode {
    Bvh bvh;                     // over the finite, non-empty operands
    std::vector<int> position;   // bvh primitive -> position in Node::children
    std::vector<int> unbounded;  // positions of infinite operands (always candidates)
};

class CsgTree {
public:
    std::vector<Node> nodes;
    std::deque<Leaf> leaves;  // stable addresses: boundaries point at leaves
    std::vector<WideNode> wide;
    static constexpr std::size_t kWideChildren = 8;  // operands from which a node gets a WideNode

    // All spans/sheets of `node` along the whole line of `ray` (sheets restricted to [wlo, whi]).
    // box_met: the caller has already found the line meeting nodes[node].box (this very box,
    // by RaySlab::enter or a bit-identical test such as BvhRay::enter) within some window; the
    // node's own whole-line box test is then skipped (it cannot fail).
    void evaluate(int node, const Ray& ray, const RaySlab& slab, double wlo, double whi, Hits& out,
                  bool box_met = false) const;
    bool inside(int node, const Vec3& p) const;
    // World bounds, computed bottom-up with POV-Ray's rules (see csg_tree.cpp).
    void compute_bounds(int node);

private:
    void build_wide(int node);
    void collect_halfspaces(int node, bool complemented, std::vector<HalfSpace>& out) const;
    void evaluate_wide(const Node& n, const Ray& ray, const RaySlab& slab, double wlo, double whi, Hits& out) const;
};

}  // namespace pov::trace
