// Normal blocks and bodies: a pattern with a bump size, slope map, normal map or list of
// normals. POV-Ray 3.7 parser/parstxtr.cpp (Parse_Tnormal, Parse_Pattern).
#include "parser/pattern_bodies.hpp"

namespace pov::parse {

std::shared_ptr<const NormalPerturbation> Parser::parse_normal_block(const NormalPerturbation* base) {
    const Token open = expect('{', "after normal");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    NormalPerturbation n = base ? *base : NormalPerturbation{};
    parse_normal_body(n, false);
    if ((pattern_info(n.pattern.type).flags & kAverage) && n.normals.empty())
        error(open, "average needs a normal_map");
    // A normal with no pattern matters only as a base (`#default { normal { bump_size 1.5 } }`).
    if (n.pattern.is_plain() && n.unsupported.empty() && n.amount == 0.5 && n.accuracy == 0.02 &&
        !n.no_bump_scale && n.normals.empty())
        return nullptr;
    return std::make_shared<NormalPerturbation>(std::move(n));
}

void Parser::parse_normal_body(NormalPerturbation& n, bool entry) {
    auto unsupported = [&](const Token& t) {
        if (n.unsupported.empty()) {
            n.unsupported = t.text;
            n.where = loc_of(t);
        }
    };
    Token t;
    while (next_body_token(t, entry)) {
        if (take_declared(t, n)) continue;
        if (t.kind == TokKind::Number || t.kind == TokKind::Ident || t.is('(') || t.is('-')) {
            unget(t);
            n.amount = parse_float();  // the bump size after a pattern or identifier
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in normal");
        if (is_unsupported_pattern_keyword(t.kw)) {
            unsupported(t);
            skip_body(entry);
            return;
        }
        if (pattern_from_name(t.text) != PatternType::Count) {
            const auto keep = n.pattern.warps;
            n.pattern = Pattern{};
            parse_pattern_keyword(t, n.pattern);
            n.pattern.warps = keep;
            n.normals.clear();
            n.slope_map.clear();
            if (n.pattern.type == PatternType::image_map) error(t, "image_map can only be used in a pigment (bump_map in a normal)");
            if (n.pattern.type == PatternType::bump_map && image_bump_size_) n.amount = *image_bump_size_;
            if (pattern_info(n.pattern.type).flags & kTodo) unsupported(t);
            if (const int count = pattern_info(n.pattern.type).list_items()) {
                int i = 0;
                while (i < count && peek().is(Kw::k_normal)) {
                    next();
                    n.normals.push_back({double(i), parse_normal_block(default_layer().normal.get())});
                    optional_comma();
                    ++i;
                }
                if (i > 0)
                    for (; i < count; ++i) n.normals.push_back({double(i), nullptr});
                close_object_pattern(n.pattern);
            }
            optional_comma();
            if (starts_expression(peek()) && !peek().is('<')) n.amount = parse_float();
            continue;
        }
        if (parse_pattern_modifier(t, n.pattern)) continue;
        switch (t.kw) {
            case Kw::k_uv_mapping:
                n.uv_mapping = true;
                n.pattern.warps.clear();
                continue;
            case Kw::k_bump_size: n.amount = parse_float(); continue;
            case Kw::k_accuracy: n.accuracy = parse_float(); continue;
            case Kw::k_no_bump_scale: n.no_bump_scale = optional_bool(); continue;
            case Kw::k_slope_map:
                parse_map_block("slope_map", BlendMapVal::Kind::Slope, &BlendMapVal::slopes, n.slope_map,
                                [&] { return parse_vector2(); });
                continue;
            case Kw::k_normal_map:
                if (pattern_info(n.pattern.type).list_items()) error(t, "cannot use normal_map with this pattern type");
                parse_map_block("normal_map", BlendMapVal::Kind::Normal, &BlendMapVal::normals, n.normals,
                                [&] { return parse_normal_entry(); }, (pattern_info(n.pattern.type).flags & kAverage) != 0);
                continue;
            case Kw::k_color_map: case Kw::k_colour_map: case Kw::k_pigment_map:
                error(t, t.text + " cannot be used in a normal");
            default: break;
        }
        error(t, "unexpected '" + t.text + "' in normal");
    }
}

// A normal_map entry's normal (up to its `]`), from the #default normal as POV-Ray's entries
// start; null when it does not perturb.
std::shared_ptr<const NormalPerturbation> Parser::parse_normal_entry() {
    NormalPerturbation e = default_layer().normal ? *default_layer().normal : NormalPerturbation{};
    parse_normal_body(e, true);
    const bool flat = e.pattern.is_plain() && e.unsupported.empty();
    return flat ? nullptr : std::make_shared<NormalPerturbation>(std::move(e));
}

}  // namespace pov::parse
