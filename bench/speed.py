#!/usr/bin/env python3
"""CPU-time comparison with POV-Ray for issue 20 (core speed), made for a shared machine.

   python3 bench/speed.py --povtrace BIN [--before BIN] [--runs 3] [--size 640x480]
                          [--opts "+A0.3"] [--threads N] [--out FILE] SCENE...

For every scene both renderers run alternately (POV-Ray, povtrace, POV-Ray, ...) at
`+W +H -J +FN16 -D OPTS`; each run is timed by its CPU time (user + system of the whole process,
from wait4), which a busy machine changes much less than wall time. Each renderer also runs the
scene at 8x6 pixels (same options) to measure its fixed cost (start-up, parse, bounding/prepare);
the render-phase CPU time is the full run's minus that. Rays per second per core = all rays the
renderer reports (camera + reflected + refracted + shadow for povtrace; POV-Ray's "Rays:" plus
"Shadow Ray Tests:") / render-phase CPU seconds. Medians over the runs. The load average is
written before and after. `--before BIN`: a second povtrace (e.g. the build before a change)
timed in the same alternation; its ratios go in extra columns.
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402  (same folder)


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def all_rays(rn, st):
    if st.get("rays", -1) < 0:
        return float("nan")
    return st["rays"] + max(st.get("shadow_rays", 0), 0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", required=True)
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--opts", default="+A0.3")
    ap.add_argument("--before", default="")
    ap.add_argument("--threads", type=int, default=0, help="+WT for both (0: their default, all cores)")
    ap.add_argument("--out", default=os.path.join(bench.HERE, "results", "speed", "cpu.md"))
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    opts = args.opts + ((" +WT%d" % args.threads) if args.threads else "")
    bins = {"povray": args.povray, "povtrace": os.path.abspath(args.povtrace)}
    renderers = ["povray", "povtrace"]
    if args.before:
        bins["before"] = os.path.abspath(args.before)
        renderers = ["povray", "before", "povtrace"]
    work = os.path.join(bench.HERE, "renders", "speed")
    os.makedirs(work, exist_ok=True)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    lines = ["# CPU time, povtrace / POV-Ray: %dx%d `%s -J`, %d alternated runs each (medians)\n" % (w, h, opts, args.runs),
             "Load average at start: %s.\n" % loadavg(),
             "| scene | POV-Ray CPU s | povtrace CPU s | **CPU ratio** | POV-Ray fixed s | povtrace fixed s | "
             "POV-Ray render CPU s | povtrace render CPU s | **render ratio** | POV-Ray Mrays/s/core | "
             "povtrace Mrays/s/core |" + (" before CPU ratio | before render ratio |" if args.before else ""),
             "|---|---|---|---|---|---|---|---|---|---|---|" + ("---|---|" if args.before else "")]
    cpu_ratios, render_ratios = [], []
    for path in args.scenes:
        path = os.path.abspath(path)
        name = os.path.splitext(os.path.basename(path))[0]
        res = {rn: [] for rn in renderers}
        fixed = {rn: [] for rn in renderers}
        ok = True
        for i in range(args.runs):
            for rn in renderers:
                out = os.path.join(work, "%s_%s.png" % (name, rn))
                for size, store in (((w, h), res), ((8, 6), fixed)):
                    cmd = bench.command(rn, bins, path, out, size[0], size[1], opts, {})
                    wall, status, text, cpu = bench.run_once(cmd, os.path.dirname(path), 1200)
                    if status != "ok":
                        print("%s %s: %s" % (name, rn, status), flush=True)
                        ok = False
                        break
                    st = bench.parse_stats("povray" if rn == "povray" else "povtrace", text)
                    store[rn].append((cpu, all_rays(rn, st)))
                if not ok:
                    break
            if not ok:
                break
        if not ok:
            continue
        m = {}
        for rn in res:
            cpu = statistics.median(c for c, _ in res[rn])
            fx = statistics.median(c for c, _ in fixed[rn])
            rays = statistics.median(r for _, r in res[rn])
            rcpu = max(cpu - fx, 1e-3)
            m[rn] = (cpu, fx, rcpu, rays / rcpu / 1e6)
        p, q = m["povray"], m["povtrace"]
        cpu_ratios.append(q[0] / p[0])
        render_ratios.append(q[2] / p[2])
        line = "| %s | %.2f | %.2f | **%.2f** | %.2f | %.2f | %.2f | %.2f | **%.2f** | %.2f | %.2f |" % (
            name, p[0], q[0], q[0] / p[0], p[1], q[1], p[2], q[2], q[2] / p[2], p[3], q[3])
        if args.before:
            b = m["before"]
            line += " %.2f | %.2f |" % (b[0] / p[0], b[2] / p[2])
        print(line, flush=True)
        lines.append(line)
    if cpu_ratios:
        lines.append("\nMedian CPU ratio **%.2f** (%.2f-%.2f), median render-phase ratio **%.2f** (%.2f-%.2f) over %d scenes."
                     % (statistics.median(cpu_ratios), min(cpu_ratios), max(cpu_ratios),
                        statistics.median(render_ratios), min(render_ratios), max(render_ratios), len(cpu_ratios)))
    lines.append("Load average at end: %s.\n" % loadavg())
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
