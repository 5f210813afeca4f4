// The top level of a scene file: objects, lights, camera, background, global_settings;
// and the checks made when an object enters the scene.
#include <algorithm>
#include <functional>

#include "parser/parser.hpp"
#include "scene/memory_budget.hpp"

namespace pov::parse {

std::shared_ptr<const CameraSpec> Parser::parse_camera_block() {
    const Token open = expect('{', "after camera");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    CameraSpec spec;
    bool other_projection = false;  // (check mode) a camera type povtrace does not draw
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Ident && t.sym) {
            if (auto* cp = std::get_if<std::shared_ptr<const CameraSpec>>(&t.sym->data)) {
                spec = **cp;
                continue;
            }
        }
        if (parse_transform_item(t, spec.transform)) continue;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in camera");
        switch (t.kw) {
            case Kw::k_perspective: spec.kind = Camera::Kind::Perspective; break;
            case Kw::k_orthographic: spec.kind = Camera::Kind::Orthographic; break;
            case Kw::k_fisheye: spec.kind = Camera::Kind::Fisheye; other_projection = true; break;
            case Kw::k_ultra_wide_angle: spec.kind = Camera::Kind::UltraWideAngle; other_projection = true; break;
            case Kw::k_omnimax: spec.kind = Camera::Kind::Omnimax; other_projection = true; break;
            case Kw::k_panoramic: spec.kind = Camera::Kind::Panoramic; other_projection = true; break;
            case Kw::k_spherical: spec.kind = Camera::Kind::Spherical; other_projection = true; break;
            case Kw::k_cylinder: {
                const Token at = peek();
                const int type = whole(parse_float(), at, "cylinder camera type", -1000000, 1000000);
                if (type < 1 || type > 4) error(at, "invalid cylinder camera type " + std::to_string(type) + " (valid: 1 to 4)");
                const Camera::Kind kinds[] = {Camera::Kind::Cylinder1, Camera::Kind::Cylinder2,
                                              Camera::Kind::Cylinder3, Camera::Kind::Cylinder4};
                spec.kind = kinds[type - 1];
                other_projection = true;
                break;
            }
            case Kw::k_mesh_camera:
                spec.kind = Camera::Kind::Mesh;
                spec.mesh = parse_mesh_camera(t);
                other_projection = true;
                break;
            case Kw::k_location: spec.location = parse_vector3(); break;
            case Kw::k_look_at: spec.look_at = parse_vector3(); spec.has_look_at = true; break;
            case Kw::k_right: spec.right = parse_vector3(); spec.has_right = true; break;
            case Kw::k_up: spec.up = parse_vector3(); spec.has_up = true; break;
            case Kw::k_direction: spec.direction = parse_vector3(); break;
            case Kw::k_sky: spec.sky = parse_vector3(); break;
            case Kw::k_angle: {
                if (spec.kind == Camera::Kind::Spherical) {  // angle h [, v]; v defaults to h / 2
                    const Token at = peek();
                    spec.h_angle = parse_float();
                    if (spec.h_angle < 0) error(at, "negative horizontal camera angle");
                    optional_comma();
                    spec.v_angle = starts_expression(peek()) ? parse_float() : spec.h_angle * 0.5;
                    if (spec.v_angle < 0) error(at, "negative vertical camera angle");
                    break;
                }
                spec.has_angle = true;
                if (starts_expression(peek())) {
                    spec.angle = parse_float();
                    if (spec.angle < 0) error(t, "negative camera angle");
                    if (spec.angle >= 180 && !other_projection)
                        error(t, "camera angle must be less than 180 degrees");
                } else if (spec.kind == Camera::Kind::Orthographic) {
                    spec.angle = 0.0;  // `orthographic angle`: keep the perspective image area
                } else {
                    error(t, "expected the camera angle");
                }
                break;
            }
            case Kw::k_aperture: spec.aperture = parse_float(); break;
            case Kw::k_blur_samples: {
                const int a = parse_int("blur_samples", 0, 1000000);
                if (a <= 0) error(t, "blur_samples must be positive");
                optional_comma();
                if (starts_expression(peek())) {
                    spec.blur_samples_min = a;
                    spec.blur_samples_max = parse_int("blur_samples", 0, 1000000);
                } else {
                    spec.blur_samples_min = 0;
                    spec.blur_samples_max = a;
                }
                break;
            }
            case Kw::k_focal_point: spec.focal_point = parse_vector3(); spec.has_focal_point = true; break;
            case Kw::k_confidence: {
                const double c = parse_float();
                if (c > 0 && c < 1) spec.confidence = c;
                else warning(t, "confidence must be in (0, 1); default used");
                break;
            }
            case Kw::k_variance: {
                const double v = parse_float();
                if (v >= 0 && v <= 1) spec.variance = v;
                else warning(t, "variance must be in [0, 1]; default used");
                break;
            }
            case Kw::k_bokeh:
                warning_once("bokeh", t, "bokeh is not supported; ignored");
                skip_block(t);
                break;
            case Kw::k_normal: {
                spec.normal = parse_normal_block(nullptr);
                if (spec.normal && !spec.normal->unsupported.empty())
                    unsupported(t, "normal pattern '" + spec.normal->unsupported + "'");
                break;
            }
            default: error(t, "unexpected '" + t.text + "' in camera");
        }
    }
    return std::make_shared<CameraSpec>(spec);
}

void Parser::parse_background() {
    expect('{', "after background");
    BarrierScope blocks(*this, false);
    const Token& p = peek();
    if (p.is('}')) error(p, "expected a color in background");
    scene_.background = parse_color();
    expect('}', "after the background color");
}

void Parser::parse_global_settings() {
    expect('{', "after global_settings");
    BarrierScope blocks(*this, false);
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in global_settings");
        switch (t.kw) {
            case Kw::k_assumed_gamma: scene_.settings.assumed_gamma = parse_float(); break;
            case Kw::k_max_trace_level: {
                const Token at = peek();
                scene_.settings.max_trace_level = whole(parse_float(), at, "max_trace_level", 1, 256);
                break;
            }
            case Kw::k_adc_bailout: scene_.settings.adc_bailout = parse_float(); break;
            case Kw::k_ambient_light: scene_.settings.ambient_light = parse_color().rgb; break;
            case Kw::k_radiosity: parse_radiosity_settings(); break;
            case Kw::k_photons: parse_global_photons(t); break;
            case Kw::k_subsurface:
                warning_once("gs-subsurface", t, "subsurface is not supported; ignored");
                skip_block(t);
                break;
            case Kw::k_charset:
                utf8_ = next().is(Kw::k_utf8);
                break;
            case Kw::k_hf_gray_16:
                optional_bool();
                break;
            case Kw::k_irid_wavelength:
                scene_.settings.irid_wavelength = parse_color().rgb;
                break;
            case Kw::k_noise_generator:
                scene_.settings.noise_generator = parse_int("noise_generator", 1, 3);
                noise_generator_given_ = true;
                break;
            case Kw::k_number_of_waves:  // POV-Ray takes the float's integer part
                scene_.settings.number_of_waves = std::max(0, int(std::trunc(parse_float())));
                break;
            case Kw::k_max_intersections:
            case Kw::k_mm_per_unit:
                warning_once("gs-" + t.text, t, "global_settings " + t.text + " ignored");
                parse_float();
                break;
            default: error(t, "unexpected '" + t.text + "' in global_settings");
        }
    }
}

std::string Parser::line_at(const SourceLoc& w) const {
    for (const auto& [path, f] : files_)
        if (f->name == w.file) return f->line_text(w.line);
    return {};
}

namespace {
// Every part of a texture povtrace cannot draw yet: report(feature, location) for each.
using ReportUnsupported = std::function<void(const std::string&, const SourceLoc&)>;

void each_unsupported_normal(const NormalPerturbation* n, const ReportUnsupported& report) {
    if (!n) return;
    if (!n->unsupported.empty()) report("normal pattern '" + n->unsupported + "'", n->where);
    for (const auto& e : n->normals) each_unsupported_normal(e.normal.get(), report);
}

void each_unsupported_pigment(const Pigment* p, const ReportUnsupported& report) {
    if (!p) return;
    if (!p->unsupported.empty()) {
        const std::string& u = p->unsupported;
        report(u.rfind("texture ", 0) == 0 ? "texture pattern '" + u.substr(8) + "'" : "pigment pattern '" + u + "'",
               p->where);
    }
    if (p->map_kind == Pigment::MapKind::Pigment)
        for (const auto& e : p->pigments) each_unsupported_pigment(e.pigment.get(), report);
}

void each_unsupported(const Texture* t, const ReportUnsupported& report) {
    if (!t) return;
    for (const auto& e : t->map) each_unsupported(e.texture.get(), report);
    if (t->patterned()) return;
    for (const auto& l : t->layers) {
        each_unsupported_pigment(l.pigment.get(), report);
        each_unsupported_normal(l.normal.get(), report);
        if (l.finish && !l.finish->unsupported.empty()) report("finish '" + l.finish->unsupported + "'", l.finish->where);
    }
}
}  // namespace

// A render stops at the first unsupported part (unsupported() throws); --check lists them all.
void Parser::check_texture(const Texture* t) const {
    each_unsupported(t, [&](const std::string& what, const SourceLoc& w) {
        unsupported(UnsupportedFeature{what, w, line_at(w), {}});
    });
}

void Parser::check_media(const std::vector<Media>& media) const {
    for (const Media& m : media)
        for (const auto& d : m.density)
            each_unsupported_pigment(d.get(), [&](const std::string& what, const SourceLoc& w) {
                const std::string p = "pigment pattern";
                const std::string name = what.rfind(p, 0) == 0 ? "density pattern" + what.substr(p.size()) : what;
                unsupported(UnsupportedFeature{name, w, line_at(w), {}});
            });
}

// POV-Ray's hollow rule: media (and atmospheric media) only act on rays whose every
// enclosing object is hollow, so media in a non-hollow object never show; said once per object.
void Parser::warn_media_not_hollow(const Object& o, const Interior* parent_interior, bool parent_hollow) {
    const Interior* in = o.interior ? o.interior.get() : parent_interior;
    const bool hollow = o.flags.hollow || parent_hollow;
    const auto* csg = std::get_if<Csg>(&o.geometry);
    if (o.interior && !o.interior->media.empty() && !hollow) {
        bool child_hollow = false;  // children marked hollow show the media they share
        if (csg)
            for (const auto& child : csg->children) child_hollow = child_hollow || child.flags.hollow;
        if (!child_hollow) {
            message(format_diagnostic(o.where, "warning",
                                      "media in an object that is not hollow: POV-Ray shows no media inside it "
                                      "(add 'hollow')",
                                      line_at(o.where)));
            return;
        }
    }
    if (csg)
        for (const auto& child : csg->children) warn_media_not_hollow(child, in, hollow);
}

void Parser::check_supported(const Object& o) const {
    if (o.interior) check_media(o.interior->media);
    check_texture(o.texture.get());
    check_texture(o.interior_texture.get());
    if (const auto* m = std::get_if<Mesh>(&o.geometry))
        for (const auto& t : m->data->textures) check_texture(t.get());
    if (const auto* c = std::get_if<Csg>(&o.geometry))
        for (const auto& child : c->children) check_supported(child);
}

// Old finish syntax, as POV-Ray 3.7 applies it once the object is complete (parse.cpp,
// Post_Process): the top layer's finish (own or inherited) gives the interior its ior and
// caustics when they were written there, and always its Old_Refract (`refraction`, 1 unless
// written) - also over an interior{} of the object. CSG children without an interior take
// their parent's (already changed) one, so they change nothing when they share its texture.
void Parser::promote_old_finish(Object& o, const std::shared_ptr<const Texture>& parent_texture,
                                const std::shared_ptr<const Interior>& parent_interior) {
    const std::shared_ptr<const Texture>& tex = o.texture ? o.texture : parent_texture;
    std::shared_ptr<const Interior> in = o.interior ? o.interior : parent_interior;
    if (tex && !tex->layers.empty() && tex->layers.front().finish) {
        const Finish& f = *tex->layers.front().finish;
        const Interior before = in ? *in : Interior{};
        Interior after = before;
        if (f.old_ior >= 0.0) after.ior = f.old_ior;
        if (f.old_caustics >= 0.0) after.caustics = f.old_caustics;
        after.refraction = f.old_refraction;
        if (after.ior != before.ior || after.caustics != before.caustics || after.refraction != before.refraction) {
            in = std::make_shared<const Interior>(after);
            o.interior = in;
        }
    }
    if (auto* csg = std::get_if<Csg>(&o.geometry))
        for (Object& c : csg->children) promote_old_finish(c, tex, in);
}

void Parser::add_top_level(std::shared_ptr<const ObjectVal> p) {
    const ObjectVal& ov = *p;
    // in check mode parsing goes on: the object is kept (it is never rendered)
    for (const auto& u : ov.unsupported) unsupported(u);
    for (const auto& l : ov.lights) scene_.lights.push_back(l);
    if (ov.light_only) return;
    // A value nobody else holds (the usual case: just parsed) is moved, not copied; the
    // ObjectVal was created non-const, so casting the const away is sound.
    Object o = p.use_count() == 1 ? std::move(const_cast<ObjectVal&>(ov).obj) : ov.obj;
    if (!o.texture) o.texture = default_texture_;
    promote_old_finish(o, nullptr, nullptr);
    check_supported(o);
    warn_media_not_hollow(o, nullptr, false);
    scene_.objects.push_back(std::move(o));
}

void Parser::parse_top_level() {
    for (;;) {
        Token t = next();
        if (t.kind == TokKind::End) break;
        if (t.kind == TokKind::Keyword) {
            if (is_object_keyword(t.kw)) {
                add_top_level(parse_object(t));
                continue;
            }
            switch (t.kw) {
                case Kw::k_camera: {
                    const auto spec = parse_camera_block();
                    scene_.camera = camera_from_spec(*spec);
                    if (have_camera_) warning(t, "more than one camera in the scene; the last one is used, as in POV-Ray");
                    have_camera_ = true;
                    continue;
                }
                case Kw::k_background: parse_background(); continue;
                case Kw::k_default: directive_default(); continue;  // old `default { }` without '#'
                // Old syntax POV-Ray 3.7 still reads at the top level, with a warning (parse.cpp,
                // Parse_Frame): `declare` and `include` without '#', max_trace_level outside
                // global_settings, and max_intersections (no effect since 3.7).
                case Kw::k_declare: {
                    warning_once("declare", t, "'declare' should be '#declare' (read as #declare, as POV-Ray does)");
                    BarrierScope barrier(*this, true);
                    directive_declare(t, false);
                    continue;
                }
                case Kw::k_include: {
                    warning_once("include", t, "'include' should be '#include' (read as #include, as POV-Ray does)");
                    BarrierScope barrier(*this, true);
                    directive_include(t);
                    continue;
                }
                case Kw::k_max_trace_level: {
                    warning(t, "'max_trace_level' belongs in global_settings (applied, as POV-Ray does)");
                    const Token at = peek();
                    scene_.settings.max_trace_level = whole(parse_float(), at, "max_trace_level", 1, 256);
                    continue;
                }
                case Kw::k_max_intersections:
                    warning(t, "'max_intersections' has no effect in POV-Ray 3.7 and later; ignored");
                    parse_float();
                    continue;
                case Kw::k_global_settings: parse_global_settings(); continue;
                case Kw::k_sky_sphere: add_atmosphere(t, *parse_sky_sphere_block()); continue;
                case Kw::k_fog: add_atmosphere(t, *parse_fog_block()); continue;
                case Kw::k_rainbow: add_atmosphere(t, *parse_rainbow_block()); continue;
                case Kw::k_media:
                    scene_.atmospheric_media.push_back(parse_media_block());
                    check_media({scene_.atmospheric_media.back()});
                    continue;
                default: break;
            }
            error(t, "'" + t.text + "' cannot start a scene item (or is not supported yet)");
        }
        if (t.kind == TokKind::Ident && !t.sym) error(t, "undefined identifier '" + t.text + "'");
        if (t.kind == TokKind::Ident) error(t, "an identifier cannot stand alone; use object { " + t.text + " }");
        if (t.is('}')) error(t, "unmatched '}'");
        error(t, "expected a scene item (object, light_source, camera, ...)");
    }
}

Scene Parser::run(std::shared_ptr<SourceFile> main_file) {
    stack_base_ = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
    stack_budget_ = options_.max_stack_bytes != 0 ? options_.max_stack_bytes : options_.parse_stack_bytes / 4 * 3;
    for (const auto& [name, value] : options_.declares) {
        auto v = std::make_shared<Value>();
        char* end = nullptr;
        const double d = std::strtod(value.c_str(), &end);
        if (!value.empty() && end && *end == '\0') v->data = d;
        else v->data = value;
        scopes_.front()[name] = v;
    }
    files_[main_file->name] = main_file;
    // Big generated scenes list their objects one after another at the top level: reserve
    // for those written outside any block, so that 10^5 objects of ~560 bytes are not moved
    // through ~17 reallocations (each touching fresh pages). Objects made by loops, macros
    // or includes still grow the vector as usual.
    {
        std::size_t top = 0;
        int depth = 0;
        for (const RawToken& r : main_file->tokens) {
            if (r.kind == TokKind::Punct) depth += r.op == '{' ? 1 : r.op == '}' ? -1 : 0;
            else if (depth == 0 && r.kind == TokKind::Keyword && is_object_keyword(r.kw)) ++top;
        }
        scene_.objects.reserve(top);
        advise_huge_pages(scene_.objects.data(), scene_.objects.capacity() * sizeof(Object));
    }
    Source s;
    s.file = main_file.get();
    s.end = main_file->tokens.size();
    sources_.push_back(s);
    try {
        parse_top_level();
    } catch (const std::bad_alloc&) {
        memory_limit_error();
    }
    if (!conds_.empty()) error(conds_.back().where, "missing #end");
    Token where;
    where.file = main_file.get();
    where.line = 1;
    where.column = 1;
    if (!seen_version_) warning(where, "the scene has no #version directive; assuming #version 3.7");
    // POV-Ray's global noise generator is 1 (the original noise) for scenes older than 3.5.
    if (!noise_generator_given_ && scene_.version < 3.5) scene_.settings.noise_generator = 1;
    if (scene_.version >= 3.7 && !scene_.settings.assumed_gamma)
        warning(where, "assumed_gamma not given in global_settings; assuming assumed_gamma 1.0");
    return std::move(scene_);
}

void Parser::memory_limit_error() const {
    const std::size_t limit = memory::limit();
    if (limit == 0 || growing_.file == nullptr) throw std::bad_alloc();  // the system's, not the budget
    Token where;
    where.file = growing_.file;
    where.line = growing_.line;
    where.column = growing_.column;
    error(where, "the scene needs more memory than the limit of " + std::to_string((limit + (1u << 20) - 1) >> 20) +
                     " MiB while this directive runs (--memory-limit=SIZE sets the limit; 0 = none)");
}

}  // namespace pov::parse

namespace pov::parse {

// The right side of #declare and a macro argument: a block value or an expression.
Val Parser::parse_rvalue() {
    RelationsScope rel(*this, false);  // a value outside parentheses: no comparisons
    Token t = next();
    if (t.kind == TokKind::Keyword) {
        if (is_object_keyword(t.kw)) return parse_object(t);
        switch (t.kw) {
            case Kw::k_texture: return parse_layered_texture();
            case Kw::k_pigment: return parse_pigment_block(*default_layer().pigment);
            case Kw::k_finish: return parse_finish_block(*default_layer().finish);
            case Kw::k_normal: {
                auto n = parse_normal_block(nullptr);
                return n ? n : std::make_shared<const NormalPerturbation>();
            }
            case Kw::k_interior: return parse_interior_block();
            case Kw::k_material: return parse_material_block();
            case Kw::k_color_map: case Kw::k_colour_map: return parse_color_map_block();
            case Kw::k_transform: {
                if (peek().is('{')) return std::make_shared<const Transform>(parse_transform_block());
                Transform tr;
                parse_transform_item(t, tr);
                return std::make_shared<const Transform>(tr);
            }
            case Kw::k_camera: return parse_camera_block();
            case Kw::k_function: return parse_function(t);
            case Kw::k_pigment_map: case Kw::k_normal_map: case Kw::k_texture_map: case Kw::k_slope_map:
                return parse_blend_map_value(t);
            case Kw::k_sky_sphere: return parse_sky_sphere_block();
            case Kw::k_fog: return parse_fog_block();
            case Kw::k_rainbow: return parse_rainbow_block();
            case Kw::k_media: return std::shared_ptr<const Media>(std::make_shared<Media>(parse_media_block()));
            case Kw::k_density: return parse_density_block();
            case Kw::k_spline: return parse_spline_block(t);
            case Kw::k_density_map: {
                unsupported(t, t.text);
                skip_block(t);
                auto u = std::make_shared<UnsupportedVal>();
                u->what = t.text;
                u->where = loc_of(t);
                return std::shared_ptr<const UnsupportedVal>(u);
            }
            default: break;
        }
    }
    unget(t);
    return parse_expression();
}

}  // namespace pov::parse
