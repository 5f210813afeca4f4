// media{} and density{} blocks (POV-Ray 3.7's Parse_Media / Parse_Media_Density_Pattern):
// interior media, atmospheric media and their declared identifiers (docs/media.md).
#include "parser/parser.hpp"

namespace pov::parse {

namespace {
// Moves every density of `m` written so far (POV-Ray's Transform_Density).
void transform_densities(Media& m, const Transform& t) {
    for (auto& d : m.density) {
        if (d->solid()) continue;
        auto p = std::make_shared<Pigment>(*d);
        p->pattern.add_transform(t);
        d = p;
    }
}
}  // namespace

void transform_media(std::vector<Media>& media, const Transform& t) {
    for (Media& m : media) transform_densities(m, t);
}

std::shared_ptr<const Pigment> Parser::parse_density_block() {
    const Token open = expect('{', "after density");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    // POV-Ray's Create_Pigment: a density starts as plain black; a pattern without a map
    // takes the pattern's default map, as a pigment does.
    Pigment p;
    p.color = RGBFT{RGB(0.0), 0.0, 0.0};
    p.where = loc_of(open);
    const bool saved = density_mode_;
    density_mode_ = true;
    parse_pigment_body(p, false);
    density_mode_ = saved;
    return std::make_shared<Pigment>(std::move(p));
}

Media Parser::parse_media_block() {
    const Token open = expect('{', "after media");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Media m;
    m.where = loc_of(open);
    if (scene_.version < 3.5) {  // POV-Ray's defaults before 3.5
        m.method = 1;
        m.intervals = 10;
        m.min_samples = m.max_samples = 1;
    }
    if (peek().kind == TokKind::Ident && peek().sym) {
        if (auto* mp = std::get_if<std::shared_ptr<const Media>>(&peek().sym->data)) {
            m = **mp;
            next();
        }
    }
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}'");
        Transform tr;
        if (parse_transform_item(t, tr)) {
            transform_densities(m, tr);
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in media");
        switch (t.kw) {
            case Kw::k_intervals: {
                const Token at = peek();
                m.intervals = whole(parse_float(), at, "intervals", -2147483647, 1000000);
                if (m.intervals < 1) error(at, "at least one interval is needed in media");
                break;
            }
            case Kw::k_samples: {
                const Token at = peek();
                m.min_samples = whole(parse_float(), at, "media samples", -2147483647, 1000000);
                optional_comma();
                m.max_samples = m.min_samples;
                const Token& n = peek();
                if (n.kind == TokKind::Number || n.is('(') || n.is('-') || n.is('+') ||
                    (n.kind == TokKind::Ident && n.sym && std::holds_alternative<double>(n.sym->data)))
                    m.max_samples = whole(parse_float(), peek(), "media samples", -2147483647, 1000000);
                if (m.min_samples < 1) error(at, "at least one sample per interval is needed in media");
                if (m.max_samples < m.min_samples)
                    error(at, "maximum number of samples per interval smaller than minimum number");
                break;
            }
            case Kw::k_method: {
                const Token at = peek();
                m.method = whole(parse_float(), at, "media method", -2147483647, 2147483647);
                if (m.method < 1 || m.method > 3) error(at, "media method choices are 1, 2, or 3");
                break;
            }
            case Kw::k_jitter: m.jitter = parse_float(); break;
            case Kw::k_aa_threshold: {
                const Token at = peek();
                m.aa_threshold = parse_float();
                if (!(m.aa_threshold > 0.0)) error(at, "aa_threshold in media must be greater than zero");
                break;
            }
            case Kw::k_aa_level: {
                const Token at = peek();
                m.aa_level = whole(parse_float(), at, "aa_level", -2147483647, 64);
                if (m.aa_level < 1) error(at, "aa_level in media must be at least one");
                break;
            }
            case Kw::k_collect: optional_bool(); break;  // photons: not used
            case Kw::k_absorption: m.absorption = parse_color().rgb; break;
            case Kw::k_emission: m.emission = parse_color().rgb; break;
            case Kw::k_scattering: {
                const Token sopen = expect('{', "after scattering");
                DepthGuard sguard(*this, sopen);
                const Token at = peek();
                m.scattering_type = whole(parse_float(), at, "scattering type", -2147483647, 2147483647);
                if (m.scattering_type < 1 || m.scattering_type > 5)
                    error(at, "unknown scattering type " + std::to_string(m.scattering_type) + " (1 to 5)");
                optional_comma();
                m.scattering = parse_color().rgb;
                for (;;) {
                    Token s = next();
                    if (s.is('}')) break;
                    if (s.is(Kw::k_eccentricity)) {
                        if (m.scattering_type != 5) error(s, "eccentricity cannot be used with this scattering type");
                        m.eccentricity = parse_float();
                    } else if (s.is(Kw::k_extinction)) {
                        m.extinction = parse_float();
                    } else {
                        error(s, "unexpected '" + s.text + "' in scattering");
                    }
                }
                break;
            }
            case Kw::k_confidence: {
                const Token at = peek();
                m.confidence = parse_float();
                if (m.confidence < 0.0 || m.confidence >= 1.0) error(at, "illegal confidence value in media");
                break;
            }
            case Kw::k_variance: m.variance = parse_float(); break;
            case Kw::k_ratio: m.ratio = parse_float(); break;
            case Kw::k_density: m.density.push_back(parse_density_block()); break;
            default: error(t, "unexpected '" + t.text + "' in media");
        }
    }
    return m;
}

}  // namespace pov::parse
