// light_group { objects... light_source {...}... [global_lights [bool]] [transforms] }
// (POV-Ray 3.7's Parse_Light_Group and Promote_Local_Lights; docs/media.md, "Light groups").
#include "parser/parser.hpp"

namespace pov::parse {

std::shared_ptr<const ObjectVal> Parser::parse_light_group(const Token& kw) {
    const Token open = expect('{', "after light_group");
    BarrierScope blocks(*this, false);
    DepthGuard guard(*this, open);
    ObjectVal ov;
    ov.obj.where = loc_of(kw);
    ov.obj.geometry = Csg{};
    const int id = next_light_group_++;
    int own_lights = 0, objects = 0;
    bool global = false;  // global_lights is off by default
    for (;;) {
        const Token t = next();
        if (t.is('}')) break;
        if (t.kind == TokKind::Keyword && is_object_keyword(t.kw)) {
            auto child = parse_object(t);
            if (child->light_only) {
                // Only the group's own light sources are its lights; lights inside its
                // objects (a union holding a light) stay what they were.
                for (Light l : child->lights) {
                    l.group = id;
                    ov.lights.push_back(l);
                    ++own_lights;
                }
                continue;
            }
            ov.unsupported.insert(ov.unsupported.end(), child->unsupported.begin(), child->unsupported.end());
            std::get<Csg>(ov.obj.geometry).children.push_back(child->obj);
            for (const auto& l : child->lights) ov.lights.push_back(l);
            ++objects;
            continue;
        }
        Transform tr;
        if (parse_transform_item(t, tr)) {
            apply_transform(ov, tr);
            continue;
        }
        if (t.is(Kw::k_global_lights)) {
            global = optional_bool();
            continue;
        }
        if (t.is(Kw::k_photons)) {
            warning_once("photons", t, "photons are not supported; photons{} ignored");
            skip_block(t);
            continue;
        }
        if (t.kind == TokKind::End) error(t, "unexpected end of file: missing '}' for light_group");
        if (t.kind == TokKind::Ident && !t.sym) error(t, "undefined identifier '" + t.text + "'");
        error(t, "unexpected '" + t.text + "' in light_group (objects, light sources, global_lights and transformations)");
    }
    // POV-Ray gives the lights to the objects only when the group has both; an inner group
    // keeps its own lights (its objects do not see the outer group's), and the outermost
    // group's global_lights decides for every object inside it (scene_builder's push-down).
    if (own_lights > 0 && objects > 0) ov.obj.flags.light_group = id;
    ov.obj.flags.global_lights = global ? 1 : 0;
    return std::make_shared<ObjectVal>(std::move(ov));
}

}  // namespace pov::parse
