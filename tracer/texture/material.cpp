// Preparing and evaluating pigments, normals and textures (see material.hpp).
#include "tracer/texture/material.hpp"

#include <cmath>

#include "tracer/texture/image_map.hpp"

namespace pov::tex {

MapPick search_map(const std::vector<double>& values, double v) {
    MapPick r;
    const int last = int(values.size()) - 1;
    if (last < 0) return r;
    if (v >= values[std::size_t(last)]) {
        r.prev = r.cur = last;
        return r;
    }
    int cur = 0, prev = 0;
    while (v > values[std::size_t(cur)]) {
        prev = cur;
        ++cur;
    }
    if (v == values[std::size_t(cur)]) prev = cur;
    r.prev = prev;
    r.cur = cur;
    if (prev != cur) r.f = (v - values[std::size_t(prev)]) / (values[std::size_t(cur)] - values[std::size_t(prev)]);
    return r;
}

namespace {
bool colour_opaque(const RGBFT& c) { return c.filter == 0.0 && c.transmit == 0.0; }

// The slope_map's Hermite cubic between <height, slope> pairs (normal.cpp, Hermite_Cubic).
double hermite(double t, const Vec2& a, const Vec2& b) {
    const double tt = t * t, ttt = tt * t;
    double r = ttt * (a.y + b.y + 2.0 * (a.x - b.x));
    r += -tt * (2.0 * a.y + b.y + 3.0 * (a.x - b.x));
    r += t * a.y + a.x;
    return r;
}

// The four directions of the numerical gradient (normal.cpp, Pyramid_Vect).
constexpr double kPyramid[4][3] = {{0.942809041, -0.333333333, 0.0},
                                   {-0.471404521, -0.333333333, 0.816496581},
                                   {-0.471404521, -0.333333333, -0.816496581},
                                   {0.0, 1.0, 0.0}};
}  // namespace

Vec3 uv_point() {
    const ShadingContext* c = shading_context();
    return c ? Vec3(c->uv.x, c->uv.y, 0.0) : Vec3(0.0);
}

RGBFT PigmentEval::eval_patterned(const Vec3& world) const {
    const Vec3 tp = pat.warp(uv ? uv_point() : world);
    if (pat.type == PatternType::image_map) return image_map_colour(*pat.image, tp);
    if (average) {  // POV-Ray's Do_Average_Pigments (weights in float)
        RGBFT sum;
        float total = 0.0f;
        for (std::size_t i = 0; i < pigments.size(); ++i) {
            const RGBFT c = pigments[i]->eval(tp);
            const double w = values[i];
            sum.rgb += c.rgb * w;
            sum.filter += c.filter * w;
            sum.transmit += c.transmit * w;
            total += float(w);
        }
        const double t = double(total);
        return {sum.rgb / t, sum.filter / t, sum.transmit / t};
    }
    const double v = pat.value(tp);
    const MapPick m = search_map(values, v);
    if (!colors.empty()) {
        if (m.prev == m.cur) return colors[std::size_t(m.cur)];
        // cur * w + prev * (1 - w) on all five channels
        const RGBFT& a = colors[std::size_t(m.prev)];
        const RGBFT& b = colors[std::size_t(m.cur)];
        const double w = m.f;
        return {b.rgb * w + a.rgb * (1.0 - w), b.filter * w + a.filter * (1.0 - w),
                b.transmit * w + a.transmit * (1.0 - w)};
    }
    // Pigment map: the entries are evaluated at this pigment's warped point.
    const RGBFT c = pigments[std::size_t(m.cur)]->eval(tp);
    if (m.prev == m.cur) return c;
    const RGBFT p = pigments[std::size_t(m.prev)]->eval(tp);
    const double f = m.f;
    return {p.rgb + f * (c.rgb - p.rgb), p.filter + f * (c.filter - p.filter), p.transmit + f * (c.transmit - p.transmit)};
}

void NormalEval::perturb(Vec3& n, const Vec3& world_point) const {
    const Vec3 world = uv ? uv_point() : world_point;
    const bool nbs = no_bump_scale;
    if (average) {  // POV-Ray's Do_Average_Normals (weights summed in float)
        n = pat.warp_normal(n, nbs);
        const Vec3 tp = pat.warp(world);
        Vec3 sum(0.0);
        float total = 0.0f;
        for (std::size_t i = 0; i < normals.size(); ++i) {
            Vec3 v = n;
            if (normals[i]) normals[i]->perturb(v, tp);
            sum += values[i] * v;
            total += float(values[i]);
        }
        n = pat.unwarp_normal(sum / double(total), nbs);
        return;
    }
    if (!values.empty()) {  // normal_map or list of normals
        const Vec3 tp = pat.warp(world);
        const MapPick m = search_map(values, pat.value(tp));
        n = pat.warp_normal(n, nbs);
        Vec3 p1 = n;
        if (const NormalEval* c = normals[std::size_t(m.cur)]) c->perturb(n, tp);
        if (m.prev != m.cur) {
            if (const NormalEval* p = normals[std::size_t(m.prev)]) p->perturb(p1, tp);
            n = (1.0 - m.f) * p1 + m.f * n;
        }
        n = glm::normalize(pat.unwarp_normal(n, nbs));
        return;
    }
    n = pat.warp_normal(n, nbs);
    const Vec3 tp = pat.warp(world);
    if (pat.normal_fn) {
        pat.normal_fn(tp, pat, amount, n);
    } else {
        const double a = amount * -5.0 * (0.02 / accuracy);
        for (const auto& d : kPyramid) {
            const Vec3 dir(d[0], d[1], d[2]);
            double v = pat.value(tp + accuracy * dir);
            if (!slope_values.empty()) {
                const MapPick m = search_map(slope_values, v);
                v = m.prev == m.cur ? slopes[std::size_t(m.cur)].x
                                    : hermite(m.f, slopes[std::size_t(m.prev)], slopes[std::size_t(m.cur)]);
            }
            n += (v * a) * dir;
        }
    }
    n = pat.unwarp_normal(n, nbs);
}

PatternEval TexturePool::prepare(const Pattern& p) {
    PatternEval e(p, noise_generator_);
    if (p.pigment) e.pigment = pigment(*p.pigment);  // pigment_pattern
    e.waves = &waves_;
    return e;
}

const PigmentEval* TexturePool::pigment(const Pigment& p) {
    if (auto it = done_.find(&p); it != done_.end()) return static_cast<const PigmentEval*>(it->second);
    PigmentEval& e = pigments_.emplace_back();
    done_[&p] = &e;
    if (p.solid()) {
        e.solid = true;
        e.color = p.color;
        e.opaque = colour_opaque(p.color);
        return &e;
    }
    e.solid = false;
    e.uv = p.uv_mapping;
    e.pat = prepare(p.pattern);
    e.uses_uv = e.uv || (e.pat.pigment && e.pat.pigment->uses_uv);
    if (p.pattern.type == PatternType::image_map) {
        e.opaque = image_map_opaque(*p.pattern.image);
        return &e;
    }
    e.average = (pattern_info(p.pattern.type).flags & kAverage) != 0;
    if (p.map_kind == Pigment::MapKind::Pigment) {
        e.opaque = true;
        for (const auto& en : p.pigments) {
            e.values.push_back(double(float(en.value)));
            const PigmentEval* c = pigment(*en.pigment);
            e.pigments.push_back(c);
            e.opaque = e.opaque && c->opaque;
            e.uses_uv = e.uses_uv || c->uses_uv;
        }
    } else {
        // POV-Ray's default maps go by its pattern types, where mandel of another exponent is
        // another type (with the grey default)
        const bool plain_default = p.pattern.type == PatternType::mandel && p.pattern.fractal.exponent != 2;
        const ColorMap map = p.map_kind == Pigment::MapKind::Color ? p.map
                             : default_color_map(plain_default ? PatternType::Plain : p.pattern.type);
        e.opaque = true;
        for (const auto& en : map.entries) {
            e.values.push_back(double(float(en.value)));
            e.colors.push_back(en.color);
            e.opaque = e.opaque && colour_opaque(en.color);
        }
    }
    return &e;
}

const NormalEval* TexturePool::normal(const NormalPerturbation& n) {
    if (auto it = done_.find(&n); it != done_.end()) return static_cast<const NormalEval*>(it->second);
    NormalEval& e = normals_.emplace_back();
    done_[&n] = &e;
    e.pat = prepare(n.pattern);
    e.uv = n.uv_mapping;
    e.uses_uv = e.uv || (e.pat.pigment && e.pat.pigment->uses_uv);
    e.amount = double(float(n.amount));
    e.accuracy = double(float(n.accuracy));
    e.no_bump_scale = n.no_bump_scale;
    e.average = (pattern_info(n.pattern.type).flags & kAverage) != 0;
    for (const auto& s : n.slope_map) {
        e.slope_values.push_back(double(float(s.value)));
        e.slopes.push_back(s.slope);
    }
    for (const auto& en : n.normals) {
        e.values.push_back(double(float(en.value)));
        e.normals.push_back(en.normal && !en.normal->pattern.is_plain() ? normal(*en.normal) : nullptr);
        if (e.normals.back()) e.uses_uv = e.uses_uv || e.normals.back()->uses_uv;
    }
    return &e;
}

const TextureEval* TexturePool::texture(const Texture& t) {
    if (auto it = done_.find(&t); it != done_.end()) return static_cast<const TextureEval*>(it->second);
    TextureEval& e = textures_.emplace_back();
    done_[&t] = &e;
    e.uv = t.uv_mapping;
    e.uses_uv = e.uv;
    if (t.patterned()) {
        e.pattern = &patterns_.emplace_back(prepare(*t.pattern));
        if (e.pattern->pigment) e.uses_uv = e.uses_uv || e.pattern->pigment->uses_uv;
        e.average = (pattern_info(t.pattern->type).flags & kAverage) != 0;
        e.opaque = true;
        for (const auto& en : t.map) {
            e.values.push_back(double(float(en.value)));
            const TextureEval* c = texture(*en.texture);
            e.children.push_back(c);
            e.opaque = e.opaque && c->opaque;
            e.uses_uv = e.uses_uv || c->uses_uv;
        }
        return &e;
    }
    for (const TextureLayer& l : t.layers) {
        LayerEval le;
        le.pigment = pigment(*l.pigment);
        le.finish = l.finish.get();
        if (l.normal && !l.normal->pattern.is_plain()) le.normal = normal(*l.normal);
        e.opaque = e.opaque || le.pigment->opaque;
        e.uses_uv = e.uses_uv || le.pigment->uses_uv || (le.normal && le.normal->uses_uv);
        e.layers.push_back(le);
    }
    return &e;
}

}  // namespace pov::tex
