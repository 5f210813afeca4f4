#!/usr/bin/env python3
"""Table of the Blender test scenes: povtrace against POV-Ray (PSNR, pixels off, CPU time).

  python3 tests/blender/report.py [--dir build/tests/blender/radiosity-off] [--build build]
                                  [--repeat 3] [--tolerance 2] [scene ...]

Renders every <scene>.ini of the export folder (made by the test blender:export, or by
export_scenes.py) with POV-Ray and with povtrace, with the switches the tests use, and prints a
Markdown table. CPU time is user + system of the child process (best of --repeat runs).
"""
import argparse
import os
import re
import resource
import subprocess
import sys

OPTIONS = ["+A0.3", "-J", "-D"]


def cpu_run(cmd, cwd):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    proc = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return proc.returncode, proc.stdout, cpu


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    p = argparse.ArgumentParser()
    p.add_argument("--dir", default=os.path.join(root, "build", "tests", "blender", "radiosity-off"))
    p.add_argument("--build", default=os.path.join(root, "build"))
    p.add_argument("--povray", default="povray")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--tolerance", default="2")
    p.add_argument("scenes", nargs="*")
    a = p.parse_args()
    povtrace = os.path.join(a.build, "povtrace")
    compare = os.path.join(a.build, "tests", "image", "compare_images")
    scenes = a.scenes or sorted(f[:-4] for f in os.listdir(a.dir) if f.endswith(".ini"))
    print("| scene | PSNR dB | pixels off by > %s/255 | povtrace CPU s | POV-Ray CPU s | ratio |" % a.tolerance)
    print("|---|---|---|---|---|---|")
    for s in scenes:
        ini = os.path.join(a.dir, s + ".ini")
        ours, theirs = (os.path.join(a.dir, s + x) for x in (".povtrace.png", ".povray.png"))
        t_ours = t_theirs = float("inf")
        for _ in range(max(1, a.repeat)):
            rc1, out1, c1 = cpu_run([a.povray, ini] + OPTIONS + ["+O" + theirs], a.dir)
            rc2, out2, c2 = cpu_run([povtrace, ini] + OPTIONS + ["+O" + ours], a.dir)
            if rc1 or rc2:
                print("| %s | failed (POV-Ray %d, povtrace %d) | | | | |" % (s, rc1, rc2))
                break
            t_theirs, t_ours = min(t_theirs, c1), min(t_ours, c2)
        else:
            out = subprocess.run([compare, ours, theirs, "--min-psnr", "0", "--max-fraction", "1",
                                  "--tolerance", a.tolerance], stdout=subprocess.PIPE, text=True).stdout
            m = re.search(r"PSNR (\S+) dB.*?= ([0-9.]+)%", out)
            psnr, frac = (m.group(1), m.group(2)) if m else ("?", "?")
            print("| %s | %s | %s%% | %.3f | %.3f | %.2f |" % (s, psnr, frac, t_ours, t_theirs,
                                                            t_ours / t_theirs if t_theirs else 0.0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
