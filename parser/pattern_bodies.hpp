#pragma once
// What the pattern-based parsers share: patterns.cpp (pattern keywords, modifiers, warps),
// blend_maps.cpp (colour maps and declared maps), pigments.cpp, normals.cpp and
// texture_bodies.cpp. POV-Ray 3.7 parser/parstxtr.cpp and parser/express.cpp.
#include <string>

#include "parser/parser.hpp"

namespace pov::parse {

constexpr std::size_t kMaxMapEntries = 256;  // POV-Ray's MAX_BLEND_MAP_ENTRIES

// Pattern keywords POV-Ray has that povtrace does not draw yet: parsed over, reported where used.
bool is_unsupported_pattern_keyword(Kw k);

// POV-Ray takes map entries as written and searches them in that order (Search_Blend_Map);
// entries out of order are legal but almost always a mistake (woods.inc has some): warned.
void check_entry_order(Parser& p, const Token& at, double prev, double v, const char* map);

// `{ Identifier }` as a whole map block: the declared map of that kind, or null.
const BlendMapVal* map_identifier(Parser& p, BlendMapVal::Kind kind, const char* name);

// `[value item]...` of pigment_map, normal_map, texture_map and slope_map; `item` parses the
// entry's contents (up to the `]`).
template <class F>
void Parser::parse_map_entries(const Token& open, const char* name, F&& item, bool weights) {
    std::size_t n = 0;
    double prev = 0.0;
    for (;;) {
        Token t = next();
        if (t.is('}')) break;
        if (!t.is('[')) error(t, std::string("expected '[' to start a ") + name + " entry");
        if (n >= kMaxMapEntries)
            error(t, std::string("too many entries in ") + name + " (at most " + std::to_string(kMaxMapEntries) + ")");
        const Token vt = peek();
        no_less_than_ = true;  // `[0 <0, 1>]`: the value ends before the vector
        double v = 1.0;  // average's weights may be left out
        try {
            if (!weights || starts_expression(peek())) v = parse_float();
        } catch (...) {
            no_less_than_ = false;
            throw;
        }
        no_less_than_ = false;
        optional_comma();
        if (n > 0 && !weights) check_entry_order(*this, vt, prev, v, name);
        prev = v;
        item(v);
        ++n;
        expect(']', (std::string("to close a ") + name + " entry").c_str());
    }
    if (n == 0) error(open, std::string("a ") + name + " needs at least one entry");
}

// pigment_map / normal_map / texture_map `{ ... }` after its keyword, into `out`: a declared
// map of that kind (`{ M }`), or entries each parsed by `entry()` (which returns the item).
template <class E, class F>
void Parser::parse_map_block(const char* name, BlendMapVal::Kind kind, std::vector<E> BlendMapVal::*member,
                             std::vector<E>& out, F&& entry, bool weights) {
    const Token open = expect('{', (std::string("after ") + name).c_str());
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    out.clear();
    if (const BlendMapVal* m = map_identifier(*this, kind, name)) {
        out = (*m).*member;
        return;
    }
    parse_map_entries(open, name, [&](double v) { out.push_back({v, entry()}); }, weights);
}

// A declared pigment, normal or texture identifier in a body of the same kind: the body
// continues from a copy of it (`uv_mapping P`: P is what is uv-mapped).
template <class T>
bool Parser::take_declared(const Token& t, T& value) {
    if (t.kind != TokKind::Ident || !t.sym) return false;
    const auto* ptr = std::get_if<std::shared_ptr<const T>>(&t.sym->data);
    if (!ptr) return false;
    const bool uv = value.uv_mapping;
    value = *ptr ? **ptr : T{};
    value.uv_mapping = value.uv_mapping || uv;
    return true;
}

}  // namespace pov::parse
