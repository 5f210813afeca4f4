#pragma once
// The functions behind pattern_functions(): raw_<keyword> for every pattern of
// POVTRACE_PATTERNS (scene/pattern.hpp), and the closed-form normals of the few patterns that
// have one (POV-Ray 3.7 texture/normal.cpp); every other normal pattern takes the numerical
// gradient of its value.
#include "tracer/texture/pattern_eval.hpp"

namespace pov::tex {

#define POVTRACE_PATTERN_DECL(name, wave, flags) double raw_##name(const Vec3& p, const PatternEval& pat);
POVTRACE_PATTERNS(POVTRACE_PATTERN_DECL)
#undef POVTRACE_PATTERN_DECL

void normal_bumps_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_dents_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_wrinkles_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_ripples_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_waves_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_quilted_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_facets_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);
void normal_bump_map_fn(const Vec3& p, const PatternEval& pat, double amount, Vec3& n);  // image_pattern.cpp

template <PatternType T> inline constexpr NormalFn special_normal = nullptr;
template <> inline constexpr NormalFn special_normal<PatternType::bumps> = &normal_bumps_fn;
template <> inline constexpr NormalFn special_normal<PatternType::dents> = &normal_dents_fn;
template <> inline constexpr NormalFn special_normal<PatternType::wrinkles> = &normal_wrinkles_fn;
template <> inline constexpr NormalFn special_normal<PatternType::ripples> = &normal_ripples_fn;
template <> inline constexpr NormalFn special_normal<PatternType::waves> = &normal_waves_fn;
template <> inline constexpr NormalFn special_normal<PatternType::quilted> = &normal_quilted_fn;
template <> inline constexpr NormalFn special_normal<PatternType::facets> = &normal_facets_fn;
template <> inline constexpr NormalFn special_normal<PatternType::bump_map> = &normal_bump_map_fn;

}  // namespace pov::tex
