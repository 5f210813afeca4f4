#!/usr/bin/env python3
"""Sums a perf profile of povtrace's render by phase of a ray (issue 20), from the flat
self-time symbol list:

   perf record -F 2000 -o perf.data povtrace ... +WT1
   perf report -i perf.data --no-children --sort sym --stdio 2>/dev/null | python3 bench/perf_phases.py

Inlining merges some phases: the BVH walk and the roots of lone spheres, boxes and planes are
inlined into RenderScene::closest_hit / shadow_hits (counted as traversal), and the shadow
query's callbacks into shadow rays. First matching rule wins.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from perf_groups import summarise  # noqa: E402

PHASES = [
    ("shadow rays (shadow_hits, point_shadow, light_ray, shadow filtering)",
     r"shadow_hits|point_shadow|light_ray|shadow_colour|fill_shadow_hit|for_each_shadow_hit|area_shadow|torus_crosses"),
    ("CSG span combination (CsgTree::evaluate, sweep, combine, SmallVec, emit_crossings)",
     r"CsgTree|sweep|combine|difference11|intersection11|union11|merge_sorted|SmallVec|Span|emit_crossings|complement|apply_clip|spans_settled|general_crossings"),
    ("primitive tests (*_hits, roots, solvers)",
     r"_hits|_roots|roots_impl|bracketed_root|poly_eval|solve|quartic|cubic|polynomial|torus|sphere_|box_|plane_|cone_|nearest_parameter|in_outline|__variant.*shape_hits"),
    ("traversal (closest_hit incl. inlined BVH walk and lone sphere/box/plane roots)",
     r"closest_hit|Bvh|traverse|solid_crossings|each_solid_along|visit_containing"),
    ("interior bookkeeping (InteriorStack, media_at, refract_eta, containing)",
     r"InteriorStack|medium_key|media_at|refract_eta|containing|inside"),
    ("hit record (fill_hit, normals, uv)", r"fill_hit|shape_normal|unit_normal|shape_uv|corner_infos|info_for"),
    ("shading (textures, lights, finish, reflection/refraction directions)",
     r"Integrator|tex::|Pigment|pattern|reflectivity|refract|reflection|fresnel|pow|exp|log|sin|cos|sqrt"),
    ("AA and camera (grid_m1, camera rays, image)", r"grid_m|ImageRenderer|CameraRays|Camera|aa_|AaMetric|Image"),
    ("start-up, parse, output", r"_dl_|ld-linux|pegtl|parse::|libz|png|deflate"),
    ("kernel", r"\[k\]"),
    ("threads, malloc, memcpy", r"tbb|malloc|free|operator new|operator delete|mem(cpy|move|set|cmp)"),
]



def main():
    summarise(sys.stdin, PHASES)


if __name__ == "__main__":
    main()
