#!/usr/bin/env python3
"""Corpus runner: every scene of a folder tree, rendered by POV-Ray 3.7 and by povtrace.

   python3 bench/corpus.py [--tree DIR] [--povtrace BIN] [--compare BIN] [--jobs N]
                           [--timeout S] [--cache DIR] [--results DIR] [--only REGEX]

Default tree: POV-Ray's own sample scenes (Debian package povray-examples, installed with
apt-get when missing). Each scene is rendered at 160x120 `+A0.3 -J` (the acceptance check's
anti-aliasing, at a quarter of its size), 8-bit PNG without alpha (-UA), one thread per
render (+WT1; --jobs renders run side by side), by both programs with the same options and the
same include path: the scene's folder, then POV-Ray's library folders found as povtrace finds
them (Library_Path of povray.ini, else /usr/share/povray-3.7/include). Each scene runs in a
scratch copy of its folder (the current folder and the folder of +I), so scenes that write or
read files next to them never touch the tree.

POV-Ray's images are cached (--cache, default bench/corpus-cache/, ignored by git), keyed by
the scene's path, its modification time and the options; only the first run renders them.
A scene POV-Ray fails on or that times out in POV-Ray is "reference unavailable" and is left
out of the counts. povtrace runs twice per scene: `--check` (lists every unsupported feature
the scene uses; the ranking counts a scene once for each feature it uses) and the render.
Images are compared with the image tests' tool (tests/image/compare_images.cpp): PSNR over
RGB and the % of pixels with a channel off by more than 0.02 (--tolerance 5.1 on the 8-bit
scale). A scene matches when PSNR >= 35 dB and <= 1% of its pixels are off.

Prints one line per scene and a summary; writes corpus.csv (one row per scene) and
summary.md (counts, rankings, the table) to --results (default bench/results/corpus/).
"""
import argparse
import concurrent.futures
import csv
import datetime
import hashlib
import json
import math
import os
import re
import resource
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
SAMPLES = "/usr/share/povray-3.7/scenes"
OPTIONS = ["+W160", "+H120", "+A0.3", "-J", "+FN8", "-UA", "+WT1", "-D"]
MIN_PSNR, MAX_OFF_PCT, TOLERANCE = 35.0, 1.0, 0.02


def library_paths():
    """POV-Ray's include folders, searched as povtrace's default_library_paths() does."""
    out = []

    def add(d):
        if d and os.path.isdir(d) and d not in out:
            out.append(d)

    inis = [os.environ.get("POVINI", "")]
    if os.environ.get("HOME"):
        inis.append(os.path.join(os.environ["HOME"], ".povray/3.7/povray.ini"))
    inis += ["/etc/povray/3.7/povray.ini", "/usr/local/etc/povray/3.7/povray.ini"]
    for ini in inis:
        if not ini or not os.path.isfile(ini):
            continue
        with open(ini, errors="replace") as f:
            for line in f:
                s = line.strip()
                if s.startswith(";") or not s.lower().startswith("library_path"):
                    continue
                if "=" in s:
                    v = s.split("=", 1)[1].strip()
                    if len(v) >= 2 and v[0] == v[-1] == '"':
                        v = v[1:-1]
                    add(v)
    add("/usr/share/povray-3.7/include")
    add("/usr/local/share/povray-3.7/include")
    return out


def ensure_samples():
    if os.path.isdir(SAMPLES):
        return
    print("installing povray-examples (POV-Ray's sample scenes) with apt-get", flush=True)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    pre = [] if os.geteuid() == 0 else ["sudo"]
    subprocess.run(pre + ["apt-get", "install", "-y", "povray", "povray-includes", "povray-examples"],
                   env=env, check=True)


def run(cmd, cwd, limit):
    """Runs cmd in its own process group with `limit` seconds of CPU time (RLIMIT_CPU, so the
    limit does not depend on how busy the machine is) and 4 x limit + 30 s of wall time.
    Returns (status, output, wall seconds, CPU seconds of the process)."""
    def prepare():
        lim = int(math.ceil(limit))
        resource.setrlimit(resource.RLIMIT_CPU, (lim, lim + 5))

    with tempfile.TemporaryFile() as log:
        t0 = time.perf_counter()
        p = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             start_new_session=True, preexec_fn=prepare)
        killed = []

        def kill():
            killed.append(True)
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass

        timer = threading.Timer(4 * limit + 30, kill)
        timer.start()
        try:
            _, code, ru = os.wait4(p.pid, 0)
        finally:
            timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(code)
        wall = time.perf_counter() - t0
        cpu = ru.ru_utime + ru.ru_stime
        log.seek(0)
        out = log.read().decode("utf-8", "replace")
    rc = p.returncode
    if killed or rc == -signal.SIGXCPU:
        return "timeout", out, wall, cpu
    status = "ok" if rc == 0 else ("exit %d" % rc if rc > 0 else "signal %d" % -rc)
    return status, out, wall, cpu


def scratch_copy(scene, work):
    """A fresh copy of the scene's folder (with its subfolders) under `work`."""
    src = os.path.dirname(scene)
    dst = tempfile.mkdtemp(prefix="scene-", dir=work)
    folder = os.path.join(dst, os.path.basename(src) or "scene")
    shutil.copytree(src, folder, symlinks=False, ignore_dangling_symlinks=True)
    for d, _, fs in os.walk(folder):
        os.chmod(d, 0o755)
        for f in fs:
            try:
                os.chmod(os.path.join(d, f), 0o644)
            except OSError:
                pass
    return dst, os.path.join(folder, os.path.basename(scene))


def cache_key(scene, opts):
    st = os.stat(scene)
    text = json.dumps([os.path.abspath(scene), st.st_mtime_ns, opts])
    return hashlib.sha1(text.encode()).hexdigest()[:16]


CHECK_LINE = re.compile(r"^(.*?):(\d+):(\d+): unsupported: (.+?)(?: \((\d+) places\))?$")
FIRST_ERROR = re.compile(r"(^.*?:\d+:\d+: error: .*$|^povtrace: error: .*$)", re.M)
NOT_SUPPORTED = re.compile(r"error: (.*?) (?:is|are) not supported")


def first_error(out):
    m = FIRST_ERROR.search(out)
    return m.group(1).strip() if m else ""


def short_path(path, folder):
    """An error's file relative to the scratch copy (or the include folder's basename)."""
    if path.startswith(folder + os.sep):
        return os.path.relpath(path, folder)
    return path


class Runner:
    def __init__(self, args):
        self.args = args
        self.libs = library_paths()
        os.makedirs(args.cache, exist_ok=True)
        os.makedirs(args.work, exist_ok=True)
        self.opts = OPTIONS + list(args.extra)

    def povray(self, rel, scene, use_cache=True):
        a = self.args
        key = cache_key(scene, self.opts + [str(a.timeout)])
        meta_path = os.path.join(a.cache, key + ".json")
        img = os.path.join(a.cache, key + ".png")
        if use_cache and os.path.isfile(meta_path):
            with open(meta_path) as f:
                meta = json.load(f)
            if meta["status"] != "ok" or os.path.isfile(img):
                return meta, img
        dst, copy = scratch_copy(scene, a.work)
        try:
            out = os.path.join(dst, "povray.png")
            cmd = ["povray", "+I" + copy, "+O" + out, "-V", "-GD", "-GR", "-GS"] + self.opts + \
                  ["+L" + os.path.dirname(copy)] + ["+L" + l for l in self.libs]
            status, text, t, cpu = run(cmd, os.path.dirname(copy), a.timeout)
            if status == "ok" and not os.path.isfile(out):
                status = "no image"
            if status == "ok" and use_cache:
                shutil.copyfile(out, img)
            err = [l for l in text.splitlines() if "error" in l.lower()][:3]
            meta = {"scene": rel, "status": status, "seconds": round(t, 3), "cpu": round(cpu, 3),
                    "error": " | ".join(err)[:300]}
        finally:
            shutil.rmtree(dst, ignore_errors=True)
        if not use_cache:
            return meta, None
        with open(meta_path, "w") as f:
            json.dump(meta, f)
        return meta, img

    def povtrace(self, rel, scene, ref_img):
        a = self.args
        row = {"parsed": False, "rendered": False, "psnr": "", "off_pct": "", "match": False,
               "povtrace_s": "", "povtrace_cpu": "", "unsupported": [], "error": "", "check_error": "", "warnings": []}
        dst, copy = scratch_copy(scene, a.work)
        folder = os.path.dirname(copy)
        try:
            inc = ["+L" + folder] + ["+L" + l for l in self.libs]
            status, text, _, _ = run([a.povtrace, "--check", "+I" + copy] + self.opts + inc, folder, a.timeout)
            features = []
            for line in text.splitlines():
                m = CHECK_LINE.match(line.strip())
                if m:
                    where = "%s:%s:%s" % (short_path(m.group(1), folder), m.group(2), m.group(3))
                    features.append((m.group(4), where, int(m.group(5) or 1)))
            row["unsupported"] = features
            row["check_status"] = status
            # an error that ended --check (after the features found up to it, if any)
            row["check_error"] = first_error(text).replace(folder + os.sep, "") if status == "exit 2" else ""
            out = os.path.join(dst, "povtrace.png")
            status, text, t, cpu = run([a.povtrace, "+I" + copy, "+O" + out] + self.opts + inc, folder, a.timeout)
            row["povtrace_s"] = round(t, 3)
            row["povtrace_cpu"] = round(cpu, 3)
            err = first_error(text).replace(folder + os.sep, "")
            if status == "timeout":
                err = "time limit (%g s of CPU) reached" % a.timeout
            elif status != "ok" and not err:
                err = status + ": " + (text.strip().splitlines() or [""])[-1][:200]
            row["error"] = err
            row["warnings"] = list(dict.fromkeys(
                re.sub(r"^.*?warning: ", "", l) for l in text.splitlines() if "warning:" in l and "not supported" in l))
            # parsed: read to the end with no error and no unsupported feature
            row["parsed"] = row["check_status"] == "ok"
            if status == "ok" and os.path.isfile(out):
                row["rendered"] = True
                if ref_img:
                    c = subprocess.run([a.compare, out, ref_img, "--tolerance", "%g" % (TOLERANCE * 255),
                                        "--min-psnr", "%g" % MIN_PSNR, "--max-fraction", "%g" % (MAX_OFF_PCT / 100)],
                                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
                    ctext = c.stdout.decode()
                    m = re.search(r"PSNR (\S+) dB", ctext)
                    row["psnr"] = float(m.group(1)) if m else ""
                    m = re.search(r"= (\S+)% \(max", ctext)
                    row["off_pct"] = float(m.group(1)) if m else ""
                    if "size mismatch" in ctext:
                        row["error"] = ctext.splitlines()[0]
                    row["match"] = c.returncode == 0
                if a.keep_images:
                    keep = os.path.join(a.results, "images")
                    os.makedirs(keep, exist_ok=True)
                    base = rel.replace(os.sep, "_")[:-4]
                    shutil.copyfile(out, os.path.join(keep, base + "_povtrace.png"))
                    if ref_img:
                        shutil.copyfile(ref_img, os.path.join(keep, base + "_povray.png"))
        finally:
            shutil.rmtree(dst, ignore_errors=True)
        return row

    def scene(self, rel):
        scene = os.path.join(self.args.tree, rel)
        meta, img = self.povray(rel, scene)
        row = {"scene": rel, "reference": meta["status"], "povray_s": meta["seconds"], "povray_cpu": meta["cpu"],
               "povray_error": meta.get("error", "")}
        if self.args.references_only:
            row.update({"parsed": False, "rendered": False, "psnr": "", "off_pct": "", "match": False,
                        "povtrace_s": "", "povtrace_cpu": "", "unsupported": [], "error": "", "check_error": "", "warnings": []})
        else:
            row.update(self.povtrace(rel, scene, img if meta["status"] == "ok" else None))
            if row["match"] and self.args.retime:
                # time POV-Ray again now, beside povtrace's run, for the time ratios
                again, _ = self.povray(rel, scene, use_cache=False)
                if again["status"] == "ok":
                    row["povray_s"], row["povray_cpu"] = again["seconds"], again["cpu"]
        return row


def fmt_row(r):
    feats = ", ".join(f for f, _, _ in r["unsupported"])
    psnr = r["psnr"]
    psnr = ("%.1f" % psnr if psnr != float("inf") else "inf") if psnr != "" else "-"
    off = "%.2f" % r["off_pct"] if r["off_pct"] != "" else "-"
    ref = "" if r["reference"] == "ok" else " [reference unavailable: %s]" % r["reference"]
    return "%-44s parsed %-3s rendered %-3s PSNR %6s off %6s%% POV-Ray %6.2fs povtrace %6ss%s %s%s" % (
        r["scene"], "yes" if r["parsed"] else "no", "yes" if r["rendered"] else "no", psnr, off,
        r["povray_s"], r["povtrace_s"], ref, "MATCH " if r["match"] else "",
        ("unsupported: " + feats + "; ") * bool(feats) + (r["error"] or ""))


def feature_of_error(err):
    m = NOT_SUPPORTED.search(err)
    return m.group(1) if m else None


def summarize(rows, args, elapsed):
    avail = [r for r in rows if r["reference"] == "ok"]
    unavailable = [r for r in rows if r["reference"] != "ok"]
    parsed = [r for r in avail if r["parsed"]]
    rendered = [r for r in avail if r["rendered"]]
    matched = [r for r in avail if r["match"]]
    ratios = [r["povtrace_s"] / r["povray_s"] for r in matched if r["povray_s"] > 0]
    cpu_ratios = [r["povtrace_cpu"] / r["povray_cpu"] for r in matched if r["povray_cpu"] > 0]
    blocks, where = {}, {}
    for r in avail:
        if r["rendered"]:
            continue
        feats = [f for f, _, _ in r["unsupported"]]
        if not feats and feature_of_error(r["error"]):
            feats = [feature_of_error(r["error"])]
        for f in dict.fromkeys(feats):
            blocks.setdefault(f, []).append(r["scene"])
    # the same features grouped by pattern name, whatever uses the pattern
    patterns = {}
    for f, sc in blocks.items():
        m = re.match(r"(pigment|normal|texture) pattern '(.*)'$", f)
        if m:
            patterns.setdefault(m.group(2), set()).update(sc)
    # errors other than an unsupported feature that stop povtrace: from --check (which gets
    # past unsupported features, so it shows what stops a scene after them), else the render's
    other = {}
    for r in avail:
        if r["rendered"]:
            continue
        err = r["check_error"] or ("" if r["unsupported"] or feature_of_error(r["error"]) else r["error"])
        if not err:
            continue
        msg = re.sub(r"^.*?:\d+:\d+: error: ", "", err) or "(no message)"
        msg = re.sub(r"'[A-Za-z_][^']*'", "'…'", msg)  # names, not punctuation
        other.setdefault(msg, []).append(r["scene"])
    lines = []
    commit = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL).stdout.decode().strip()
    lines.append("# Corpus: %s" % args.tree)
    lines.append("")
    lines.append("Run %s UTC from commit %s, %.0f s, `python3 bench/corpus.py %s`." % (
        datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), commit or "?", elapsed,
        " ".join(args.argv)))
    lines.append("Options for both renderers: `%s` + the scene's folder and `%s` as +L; time limit %g s each." % (
        " ".join(OPTIONS + list(args.extra)), " ".join(library_paths()), args.timeout))
    lines.append("")
    lines.append("| | scenes |")
    lines.append("|---|---|")
    lines.append("| scenes in the tree | %d |" % len(rows))
    lines.append("| reference unavailable (POV-Ray fails or times out) | %d |" % len(unavailable))
    lines.append("| **POV-Ray renders** | **%d** |" % len(avail))
    lines.append("| povtrace parses | %d |" % len(parsed))
    lines.append("| povtrace renders | %d |" % len(rendered))
    lines.append("| povtrace matches (PSNR >= %g dB, <= %g%% of pixels off by > %g) | %d |" % (
        MIN_PSNR, MAX_OFF_PCT, TOLERANCE, len(matched)))
    if ratios:
        lines.append("| median wall-time ratio povtrace / POV-Ray on the matching scenes | %.2f (%.2f-%.2f) |" % (
            statistics.median(ratios), min(ratios), max(ratios)))
    if cpu_ratios:
        lines.append("| median CPU-time ratio povtrace / POV-Ray on the matching scenes | %.2f (%.2f-%.2f) |" % (
            statistics.median(cpu_ratios), min(cpu_ratios), max(cpu_ratios)))
    lines.append("")
    lines.append("## Missing features, by the number of scenes they block")
    lines.append("")
    lines.append("Over the scenes POV-Ray renders and povtrace does not; a scene using several missing "
                 "features counts for each (from `povtrace --check`).")
    lines.append("")
    lines.append("| feature | scenes | e.g. |")
    lines.append("|---|---|---|")
    for f, sc in sorted(blocks.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        lines.append("| %s | %d | %s |" % (f, len(sc), ", ".join(sc[:3])))
    lines.append("")
    lines.append("The same, by pattern (used in a pigment, a normal or a texture):")
    lines.append("")
    lines.append("| pattern | scenes |")
    lines.append("|---|---|")
    for f, sc in sorted(patterns.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        lines.append("| %s | %d |" % (f, len(sc)))
    lines.append("")
    if other:
        lines.append("## Errors that stop povtrace, other than unsupported features")
        lines.append("")
        lines.append("From `povtrace --check`, which goes on past unsupported features (an error after one may "
                     "come from the placeholder it left), else from the render.")
        lines.append("")
        lines.append("| error | scenes | e.g. |")
        lines.append("|---|---|---|")
        for m, sc in sorted(other.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            lines.append("| %s | %d | %s |" % (m.replace("|", "\\|"), len(sc), ", ".join(sc[:3])))
        lines.append("")
    mismatch = [r for r in rendered if not r["match"]]
    if mismatch:
        lines.append("## Rendered but not matching")
        lines.append("")
        for r in mismatch:
            warn = "; povtrace warns: " + "; ".join(r["warnings"]) if r["warnings"] else ""
            lines.append("- %s: PSNR %s dB, %s%% off%s" % (r["scene"], r["psnr"], r["off_pct"], warn))
        lines.append("")
    if unavailable:
        lines.append("## Reference unavailable (left out of the counts)")
        lines.append("")
        for r in unavailable:
            ini = os.path.join(args.tree, r["scene"][:-4] + ".ini")
            lines.append("- %s: POV-Ray %s%s%s" % (
                r["scene"], r["reference"], (": " + r["povray_error"]) if r["povray_error"] else "",
                " (meant to be run with %s)" % os.path.basename(ini) if os.path.isfile(ini) else ""))
        lines.append("")
    summary = "\n".join(lines)
    table = ["## All scenes", "",
             "| scene | reference | parsed | rendered | PSNR | % off | POV-Ray s | povtrace s | unsupported | first error |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        table.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["scene"], r["reference"], "yes" if r["parsed"] else "no", "yes" if r["rendered"] else "no",
            r["psnr"] if r["psnr"] == "" else ("%.2f" % r["psnr"] if r["psnr"] != float("inf") else "inf"),
            r["off_pct"], r["povray_s"], r["povtrace_s"],
            ", ".join("%s (%s)" % (f, w) for f, w, _ in r["unsupported"]).replace("|", "\\|"),
            r["error"].replace("|", "\\|")[:160]))
    return summary, "\n".join(table)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tree", default=SAMPLES, help="folder of scenes (default: POV-Ray's samples)")
    ap.add_argument("--povtrace", default=os.path.join(REPO, "build", "povtrace"))
    ap.add_argument("--compare", default=os.path.join(REPO, "build", "tests", "image", "compare_images"))
    ap.add_argument("--jobs", "-j", type=int, default=min(2, os.cpu_count() or 1),
                    help="scenes rendered side by side (default: 2, or 1 on one core)")
    ap.add_argument("--timeout", type=float, default=60,
                    help="CPU seconds per scene for each renderer (default 60; wall limit 4x + 30 s)")
    ap.add_argument("--cache", default=os.path.join(HERE, "corpus-cache"))
    ap.add_argument("--results", default=os.path.join(HERE, "results", "corpus"))
    ap.add_argument("--work", default=None, help="scratch folder (default: a temporary one)")
    ap.add_argument("--only", default=None, help="regular expression on the scene's path in the tree")
    ap.add_argument("--nice", type=int, default=10, help="run at this niceness (default 10)")
    ap.add_argument("--keep-images", action="store_true", help="copy both images to RESULTS/images/")
    ap.add_argument("--no-retime", dest="retime", action="store_false",
                    help="keep the cached POV-Ray times for matching scenes instead of timing POV-Ray again")
    ap.add_argument("--references-only", action="store_true",
                    help="only fill the cache with POV-Ray's images (no povtrace, no results written)")
    ap.add_argument("--extra", action="append", default=[], help="an option added for both renderers")
    args = ap.parse_args()
    args.argv = sys.argv[1:]
    if args.nice:
        os.nice(args.nice)
    if args.tree == SAMPLES:
        ensure_samples()
    args.tree = os.path.abspath(args.tree)
    build = os.path.join(REPO, "build")
    for tool, target in () if args.references_only else ((args.povtrace, "povtrace"), (args.compare, "compare_images")):
        if not os.access(tool, os.X_OK) and os.path.dirname(tool).startswith(build) and \
                os.path.isfile(os.path.join(build, "CMakeCache.txt")):
            # a clone set up by .ci/setup has povtrace only: build the comparison tool there
            print("building %s in %s" % (target, build), flush=True)
            subprocess.run(["cmake", "--build", build, "--target", target], check=False)
        if not os.access(tool, os.X_OK):
            sys.exit("corpus.py: %s not found: build it (cmake --build build --target povtrace compare_images)" % tool)
    if shutil.which("povray") is None:
        sys.exit("corpus.py: povray (POV-Ray 3.7) not found: apt-get install povray")
    own_work = args.work is None
    args.work = args.work or tempfile.mkdtemp(prefix="povtrace-corpus-")
    os.makedirs(args.results, exist_ok=True)
    scenes = []
    for d, dirs, fs in os.walk(args.tree, followlinks=True):
        dirs.sort()
        for f in sorted(fs):
            if f.endswith(".pov"):
                rel = os.path.relpath(os.path.join(d, f), args.tree)
                if args.only is None or re.search(args.only, rel):
                    scenes.append(rel)
    print("%d scenes in %s, %d jobs, %g s limit" % (len(scenes), args.tree, args.jobs, args.timeout), flush=True)
    runner = Runner(args)
    t0 = time.perf_counter()
    rows = []
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as ex:
            for r in ex.map(runner.scene, scenes):
                rows.append(r)
                print(fmt_row(r), flush=True)
    finally:
        if own_work:
            shutil.rmtree(args.work, ignore_errors=True)
    if args.references_only:
        ok = sum(r["reference"] == "ok" for r in rows)
        print("POV-Ray renders %d of %d scenes (%.0f s)" % (ok, len(rows), time.perf_counter() - t0))
        return
    summary, table = summarize(rows, args, time.perf_counter() - t0)
    print()
    print(summary)
    with open(os.path.join(args.results, "summary.md"), "w") as f:
        f.write(summary + "\n" + table + "\n")
    with open(os.path.join(args.results, "corpus.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "reference", "povray_s", "povray_cpu_s", "parsed", "rendered", "psnr_db", "off_pct",
                    "match", "povtrace_s", "povtrace_cpu_s", "unsupported", "first_error", "check_error",
                    "unsupported_warnings", "povray_error"])
        for r in rows:
            w.writerow([r["scene"], r["reference"], r["povray_s"], r["povray_cpu"], int(r["parsed"]),
                        int(r["rendered"]), r["psnr"], r["off_pct"], int(r["match"]), r["povtrace_s"], r["povtrace_cpu"],
                        "; ".join("%s @ %s x%d" % (f, w_, n) for f, w_, n in r["unsupported"]),
                        r["error"], r["check_error"], "; ".join(r["warnings"]), r["povray_error"]])
    print("wrote %s and %s" % (os.path.join(args.results, "corpus.csv"), os.path.join(args.results, "summary.md")))


if __name__ == "__main__":
    main()
