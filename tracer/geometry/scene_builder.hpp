#pragma once
// Turns a parsed Scene into the render form: top-level unions flattened into separate
// solids, transforms composed down to the leaves, texture/interior/flags pushed down to
// children that lack them, defaults filled in.
#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "scene/scene.hpp"
#include "tracer/geometry/csg_tree.hpp"
#include "tracer/texture/material.hpp"

namespace pov::trace {

class MeshAccel;

// One independently shaded region: a primitive or a merge/intersection/difference (or an
// inverse or clipped union) as a whole. Its index is the solid_id of its crossings.
struct Solid {
    int node = -1;
    int id = -1;
    const SurfaceInfo* info = nullptr;
    AABB box = AABB::everything();  // world, padded
    bool finite = false;
    bool empty = false;
    std::vector<int> bounds;  // bounded_by nodes
};

struct BuiltScene {
    CsgTree tree;
    std::vector<Solid> solids;
    std::deque<SurfaceInfo> infos;  // stable addresses
    Texture default_texture;        // black pigment, default finish
    Interior default_interior;
    std::vector<std::shared_ptr<const void>> keep_alive;  // textures/interiors the infos point at
    std::unique_ptr<tex::TexturePool> textures;  // the prepared textures the infos point at
    std::map<const MeshData*, std::shared_ptr<const MeshAccel>> meshes;
};

void build_scene(const Scene& scene, BuiltScene& out);

}  // namespace pov::trace
