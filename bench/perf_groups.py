#!/usr/bin/env python3
"""Sums a perf profile of povtrace by subsystem (the flat symbol list splits the PEGTL lexer
into hundreds of template instances, which hides where the time goes).

   perf report -i perf.data --no-children --sort dso,sym --stdio 2>/dev/null | python3 bench/perf_groups.py
"""
import re
import sys

GROUPS = [
    # (group, regex on "dso symbol"); first match wins
    ("start-up: dynamic loader + library initialisers", r"ld-linux|_dl_|do_lookup|check_match|OpenImageIO|gdcm|ustring"),
    ("lexer (PEGTL keyword alternatives, Token vector)", r"tao::pegtl|_ZN3tao5pegtl|pov::parse::tokenize|parse::Token"),
    ("parser (interpreter)", r"pov::parse::"),
    ("CSG interval lists (CsgTree::evaluate, sweep, combine, SmallVec<Span>)",
     r"CsgTree|sweep|combine|SmallVec|Span"),
    ("primitive intersection (*_hits, roots, triangles)",
     r"_hits|roots_impl|solve_|triangle|MeshAccel::crossings|polynomial"),
    ("scene traversal (BVH, closest_hit, shadow hits, solid_crossings)",
     r"closest_hit|for_each_shadow_hit|solid_crossings|Bvh|traverse"),
    ("BVH / mesh build", r"build_node|MeshAccel::MeshAccel|RenderScene::RenderScene|scene_builder"),
    ("shading, lights, textures, camera (Integrator, Pigment, fill_hit, pow)",
     r"Integrator|Pigment|fill_hit|shape_normal|pow|exp|camera|Camera|grid_m|ImageRenderer|reflectivity|optics|refract"),
    ("malloc/free", r"malloc|_int_free|cfree|operator new|operator delete|\bfree\b"),
    ("memcpy/memset/memcmp", r"mem(cpy|move|set|cmp)"),
    ("kernel (page faults, scheduling)", r"\[kernel|\[k\]"),
    ("image output (zlib, png)", r"libz|libpng|deflate"),
]


def summarise(lines, groups):
    """Prints the percentages of a flat perf report summed per (name, regex) group; the
    first group whose regex matches a line takes it, the rest is "other". perf_phases.py
    uses this with its own table."""
    tot = {}
    for line in lines:
        m = re.match(r"\s+([\d.]+)%\s+(.*)$", line)
        if not m:
            continue
        pct, rest = float(m.group(1)), m.group(2)
        g = next((name for name, rx in groups if re.search(rx, rest)), "other")
        tot[g] = tot.get(g, 0.0) + pct
    for g, p in sorted(tot.items(), key=lambda kv: -kv[1]):
        print("%6.1f%%  %s" % (p, g))


def main():
    summarise(sys.stdin, GROUPS)


if __name__ == "__main__":
    main()
