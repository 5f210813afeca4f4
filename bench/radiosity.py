#!/usr/bin/env python3
"""Radiosity bench (issue 16): CPU time against error for POV-Ray 3.7 and povtrace on some of
POV-Ray's radiosity sample scenes, the error measured against povtrace's converged reference
(`--radiosity-reference=N`, docs/radiosity.md), never against either renderer's cached result.

   python3 bench/radiosity.py [--povtrace build/povtrace] [--size 160x120] [--rays 1024]
                              [--runs 1] [--out bench/results/radiosity] [scene ...]

For every scene, three quality levels are rendered by both programs from the same scene text:
  low     count / 2 (at least 10), error_bound x 2
  scene   the scene's own radiosity block
  high    count x 4, error_bound / 2, pretrace_end / 2
(the first `count`, `error_bound` and `pretrace_end` of the scene's radiosity block are rewritten
in a copy of the scene). Options: +A0.3 -J +WT1, 16-bit PNG; CPU time is user + system of the
process. Error: RMSE (and PSNR) of the 16-bit image against the reference, over RGB in [0, 1]
(bench/image_error). The reference is rendered once per scene and size, kept in
bench/renders/radiosity/ (not committed), and re-rendered only when its command changes.

Writes OUT/results.md (the table) and OUT/results.csv.
"""
import argparse
import csv
import hashlib
import math
import os
import re
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402  (same folder)

SCENES = "/usr/share/povray-3.7/scenes/radiosity"
DEFAULT = ["cornell", "radiosity2", "radiosity_37"]


def first_radiosity_block(text):
    """(start, end) of the first global radiosity{} block not inside a /* */ comment."""
    stripped = re.sub(r"/\*.*?\*/", lambda m: " " * len(m.group(0)), text, flags=re.S)
    stripped = re.sub(r"//[^\n]*", lambda m: " " * len(m.group(0)), stripped)
    m = re.search(r"\bradiosity\s*\{", stripped)
    if not m:
        raise SystemExit("no radiosity block")
    depth, i = 0, m.end() - 1
    while i < len(stripped):
        if stripped[i] == "{":
            depth += 1
        elif stripped[i] == "}":
            depth -= 1
            if depth == 0:
                return m.start(), i + 1, stripped
        i += 1
    raise SystemExit("unclosed radiosity block")


def variant(text, level):
    if level == "scene":
        return text
    start, end, stripped = first_radiosity_block(text)
    block = stripped[start:end]

    def sub(key, fn, default):
        nonlocal block
        m = re.search(r"\b%s\s+([0-9.]+)" % key, block)
        if m:
            block = block[:m.start(1)] + fn(float(m.group(1))) + block[m.end(1):]
        else:
            block = block[:-1] + " %s %s }" % (key, fn(default))

    if level == "low":
        sub("count", lambda v: "%d" % max(10, int(v / 2)), 35)
        sub("error_bound", lambda v: "%g" % (v * 2), 1.8)
    else:
        sub("count", lambda v: "%d" % int(v * 4), 35)
        sub("error_bound", lambda v: "%g" % (v / 2), 1.8)
        sub("pretrace_end", lambda v: "%g" % (v / 2), 0.04)
    return text[:start] + block + text[end:]


def run(cmd, cwd):
    wall, status, out, cpu = bench.run_once(cmd, cwd, 7200)
    if status != "ok":
        print(out[-2000:])
        raise SystemExit("failed: %s" % " ".join(cmd))
    return cpu, wall


def image_error(build, a, b):
    out = subprocess.run([os.path.join(build, "image_error"), a, b], stdout=subprocess.PIPE,
                         text=True).stdout
    m = re.search(r"rmse=([0-9.e+-]+)", out)
    return float(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", default=os.path.join(bench.HERE, "..", "build", "povtrace"))
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--rays", type=int, default=1024, help="reference rays per shading point")
    ap.add_argument("--runs", type=int, default=1)
    ap.add_argument("--out", default=os.path.join(bench.HERE, "results", "radiosity"))
    ap.add_argument("scenes", nargs="*")
    a = ap.parse_args()
    w, h = (int(x) for x in a.size.split("x"))
    povtrace = os.path.abspath(a.povtrace)
    build = os.path.dirname(povtrace)
    work = os.path.join(bench.HERE, "renders", "radiosity")
    os.makedirs(work, exist_ok=True)
    os.makedirs(a.out, exist_ok=True)
    common = ["+W%d" % w, "+H%d" % h, "+A0.3", "-J", "+FN16", "-D", "+WT1", "+L" + SCENES]
    rows = []
    noise = {}
    for name in a.scenes or DEFAULT:
        src = os.path.join(SCENES, name + ".pov")
        with open(src) as f:
            text = f.read()
        # the reference: the scene's own settings, brute force
        ref = os.path.join(work, "%s_%dx%d_ref%d.png" % (name, w, h, a.rays))
        ref_cmd = [povtrace, "+I" + src, "+O" + ref] + common + ["--radiosity-reference=%d" % a.rays]
        stamp = ref + ".cmd"
        key = hashlib.sha1((" ".join(ref_cmd) + str(os.path.getmtime(povtrace))).encode()).hexdigest()
        if not (os.path.exists(ref) and os.path.exists(stamp) and open(stamp).read() == key):
            print("%s: reference (%d rays) ..." % (name, a.rays), flush=True)
            cpu, _ = run(ref_cmd, work)
            with open(stamp, "w") as f:
                f.write(key)
            with open(ref + ".cpu", "w") as f:
                f.write("%.2f" % cpu)
        ref_cpu = float(open(ref + ".cpu").read()) if os.path.exists(ref + ".cpu") else float("nan")
        # the reference's own noise: against one with half the rays, RMSE^2 = s^2 (1 + 2) for
        # the full reference's variance s^2 per channel, so s = RMSE / sqrt(3)
        half = os.path.join(work, "%s_%dx%d_ref%d.png" % (name, w, h, a.rays // 2))
        if not os.path.exists(half) or os.path.getmtime(half) < os.path.getmtime(ref):
            run([povtrace, "+I" + src, "+O" + half] + common + ["--radiosity-reference=%d" % (a.rays // 2)], work)
        ref_noise = image_error(build, half, ref) / math.sqrt(3.0)
        noise[name] = ref_noise
        for level in ("low", "scene", "high"):
            scene = os.path.join(work, "%s_%s.pov" % (name, level))
            with open(scene, "w") as f:
                f.write(variant(text, level))
            for rn, binary in (("povray", a.povray), ("povtrace", povtrace)):
                out = os.path.join(work, "%s_%s_%s.png" % (name, level, rn))
                cmd = [binary, "+I" + scene, "+O" + out] + common + (["-V"] if rn == "povray" else [])
                cpus = [run(cmd, work)[0] for _ in range(a.runs)]
                rmse = image_error(build, out, ref)
                psnr = 20 * math.log10(1 / rmse) if rmse > 0 else float("inf")
                row = dict(scene=name, level=level, renderer=rn, cpu_s=statistics.median(cpus),
                           rmse=rmse, psnr_db=psnr, reference_cpu_s=ref_cpu)
                print("%(scene)s %(level)s %(renderer)s: %(cpu_s).2f s CPU, RMSE %(rmse).5f (%(psnr_db).1f dB)" % row,
                      flush=True)
                rows.append(row)
    with open(os.path.join(a.out, "results.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        wr.writeheader()
        wr.writerows(rows)
    lines = ["# Radiosity: CPU time against error (%dx%d `+A0.3 -J`, 1 thread)" % (w, h), "",
             "Error: RMSE over RGB in [0, 1] of the 16-bit image against povtrace's converged reference "
             "(`--radiosity-reference=%d`, its CPU time in the last column; its own noise, estimated against a "
             "reference with half the rays, in the column before). Levels: see bench/radiosity.py." % a.rays,
             "", "| scene | level | POV-Ray CPU s | POV-Ray RMSE | povtrace CPU s | povtrace RMSE | CPU ratio | reference noise | reference CPU s |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name in a.scenes or DEFAULT:
        for level in ("low", "scene", "high"):
            p = next(r for r in rows if r["scene"] == name and r["level"] == level and r["renderer"] == "povray")
            q = next(r for r in rows if r["scene"] == name and r["level"] == level and r["renderer"] == "povtrace")
            lines.append("| %s | %s | %.2f | %.4f | %.2f | %.4f | %.2f | %.4f | %.0f |" % (
                name, level, p["cpu_s"], p["rmse"], q["cpu_s"], q["rmse"], q["cpu_s"] / p["cpu_s"],
                noise[name], p["reference_cpu_s"]))
    with open(os.path.join(a.out, "results.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
