"""A few hundred objects: a 20 x 15 grid of linked duplicates (shared mesh) in three materials
(three meshes, each shared by a hundred objects)."""
import bpy


def build(kit):
    kit.clear_scene(keep_light=True)
    mats = [kit.material("M%d" % i, c) for i, c in
            enumerate(((0.8, 0.2, 0.2), (0.2, 0.7, 0.3), (0.2, 0.3, 0.8)))]
    protos = []
    for m in mats:
        bpy.ops.mesh.primitive_uv_sphere_add(radius=0.22, segments=12, ring_count=6)
        proto = bpy.context.active_object
        bpy.ops.object.shade_smooth()
        proto.data.materials.append(m)
        protos.append(proto)
    coll = bpy.context.scene.collection
    for j in range(15):
        for i in range(20):
            k = (i + j) % 3
            # the first of each material is the original, the others linked duplicates (Alt+D)
            ob = protos[k] if (i, j) in ((0, 0), (1, 0), (2, 0)) else protos[k].copy()
            ob.location = (-4.75 + 0.5 * i, -3.5 + 0.5 * j, 0.22 + 0.1 * ((i * 7 + j * 3) % 5))
            if ob.name not in coll.objects:
                coll.objects.link(ob)
    kit.add_floor()
    kit.point_camera((0.0, -11.0, 7.0), (0.0, 0.0, 0.0))
