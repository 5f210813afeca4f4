#!/usr/bin/env python3
"""MPI measurements for bench/results/mpi (docs/mpi.md): one process x 2 threads against
2 ranks x 1 thread (and 1 x 1) on bench/mpi/uneven.pov, wall and CPU time (all processes),
bytes sent per tile, and every tile's render time (POVTRACE_MPI_TILE_LOG) for model.py.

usage: bench/mpi/measure.py --povtrace build/povtrace [--runs 3] [--size 640x480] [--out bench/results/mpi]
povtrace must be built with -DPOVTRACE_MPI=ON; mpirun from Debian's openmpi-bin."""
import argparse, csv, os, re, resource, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none", "--mca", "btl", "self,vader"]


def run(cmd, env=None):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    if p.returncode != 0:
        sys.exit("failed: " + " ".join(cmd) + "\n" + p.stdout)
    return wall, cpu, p.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--povtrace", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="640x480")
    ap.add_argument("--out", default=os.path.join(HERE, "..", "results", "mpi"))
    ap.add_argument("--configs", default="1x2,1x1,2x1,2x1_tiny", help="which of 1x2,1x1,2x1,2x1_tiny to run")
    a = ap.parse_args()
    w, h = a.size.split("x")
    os.makedirs(a.out, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="povtrace-mpi-bench-")
    scene = os.path.join(HERE, "uneven.pov")
    base = ["+I" + scene, "+W" + w, "+H" + h, "+A0.1", "+AM2", "-D"]
    configs = {
        "1x2": [a.povtrace] + base + ["+WT2", "+O" + tmp + "/one.png"],
        "1x1": [a.povtrace] + base + ["+WT1", "+O" + tmp + "/single.png"],
        "2x1": MPIRUN + ["-np", "2", a.povtrace] + base + ["+WT1", "+O" + tmp + "/two.png"],
        # MPI start-up and a frame's fixed costs: a 16 x 16 image on 2 ranks
        "2x1_tiny": MPIRUN + ["-np", "2", a.povtrace] + ["+I" + scene, "+W16", "+H16", "-D", "+WT1", "+O" + tmp + "/tiny.png"],
    }
    configs = {k: v for k, v in configs.items() if k in a.configs.split(",")}
    rows = []
    load = os.getloadavg()[0]
    for r in range(a.runs):
        for name, cmd in configs.items():
            env = dict(os.environ)
            if name == "2x1":
                env["POVTRACE_MPI_TILE_LOG"] = os.path.join(a.out, "tiles.csv")
            wall, cpu, out = run(cmd, env)
            row = {"config": name, "run": r + 1, "wall_s": round(wall, 3), "cpu_s": round(cpu, 3),
                   "load_avg_1min": round(os.getloadavg()[0], 1)}
            m = re.search(r"(\d+) tiles of (\d+) px on (\d+) ranks \(rank 0: (\d+)\), (\d+) bytes sent, ([\d.]+) s "
                          r"\(rank 0: parse\+prepare ([\d.]+) s, write ([\d.]+) s\)", out)
            if m:
                row.update(tiles=int(m[1]), tile_px=int(m[2]), ranks=int(m[3]), rank0_tiles=int(m[4]),
                           bytes_sent=int(m[5]), mpi_run_s=float(m[6]), prepare_s=float(m[7]), write_s=float(m[8]))
            m = re.search(r"render\s+([\d.]+) s on (\d+) threads", out)
            if m:
                row.update(render_s=float(m[1]))
            m = re.search(r"parse\s+([\d.]+) s", out)
            if m:
                row.update(prepare_s=float(m[1]))
            rows.append(row)
            print(row, flush=True)
    if "1x2" in configs and subprocess.run(["cmp", tmp + "/one.png", tmp + "/two.png"]).returncode != 0:
        sys.exit("the 2-rank image differs from the one-process image")
    keys = []
    for row in rows:
        for k in row:
            if k not in keys:
                keys.append(k)
    with open(os.path.join(a.out, "measurements.csv"), "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=keys)
        wr.writeheader()
        wr.writerows(rows)
    print("load average at the start: %.1f; wrote %s" % (load, os.path.join(a.out, "measurements.csv")))


if __name__ == "__main__":
    main()
