// Pigment blocks and bodies: a colour, or a pattern with a colour map, a pigment map or a list
// of items. POV-Ray 3.7 parser/parstxtr.cpp (Parse_Pigment, Parse_Pattern).
#include "parser/pattern_bodies.hpp"

namespace pov::parse {

namespace {
void mark_unsupported(Pigment& p, const Token& t, const std::string& what) {
    if (!p.unsupported.empty()) return;
    p.unsupported = what;
    p.where = loc_of(t);
}
}  // namespace

std::shared_ptr<const Pigment> Parser::parse_pigment_block(const Pigment& base) {
    const Token open = expect('{', "after pigment");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    Pigment p = base;
    if (p.where.line == 0) p.where = loc_of(open);
    parse_pigment_body(p, false);
    if ((pattern_info(p.pattern.type).flags & kAverage) && p.map_kind != Pigment::MapKind::Pigment)
        error(open, "average needs a pigment_map");
    return std::make_shared<Pigment>(std::move(p));
}

void Parser::parse_pigment_list(Pigment& p, int count) {
    const ColorMap defaults = default_color_map(p.pattern.type);
    p.map = ColorMap{};
    p.pigments.clear();
    if (peek().is(Kw::k_pigment)) {
        p.map_kind = Pigment::MapKind::Pigment;
        int i = 0;
        while (i < count && peek().is(Kw::k_pigment)) {
            next();
            p.pigments.push_back({double(i), parse_pigment_block(*default_layer().pigment)});
            optional_comma();
            ++i;
        }
        for (; i < count; ++i) p.pigments.push_back({double(i), default_layer().pigment});
        return;
    }
    p.map_kind = Pigment::MapKind::Color;
    int i = 0;
    while (i < count && starts_color(peek()) && !(peek().kind == TokKind::Ident && peek().sym &&
                                                  !std::holds_alternative<VecVal>(peek().sym->data) &&
                                                  !std::holds_alternative<double>(peek().sym->data))) {
        p.map.entries.push_back({double(i), parse_color()});
        optional_comma();
        ++i;
    }
    for (; i < count; ++i) p.map.entries.push_back({double(i), defaults.entries[std::size_t(i)].color});
}

void Parser::parse_pigment_body(Pigment& p, bool entry) {
    Token t;
    while (next_body_token(t, entry)) {
        if (take_declared(t, p)) continue;
        const bool pattern_kw = t.kind == TokKind::Keyword && pattern_from_name(t.text) != PatternType::Count;
        if (t.kind == TokKind::Ident || t.kind == TokKind::Number || t.is('<') || t.is('(') ||
            (t.kind == TokKind::Keyword && starts_color(t) && !pattern_kw && !is_unsupported_pattern_keyword(t.kw))) {
            unget(t);
            p.color = parse_color();
            p.pattern = Pattern{};
            p.map_kind = Pigment::MapKind::Default;
            continue;
        }
        if (t.kind != TokKind::Keyword) error(t, "unexpected token in pigment");
        if (is_unsupported_pattern_keyword(t.kw)) {
            mark_unsupported(p, t, t.text);
            skip_body(entry);
            return;
        }
        if (pattern_kw) {
            const Pattern keep = p.pattern;
            p.pattern.type = PatternType::Plain;
            parse_pattern_keyword(t, p.pattern);
            // transforms and warps written before the pattern keyword stay
            p.pattern.warps = keep.warps;
            if (pattern_info(p.pattern.type).flags & kNormalOnly) error(t, t.text + " can only be used in a normal");
            if (pattern_info(p.pattern.type).flags & kTodo) mark_unsupported(p, t, t.text);
            if (const int n = pattern_info(p.pattern.type).list_items()) {
                parse_pigment_list(p, n);
                close_object_pattern(p.pattern);
            }
            else if (p.map_kind == Pigment::MapKind::Color && p.map.entries.empty()) p.map_kind = Pigment::MapKind::Default;
            continue;
        }
        if (parse_pattern_modifier(t, p.pattern)) continue;
        switch (t.kw) {
            case Kw::k_uv_mapping:  // the rest of the block is the uv-mapped pigment
                p.uv_mapping = true;
                p.pattern.warps.clear();
                continue;
            case Kw::k_color_map: case Kw::k_colour_map:
                if (pattern_info(p.pattern.type).list_items() || (pattern_info(p.pattern.type).flags & kAverage))
                    error(t, "cannot use color_map with this pattern type");
                p.map = *parse_color_map_block();
                p.map_kind = Pigment::MapKind::Color;
                continue;
            case Kw::k_density_map:
                if (!density_mode_) error(t, "density_map can only be used in a density");
                [[fallthrough]];
            case Kw::k_pigment_map:
                if (density_mode_ && t.is(Kw::k_pigment_map)) error(t, "pigment_map can only be used in a pigment");
                if (pattern_info(p.pattern.type).list_items()) error(t, "cannot use " + t.text + " with this pattern type");
                parse_map_block("pigment_map", BlendMapVal::Kind::Pigment, &BlendMapVal::pigments, p.pigments,
                                [&] { return parse_pigment_entry(); }, (pattern_info(p.pattern.type).flags & kAverage) != 0);
                p.map_kind = Pigment::MapKind::Pigment;
                continue;
            case Kw::k_quick_color: case Kw::k_quick_colour:
                parse_color();  // POV-Ray uses it only for +Q5 and below
                continue;
            default: break;
        }
        error(t, "unexpected '" + t.text + "' in pigment");
    }
}

// A pigment_map entry's pigment (up to its `]`), from the #default pigment.
std::shared_ptr<const Pigment> Parser::parse_pigment_entry() {
    Pigment e = *default_layer().pigment;
    e.where = loc_of(peek());
    parse_pigment_body(e, true);
    return std::make_shared<Pigment>(std::move(e));
}

}  // namespace pov::parse
