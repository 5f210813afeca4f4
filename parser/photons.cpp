// photons{} blocks of global_settings, objects and lights (POV-Ray 3.7's Parse_Global_Settings,
// Parse_Object_Mods and Parse_Light_Source photon cases; docs/photons.md).
#include "parser/parser.hpp"

namespace pov::parse {

namespace {
PhotonSwitch switch_of(double v) { return int(v) != 0 ? PhotonSwitch::On : PhotonSwitch::Off; }
}  // namespace

void Parser::parse_global_photons(const Token& kw) {
    const Token open = expect('{', "after photons");
    DepthGuard guard(*this, open);
    PhotonSettings ps;  // a new block starts from the defaults, as in POV-Ray
    // An int-valued float expression (POV-Ray's (int)Parse_Float(), range-checked).
    auto whole_number = [this](const char* what) {
        const Token at = peek();
        return whole(parse_float(), at, what, -2147483647, 2147483647);
    };
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in photons");
        switch (t.kw) {
            case Kw::k_radius:
                ps.radius = optional_float(-1.0);
                optional_comma();
                ps.radius_mult = optional_float(1.0);
                optional_comma();
                ps.media_radius = optional_float(-1.0);
                optional_comma();
                ps.media_radius_mult = optional_float(1.0);
                break;
            case Kw::k_spacing: ps.spacing = parse_float(); break;
            case Kw::k_count: ps.count = whole_number("photon count"); break;
            case Kw::k_expand_thresholds: {
                ps.expand_tolerance = parse_float();
                optional_comma();
                ps.expand_min = whole_number("expand_thresholds");
                if (ps.expand_tolerance < 0.0) {
                    warning(t, "The first parameter of expand_thresholds must be greater than or equal to 0; "
                               "setting it to 0 now");
                    ps.expand_tolerance = 0.0;
                }
                if (ps.expand_min < 0) {
                    warning(t, "The second parameter of expand_thresholds must be greater than or equal to 0; "
                               "setting it to 0 now");
                    ps.expand_min = 0;
                }
                break;
            }
            case Kw::k_gather:
                ps.gather_min = whole_number("gather");
                optional_comma();
                ps.gather_max = whole_number("gather");
                break;
            case Kw::k_jitter: ps.jitter = parse_float(); break;
            case Kw::k_autostop: ps.autostop = parse_float(); break;
            case Kw::k_adc_bailout: ps.adc_bailout = parse_float(); break;
            case Kw::k_max_trace_level: ps.max_trace_level = whole_number("max_trace_level"); break;
            case Kw::k_load_file: {  // found as data files are (tracer/render/photon_file.cpp)
                const Token at = peek();
                const std::string name = parse_string();
                ps.load_file = find_data_file(name, sources_.empty() ? nullptr : sources_.back().file);
                if (ps.load_file.empty()) error(at, "cannot find photon file \"" + name + "\" (load_file)");
                ps.save_file.clear();
                break;
            }
            case Kw::k_save_file: {  // written where #fopen may write
                const Token at = peek();
                ps.save_file = parse_string();
                if (!may_write(ps.save_file))
                    error(at, "writing the photon file \"" + ps.save_file +
                                  "\" is not allowed: files may be written only in the scene's folder, the output "
                                  "image's folder, the current folder and folders given with --allow-write=DIR");
                ps.load_file.clear();
                break;
            }
            case Kw::k_media: {
                const Token at = peek();
                ps.media_steps = whole_number("media photon steps");
                if (ps.media_steps < 0) error(at, "max media steps must be non-negative");
                optional_comma();
                ps.media_factor = optional_float(1.0);
                if (!(ps.media_factor > 0.0)) error(at, "media spacing factor must be greater than zero");
                if (ps.media_steps > 0)
                    warning_once("media-photons", t, "photons in media are not supported yet; only surface photons are shot");
                break;
            }
            default: error(t, "unexpected " + t.text + " in photons");
        }
    }
    ps.enabled = ps.gather_max > 0;  // a maximum gather count of 0 means no photon maps
    if (ps.enabled) {
        if (ps.gather_min < 0) error(kw, "min_gather_count cannot be negative");
        if (ps.gather_min > ps.gather_max) error(kw, "min_gather_count must be less than max_gather_count");
    }
    scene_.settings.photons = ps;
}

void Parser::parse_object_photons(ObjectPhotons& op) {
    const Token open = expect('{', "after photons");
    DepthGuard guard(*this, open);
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in photons");
        switch (t.kw) {
            case Kw::k_target:
                op.spacing_mult = optional_float(1.0);
                op.target = op.spacing_mult > 0.0;
                break;
            case Kw::k_refraction: op.refraction = switch_of(parse_float()); break;
            case Kw::k_reflection: op.reflection = switch_of(parse_float()); break;
            case Kw::k_pass_through: op.pass_through = int(optional_float(1.0)) != 0; break;
            case Kw::k_collect: op.collect = optional_float(1.0) > 0.0; break;
            default: error(t, "unexpected " + t.text + " in photons");
        }
        // POV-Ray's CheckPassThru: pass_through, target and refraction cannot all be on.
        if (op.pass_through && op.target && op.refraction != PhotonSwitch::Off) {
            if (t.is(Kw::k_pass_through) || op.refraction != PhotonSwitch::On) {
                warning(t, "Cannot use pass_through with refraction & target; turning off refraction");
                op.refraction = PhotonSwitch::Off;
            } else {
                warning(t, "Cannot use pass_through with refraction & target; turning off pass_through");
                op.pass_through = false;
            }
        }
    }
}

void Parser::parse_light_photons(LightPhotons& lp) {
    const Token open = expect('{', "after photons");
    DepthGuard guard(*this, open);
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in photons");
        switch (t.kw) {
            case Kw::k_refraction: lp.refraction = switch_of(parse_float()); break;
            case Kw::k_reflection: lp.reflection = switch_of(parse_float()); break;
            case Kw::k_area_light: lp.area_light = true; break;
            default: error(t, "unexpected " + t.text + " in photons");
        }
    }
}

}  // namespace pov::parse
