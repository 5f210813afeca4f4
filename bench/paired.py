#!/usr/bin/env python3
"""Paired timing at the acceptance check's options: both renderers, same scene, same options
(default 1280x960 +A0.3 -J, all cores), runs alternated (POV-Ray, povtrace, POV-Ray, ...) so that
a change in machine load hits both. No reference and no error: the images agree (see results.md).

   python3 bench/paired.py --povtrace BIN [--runs N] [--size WxH] [--opts "+A0.3"] [--out FILE] SCENE...

Prints and writes (default bench/results/paired.md) a table: median wall, CPU (user+sys) and
render time per renderer, and the povtrace / POV-Ray ratios.
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402  (same folder)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", required=True)
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="1280x960")
    ap.add_argument("--opts", default="+A0.3")
    ap.add_argument("--out", default=os.path.join(bench.HERE, "results", "paired.md"))
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    bins = {"povray": args.povray, "povtrace": os.path.abspath(args.povtrace)}
    work = os.path.join(bench.HERE, "renders", "paired")
    os.makedirs(work, exist_ok=True)
    lines = ["# Paired timing: %dx%d `%s -J`, all cores, %d alternated runs each (medians)\n" % (w, h, args.opts, args.runs),
             "| scene | POV-Ray wall s | povtrace wall s | wall ratio | POV-Ray CPU s | povtrace CPU s | CPU ratio | "
             "POV-Ray render s | povtrace render s | render ratio |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    ratios, cpu_ratios = [], []
    for path in args.scenes:
        path = os.path.abspath(path)
        name = os.path.splitext(os.path.basename(path))[0]
        res = {"povray": [], "povtrace": []}
        for i in range(args.runs):
            for rn in ("povray", "povtrace"):
                out = os.path.join(work, "%s_%s.png" % (name, rn))
                cmd = bench.command(rn, bins, path, out, w, h, args.opts, {})
                wall, status, text, cpu = bench.run_once(cmd, os.path.dirname(path), 600)
                if status != "ok":
                    print("%s %s: %s" % (name, rn, status))
                    break
                res[rn].append((wall, cpu, bench.parse_stats(rn, text)["render_s"]))
        if not res["povray"] or not res["povtrace"]:
            continue
        m = {rn: [statistics.median(x[k] for x in v) for k in range(3)] for rn, v in res.items()}
        p, q = m["povray"], m["povtrace"]
        ratios.append(q[0] / p[0])
        cpu_ratios.append(q[1] / p[1])
        line = "| %s | %.2f | %.2f | **%.2f** | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            name, p[0], q[0], q[0] / p[0], p[1], q[1], q[1] / p[1], p[2], q[2], q[2] / p[2])
        print(line, flush=True)
        lines.append(line)
    if ratios:
        lines.append("\nMedian wall ratio: **%.2f**, median CPU ratio: **%.2f**, over %d scenes.\n" % (
            statistics.median(ratios), statistics.median(cpu_ratios), len(ratios)))
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
