// The object pattern: `object { OBJECT [transforms] item item }` (POV-Ray 3.7 parstxtr.cpp,
// OBJECT_TOKEN in Parse_Pattern; pattern.cpp, object_pattern). The object is built into its
// render form once (as trace() does) and asked whether a point is inside it; the two items
// (outside, inside) are read by the pigment, normal or texture body that called this.
#include "parser/pattern_bodies.hpp"
#include "tracer/geometry/render_scene.hpp"

namespace pov::parse {

namespace {
class ObjectInside final : public InsideTest {
public:
    explicit ObjectInside(const Object& o) {
        scene_.objects.push_back(o);
        render_ = std::make_unique<trace::RenderScene>(scene_);
    }
    bool inside(const Vec3& p) const override { return !render_->containing(p).empty(); }

private:
    Scene scene_;  // the render form refers to it: declared first, destroyed last
    std::unique_ptr<trace::RenderScene> render_;
};
}  // namespace

void Parser::parse_object_pattern(const Token& kw, Pattern& pat) {
    expect('{', "after object");
    const Token c = next();
    std::shared_ptr<const ObjectVal> ov;
    if (c.kind == TokKind::Ident && c.sym && std::holds_alternative<std::shared_ptr<const ObjectVal>>(c.sym->data))
        ov = std::get<std::shared_ptr<const ObjectVal>>(c.sym->data);
    else if (c.kind == TokKind::Keyword && is_object_keyword(c.kw) && !c.is(Kw::k_light_source))
        ov = parse_object(c);
    else
        error(c, "expected an object or object identifier in the object pattern");
    if (!ov->unsupported.empty()) unsupported(c, ov->unsupported.front().feature, " (in an object pattern)");
    ObjectVal moved = *ov;
    for (;;) {  // transforms after the object move it (POV-Ray's Parse_Bound_Clip)
        Transform tr;
        const Token t = next();
        if (!parse_transform_item(t, tr)) {
            unget(t);
            break;
        }
        apply_transform(moved, tr);
    }
    try {
        pat.object = std::make_shared<ObjectInside>(moved.obj);
    } catch (const SceneError& e) {
        error(kw, std::string("object pattern: ") + e.what());
    }
}

// The `}` that closes an object pattern's block, after its items.
void Parser::close_object_pattern(const Pattern& pat) {
    if (pat.type == PatternType::object) expect('}', "to close the object pattern");
}

}  // namespace pov::parse
