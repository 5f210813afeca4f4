#!/usr/bin/env python3
"""Media benches (issue 15): CPU time and error against a converged reference, both renderers.

   python3 bench/media_error.py --povtrace BIN --image-error BIN [--size 320x240] [--runs 3]
                                [--samples 40] [--out FILE] SCENE...

For each scene: a reference rendered once by POV-Ray with `Declare=Samples=N` (N media samples
per interval instead of the scene's own; scenes without the knob ignore it) and
`+AM1 +A0.0 +R3` (every pixel supersampled 3x3); then POV-Ray and povtrace at the scene's own
settings and `+A0.3`, alternated `--runs` times (medians of the CPU time, user + system). The
error of each renderer's first image against the reference: RMSE, PSNR and LDR-FLIP (image_error).
Writes a markdown table (default bench/results/media/error.md).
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
    ap.add_argument("--image-error", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--samples", type=int, default=40)
    ap.add_argument("--opts", default="+A0.3")
    ap.add_argument("--ref-opts", default="+AM1 +A0.0 +R3")
    ap.add_argument("--out", default=os.path.join(bench.HERE, "results", "media", "error.md"))
    ap.add_argument("scenes", nargs="+")
    args = ap.parse_args()
    w, h = (int(x) for x in args.size.split("x"))
    bins = {"povray": args.povray, "povtrace": os.path.abspath(args.povtrace)}
    tool = os.path.abspath(args.image_error)
    work = os.path.join(bench.HERE, "renders", "media_error")
    os.makedirs(work, exist_ok=True)
    lines = ["# Media benches: CPU time and error against a converged reference\n",
             "%dx%d, `%s -J`, all cores, %d alternated runs each (median CPU = user + system). Reference: "
             "POV-Ray `%s -J` with `Declare=Samples=%d` (media samples per interval). Error of the first "
             "run's image: RMSE on [0,1] display values, PSNR, mean LDR-FLIP.\n" % (
                 w, h, args.opts, args.runs, args.ref_opts, args.samples),
             "| scene | POV-Ray CPU s | povtrace CPU s | CPU ratio | POV-Ray RMSE | povtrace RMSE | "
             "POV-Ray PSNR | povtrace PSNR | POV-Ray FLIP | povtrace FLIP | povtrace vs POV-Ray PSNR |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    ratios = []
    for path in args.scenes:
        path = os.path.abspath(path)
        name = os.path.splitext(os.path.basename(path))[0]
        ref = os.path.join(work, "%s_ref_%dx%d_s%d.png" % (name, w, h, args.samples))
        if not os.path.exists(ref):
            cmd = bench.command("povray", bins, path, ref, w, h, args.ref_opts, {"Samples": args.samples})
            _, status, _, _ = bench.run_once(cmd, os.path.dirname(path), 7200)
            if status != "ok":
                print("%s reference: %s" % (name, status))
                continue
        cpu = {"povray": [], "povtrace": []}
        outs = {}
        for i in range(args.runs):
            for rn in ("povray", "povtrace"):
                out = os.path.join(work, "%s_%s%s.png" % (name, rn, "" if i == 0 else "_again"))
                outs.setdefault(rn, out)
                cmd = bench.command(rn, bins, path, out, w, h, args.opts, {})
                _, status, _, c = bench.run_once(cmd, os.path.dirname(path), 3600)
                if status != "ok":
                    print("%s %s: %s" % (name, rn, status))
                    break
                cpu[rn].append(c)
        if not cpu["povray"] or not cpu["povtrace"]:
            continue
        p, q = statistics.median(cpu["povray"]), statistics.median(cpu["povtrace"])
        ep = bench.image_error(tool, outs["povray"], ref)
        eq = bench.image_error(tool, outs["povtrace"], ref)
        pair = bench.image_error(tool, outs["povtrace"], outs["povray"])
        ratios.append(q / p)
        line = "| %s | %.2f | %.2f | **%.2f** | %.5f | %.5f | %.1f | %.1f | %.4f | %.4f | %.1f |" % (
            name, p, q, q / p, ep[0], eq[0], ep[1], eq[1], ep[2], eq[2], pair[1])
        print(line, flush=True)
        lines.append(line)
    if ratios:
        lines.append("\nMedian CPU ratio: **%.2f** over %d scenes.\n" % (statistics.median(ratios), len(ratios)))
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
