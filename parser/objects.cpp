// Shapes, CSG, object modifiers, meshes and light sources.
#include <array>
#include <cmath>
#include <unordered_map>

#include "parser/parser.hpp"
#include "parser/shapes.hpp"

namespace pov::parse {

namespace {
using TexCache = std::unordered_map<const Texture*, std::shared_ptr<const Texture>>;

bool texture_needs_transform(const Texture& t) {
    if (t.patterned()) return true;
    for (const auto& l : t.layers)
        if ((l.pigment && !l.pigment->solid()) || l.normal) return true;
    return false;
}

void transform_texture(std::shared_ptr<const Texture>& tex, const Transform& t, TexCache& cache) {
    if (!tex || !texture_needs_transform(*tex)) return;
    auto it = cache.find(tex.get());
    if (it != cache.end()) {
        tex = it->second;
        return;
    }
    auto copy = std::make_shared<Texture>(*tex);
    transform_layers(*copy, t);
    cache[tex.get()] = copy;
    tex = copy;
}

// Textures are kept in world space; an object's transform carries the textures of
// the object and of all its CSG children along (POV-Ray's Transform_Object).
using InteriorCache = std::unordered_map<const Interior*, std::shared_ptr<const Interior>>;

// Interior media densities move with the object (POV-Ray's Transform_Interior); children
// sharing an interior keep sharing the moved one.
void transform_interior(std::shared_ptr<const Interior>& in, const Transform& t, InteriorCache& cache) {
    if (!in || in->media.empty()) return;
    auto it = cache.find(in.get());
    if (it != cache.end()) {
        in = it->second;
        return;
    }
    auto copy = std::make_shared<Interior>(*in);
    transform_media(copy->media, t);
    cache[in.get()] = copy;
    in = copy;
}

void transform_object_textures(Object& o, const Transform& t, TexCache& cache, InteriorCache& icache) {
    transform_interior(o.interior, t, icache);
    transform_texture(o.texture, t, cache);
    transform_texture(o.interior_texture, t, cache);
    if (auto* m = std::get_if<Mesh>(&o.geometry)) {
        bool any = false;
        for (const auto& tx : m->data->textures) any = any || (tx && texture_needs_transform(*tx));
        if (any) {
            auto d = std::make_shared<MeshData>(*m->data);
            for (auto& tx : d->textures) transform_texture(tx, t, cache);
            m->data = d;
        }
    }
    if (auto* c = std::get_if<Csg>(&o.geometry))
        for (auto& child : c->children) transform_object_textures(child, t, cache, icache);
}

void transform_light(Light& l, const Transform& t) {
    l.location = t.point(l.location);
    l.point_at = t.point(l.point_at);
    l.area_light.axis1 = t.vector(l.area_light.axis1);
    l.area_light.axis2 = t.vector(l.area_light.axis2);
    if (l.projected_through) {  // the projector moves with its light
        auto o = std::make_shared<Object>(*l.projected_through);
        o->transform = o->transform.then(t);
        TexCache cache;
        InteriorCache icache;
        transform_object_textures(*o, t, cache, icache);
        l.projected_through = o;
    }
}

std::shared_ptr<const Texture> layer_on_top(const std::shared_ptr<const Texture>& below,
                                            const std::shared_ptr<const Texture>& above) {
    if (!below) return above;
    if (below->patterned() || above->patterned()) return nullptr;  // the caller reports it
    auto t = std::make_shared<Texture>(*above);
    t->layers.insert(t->layers.end(), below->layers.begin(), below->layers.end());
    return t;
}
}  // namespace

void Parser::apply_transform(ObjectVal& ov, const Transform& t) {
    ov.obj.transform = ov.obj.transform.then(t);
    TexCache cache;
    InteriorCache icache;
    transform_object_textures(ov.obj, t, cache, icache);
    for (auto& l : ov.lights) transform_light(l, t);
}

bool Parser::is_object_keyword(Kw k) const {
    switch (k) {
        case Kw::k_mesh: case Kw::k_mesh2: case Kw::k_union: case Kw::k_merge: case Kw::k_intersection:
        case Kw::k_difference: case Kw::k_object: case Kw::k_light_source: case Kw::k_composite:
        case Kw::k_light_group:
            return true;
        // unsupported shapes are recognised so that they are reported by name, at their location
        default: return shape_parser(k) != nullptr || unsupported_shape_keyword(k);
    }
}

void Parser::set_object_pigment(Object& o, const Token& t) {
    auto tex = std::make_shared<Texture>(o.texture ? *o.texture : *default_texture_);
    if (tex->patterned()) error(t, "pigment cannot be added to a patterned texture");
    tex->layers.front().pigment = parse_pigment_block(*tex->layers.front().pigment);
    o.texture = tex;
}

void Parser::set_object_finish(Object& o, const Token& t) {
    auto tex = std::make_shared<Texture>(o.texture ? *o.texture : *default_texture_);
    if (tex->patterned()) error(t, "finish cannot be added to a patterned texture");
    tex->layers.front().finish = parse_finish_block(*tex->layers.front().finish);
    o.texture = tex;
}

void Parser::set_object_normal(Object& o, const Token& t) {
    auto tex = std::make_shared<Texture>(o.texture ? *o.texture : *default_texture_);
    if (tex->patterned()) error(t, "normal cannot be added to a patterned texture");
    tex->layers.front().normal = parse_normal_block(tex->layers.front().normal.get());
    o.texture = tex;
}

std::shared_ptr<const ObjectVal> Parser::parse_object(const Token& kw) {
    DepthGuard guard(*this, kw);
    if (kw.is(Kw::k_light_source)) return parse_light(kw);
    if (kw.is(Kw::k_light_group)) return parse_light_group(kw);
    ObjectVal ov;
    ov.obj.where = loc_of(kw);
    const ShapeParser shape = shape_parser(kw.kw);
    if (!shape && unsupported_shape_keyword(kw.kw)) {
        // parsed over and kept as a placeholder: an error only if it reaches the scene
        ov.unsupported.push_back({kw.text, loc_of(kw), source_line_of(kw), {}});
        skip_block(kw);
        return std::make_shared<ObjectVal>(std::move(ov));
    }
    expect('{', ("after " + kw.text).c_str());
    BarrierScope blocks(*this, false);
    if (shape) {
        ov.obj.geometry = shape(*this, kw);
        // a shape made of parts (text: a union of glyphs) reports them at its keyword
        if (auto* parts = std::get_if<Csg>(&ov.obj.geometry))
            for (Object& c : parts->children) c.where = ov.obj.where;
        parse_object_modifiers(ov, kw.kw);
        return std::make_shared<ObjectVal>(std::move(ov));
    }
    switch (kw.kw) {
        case Kw::k_mesh: parse_mesh(ov, kw); break;
        case Kw::k_mesh2: parse_mesh2(ov, kw); break;
        case Kw::k_union: parse_csg(ov, kw, CsgOp::Union); return std::make_shared<ObjectVal>(std::move(ov));
        case Kw::k_composite:  // POV-Ray 1 name of union: read as union with a warning, as POV-Ray 3.7 does
            warning_once("composite", kw, "'composite' is old syntax for union (read as union, as POV-Ray does)");
            parse_csg(ov, kw, CsgOp::Union);
            return std::make_shared<ObjectVal>(std::move(ov));
        case Kw::k_merge: parse_csg(ov, kw, CsgOp::Merge); return std::make_shared<ObjectVal>(std::move(ov));
        case Kw::k_intersection: parse_csg(ov, kw, CsgOp::Intersection); return std::make_shared<ObjectVal>(std::move(ov));
        case Kw::k_difference: parse_csg(ov, kw, CsgOp::Difference); return std::make_shared<ObjectVal>(std::move(ov));
        case Kw::k_object: {
            Token t = next();
            if (t.kind == TokKind::Ident && t.sym && std::holds_alternative<std::shared_ptr<const ObjectVal>>(t.sym->data)) {
                ov = *std::get<std::shared_ptr<const ObjectVal>>(t.sym->data);
            } else if (t.kind == TokKind::Keyword && is_object_keyword(t.kw)) {
                ov = *parse_object(t);
            } else if (t.kind == TokKind::Ident && !t.sym) {
                error(t, "undefined identifier '" + t.text + "'");
            } else {
                error(t, "expected an object identifier or an object in object { }");
            }
            if (ov.light_only) {
                // object { Light modifiers }: only transforms make sense
                for (;;) {
                    Token m = next();
                    if (m.is('}')) break;
                    Transform tr;
                    if (!parse_transform_item(m, tr)) error(m, "unexpected '" + m.text + "' in a light_source object");
                    apply_transform(ov, tr);
                }
                return std::make_shared<ObjectVal>(std::move(ov));
            }
            break;
        }
        default: break;
    }
    parse_object_modifiers(ov, kw.kw);
    return std::make_shared<ObjectVal>(std::move(ov));
}

void Parser::parse_object_modifiers(ObjectVal& ov, Kw shape) {
    for (;;) {
        Token t = next();
        if (t.is('}')) return;
        if (!parse_object_modifier(t, ov, shape)) {
            if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
            if (t.kind == TokKind::Ident && !t.sym) error(t, "undefined identifier '" + t.text + "'");
            error(t, "unexpected " + (t.kind == TokKind::Punct ? std::string("'") + t.op + "'" : "'" + t.text + "'") +
                         " in " + keyword_name(shape));
        }
    }
}

bool Parser::parse_object_modifier(const Token& t, ObjectVal& ov, Kw shape) {
    const bool done = parse_object_modifier_inner(t, ov, shape);
    if (done && ov.uv_mapping) {
        // The object's uv_mapping makes its textures uv-mapped (POV-Ray's UV_FLAG).
        for (auto* tex : {&ov.obj.texture, &ov.obj.interior_texture})
            if (*tex && !(*tex)->uv_mapping) {
                auto copy = std::make_shared<Texture>(**tex);
                copy->uv_mapping = true;
                *tex = copy;
            }
    }
    return done;
}

bool Parser::parse_object_modifier_inner(const Token& t, ObjectVal& ov, Kw shape) {
    Object& o = ov.obj;
    if (t.kind != TokKind::Keyword) return false;
    Transform tr;
    if (parse_transform_item(t, tr)) {
        apply_transform(ov, tr);
        return true;
    }
    switch (t.kw) {
        case Kw::k_texture: {
            auto above = parse_layered_texture();
            auto layered = layer_on_top(o.texture, above);
            if (!layered) error(t, layering_error(*o.texture, *above));
            o.texture = layered;
            return true;
        }
        case Kw::k_pigment: set_object_pigment(o, t); return true;
        case Kw::k_finish: set_object_finish(o, t); return true;
        case Kw::k_normal: set_object_normal(o, t); return true;
        case Kw::k_interior: o.interior = parse_interior_block(); return true;
        case Kw::k_interior_texture: o.interior_texture = parse_layered_texture(); return true;
        case Kw::k_material: {
            const auto m = parse_material_block();
            if (m->texture) {
                auto layered = layer_on_top(o.texture, m->texture);
                if (!layered) error(t, layering_error(*o.texture, *m->texture));
                o.texture = layered;
            }
            if (m->interior_texture) o.interior_texture = m->interior_texture;
            // A fresh interior per use, as `interior { Ident }` makes: media are told apart by
            // Interior, and two objects sharing one declared material are two media.
            if (m->interior) o.interior = std::make_shared<Interior>(*m->interior);
            return true;
        }
        case Kw::k_no_shadow: o.flags.no_shadow = true; return true;
        case Kw::k_no_image: o.flags.no_image = true; return true;
        case Kw::k_no_reflection: o.flags.no_reflection = true; return true;
        case Kw::k_double_illuminate: o.flags.double_illuminate = true; return true;
        case Kw::k_hollow: o.flags.hollow = optional_bool(); return true;
        case Kw::k_inverse: o.inverse = !o.inverse; return true;
        case Kw::k_sturm: {
            // accepted wherever it is written; kept by the shapes that have a `sturm` member
            const bool on = optional_bool();
            std::visit([&](auto& g) { if constexpr (requires { g.sturm; }) g.sturm = on; }, o.geometry);
            return true;
        }
        case Kw::k_open: {
            // the shapes with an `open` member (cylinder, cone, lathe-like sweeps) lose their caps
            const bool has = std::visit(
                [&](auto& g) {
                    if constexpr (requires { g.open; }) {
                        g.open = true;
                        return true;
                    } else {
                        return false;
                    }
                },
                o.geometry);
            if (!has) warning(t, "'open' has no effect on this object");
            return true;
        }
        case Kw::k_clipped_by:
        case Kw::k_bounded_by: {
            expect('{', ("after " + t.text).c_str());
            std::vector<Object> list;
            for (;;) {
                Token c = next();
                if (c.is('}')) break;
                if (c.is(Kw::k_clipped_by) && t.is(Kw::k_bounded_by)) {
                    list = o.clipped_by;
                    continue;
                }
                if (c.is(Kw::k_bounded_by) && t.is(Kw::k_clipped_by)) {
                    list = o.bounded_by;
                    continue;
                }
                if (c.kind != TokKind::Keyword || !is_object_keyword(c.kw) || c.is(Kw::k_light_source))
                    error(c, "expected an object in " + t.text);
                auto child = parse_object(c);
                ov.unsupported.insert(ov.unsupported.end(), child->unsupported.begin(), child->unsupported.end());
                Object co = child->obj;
                // stored in this object's space: undo the transforms applied so far
                co.transform = co.transform.then(o.transform.inverse());
                list.push_back(std::move(co));
            }
            // Several clipped_by / bounded_by blocks add up, as in POV-Ray.
            auto& target = t.is(Kw::k_clipped_by) ? o.clipped_by : o.bounded_by;
            target.insert(target.end(), std::make_move_iterator(list.begin()), std::make_move_iterator(list.end()));
            return true;
        }
        case Kw::k_inside_vector: {
            const Vec3 v = parse_vector3();
            if (auto* m = std::get_if<Mesh>(&o.geometry)) {
                auto d = std::make_shared<MeshData>(*m->data);
                d->has_inside_vector = true;
                d->inside_vector = v;
                m->data = d;
            }
            return true;
        }
        case Kw::k_photons: parse_object_photons(o.flags.photons); return true;
        case Kw::k_radiosity: {
            const float importance = parse_radiosity_importance();
            if (importance > 0.0f) o.flags.radiosity_importance = importance;
            return true;
        }
        case Kw::k_no_radiosity: o.flags.no_radiosity = optional_bool(); return true;
        case Kw::k_split_union: optional_bool(); return true;
        case Kw::k_hierarchy: optional_bool(); return true;  // blob, height_field, mesh: a bounding choice
        case Kw::k_cutaway_textures: return true;
        case Kw::k_uv_mapping:
            // POV-Ray 3.7 (parse.cpp, Parse_Object_Mods) refuses it after a texture
            if (o.texture) error(t, "uv_mapping must be specified before texture");
            ov.uv_mapping = true;
            return true;
        case Kw::k_smooth:
            return shape == Kw::k_mesh;
        // A bare colour among the object's modifiers (POV-Ray 1 "quick colour"): POV-Ray 3.7
        // reads it and ignores it with a warning (parse.cpp, Parse_Object_Mods).
        case Kw::k_color: case Kw::k_colour: case Kw::k_rgb: case Kw::k_rgbf: case Kw::k_rgbt: case Kw::k_rgbft:
        case Kw::k_srgb: case Kw::k_srgbf: case Kw::k_srgbt: case Kw::k_srgbft: {
            unget(t);
            parse_color();
            warning(t, "a colour directly in an object belongs in a texture; ignored, as POV-Ray 3.7 does");
            return true;
        }
        default: break;
    }
    switch (t.kw) {
        case Kw::k_media:  // not an object modifier in POV-Ray 3.7 (docs/media.md)
            error(t, "media belongs in interior { } (POV-Ray 3.7 has no media directly in an object)");
        case Kw::k_looks_like: case Kw::k_projected_through:
            unsupported(t, t.text);
            skip_block(t);
            return true;
        default: return false;
    }
}

void Parser::parse_csg(ObjectVal& ov, const Token& kw, CsgOp op) {
    Csg csg;
    csg.op = op;
    ov.obj.geometry = Csg{};
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Keyword && is_object_keyword(t.kw)) {
            auto child = parse_object(t);
            if (child->light_only) {
                for (const auto& l : child->lights) ov.lights.push_back(l);
                continue;
            }
            ov.unsupported.insert(ov.unsupported.end(), child->unsupported.begin(), child->unsupported.end());
            auto& c = std::get<Csg>(ov.obj.geometry);
            c.children.push_back(child->obj);
            for (const auto& l : child->lights) ov.lights.push_back(l);
            continue;
        }
        if (!parse_object_modifier(t, ov, kw.kw)) {
            if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}' for " + kw.text);
            if (t.kind == TokKind::Ident && !t.sym) error(t, "undefined identifier '" + t.text + "'");
            error(t, "unexpected " + (t.kind == TokKind::Punct ? std::string("'") + t.op + "'" : "'" + t.text + "'") +
                         " in " + kw.text);
        }
    }
    std::get<Csg>(ov.obj.geometry).op = op;
}

// `mesh { Ident ... }` / `mesh2 { Ident ... }`: a copy of a declared mesh, then the
// modifiers that follow (POV-Ray's Parse_Object_Id; the mesh_camera demos write it).
bool Parser::mesh_from_identifier(ObjectVal& ov, const Token& kw) {
    const Token& p = peek();
    if (p.kind != TokKind::Ident || !p.sym) return false;
    const auto* o = std::get_if<std::shared_ptr<const ObjectVal>>(&p.sym->data);
    if (!o) return false;
    const Token t = next();
    if (!std::holds_alternative<Mesh>((*o)->obj.geometry))
        error(t, "'" + t.text + "' is not a mesh (in " + kw.text + ")");
    const SourceLoc where = ov.obj.where;
    ov = **o;
    ov.obj.where = where;
    return true;
}

void Parser::parse_mesh(ObjectVal& ov, const Token& kw) {
    if (mesh_from_identifier(ov, kw)) return;
    auto data = std::make_shared<MeshData>();
    std::unordered_map<const Texture*, int> tex_index;
    for (;;) {
        Token t = next();
        if (t.is(Kw::k_triangle) || t.is(Kw::k_smooth_triangle)) {
            const bool smooth = t.is(Kw::k_smooth_triangle);
            expect('{', ("after " + t.text).c_str());
            MeshData::Face f;
            for (int i = 0; i < 3; ++i) {
                if (i) optional_comma();
                f.v[i] = static_cast<int>(data->vertices.size());
                data->vertices.push_back(parse_vector3());
                if (smooth) {
                    optional_comma();
                    f.n[i] = static_cast<int>(data->normals.size());
                    data->normals.push_back(parse_vector3());
                }
            }
            for (;;) {
                Token m = next();
                if (m.is('}')) break;
                if (m.is(Kw::k_texture)) {
                    auto tex = parse_texture_block();
                    auto it = tex_index.find(tex.get());
                    int idx;
                    if (it == tex_index.end()) {
                        idx = static_cast<int>(data->textures.size());
                        data->textures.push_back(tex);
                        tex_index[tex.get()] = idx;
                    } else {
                        idx = it->second;
                    }
                    f.tex[0] = f.tex[1] = f.tex[2] = idx;
                } else if (m.is(Kw::k_uv_vectors)) {
                    for (int i = 0; i < 3; ++i) {
                        if (i) optional_comma();
                        f.uv[i] = static_cast<int>(data->uvs.size());
                        data->uvs.push_back(parse_vector2());
                    }
                } else {
                    error(m, "unexpected '" + m.text + "' in a mesh triangle");
                }
            }
            data->faces.push_back(f);
            continue;
        }
        if (t.is(Kw::k_inside_vector)) {
            data->has_inside_vector = true;
            data->inside_vector = parse_vector3();
            continue;
        }
        unget(t);
        break;
    }
    if (data->faces.empty()) error(kw, "mesh without triangles");
    ov.obj.geometry = Mesh{data};
}

void Parser::parse_mesh2(ObjectVal& ov, const Token& kw) {
    if (mesh_from_identifier(ov, kw)) return;
    auto data = std::make_shared<MeshData>();
    auto count_of = [&](const Token& t) {
        expect('{', ("after " + t.text).c_str());
        const double n = parse_float();
        if (!(n >= 0 && n <= 1e8)) error(t, "invalid count in " + t.text);  // NaN too
        return static_cast<std::size_t>(n);
    };
    std::vector<std::array<int, 3>> normal_idx, uv_idx;
    bool have_faces = false;
    for (;;) {
        Token t = next();
        if (t.is(Kw::k_vertex_vectors) || t.is(Kw::k_normal_vectors) || t.is(Kw::k_uv_vectors)) {
            const std::size_t n = count_of(t);
            for (std::size_t i = 0; i < n; ++i) {
                optional_comma();
                if (t.is(Kw::k_uv_vectors)) data->uvs.push_back(parse_vector2());
                else if (t.is(Kw::k_vertex_vectors)) data->vertices.push_back(parse_vector3());
                else data->normals.push_back(parse_vector3());
            }
            accept(',');
            expect('}', ("after the values of " + t.text).c_str());
        } else if (t.is(Kw::k_texture_list)) {
            const std::size_t n = count_of(t);
            for (std::size_t i = 0; i < n; ++i) {
                optional_comma();
                expect(Kw::k_texture, "in texture_list");
                data->textures.push_back(parse_texture_block());
            }
            accept(',');
            expect('}', "after the textures of texture_list");
        } else if (t.is(Kw::k_face_indices)) {
            have_faces = true;
            const std::size_t n = count_of(t);
            data->faces.reserve(n);
            for (std::size_t i = 0; i < n; ++i) {
                optional_comma();
                const Token at = peek();
                const Vec3 v = parse_vector3();
                MeshData::Face f;
                for (int k = 0; k < 3; ++k) f.v[k] = whole(v[k], at, "a vertex index", 0, 2147483647);
                // optional texture indices: one (whole face) or three (per vertex)
                auto index_follows = [&] {
                    const Token& p = peek();
                    if (p.is(',')) {
                        next();
                        const Token& q = peek();
                        const bool num = q.kind == TokKind::Number ||
                                         (q.kind == TokKind::Ident && q.sym && std::holds_alternative<double>(q.sym->data));
                        return num;
                    }
                    return p.kind == TokKind::Number;
                };
                if (index_follows()) {
                    f.tex[0] = f.tex[1] = f.tex[2] = parse_int("a texture index", 0, 2147483647);
                    if (index_follows()) {
                        f.tex[1] = parse_int("a texture index", 0, 2147483647);
                        optional_comma();
                        f.tex[2] = parse_int("a texture index", 0, 2147483647);
                    }
                }
                data->faces.push_back(f);
            }
            accept(',');
            expect('}', "after the faces of face_indices");
        } else if (t.is(Kw::k_normal_indices) || t.is(Kw::k_uv_indices)) {
            const std::size_t n = count_of(t);
            auto& list = t.is(Kw::k_normal_indices) ? normal_idx : uv_idx;
            for (std::size_t i = 0; i < n; ++i) {
                optional_comma();
                const Token at = peek();
                const Vec3 v = parse_vector3();
                list.push_back({whole(v.x, at, "an index", 0, 2147483647), whole(v.y, at, "an index", 0, 2147483647),
                                whole(v.z, at, "an index", 0, 2147483647)});
            }
            accept(',');
            expect('}', ("after the values of " + t.text).c_str());
        } else if (t.is(Kw::k_inside_vector)) {
            data->has_inside_vector = true;
            data->inside_vector = parse_vector3();
        } else {
            unget(t);
            break;
        }
    }
    if (!have_faces) error(kw, "mesh2 without face_indices");
    const int nv = static_cast<int>(data->vertices.size());
    const int nt = static_cast<int>(data->textures.size());
    for (std::size_t i = 0; i < data->faces.size(); ++i) {
        auto& f = data->faces[i];
        for (int k = 0; k < 3; ++k) {
            if (f.v[k] < 0 || f.v[k] >= nv) error(kw, "mesh2 face " + std::to_string(i) + " uses vertex " + std::to_string(f.v[k]) + " of " + std::to_string(nv));
            if (f.tex[k] >= nt || f.tex[k] < -1) error(kw, "mesh2 face " + std::to_string(i) + " uses texture " + std::to_string(f.tex[k]) + " of " + std::to_string(nt));
        }
    }
    auto apply = [&](const std::vector<std::array<int, 3>>& idx, std::size_t count, bool normals) {
        if (idx.empty()) {
            // without *_indices, the face's vertex indices are used (if enough values exist)
            if (count == 0) return;
            for (auto& f : data->faces)
                for (int k = 0; k < 3; ++k)
                    if (static_cast<std::size_t>(f.v[k]) < count) (normals ? f.n[k] : f.uv[k]) = f.v[k];
            return;
        }
        if (idx.size() != data->faces.size()) error(kw, "mesh2 index list and face_indices have different lengths");
        for (std::size_t i = 0; i < idx.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                if (idx[i][static_cast<std::size_t>(k)] < 0 || static_cast<std::size_t>(idx[i][static_cast<std::size_t>(k)]) >= count)
                    error(kw, "mesh2 index out of range");
                (normals ? data->faces[i].n[k] : data->faces[i].uv[k]) = idx[i][static_cast<std::size_t>(k)];
            }
    };
    apply(normal_idx, data->normals.size(), true);
    apply(uv_idx, data->uvs.size(), false);
    ov.obj.geometry = Mesh{data};
}

std::shared_ptr<const ObjectVal> Parser::parse_light(const Token& kw) {
    ObjectVal ov;
    ov.light_only = true;
    std::shared_ptr<ObjectVal> looks;  // looks_like
    std::shared_ptr<ObjectVal> projector;  // projected_through
    Light l;
    l.where = loc_of(kw);
    expect('{', "after light_source");
    BarrierScope blocks(*this, false);
    {
        const Token& p = peek();
        if (p.kind == TokKind::Ident && p.sym && std::holds_alternative<std::shared_ptr<const ObjectVal>>(p.sym->data)) {
            const auto base = std::get<std::shared_ptr<const ObjectVal>>(next().sym->data);
            if (base->lights.empty()) error(p, "expected a light_source identifier");
            l = base->lights.back();
            if (!base->light_only) {  // a light with looks_like: its object comes along
                ObjectVal shape = *base;
                shape.lights.pop_back();
                looks = std::make_shared<ObjectVal>(std::move(shape));
            }
        } else {
            l.location = parse_vector3();
            optional_comma();
            l.color = parse_color().rgb;
        }
    }
    Transform tr;
    // looks_like { OBJECT ... } / projected_through { OBJECT ... }: the light's transforms so far
    // are applied first (later ones move the object with the light); returns the object, its
    // own modifiers still to be read.
    auto light_object = [&](const Token& kw) {
        expect('{', ("after " + kw.text).c_str());
        if (!tr.identity) {
            transform_light(l, tr);
            tr = Transform{};
        }
        const Token o = next();
        ObjectVal child;
        if (o.kind == TokKind::Ident && o.sym && std::holds_alternative<std::shared_ptr<const ObjectVal>>(o.sym->data))
            child = *std::get<std::shared_ptr<const ObjectVal>>(o.sym->data);
        else if (o.kind == TokKind::Keyword && is_object_keyword(o.kw))
            child = *parse_object(o);
        else
            error(o, "expected an object in " + kw.text);
        if (child.light_only) error(o, kw.text + " needs an object, not a light_source");
        return child;
    };
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (parse_transform_item(t, tr)) continue;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in light_source");
        switch (t.kw) {
            case Kw::k_color: case Kw::k_colour: unget(t); l.color = parse_color().rgb; break;
            case Kw::k_spotlight: l.spotlight = true; l.cylinder = false; break;
            case Kw::k_cylinder:  // POV-Ray's cylinder light: its defaults, parallel rays
                l.cylinder = true;
                l.spotlight = false;
                l.radius = 0.75;
                l.falloff = 1.0;
                l.tightness = 0.0;
                l.parallel = true;
                break;
            case Kw::k_looks_like: {
                // POV-Ray's looks_like: the object, moved to the light's location before its
                // own modifiers, casts no shadow and follows the light's later transforms.
                if (looks) error(t, "only one looks_like allowed per light_source");
                ObjectVal child = light_object(t);
                apply_transform(child, Transform::translate(l.location));
                parse_object_modifiers(child, Kw::k_object);
                child.obj.flags.no_shadow = true;
                looks = std::make_shared<ObjectVal>(std::move(child));
                break;
            }
            case Kw::k_parallel: l.parallel = true; break;
            case Kw::k_point_at: l.point_at = parse_vector3(); break;
            case Kw::k_radius: l.radius = parse_float(); break;
            case Kw::k_falloff: l.falloff = parse_float(); break;
            case Kw::k_tightness: l.tightness = parse_float(); break;
            case Kw::k_shadowless: l.shadowless = true; break;
            case Kw::k_fade_distance: l.fade_distance = parse_float(); break;
            case Kw::k_fade_power: l.fade_power = parse_float(); break;
            case Kw::k_area_light: {
                l.area = true;
                l.area_light.axis1 = parse_vector3();
                optional_comma();
                l.area_light.axis2 = parse_vector3();
                optional_comma();
                l.area_light.size1 = std::max(1, parse_int("an area_light size", -2147483647, 65536));
                optional_comma();
                l.area_light.size2 = std::max(1, parse_int("an area_light size", -2147483647, 65536));
                break;
            }
            case Kw::k_adaptive: l.area_light.adaptive = parse_int("adaptive", 0, 30); break;
            case Kw::k_jitter: l.area_light.jitter = optional_bool(); break;
            case Kw::k_circular: l.area_light.circular = optional_bool(); break;
            case Kw::k_orient: l.area_light.orient = optional_bool(); break;
            case Kw::k_area_illumination:
                l.area_illumination = optional_bool();
                if (!l.area) warning(t, "area_illumination only affects area lights (write it after area_light)");
                break;
            case Kw::k_media_interaction: l.media_interaction = optional_bool(); break;
            case Kw::k_media_attenuation: l.media_attenuation = optional_bool(); break;
            case Kw::k_photons: parse_light_photons(l.photons); break;
            case Kw::k_projected_through: {
                // POV-Ray's projected_through: an object outside the scene; the light reaches
                // a point only if the shadow ray crosses it, and later transforms move it too.
                if (projector) error(t, "only one projected_through allowed per light_source");
                ObjectVal child = light_object(t);
                parse_object_modifiers(child, Kw::k_object);
                for (const auto& u : child.unsupported) unsupported(u);
                projector = std::make_shared<ObjectVal>(std::move(child));
                break;
            }
            default: error(t, "unexpected '" + t.text + "' in light_source");
        }
    }
    if (projector) {  // the light's later transforms move it in transform_light below
        if (!projector->obj.texture) projector->obj.texture = default_texture_;
        l.projected_through = std::make_shared<Object>(projector->obj);
    }
    if (looks) {
        ObjectVal child = *looks;
        if (!tr.identity) apply_transform(child, tr);
        ov.obj = std::move(child.obj);
        ov.unsupported = std::move(child.unsupported);
        for (const Light& cl : child.lights) ov.lights.push_back(cl);
        ov.light_only = false;
    }
    if (!tr.identity) transform_light(l, tr);
    if (l.area) {
        // POV-Ray's checks after each light: `circular` written with one point along an axis
        // is an error (Parse_Light_Source); then (Post_Process) `orient` makes the light
        // circular, and one made circular so with one point along an axis is not circular.
        AreaLight& al = l.area_light;
        if (al.orient) {
            if (!al.circular) {
                al.circular = true;
                warning(kw, "orient can only be used with circular area lights; this area light is now circular");
            }
            if (std::abs(glm::length(al.axis1) - glm::length(al.axis2)) > 1e-10)
                warning(kw, "with orient the two axes of an area light must be of equal length; only the first "
                            "axis's length is used");
            if (al.size1 != al.size2)
                warning(kw, "with orient the two sample sizes of an area light should be equal");
        }
        if (al.circular && (al.size1 <= 1 || al.size2 <= 1)) {
            if (!al.orient) error(kw, "a circular area light must have more than 1 point per axis");
            warning(kw, "circular area lights must have more than one sample along each axis");
            al.circular = false;
        }
    }
    ov.lights.push_back(l);
    return std::make_shared<ObjectVal>(std::move(ov));
}

}  // namespace pov::parse
