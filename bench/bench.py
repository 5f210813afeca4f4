#!/usr/bin/env python3
"""povtrace vs POV-Ray 3.7: run time against error (issue 4). Run through bench/run.sh.

   python3 bench/bench.py --povtrace BIN --image-error BIN [--quick] [--runs N]
                          [--size WxH] [--only REGEX] [--skip-growth] [--out DIR]

For every scene: a converged POV-Ray reference (+AM1 +A0.0 +R5 -J, or the scene's own
reference knobs: large area-light grids, many focal-blur samples), then both renderers over
the scene's sweep of quality settings. Each (scene, renderer, setting) is run --runs times;
the whole-process wall time and the render time (from each program's statistics) are
medians. Error (RMSE, PSNR, FLIP) is of the first run's 16-bit PNG against the reference.
Writes results.csv, results.md, error_vs_time.png and growth.png into --out.
Only the Python standard library is used; the plot is drawn by gnuplot.
"""
import argparse
import csv
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
INC = "/usr/share/povray-3.7/include"
SAMPLES = "/usr/share/povray-3.7/scenes"

# quality sweeps: (label, options, declares); the label marked STD is the "standard" setting
# at which the equal-error comparison is made (the setting the check uses: +A0.3, jitter off)
AA_FULL = [("noaa", "-A", {}), ("a0.3r2", "+AM1 +A0.3 +R2", {}), ("a0.3r3", "+AM1 +A0.3 +R3", {}),
           ("a0.1r3", "+AM1 +A0.1 +R3", {}), ("a0.03r4", "+AM1 +A0.03 +R4", {}),
           ("am2a0.1r2", "+AM2 +A0.1 +R2", {})]
AA_QUICK = [("noaa", "-A", {}), ("a0.3r3", "+AM1 +A0.3 +R3", {}), ("a0.1r3", "+AM1 +A0.1 +R3", {})]
# povtrace's own adaptive mode (+AM3, not in POV-Ray: run for povtrace only), added to every
# anti-aliasing sweep; the "+AM3 vs +AM1/+AM2" table compares it with povtrace's other modes
AM3 = [("am3a0.3r3", "+AM3 +A0.3 +R3", {}), ("am3a0.15r3", "+AM3 +A0.15 +R3", {}),
       ("am3a0.07r3", "+AM3 +A0.07 +R3", {})]
# One setting finer than any POV-Ray runs, for povtrace only: without it povtrace's front ends
# at POV-Ray's finest setting, and where its error there is a hair above POV-Ray's (arealit2:
# 0.2%) the front could not be compared at POV-Ray's finest point at all.
FINE = [("a0.01r5", "+AM1 +A0.01 +R5", {})]
# examples/ and sample scenes get three settings (cheap, standard, fine) to keep the full run
# near an hour on 2 cores; the bench/ scenes get the whole sweep
AA_SHORT = [("noaa", "-A", {}), ("a0.3r3", "+AM1 +A0.3 +R3", {}), ("a0.03r4", "+AM1 +A0.03 +R4", {})]
# sample scenes used in the full run (when bench/sample_scenes.txt lists them): many objects,
# CSG and mirrors, glass, area lights
PREFERRED_SAMPLES = ("advanced/infinitybox.pov", "advanced/sombrero.pov", "interior/iortest.pov",
                     "interior/atten1.pov", "lights/arealit1.pov", "lights/arealit2.pov", "lights/soft.pov",
                     "objects/polygon.pov")
STD = "a0.3r3"
REF_AA = "+AM1 +A0.0 +R5"  # --ref-aa replaces it (e.g. "+AM1 +A0.0 +R9 +J": closer to converged)


def povtrace_only(opts):
    return "+AM3" in opts.split() or opts in [o for _, o, _ in FINE]


def area_sweep(quick):
    aa = "+AM1 +A0.3 +R3"
    grids = (2, 5, 9) if quick else (2, 3, 5, 9, 13)
    sweep = [("al%d" % n, aa, {"AL": n, "ALAD": 1}) for n in grids]
    sweep += [("noaa_al5", "-A", {"AL": 5, "ALAD": 1})]
    if not quick:
        sweep += [("a0.1r3_al9", "+AM1 +A0.1 +R3", {"AL": 9, "ALAD": 2})]
    # reference: the full 17x17 grid (adaptive 4 = 17x17 from the start); it costs POV-Ray
    # ~9 minutes at 320x240 on 2 busy cores, once (references are kept in bench/renders/)
    return sweep, "al5", (REF_AA, {"AL": 17, "ALAD": 4})


def blur_sweep(quick):
    counts = (5, 20, 60) if quick else (5, 10, 20, 40, 80)
    return ([("fb%d" % n, "-A", {"FB": n}) for n in counts], "fb20", ("-A", {"FB": 400}))


class Scene:
    def __init__(self, name, path, group, sweep, std, ref=None):
        self.name, self.path, self.group = name, path, group
        self.sweep, self.std, self.ref = sweep, std, ref or (REF_AA, {})


def scene_list(args):
    aa = (AA_QUICK if args.quick else AA_FULL + FINE) + AM3
    short = (AA_QUICK if args.quick else AA_SHORT + FINE) + AM3
    scenes = []
    ex = sorted(f[:-4] for f in os.listdir(os.path.join(ROOT, "examples")) if f.endswith(".pov"))
    if args.quick:
        ex = [e for e in ex if e in ("csg_difference", "refraction", "mirror", "mesh2", "default")]
    for e in ex:
        if e == "depth_of_field":  # focal blur does its own sampling: sweep is the blur scene's
            continue
        scenes.append(Scene(e, os.path.join(ROOT, "examples", e + ".pov"), "examples", short, STD))
    b = os.path.join(HERE, "scenes")
    g = os.path.join(b, "generated")
    scenes.append(Scene("glass", os.path.join(b, "glass.pov"), "bench", aa, STD))
    scenes.append(Scene("mirrors", os.path.join(b, "mirrors.pov"), "bench", aa, STD))
    sw, std, ref = area_sweep(args.quick)
    scenes.append(Scene("area_lights", os.path.join(b, "area_lights.pov"), "bench", sw, std, ref))
    sw, std, ref = blur_sweep(args.quick)
    scenes.append(Scene("focal_blur", os.path.join(b, "focal_blur.pov"), "bench", sw, std, ref))
    scenes.append(Scene("csg_swiss", os.path.join(g, "csg_swiss.pov"), "bench", aa, STD))
    scenes.append(Scene("spheres_10000", os.path.join(g, "spheres_10000.pov"), "bench", aa, STD))
    scenes.append(Scene("mesh_100k", os.path.join(g, "mesh_100k.pov"), "bench", aa, STD))
    listed = os.path.join(HERE, "sample_scenes.txt")
    if os.path.exists(listed):
        names = [l.split()[0] for l in open(listed) if l.strip() and not l.startswith("#")]
        pref = [n for n in PREFERRED_SAMPLES if n in names]
        names = pref or names[:8]
        if args.quick:
            names = names[:2]
        for rel in names:
            p = os.path.join(SAMPLES, rel)
            if os.path.exists(p):
                nm = "sample:" + os.path.splitext(os.path.basename(rel))[0]
                scenes.append(Scene(nm, p, "samples", short, STD))
    if args.only:
        scenes = [s for s in scenes if re.search(args.only, s.name)]
    return scenes


# ---------------------------------------------------------------- running one render

def parse_stats(renderer, text):
    st = {}
    if renderer == "povray":
        m = re.search(r"Trace Time:.*?\(\s*([\d.]+) seconds\)", text)
        st["render_s"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"Parse Time:.*?\(\s*([\d.]+) seconds\)", text)
        st["parse_s"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"Bounding Time:.*?\(\s*([\d.]+) seconds\)", text)
        st["prepare_s"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"^Rays:\s+(\d+)", text, re.M)
        st["rays"] = int(m.group(1)) if m else -1
        m = re.search(r"Shadow Ray Tests:\s+(\d+)", text)
        st["shadow_rays"] = int(m.group(1)) if m else 0
        m = re.search(r"^Pixels:\s+(\d+)\s+Samples:\s+(\d+)", text, re.M)
        st["camera_rays"] = int(m.group(1)) + int(m.group(2)) if m else -1
        m = re.search(r"using (\d+) thread\(s\)", text.split("Render Time:")[-1])
        st["threads"] = int(m.group(1)) if m else 0
    else:
        m = re.search(r"render\s+([\d.]+) s on (\d+) threads", text)
        st["render_s"] = float(m.group(1)) if m else float("nan")
        st["threads"] = int(m.group(2)) if m else 0
        m = re.search(r"parse\s+([\d.]+) s", text)
        st["parse_s"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"prepare\s+([\d.]+) s", text)
        st["prepare_s"] = float(m.group(1)) if m else float("nan")
        m = re.search(r"rays\s+camera (\d+), reflected (\d+), refracted (\d+), shadow (\d+)", text)
        if m:
            c, rl, rf, sh = (int(x) for x in m.groups())
            st.update(camera_rays=c, shadow_rays=sh, rays=c + rl + rf)
        else:
            st.update(camera_rays=-1, shadow_rays=-1, rays=-1)
    return st


def command(renderer, bins, scene_path, out, w, h, opts, declares):
    cmd = [bins[renderer], "+I" + scene_path, "+O" + out, "+W%d" % w, "+H%d" % h, "-J", "+FN16",
           "+L" + INC, "-D"]
    if renderer == "povray":
        cmd += ["-V"]  # quiet, but keeps the statistics streams
    cmd += opts.split()
    cmd += ["Declare=%s=%s" % kv for kv in sorted(declares.items())]
    return cmd


def run_once(cmd, cwd, timeout):
    """Returns (wall s, status, output, CPU s = user + system of the child)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timeout", "", None
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    text = p.stdout.decode("utf-8", "replace")
    return wall, ("ok" if p.returncode == 0 else "exit%d" % p.returncode), text, cpu


def timed(renderer, bins, scene, out, w, h, opts, declares, runs, timeout):
    """Runs a render `runs` times; returns dict with medians and the stats of the runs."""
    cmd = command(renderer, bins, scene.path, out, w, h, opts, declares)
    walls, renders, cpus, st = [], [], [], {}
    status = "ok"
    for i in range(runs):
        o = out if i == 0 else out + ".again.png"
        c = list(cmd)
        c[2] = "+O" + o
        wall, status, text, cpu = run_once(c, os.path.dirname(scene.path), timeout)
        if status != "ok":
            tail = text.strip().splitlines()[-3:]
            sys.stderr.write("  %s %s: %s %s\n" % (renderer, scene.name, status, " | ".join(tail)))
            break
        s = parse_stats(renderer, text)
        walls.append(wall)
        cpus.append(cpu)
        renders.append(s["render_s"])
        st = s
    if os.path.exists(out + ".again.png"):
        os.remove(out + ".again.png")
    res = dict(status=status, runs=len(walls), cmd=" ".join(os.path.basename(x) if j == 0 else x
                                                             for j, x in enumerate(cmd)))
    if walls:
        res.update(wall_s=statistics.median(walls), wall_min=min(walls), render_s=statistics.median(renders),
                   cpu_s=statistics.median(cpus))
        res.update({k: v for k, v in st.items() if k != "render_s"})
    return res


def image_error(tool, test, ref):
    p = subprocess.run([tool, test, ref], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    m = re.search(r"rmse=(\S+) psnr=(\S+) flip=(\S+)", p.stdout.decode())
    if p.returncode != 0 or not m:
        return float("nan"), float("nan"), float("nan")
    return float(m.group(1)), float(m.group(2)), float(m.group(3))


# ---------------------------------------------------------------- analysis

def pareto(points):
    """points: [(time, error)] -> the lower-left front sorted by time."""
    front, best = [], float("inf")
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


# Relative RMSE difference below which two errors count as equal in the `below` check
# (0.1%, i.e. 0.009 dB of PSNR; e.g. mesh2 at +A0.03 +R4: POV-Ray 0.006506, povtrace 0.006507).
EQUAL_RMSE = 1e-3


def time_at_error(points, target):
    """Time at which a renderer's front reaches error <= target (log-log interpolation).
    Returns (time, how): how = 'interp', 'cheapest' (its cheapest setting is already at or
    below target), or 'not reached' (time of its most accurate setting)."""
    f = pareto([p for p in points if p[1] == p[1] and p[0] == p[0]])
    if not f:
        return float("nan"), "none"
    if f[0][1] <= target:
        return f[0][0], "cheapest"
    for (t0, e0), (t1, e1) in zip(f, f[1:]):
        if e1 <= target <= e0:
            if e0 == e1 or target <= 0:
                return t1, "interp"
            a = (math.log(e0) - math.log(target)) / (math.log(e0) - math.log(e1))
            return math.exp(math.log(t0) + a * (math.log(t1) - math.log(t0))), "interp"
    return f[-1][0], "not reached"


def fmt(x, d=3):
    if isinstance(x, str):
        return x
    if x is None or x != x:
        return "-"
    return "%.*f" % (d, x)


# ---------------------------------------------------------------- main

def main():
    global REF_AA
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", default="")
    ap.add_argument("--povray", default=shutil.which("povray") or "povray")
    ap.add_argument("--image-error", default="")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--runs", type=int, default=0)
    ap.add_argument("--size", default="")
    ap.add_argument("--only", default="")
    ap.add_argument("--skip-growth", action="store_true")
    ap.add_argument("--growth-only", action="store_true",
                    help="only the growth and throughput runs, added to an existing results.csv")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("--ref-aa", default="", help="anti-aliasing options of the POV-Ray references "
                    "(default %s)" % REF_AA)
    ap.add_argument("--out", default=os.path.join(HERE, "results"))
    ap.add_argument("--work", default=os.path.join(HERE, "renders"))
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite results.md and the plots from an existing results.csv")
    args = ap.parse_args()
    if args.ref_aa:
        REF_AA = args.ref_aa
    if args.report_only:
        report_only(args)
        return
    if not args.povtrace or not args.image_error:
        ap.error("--povtrace and --image-error are required")
    runs = args.runs or (2 if args.quick else 5)
    w, h = (int(x) for x in (args.size or "320x240").split("x"))
    bins = {"povray": args.povray, "povtrace": os.path.abspath(args.povtrace)}
    tool = os.path.abspath(args.image_error)
    os.makedirs(args.out, exist_ok=True)
    refdir = os.path.join(args.work, "ref_%dx%d" % (w, h))
    imgdir = os.path.join(args.work, "img_%dx%d" % (w, h))
    os.makedirs(refdir, exist_ok=True)
    os.makedirs(imgdir, exist_ok=True)
    scenes = [] if args.growth_only else scene_list(args)
    rows = []
    fields = ["scene", "group", "renderer", "setting", "options", "declares", "width", "height", "runs",
              "wall_s", "wall_min", "cpu_s", "render_s", "parse_s", "prepare_s", "threads", "camera_rays",
              "shadow_rays", "rays", "rmse", "psnr", "flip", "status"]
    csv_path = os.path.join(args.out, "results.csv")
    t_start = time.time()
    for si, sc in enumerate(scenes):
        safe = sc.name.replace(":", "_")
        key = zlib.crc32(repr((sc.ref[0], sorted(sc.ref[1].items()))).encode()) & 0xffff
        ref = os.path.join(refdir, "%s_%04x.png" % (safe, key))
        print("[%d/%d] %s (%.0f s so far)" % (si + 1, len(scenes), sc.name, time.time() - t_start), flush=True)
        if not os.path.exists(ref):
            r = timed("povray", bins, sc, ref + ".tmp.png", w, h, sc.ref[0], sc.ref[1], 1, args.timeout * 4)
            if r["status"] != "ok":
                print("  reference failed; scene skipped", flush=True)
                continue
            os.replace(ref + ".tmp.png", ref)
            print("  reference %.1f s" % r["wall_s"], flush=True)
        for label, opts, decl in sc.sweep:
            for rn in ("povray", "povtrace"):
                if rn == "povray" and povtrace_only(opts):
                    continue
                out = os.path.join(imgdir, "%s__%s__%s.png" % (safe, rn, label))
                r = timed(rn, bins, sc, out, w, h, opts, decl, runs, args.timeout)
                e = image_error(tool, out, ref) if r["status"] == "ok" else (float("nan"),) * 3
                row = dict(scene=sc.name, group=sc.group, renderer=rn, setting=label, options=opts,
                           declares=" ".join("%s=%s" % kv for kv in sorted(decl.items())),
                           width=w, height=h, rmse=e[0], psnr=e[1], flip=e[2], **r)
                rows.append(row)
                print("  %-8s %-11s wall %6.2f s render %6.2f s rmse %.5f flip %.4f %s" %
                      (rn, label, row.get("wall_s", float("nan")), row.get("render_s", float("nan")),
                       e[0], e[2], r["status"]), flush=True)
        write_csv(csv_path, fields, rows)
    if args.growth_only and os.path.exists(csv_path):
        report_rows = read_rows(csv_path)
        rows[:0] = [r for r in report_rows if r.get("group") not in ("growth-count", "growth-size", "throughput")]
        scenes = scene_list(args)
    extra = {}
    if not args.skip_growth:
        extra = growth(args, bins, runs, rows, fields, csv_path)
    write_csv(csv_path, fields, rows)
    write_md(args, rows, scenes, extra, runs, w, h)
    plot(args.out, rows, scenes)
    plot_growth(args.out, rows)
    print("done in %.0f s: %s" % (time.time() - t_start, args.out))


def read_rows(path):
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            for k, v in list(r.items()):
                if k in ("width", "height", "runs", "threads", "camera_rays", "shadow_rays", "rays"):
                    r[k] = int(v) if v not in ("", None, "-") else -1
                elif k in ("wall_s", "wall_min", "cpu_s", "render_s", "parse_s", "prepare_s", "rmse", "psnr",
                           "flip"):
                    r[k] = float(v) if v not in ("", None, "-") else float("nan")
            r = {k: v for k, v in r.items() if not (isinstance(v, float) and v != v and k in ("cpu_s",))}
            rows.append(r)
    return rows


def report_only(args):
    rows = read_rows(os.path.join(args.out, "results.csv"))
    w, h = rows[0]["width"], rows[0]["height"]
    runs = max(r["runs"] for r in rows)
    # every scene that has rows, in file order, with its standard setting
    scenes = scene_list(args)
    known = {(s.name, s.group) for s in scenes}
    write_md(args, rows, [s for s in scenes if any(r["scene"] == s.name and r["group"] == s.group for r in rows)]
             + [], {}, runs, w, h)
    plot(args.out, rows, [s for s in scenes if (s.name, s.group) in known])
    plot_growth(args.out, rows)


def write_csv(path, fields, rows):
    with open(path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        wr.writeheader()
        for r in rows:
            wr.writerow({k: (fmt(v, 6) if isinstance(v, float) else v) for k, v in r.items()})


def growth(args, bins, runs, rows, fields, csv_path):
    """Object-count series, image-size series, and the shadowless runs for ray throughput."""
    g = os.path.join(HERE, "scenes", "generated")
    gdir = os.path.join(args.work, "growth")
    os.makedirs(gdir, exist_ok=True)
    counts = (100, 1000, 10000) if args.quick else (100, 1000, 10000, 100000)
    sizes = ((160, 120), (320, 240), (640, 480)) if args.quick else \
        ((160, 120), (320, 240), (640, 480), (1280, 960))
    out = {"count": [], "size": [], "throughput": []}
    for n in counts:
        sc = Scene("spheres_%d" % n, os.path.join(g, "spheres_%d.pov" % n), "growth", [], STD)
        for rn in ("povray", "povtrace"):
            r = timed(rn, bins, sc, os.path.join(gdir, "n%d_%s.png" % (n, rn)), 320, 240, "-A", {}, runs,
                      args.timeout)
            r.update(scene=sc.name, group="growth-count", renderer=rn, setting="noaa", options="-A",
                     width=320, height=240)
            rows.append(r)
            out["count"].append((n, rn, r))
            print("  growth N=%d %s wall %.2f render %.3f" % (n, rn, r.get("wall_s", -1), r.get("render_s", -1)),
                  flush=True)
    sc = Scene("spheres_1000", os.path.join(g, "spheres_1000.pov"), "growth", [], STD)
    for (sw, sh) in sizes:
        for rn in ("povray", "povtrace"):
            r = timed(rn, bins, sc, os.path.join(gdir, "s%d_%s.png" % (sw, rn)), sw, sh, "+AM1 +A0.3 +R3", {},
                      runs, args.timeout)
            r.update(scene=sc.name, group="growth-size", renderer=rn, setting=STD, options="+AM1 +A0.3 +R3",
                     width=sw, height=sh)
            rows.append(r)
            out["size"].append(((sw, sh), rn, r))
            print("  growth %dx%d %s wall %.2f render %.3f" % (sw, sh, rn, r.get("wall_s", -1),
                                                               r.get("render_s", -1)), flush=True)
    for name in ("spheres_10000", "mesh_100k"):
        sc = Scene(name, os.path.join(g, name + ".pov"), "throughput", [], STD)
        for rn in ("povray", "povtrace"):
            res = {}
            for sl in (1, 0):
                r = timed(rn, bins, sc, os.path.join(gdir, "t_%s_%s_%d.png" % (name, rn, sl)), 640, 480, "-A",
                          {"SHADOWLESS": sl}, runs, args.timeout)
                r.update(scene=name, group="throughput", renderer=rn, setting="noaa_shadowless%d" % sl,
                         options="-A", declares="SHADOWLESS=%d" % sl, width=640, height=480)
                rows.append(r)
                res[sl] = r
            out["throughput"].append((name, rn, res))
        write_csv(csv_path, fields, rows)
    return out


def equal_error_table(rows, scenes):
    """One line per scene: POV-Ray at its standard setting vs povtrace at equal RMSE."""
    table = []
    for sc in scenes:
        rs = [r for r in rows if r["scene"] == sc.name and r["group"] == sc.group and r.get("status") == "ok"]
        pv = [r for r in rs if r["renderer"] == "povray"]
        pt = [r for r in rs if r["renderer"] == "povtrace"]
        std = [r for r in pv if r["setting"] == sc.std]
        if not std or not pt:
            continue
        s = std[0]
        same = [r for r in pt if r["setting"] == sc.std]
        t_eq, how = time_at_error([(r["wall_s"], r["rmse"]) for r in pt], s["rmse"])
        tr_eq, _ = time_at_error([(r["render_s"], r["rmse"]) for r in pt], s["rmse"])
        tc_eq, _ = time_at_error([(r.get("cpu_s", float("nan")), r["rmse"]) for r in pt], s["rmse"])
        pv_cpu = s.get("cpu_s", float("nan"))
        # is povtrace's curve at or below POV-Ray's everywhere? check every POV-Ray point
        # (errors within EQUAL_RMSE of each other count as equal: at a POV-Ray point whose
        # RMSE povtrace matches to 1e-6 with the same settings, 'not reached' would be noise)
        def at(p):
            return time_at_error([(r["wall_s"], r["rmse"]) for r in pt], p["rmse"] * (1.0 + EQUAL_RMSE))
        below = all(at(p)[0] <= p["wall_s"] and at(p)[1] != "not reached" for p in pv)
        table.append(dict(scene=sc.name, group=sc.group, pv_wall=s["wall_s"], pv_render=s["render_s"],
                          pv_rmse=s["rmse"], pv_flip=s["flip"], pt_wall=t_eq, pt_render=tr_eq, how=how,
                          ratio=t_eq / s["wall_s"], cpu_ratio=tc_eq / pv_cpu if pv_cpu == pv_cpu and pv_cpu > 0 else float("nan"), render_ratio=tr_eq / s["render_s"] if s["render_s"] else float("nan"),
                          same_wall=same[0]["wall_s"] if same else float("nan"),
                          same_rmse=same[0]["rmse"] if same else float("nan"),
                          same_flip=same[0]["flip"] if same else float("nan"),
                          same_ratio=same[0]["wall_s"] / s["wall_s"] if same else float("nan"),
                          below=below))
    return table


def am3_table(rows, scenes):
    """povtrace's +AM3 points against the front of its +AM1/+AM2 settings."""
    table = []
    for sc in scenes:
        pt = [r for r in rows if r["scene"] == sc.name and r["group"] == sc.group and
              r["renderer"] == "povtrace" and r.get("status") == "ok"]
        mine = [r for r in pt if "+AM3" in r["options"].split()]
        other = [r for r in pt if "+AM1" in r["options"] or "+AM2" in r["options"]]
        if not mine or not other:
            continue
        front = [(r["wall_s"], r["rmse"]) for r in other]
        for r in sorted(mine, key=lambda r: r["wall_s"]):
            t, how = time_at_error(front, r["rmse"])
            table.append(dict(scene=sc.name, setting=r["setting"], wall=r["wall_s"], rmse=r["rmse"], other=t,
                              ratio=r["wall_s"] / t if t == t and t > 0 else float("nan"), how=how))
    return table


def extra_from_rows(rows):
    """The growth and throughput runs, regrouped from the result rows."""
    ok = [r for r in rows if r.get("group") in ("growth-count", "growth-size", "throughput")]
    if not ok:
        return {}
    out = {"count": [], "size": [], "throughput": []}
    for r in ok:
        if r["group"] == "growth-count":
            out["count"].append((int(r["scene"].split("_")[1]), r["renderer"], r))
        elif r["group"] == "growth-size":
            out["size"].append(((int(r["width"]), int(r["height"])), r["renderer"], r))
    tp = {}
    for r in ok:
        if r["group"] == "throughput":
            tp.setdefault((r["scene"], r["renderer"]), {})[int(r["setting"][-1])] = r
    out["throughput"] = [(k[0], k[1], v) for k, v in tp.items()]
    return out


def write_md(args, rows, scenes, extra, runs, w, h):
    extra = extra_from_rows(rows)
    L = []
    L.append("# Benchmark results: povtrace vs POV-Ray 3.7\n")
    L.append(("Report rewritten from results.csv by `bench.py --report-only`. " if args.report_only else "") +
             "Made by `bash bench/run.sh%s` on %s; %d x %d, -J, 16-bit PNG, both renderers on all cores "
             "(%s); times are medians of %d runs. Reference: POV-Ray `%s` (area lights 17x17 "
             "adaptive 4, focal blur 400 samples). Error: RMSE on [0,1] display values; FLIP = mean "
             "LDR-FLIP (67 px/degree).\n" % (" --quick" if args.quick else "", time.strftime("%Y-%m-%d %H:%M"),
                                             w, h, "%d cores" % os.cpu_count(), runs, REF_AA))
    tab = equal_error_table(rows, scenes)
    L.append("## Time at equal error (whole-process wall time)\n")
    L.append("POV-Ray at its standard setting (`+AM1 +A0.3 +R3`; area lights 5x5; focal blur 20 samples) "
             "against povtrace's error-vs-time front interpolated (log-log) to the same RMSE. "
             "`how`: interp = between two povtrace settings; cheapest = povtrace's cheapest setting already "
             "has lower error (an upper bound on its time); not reached = povtrace never gets that low "
             "(time of its most accurate setting). `same opts` = povtrace at POV-Ray's exact options. "
             "`below` = povtrace's front is at or below every POV-Ray point (errors within 0.1% count as equal). CPU time = user + system of the "
             "process (less sensitive than wall time to a loaded machine).\n")
    L.append("| scene | POV-Ray s | POV-Ray RMSE | povtrace s at equal RMSE | ratio | render-time ratio | "
             "CPU-time ratio | how | same opts: povtrace s / RMSE / ratio | FLIP POV-Ray / povtrace | below |")
    L.append("|---|---|---|---|---|---|---|---|---|---|---|")
    for t in tab:
        L.append("| %s | %s | %s | %s | **%s** | %s | %s | %s | %s / %s / %s | %s / %s | %s |" % (
            t["scene"], fmt(t["pv_wall"], 2), fmt(t["pv_rmse"], 5), fmt(t["pt_wall"], 2), fmt(t["ratio"], 2),
            fmt(t["render_ratio"], 2), fmt(t["cpu_ratio"], 2), t["how"], fmt(t["same_wall"], 2), fmt(t["same_rmse"], 5),
            fmt(t["same_ratio"], 2), fmt(t["pv_flip"], 4), fmt(t["same_flip"], 4), "yes" if t["below"] else "no"))
    ratios = [t["ratio"] for t in tab if t["ratio"] == t["ratio"] and t["how"] != "not reached"]
    if ratios:
        L.append("\nMedian wall-time ratio at equal error: **%.2f** over %d scenes (target <= 0.5); "
                 "render-time median %.2f; scenes where povtrace never reaches POV-Ray's error: %d; "
                 "fronts at or below POV-Ray's: %d of %d.\n" % (
                     statistics.median(ratios), len(ratios),
                     statistics.median([t["render_ratio"] for t in tab if t["render_ratio"] == t["render_ratio"]] or [0]),
                     sum(1 for t in tab if t["how"] == "not reached"), sum(1 for t in tab if t["below"]), len(tab)))
    am3 = am3_table(rows, scenes)
    if am3:
        L.append("## povtrace +AM3 against its +AM1/+AM2 at equal error\n")
        L.append("For each +AM3 setting: the wall time povtrace's +AM1/+AM2 front (all its other "
                 "anti-aliased settings) needs for the same RMSE, interpolated log-log. ratio < 1: +AM3 "
                 "is faster at that error; `not reached` = +AM1/+AM2 never get that low (time of their "
                 "most accurate setting).\n")
        L.append("| scene | +AM3 setting | +AM3 s | RMSE | +AM1/+AM2 s at equal RMSE | ratio | how |")
        L.append("|---|---|---|---|---|---|---|")
        for t in am3:
            L.append("| %s | %s | %s | %s | %s | **%s** | %s |" % (
                t["scene"], t["setting"], fmt(t["wall"], 2), fmt(t["rmse"], 5), fmt(t["other"], 2),
                fmt(t["ratio"], 2), t["how"]))
        L.append("")
    L.append("Plot: `error_vs_time.png` (RMSE vs wall time, log-log, one panel per scene).\n")
    if extra:
        L.append("## Ray throughput (640x480, -A; Mrays/s per core)\n")
        L.append("Primary: camera rays / (render time x threads) of the shadowless run (`Declare=SHADOWLESS=1`: "
                 "no shadow rays, shading included). Shadow: shadow rays / ((render time with shadows - "
                 "shadowless) x threads).\n")
        L.append("| scene | renderer | camera rays | render s (shadowless) | primary Mrays/s/core | shadow rays | "
                 "render s (shadows) | shadow Mrays/s/core |")
        L.append("|---|---|---|---|---|---|---|---|")
        for name, rn, res in extra["throughput"]:
            a, b = res.get(1, {}), res.get(0, {})
            if a.get("status") != "ok" or b.get("status") != "ok":
                L.append("| %s | %s | failed | | | | | |" % (name, rn))
                continue
            thr = max(1, a.get("threads", 1))
            prim = a["camera_rays"] / (a["render_s"] * thr) / 1e6 if a["render_s"] > 0 else float("nan")
            dt = b["render_s"] - a["render_s"]
            shad = b["shadow_rays"] / (dt * thr) / 1e6 if dt > 0 else float("nan")
            L.append("| %s | %s | %d | %.3f | %s | %d | %.3f | %s |" % (name, rn, a["camera_rays"], a["render_s"],
                                                                       fmt(prim, 2), b["shadow_rays"], b["render_s"],
                                                                       fmt(shad, 2)))
        L.append("\n## Growth with object count (spheres_N, 320x240, -A)\n")
        L.append("| N | POV-Ray wall s | POV-Ray parse+bound s | POV-Ray render s | povtrace wall s | "
                 "povtrace parse+prepare s | povtrace render s |")
        L.append("|---|---|---|---|---|---|---|")
        byn = {}
        for n, rn, r in extra["count"]:
            byn.setdefault(n, {})[rn] = r
        for n in sorted(byn):
            p, q = byn[n].get("povray", {}), byn[n].get("povtrace", {})
            L.append("| %d | %s | %s | %s | %s | %s | %s |" % (
                n, fmt(p.get("wall_s"), 2), fmt(p.get("parse_s", 0) + p.get("prepare_s", 0) if p else None, 3),
                fmt(p.get("render_s"), 3), fmt(q.get("wall_s"), 2),
                fmt(q.get("parse_s", 0) + q.get("prepare_s", 0) if q else None, 3), fmt(q.get("render_s"), 3)))
        L.append("\n## Growth with image size (spheres_1000, +AM1 +A0.3 +R3)\n")
        L.append("| size | POV-Ray wall s | POV-Ray render s | povtrace wall s | povtrace render s | wall ratio |")
        L.append("|---|---|---|---|---|---|")
        bys = {}
        for s, rn, r in extra["size"]:
            bys.setdefault(s, {})[rn] = r
        for s in sorted(bys):
            p, q = bys[s].get("povray", {}), bys[s].get("povtrace", {})
            L.append("| %dx%d | %s | %s | %s | %s | %s |" % (
                s[0], s[1], fmt(p.get("wall_s"), 2), fmt(p.get("render_s"), 3), fmt(q.get("wall_s"), 2),
                fmt(q.get("render_s"), 3),
                fmt(q["wall_s"] / p["wall_s"], 2) if "wall_s" in p and "wall_s" in q else "-"))
        L.append("\nPlot: `growth.png`.\n")
    L.append("## All runs\n")
    L.append("| scene | renderer | setting | wall s | render s | RMSE | PSNR | FLIP | status |")
    L.append("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        if r["group"] in ("growth-count", "growth-size", "throughput"):
            continue
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["renderer"], r["setting"], fmt(r.get("wall_s"), 2), fmt(r.get("render_s"), 3),
            fmt(r.get("rmse"), 5), fmt(r.get("psnr"), 2), fmt(r.get("flip"), 4), r.get("status")))
    with open(os.path.join(args.out, "results.md"), "w") as f:
        f.write("\n".join(L) + "\n")


def plot(outdir, rows, scenes):
    gp = shutil.which("gnuplot")
    if not gp:
        print("gnuplot not found: no plot")
        return
    dat = os.path.join(outdir, ".plot")
    os.makedirs(dat, exist_ok=True)
    names = []
    for sc in scenes:
        any_ok = False
        for rn in ("povray", "povtrace"):
            pts = sorted((r["wall_s"], r["rmse"], r["setting"]) for r in rows
                         if r["scene"] == sc.name and r["group"] == sc.group and r["renderer"] == rn
                         and r.get("status") == "ok" and r["rmse"] == r["rmse"] and r["rmse"] > 0)
            with open(os.path.join(dat, "%s_%s.dat" % (sc.name.replace(":", "_"), rn)), "w") as f:
                for t, e, lab in pts:
                    f.write("%g %g %s\n" % (t, e, lab))
            with open(os.path.join(dat, "%s_%s.front" % (sc.name.replace(":", "_"), rn)), "w") as f:
                for t, e in pareto([(t, e) for t, e, _ in pts]):
                    f.write("%g %g\n" % (t, e))
            any_ok = any_ok or bool(pts)
        if any_ok:
            names.append(sc.name)
    if not names:
        return
    cols = 5
    nrow = (len(names) + cols - 1) // cols
    g = ["set terminal pngcairo size %d,%d font ',9'" % (cols * 420, nrow * 320),
         "set output '%s'" % os.path.join(outdir, "error_vs_time.png"),
         "set multiplot layout %d,%d title 'RMSE vs whole-process wall time (log-log): POV-Ray 3.7 (red) vs "
         "povtrace (blue); points = settings, lines = Pareto fronts'" % (nrow, cols),
         "set logscale xy", "set format x '%g'", "set format y '%.0e'", "set key off", "set grid",
         "set xlabel 'wall s'", "set ylabel 'RMSE'"]
    for n in names:
        b = os.path.join(dat, n.replace(":", "_"))
        g.append("set title '%s' noenhanced" % n)
        g.append("plot '%s_povray.dat' u 1:2 w p lc rgb '#d62728' pt 7 ps 0.7, "
                 "'%s_povray.front' u 1:2 w l lc rgb '#d62728' lw 1.5, "
                 "'%s_povtrace.dat' u 1:2 w p lc rgb '#1f77b4' pt 5 ps 0.7, "
                 "'%s_povtrace.front' u 1:2 w l lc rgb '#1f77b4' lw 1.5" % (b, b, b, b))
    g.append("unset multiplot")
    subprocess.run([gp], input="\n".join(g).encode(), stderr=subprocess.DEVNULL)


def plot_growth(outdir, rows):
    gp = shutil.which("gnuplot")
    gr = [r for r in rows if r["group"] in ("growth-count", "growth-size") and r.get("status") == "ok"]
    if not gp or not gr:
        return
    dat = os.path.join(outdir, ".plot")
    os.makedirs(dat, exist_ok=True)
    for rn in ("povray", "povtrace"):
        with open(os.path.join(dat, "count_%s.dat" % rn), "w") as f:
            for r in sorted((r for r in gr if r["group"] == "growth-count" and r["renderer"] == rn),
                            key=lambda r: int(r["scene"].split("_")[1])):
                f.write("%s %g %g %g\n" % (r["scene"].split("_")[1], r["render_s"], r["wall_s"],
                                          r.get("parse_s", 0) + r.get("prepare_s", 0)))
        with open(os.path.join(dat, "size_%s.dat" % rn), "w") as f:
            for r in sorted((r for r in gr if r["group"] == "growth-size" and r["renderer"] == rn),
                            key=lambda r: r["width"]):
                f.write("%d %g %g\n" % (r["width"] * r["height"], r["render_s"], r["wall_s"]))
    d = dat
    g = ["set terminal pngcairo size 1200,480 font ',10'",
         "set output '%s'" % os.path.join(outdir, "growth.png"),
         "set multiplot layout 1,2", "set logscale xy", "set grid", "set key top left",
         "set title 'spheres_N, 320x240, -A' noenhanced", "set xlabel 'objects N'", "set ylabel 'seconds'",
         "plot '%s/count_povray.dat' u 1:2 w lp lc rgb '#d62728' pt 7 t 'POV-Ray render', "
         "'%s/count_povtrace.dat' u 1:2 w lp lc rgb '#1f77b4' pt 5 t 'povtrace render', "
         "'%s/count_povray.dat' u 1:3 w lp dt 2 lc rgb '#d62728' pt 6 t 'POV-Ray wall', "
         "'%s/count_povtrace.dat' u 1:3 w lp dt 2 lc rgb '#1f77b4' pt 4 t 'povtrace wall'" % (d, d, d, d),
         "set title 'spheres_1000, +A0.3 +R3' noenhanced", "set xlabel 'pixels'",
         "plot '%s/size_povray.dat' u 1:2 w lp lc rgb '#d62728' pt 7 t 'POV-Ray render', "
         "'%s/size_povtrace.dat' u 1:2 w lp lc rgb '#1f77b4' pt 5 t 'povtrace render', "
         "'%s/size_povray.dat' u 1:3 w lp dt 2 lc rgb '#d62728' pt 6 t 'POV-Ray wall', "
         "'%s/size_povtrace.dat' u 1:3 w lp dt 2 lc rgb '#1f77b4' pt 4 t 'povtrace wall'" % (d, d, d, d),
         "unset multiplot"]
    subprocess.run([gp], input="\n".join(g).encode(), stderr=subprocess.DEVNULL)


if __name__ == "__main__":
    main()
