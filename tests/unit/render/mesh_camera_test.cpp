// mesh_camera: which face each pixel's ray leaves from and in which direction, for the four
// distribution types, against the faces' own geometry (docs/atmosphere.md, "mesh_camera").
#include <catch2/catch.hpp>

#include <cmath>

#include "scene/object.hpp"
#include "tracer/render/camera_rays.hpp"
#include "tracer/render/mesh_camera.hpp"

using namespace pov;
using namespace pov::trace;

namespace {
// A mesh of n faces in a row: face i is p1 = (i, y, 0), p2 = (i + 1, y, 0), p3 = (i, y + 1, 0)
// (exact in single precision); its normal (p3 - p1) x (p2 - p1) = y x x = -z.
std::shared_ptr<MeshData> strip(int n, double y = 0.0) {
    auto d = std::make_shared<MeshData>();
    for (int i = 0; i < n; ++i) {
        const int b = int(d->vertices.size());
        d->vertices.push_back(Vec3(i, y, 0.0));
        d->vertices.push_back(Vec3(i + 1, y, 0.0));
        d->vertices.push_back(Vec3(i, y + 1, 0.0));
        MeshData::Face f;
        f.v[0] = b;
        f.v[1] = b + 1;
        f.v[2] = b + 2;
        d->faces.push_back(f);
    }
    return d;
}
Vec3 centroid(int i, double y = 0.0) { return Vec3(i + 1.0 / 3.0, y + 1.0 / 3.0, 0.0); }

void check_vec(const Vec3& a, const Vec3& b, double tol = 1e-9) {
    CHECK(a.x == Approx(b.x).margin(tol));
    CHECK(a.y == Approx(b.y).margin(tol));
    CHECK(a.z == Approx(b.z).margin(tol));
}

MeshCamera camera(int rays, int dist, std::vector<std::shared_ptr<MeshData>> meshes) {
    MeshCamera mc;
    mc.rays_per_pixel = rays;
    mc.distribution = dist;
    for (auto& m : meshes) mc.meshes.push_back({m, Transform{}});
    return mc;
}
}  // namespace

TEST_CASE("mesh_camera 0: face = row x width + column of the shifted, clamped position") {
    // The normal of p1=(i,0,0), p2=(i+1,0,0), p3=(i,1,0): (p3-p1) x (p2-p1) = y x x = -z.
    const MeshCamera mc = camera(1, 0, {strip(10)});
    MeshCameraRays rays(mc, 4, 3, 0.0, false);
    Ray r;
    // Pixel (2, 0): POV-Ray's x + 1/2 = 2.5 -> column 2, y - 1/2 clamped to 0 -> row 0: face 2.
    REQUIRE(rays.ray(2.0, 0.0, 0, r));
    check_vec(r.origin, centroid(2));
    check_vec(glm::normalize(r.dir), Vec3(0, 0, -1));
    // Row 1 also reads face row 0 (y - 1/2 = 0.5 truncates to 0), row 2 reads row 1.
    REQUIRE(rays.ray(3.0, 1.0, 0, r));
    check_vec(r.origin, centroid(3));
    REQUIRE(rays.ray(1.0, 2.0, 0, r));
    check_vec(r.origin, centroid(4 + 1));
    // The last column clamps to width - 1.
    REQUIRE(rays.ray(3.4, 0.0, 0, r));
    check_vec(r.origin, centroid(3));
    // Face 4 * 2 + 3 = 11 does not exist: no ray.
    CHECK_FALSE(rays.ray(3.0, 3.0, 0, r));
}

TEST_CASE("mesh_camera 0: ray n comes from mesh n, the location z offsets, direction z < 0 reverses") {
    const MeshCamera mc = camera(2, 0, {strip(4), strip(4, 5.0)});
    MeshCameraRays rays(mc, 4, 1, 0.25, true);
    Ray r;
    REQUIRE(rays.ray(1.0, 0.0, 1, r));
    // centroid + 0.25 along the face normal (-z), then turned round (+z)
    check_vec(r.origin, centroid(1, 5.0) + Vec3(0, 0, -0.25));
    check_vec(glm::normalize(r.dir), Vec3(0, 0, 1));
    REQUIRE(rays.ray(1.0, 0.0, 0, r));
    check_vec(r.origin, centroid(1) + Vec3(0, 0, -0.25));
}

TEST_CASE("mesh_camera: the mesh's transformation moves the origin and turns the normal") {
    MeshCamera mc = camera(1, 0, {strip(2)});
    mc.meshes[0].transform = Transform::rotate(Vec3(0, 90, 0)).then(Transform::translate(Vec3(0, 0, 10)));
    MeshCameraRays rays(mc, 2, 1, 0.0, false);
    Ray r;
    REQUIRE(rays.ray(1.0, 0.0, 0, r));
    const Vec3 expect_o = mc.meshes[0].transform.point(centroid(1));
    check_vec(r.origin, expect_o);
    // rotate y 90 takes -z to -x (POV-Ray's left-handed rotation: z -> x)
    check_vec(glm::normalize(r.dir), glm::normalize(mc.meshes[0].transform.normal(Vec3(0, 0, -1))));
    CHECK(std::abs(glm::normalize(r.dir).x) == Approx(1.0));
}

TEST_CASE("mesh_camera 1: the meshes' faces form one list, only the first ray finds a face") {
    const MeshCamera mc = camera(2, 1, {strip(3), strip(5, 7.0)});
    MeshCameraRays rays(mc, 4, 2, 0.0, false);
    Ray r;
    REQUIRE(rays.ray(2.0, 0.0, 0, r));  // face 2: mesh 0
    check_vec(r.origin, centroid(2));
    REQUIRE(rays.ray(3.0, 0.0, 0, r));  // face 3: mesh 1, its face 0
    check_vec(r.origin, centroid(0, 7.0));
    REQUIRE(rays.ray(3.0, 2.0, 0, r));  // row 1 (from y = 2), face 4 + 3 = 7: mesh 1 face 4
    check_vec(r.origin, centroid(4, 7.0));
    CHECK_FALSE(rays.ray(0.0, 0.0, 1, r));  // POV-Ray adds rays x faces: beyond the list
}

TEST_CASE("mesh_camera 2: meshes side by side, the face index uses the image column") {
    const MeshCamera mc = camera(1, 2, {strip(20), strip(20, 3.0)});
    MeshCameraRays rays(mc, 8, 2, 0.0, false);  // bands of 4 columns
    Ray r;
    REQUIRE(rays.ray(1.0, 0.0, 0, r));  // column 1 -> mesh 0, face 1
    check_vec(r.origin, centroid(1));
    REQUIRE(rays.ray(5.0, 0.0, 0, r));  // column 5 -> mesh 1, face 0 * 4 + 5
    check_vec(r.origin, centroid(5, 3.0));
    REQUIRE(rays.ray(6.0, 2.0, 0, r));  // row 1: face 1 * 4 + 6 = 10 of mesh 1
    check_vec(r.origin, centroid(10, 3.0));
}

TEST_CASE("mesh_camera 3: the face whose uv triangle holds the pixel, at the barycentric point, smooth normals") {
    auto d = std::make_shared<MeshData>();
    // One square (0..2 x 0..2 at z = 0) of two triangles with uv = xy / 2.
    d->vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0)};
    d->uvs = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
    d->normals = {Vec3(-1, -1, 4), Vec3(1, -1, 4), Vec3(1, 1, 4), Vec3(-1, 1, 4)};
    for (auto tri : {std::array<int, 3>{0, 2, 1}, std::array<int, 3>{0, 3, 2}}) {
        MeshData::Face f;
        for (int k = 0; k < 3; ++k) f.v[k] = f.uv[k] = f.n[k] = tri[size_t(k)];
        d->faces.push_back(f);
    }
    MeshCamera mc = camera(1, 3, {d});
    MeshCameraRays flat(mc, 10, 10, 0.0, false);
    mc.smooth = true;
    MeshCameraRays smooth(mc, 10, 10, 0.0, false);
    Ray r;
    // Pixel (6, 2): x = 6.5 -> u = 6 / 10; y = 1.5 -> v = 1 - 2 / 10.
    const double u = 0.6, v = 0.8;
    REQUIRE(flat.ray(6.0, 2.0, 0, r));
    check_vec(r.origin, Vec3(2 * u, 2 * v, 0.0), 1e-6);
    // face normal of (0,0,0), (0,2,0), (2,2,0): (p3 - p1) x (p2 - p1) = (2,2,0) x (0,2,0) = +z
    check_vec(glm::normalize(r.dir), Vec3(0, 0, 1));
    REQUIRE(smooth.ray(6.0, 2.0, 0, r));
    // v > u: the second triangle (0, 3, 2); barycentric weights from the uv point
    const Vec3 n0 = glm::normalize(Vec3(-1, -1, 4)), n3 = glm::normalize(Vec3(-1, 1, 4)),
               n2 = glm::normalize(Vec3(1, 1, 4));
    const double b3 = v - u, b2 = u, b0 = 1.0 - v;  // p = b0 p0 + b3 p3 + b2 p2
    check_vec(glm::normalize(r.dir), glm::normalize(b0 * n0 + b3 * n3 + b2 * n2), 1e-6);
    // Outside every uv triangle: no ray.
    auto half = std::make_shared<MeshData>(*d);
    half->faces.pop_back();
    MeshCamera mh = camera(1, 3, {half});
    MeshCameraRays one(mh, 10, 10, 0.0, false);
    CHECK_FALSE(one.ray(2.0, 2.0, 0, r));  // u = 0.2, v = 0.8: in the removed half
}

TEST_CASE("mesh_camera: zero-area triangles are not faces (POV-Ray drops them)") {
    auto d = strip(3);
    d->vertices[4] = d->vertices[3];  // face 1 collapses to a line
    const MeshCamera mc = camera(1, 0, {d});
    MeshCameraRays rays(mc, 3, 1, 0.0, false);
    Ray r;
    REQUIRE(rays.ray(1.0, 0.0, 0, r));  // face index 1 is now the third triangle
    check_vec(r.origin, centroid(2));
    CHECK_FALSE(rays.ray(2.0, 0.0, 0, r));
}

TEST_CASE("CameraRays: a mesh camera's rays are unit length, with its ray count and distance") {
    Camera c;
    c.kind = Camera::Kind::Mesh;
    auto mc = std::make_shared<MeshCamera>(camera(2, 0, {strip(4), strip(4)}));
    mc->max_distance = 7.5;
    c.mesh = mc;
    CameraRays rays(c, 4, 2);
    CHECK(rays.mesh());
    CHECK(rays.moving_origin());
    CHECK(rays.rays_per_pixel() == 2);
    CHECK(rays.max_distance() == 7.5);
    Ray r;
    REQUIRE(rays.mesh_ray(0.0, 0.0, 1, r));
    CHECK(glm::length(r.dir) == Approx(1.0));
    CHECK_FALSE(rays.mesh_ray(0.0, 5.0, 0, r));  // clamped to row 1: face 4, none
}
