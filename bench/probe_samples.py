#!/usr/bin/env python3
"""Finds the POV-Ray sample scenes (package povray-examples) that povtrace renders.

   python3 bench/probe_samples.py --povtrace BIN --image-error BIN [--timeout S] [--jobs N]

For each /usr/share/povray-3.7/scenes/**/*.pov (animations, radiosity, photons, subsurface,
media and language-demo folders are left out: povtrace does not do those effects, so they
would be wrong rather than slow): render with povtrace at 160x120 -A; if it succeeds without
a warning, render with POV-Ray at the same options and compare (PSNR on [0,1]). A scene is
kept when povtrace exits 0, prints no warning, PSNR >= 30 dB and POV-Ray takes < 30 s at
160x120 (the benchmark's reference at 320x240 with 25 samples per pixel must stay affordable).
Writes bench/sample_scenes.txt: kept scenes first (path relative to the scenes folder, PSNR),
then the rejected ones with the reason, as comments.
"""
import argparse
import os
import re
import subprocess
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SAMPLES = "/usr/share/povray-3.7/scenes"
INC = "/usr/share/povray-3.7/include"
SKIP_DIRS = ("animations", "radiosity", "subsurface", "qtvr", "previews", "templates", "incdemo")


def run(cmd, cwd, timeout):
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", "", timeout
    return ("ok" if p.returncode == 0 else "exit%d" % p.returncode), p.stdout.decode("utf-8", "replace"), \
        time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", required=True)
    ap.add_argument("--image-error", required=True)
    ap.add_argument("--timeout", type=float, default=30)
    ap.add_argument("--work", default=os.path.join(HERE, "renders", "probe"))
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    files = []
    for d, _, fs in os.walk(SAMPLES):
        rel = os.path.relpath(d, SAMPLES)
        if rel.split(os.sep)[0] in SKIP_DIRS:
            continue
        files += [os.path.join(rel, f) for f in fs if f.endswith(".pov")]
    kept, rejected = [], []
    for rel in sorted(files):
        path = os.path.join(SAMPLES, rel)
        base = rel.replace(os.sep, "_")[:-4]
        opts = ["+W160", "+H120", "-A", "-J", "+FN16", "+L" + INC, "+L" + os.path.dirname(path), "-D"]
        st, out, t = run([args.povtrace, "+I" + path, "+O" + os.path.join(args.work, base + "_pt.png")] + opts,
                         os.path.dirname(path), args.timeout)
        if st != "ok":
            line = [l for l in out.splitlines() if "error" in l][:1]
            rejected.append((rel, "povtrace %s: %s" % (st, line[0].strip()[:110] if line else "")))
            print("-", rel, st, flush=True)
            continue
        warn = [l for l in out.splitlines() if "warning" in l.lower()]
        if warn:
            rejected.append((rel, "povtrace warning: " + warn[0].strip()[:100]))
            print("-", rel, "warning", flush=True)
            continue
        st2, out2, t2 = run(["povray", "+I" + path, "+O" + os.path.join(args.work, base + "_pv.png"), "-V"] + opts,
                            os.path.dirname(path), args.timeout)
        if st2 != "ok":
            rejected.append((rel, "POV-Ray %s" % st2))
            continue
        p = subprocess.run([args.image_error, os.path.join(args.work, base + "_pt.png"),
                            os.path.join(args.work, base + "_pv.png")], stdout=subprocess.PIPE)
        m = re.search(r"psnr=(\S+)", p.stdout.decode())
        psnr = float(m.group(1)) if m else 0.0
        if psnr < 30:
            rejected.append((rel, "differs from POV-Ray: PSNR %.1f dB at 160x120 -A" % psnr))
            print("-", rel, "psnr %.1f" % psnr, flush=True)
            continue
        kept.append((rel, psnr, t2))
        print("+", rel, "psnr %.1f povray %.1f s" % (psnr, t2), flush=True)
    with open(os.path.join(HERE, "sample_scenes.txt"), "w") as f:
        f.write("# POV-Ray sample scenes (under %s) that povtrace renders, found by\n" % SAMPLES)
        f.write("# bench/probe_samples.py: <path> <PSNR dB vs POV-Ray at 160x120 -A> <POV-Ray wall s>\n")
        for rel, psnr, t2 in kept:
            f.write("%s %.1f %.1f\n" % (rel, psnr, t2))
        f.write("# rejected:\n")
        for rel, why in rejected:
            f.write("# %s: %s\n" % (rel, why))
    print("kept %d of %d" % (len(kept), len(files)))


if __name__ == "__main__":
    main()
