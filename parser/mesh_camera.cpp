// mesh_camera { rays_per_pixel, distribution_type [, max_distance] mesh{...}... [smooth] }
// inside a camera block, with POV-Ray 3.7's checks (docs/atmosphere.md, "mesh_camera").
#include "parser/parser.hpp"

namespace pov::parse {

std::shared_ptr<const MeshCamera> Parser::parse_mesh_camera(const Token& kw) {
    const Token open = expect('{', "after mesh_camera");
    DepthGuard guard(*this, open);
    auto mc = std::make_shared<MeshCamera>();
    // POV-Ray reads the numbers one after the other: a comma there stops its parser.
    auto no_comma = [&] {
        const Token& c = peek();
        if (c.is(',')) error(c, "no comma in mesh_camera: write its numbers one after the other (mesh_camera { 1 0 mesh {...} })");
    };

    // POV-Ray converts both numbers to unsigned integers (truncating).
    Token at = peek();
    mc->rays_per_pixel = whole(parse_float(), at, "mesh_camera rays per pixel", -1000000, 1000000);
    if (mc->rays_per_pixel <= 0) error(at, "mesh_camera: rays per pixel must be at least 1");
    no_comma();
    at = peek();
    mc->distribution = whole(parse_float(), at, "mesh_camera distribution type", -1000000, 1000000);
    if (mc->distribution < 0 || mc->distribution > 3)
        error(at, "mesh_camera: unknown distribution type " + std::to_string(mc->distribution) + " (valid: 0 to 3)");
    if ((mc->distribution == 2 || mc->distribution == 3) && mc->rays_per_pixel != 1)
        error(at, "mesh_camera: rays per pixel must be 1 for distribution type " + std::to_string(mc->distribution));
    no_comma();
    if (starts_expression(peek())) {
        mc->max_distance = parse_float();
        no_comma();
    }

    for (;;) {
        const Token t = next();
        if (t.is(Kw::k_mesh) || t.is(Kw::k_mesh2)) {
            const auto ov = parse_object(t);
            const auto* m = std::get_if<Mesh>(&ov->obj.geometry);
            if (!m || !m->data) error(t, "mesh_camera: expected a mesh");
            mc->meshes.push_back({m->data, ov->obj.transform});
            continue;
        }
        if (t.is(Kw::k_smooth)) {
            if (mc->distribution != 3) error(t, "mesh_camera: smooth can only be used with distribution type 3");
            mc->smooth = true;
            expect('}', "after smooth in mesh_camera");
            break;
        }
        if (t.is('}')) break;
        error(t, "unexpected '" + t.text + "' in mesh_camera (expected mesh, mesh2, smooth or '}')");
    }
    if (mc->meshes.empty()) error(kw, "mesh_camera needs at least one mesh or mesh2");
    if (mc->distribution == 0 && size_t(mc->rays_per_pixel) > mc->meshes.size())
        error(kw, "mesh_camera: distribution type 0 needs at least as many meshes as rays per pixel (" +
                      std::to_string(mc->rays_per_pixel) + ")");
    if (mc->distribution == 3 && mc->meshes.size() > 1)
        warning(kw, "mesh_camera: distribution type 3 uses the first mesh only; the others are ignored, as in POV-Ray");
    return mc;
}

}  // namespace pov::parse
