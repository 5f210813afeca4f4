// trace() and inside(): the object's render form is built at parse time (tracer/geometry) and intersected.
// The last object queried is kept (per thread), so a loop tracing one object builds it once.
#include "parser/trace.hpp"

#include <cmath>

#include "tracer/geometry/render_scene.hpp"
#include "tracer/render/constants.hpp"

namespace pov::parse {

namespace {
struct TraceCache {
    std::shared_ptr<const ObjectVal> object;
    std::unique_ptr<Scene> scene;
    std::unique_ptr<trace::RenderScene> render;
};
thread_local TraceCache tl_trace;

// The render form of the object named by `id` (kept for the next query of the same object).
const trace::RenderScene& render_form(Parser& p, const Token& id, const std::shared_ptr<const ObjectVal>& ov,
                                      const char* call) {
    if (tl_trace.object != ov || !tl_trace.render) {
        tl_trace.object.reset();
        tl_trace.render.reset();
        tl_trace.scene = std::make_unique<Scene>();
        tl_trace.scene->objects.push_back(ov->obj);
        try {
            tl_trace.render = std::make_unique<trace::RenderScene>(*tl_trace.scene);
        } catch (const SceneError& e) {
            p.error(id, std::string(call) + "(): " + e.what());
        }
        tl_trace.object = ov;
    }
    return *tl_trace.render;
}

std::shared_ptr<const ObjectVal> object_argument(Parser& p, const Token& id, const char* call) {
    if (id.kind != TokKind::Ident || !id.sym || !std::holds_alternative<std::shared_ptr<const ObjectVal>>(id.sym->data))
        p.error(id, std::string("expected an object identifier in ") + call + "()");
    return std::get<std::shared_ptr<const ObjectVal>>(id.sym->data);
}
}  // namespace

// inside(object, point): POV-Ray's exact inside test of the object (its CSG, clipped_by,
// inverse and transforms), 1 or 0. Thin shapes (planes' far side aside) have no inside.
Val parse_inside_call(Parser& p, const Token& kw) {
    p.expect('(', "after inside");
    const Token id = p.next();
    const auto ov = object_argument(p, id, "inside");
    p.optional_comma();
    const Vec3 point = p.parse_vector3();
    p.expect(')', "closing inside(");
    (void)kw;
    if (!ov->unsupported.empty()) {
        p.unsupported(id, "inside of " + ov->unsupported.front().feature);
        return 0.0;
    }
    return render_form(p, id, ov, "inside").containing(point).empty() ? 0.0 : 1.0;
}

Val parse_trace_call(Parser& p, const Token& kw) {
    p.expect('(', "after trace");
    const Token id = p.next();
    const auto ov = object_argument(p, id, "trace");
    if (!ov->unsupported.empty()) {
        p.unsupported(id, "trace of " + ov->unsupported.front().feature);
    }
    p.optional_comma();
    const Vec3 start = p.parse_vector3();
    p.optional_comma();
    const Token dir_tok = p.peek();
    Vec3 dir = p.parse_vector3();
    const double len = glm::length(dir);
    if (!(len > 0.0)) p.error(dir_tok, "trace() with a zero direction");
    dir /= len;
    p.optional_comma();
    std::shared_ptr<Value> normal_var;
    if (!p.peek().is(')')) {
        const Token nv = p.next();
        if (nv.kind != TokKind::Ident) p.error(nv, "expected a vector identifier for the normal in trace()");
        if (!nv.sym) p.error(nv, "undefined identifier '" + nv.text + "' (declare the normal's vector before trace())");
        normal_var = nv.sym;
    }
    p.expect(')', "closing trace(");
    Vec3 point(0.0), normal(0.0);
    if (ov->unsupported.empty()) {
        trace::SurfaceHit hit;
        if (render_form(p, id, ov, "trace").closest_hit(trace::Ray{start, dir}, trace::kMinIsectDepth, trace::kMaxDistance,
                                         trace::RayKind::Refracted, hit)) {
            point = hit.point;
            normal = hit.normal;
        }
    }
    if (normal_var) {
        VecVal v;
        v.n = 3;
        v.c[0] = normal.x;
        v.c[1] = normal.y;
        v.c[2] = normal.z;
        normal_var->data = v;
    }
    VecVal r;
    r.n = 3;
    r.c[0] = point.x;
    r.c[1] = point.y;
    r.c[2] = point.z;
    (void)kw;
    return r;
}

}  // namespace pov::parse
