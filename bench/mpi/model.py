#!/usr/bin/env python3
"""A model of povtrace's MPI speed-up (docs/mpi.md), checked against bench/results/mpi.

Inputs: measurements.csv and tiles.csv from measure.py (a 640x480 frame of bench/mpi/uneven.pov,
64-pixel tiles, every tile's render time on one thread). The model of N ranks x 1 thread:

  T(N) = t_start + t_prepare + max(makespan(tiles, N), bytes / B) + t_write

  makespan: the tiles handed out in order by the shared counter, each to the rank that is free
            first (what MPI_Fetch_and_op does), each costing its measured time + t_tile;
  bytes / B: every tile's pixels (32 bytes a pixel + 8) funnel into rank 0 at bandwidth B;
  t_prepare (parse + prepare, on every rank at once) and t_write (rank 0 encodes and writes).

It is checked against the measured 2-rank wall time, then evaluated for a 4K frame (3840 x 2160,
the measured cost per pixel scaled up) and a 1 000-frame 4K animation at 8, 64 and 512 ranks.

usage: bench/mpi/model.py [--dir bench/results/mpi] [--bandwidth-gbit 10]"""
import argparse, csv, math, os, statistics

HERE = os.path.dirname(os.path.abspath(__file__))


def makespan(costs, ranks, per_tile=0.0):
    free = [0.0] * ranks
    for c in costs:  # the counter hands tile i to whichever rank asks first: the one free first
        r = min(range(ranks), key=lambda k: free[k])
        free[r] += c + per_tile
    return max(free)


def static_strips(grid, ranks, per_tile=0.0):
    """The same tiles in N fixed bands of rows (no sharing): the slowest band."""
    rows = sorted(grid)
    worst = 0.0
    for k in range(ranks):
        band = rows[len(rows) * k // ranks: len(rows) * (k + 1) // ranks]
        worst = max(worst, sum(c + per_tile for y in band for c in grid[y]))
    return worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", default=os.path.join(HERE, "..", "results", "mpi"))
    ap.add_argument("--bandwidth-gbit", type=float, default=10.0, help="network into rank 0 (cluster model)")
    a = ap.parse_args()
    meas = list(csv.DictReader(open(os.path.join(a.dir, "measurements.csv"))))
    tiles = list(csv.DictReader(open(os.path.join(a.dir, "tiles.csv"))))
    check_path = os.path.join(a.dir, "check_320x240", "measurements.csv")
    check = list(csv.DictReader(open(check_path))) if os.path.exists(check_path) else []

    def med(rows, config, key):
        v = [float(r[key]) for r in rows if r["config"] == config and r.get(key)]
        return statistics.median(v) if v else float("nan")

    t12, t21, t11 = med(meas, "1x2", "wall_s"), med(meas, "2x1", "wall_s"), med(meas, "1x1", "wall_s")
    c12, c21, c11 = med(meas, "1x2", "cpu_s"), med(meas, "2x1", "cpu_s"), med(meas, "1x1", "cpu_s")
    c_tiny = med(meas, "2x1_tiny", "cpu_s")
    t_prep, w_write = med(meas, "2x1", "prepare_s"), med(meas, "2x1", "write_s")
    bytes_sent = med(meas, "2x1", "bytes_sent")
    wall_costs = [float(t["seconds"]) for t in tiles]  # wall seconds on a shared core
    n = len(wall_costs)
    w = max(int(t["x1"]) for t in tiles)
    h = max(int(t["y1"]) for t in tiles)
    # The machine was shared: tile times are wall seconds of a contended core. In CPU seconds
    # (what a dedicated core would take) they sum to the one-thread run's CPU time.
    k = sum(wall_costs) / c11
    costs = [c / k for c in wall_costs]
    per_tile = max(0.0, (c21 - c_tiny - c11) / n)  # CPU per tile beyond the tracing itself
    order = sorted(range(n), key=lambda i: int(tiles[i]["tile"]))
    in_order = [costs[i] for i in order]
    grid = {}
    for i in order:
        grid.setdefault(int(tiles[i]["y0"]), []).append(costs[i])
    busy = {}
    for t, c in zip(tiles, wall_costs):
        busy[t["rank"]] = busy.get(t["rank"], 0.0) + c
    bw = a.bandwidth_gbit * 1e9 / 8
    loads = sorted(float(r["load_avg_1min"]) for r in meas)

    out = []
    p = out.append
    p("# MPI: measured and modelled\n")
    p("`bench/mpi/measure.py` then `bench/mpi/model.py` (docs/mpi.md). Machine: 2 cores shared with other "
      "builds and tests (load average %.0f-%.0f), so wall times measure the other jobs as much as povtrace; "
      "the overhead is also given in CPU seconds (all processes, mpirun included), and the model works in "
      "CPU seconds of a dedicated core. Scene: bench/mpi/uneven.pov, %dx%d, +A0.1 +AM2, %d tiles of 64 px; "
      "medians of %d runs; the 2-rank image is byte-identical to the one-process image (checked by the script).\n"
      % (loads[0], loads[-1], w, h, n, len([r for r in meas if r["config"] == "1x2"])))
    p("| run | wall s | CPU s |\n|---|---|---|")
    p("| 1 process x 1 thread | %.2f | %.2f |" % (t11, c11))
    p("| 1 process x 2 threads | %.2f | %.2f |" % (t12, c12))
    p("| 2 ranks x 1 thread (`mpirun -np 2 --bind-to none`) | %.2f | %.2f |" % (t21, c21))
    p("| 2 ranks, a 16x16 frame (MPI start-up and shut-down) | %.2f | %.2f |\n" % (med(meas, "2x1_tiny", "wall_s"), c_tiny))
    p("**Overhead, 2 ranks x 1 thread against 1 process x 2 threads:** %+.0f%% CPU (%+.0f%% wall, noisy). "
      "Of the %.2f CPU-s more, %.2f s is MPI's start-up and shut-down (mpirun and two MPI_Init); the rest, "
      "%.1f ms a tile (%+.0f%%), is each tile's render call (integrator, thread arena), packing and the transfer.\n"
      % (100 * (c21 / c12 - 1), 100 * (t21 / t12 - 1), c21 - c12, c_tiny, 1000 * per_tile,
         100 * (c21 - c_tiny - c12) / c12))
    p("**Bytes per tile:** 64 x 64 x 32 + 8 = %d (tile index; r, g, b, alpha as doubles). The 2-rank run "
      "moved %.1f MB (%.0f tiles) from rank 1 to rank 0. A 4K frame: %.0f MB in 2040 tiles; a 1 000-frame 4K "
      "animation: %.0f GB.\n" % (64 * 64 * 32 + 8, bytes_sent / 1e6, bytes_sent / (64 * 64 * 32 + 8),
                                 (3840 * 2160 * 32 + 2040 * 8) / 1e6, 1000 * (3840 * 2160 * 32 + 2040 * 8) / 1e9))
    p("**Load balance:** the costliest tile takes %.1fx the mean (the glass is in the bottom-left third). "
      "Measured busy time per rank in the 2-rank run: %s (wall s). Makespan from the tile costs (CPU s), "
      "dynamic hand-out against fixed bands of rows:\n"
      % (max(costs) / (sum(costs) / n), ", ".join("rank %s %.2f" % kv for kv in sorted(busy.items()))))
    p("| ranks | dynamic | fixed bands | bands / dynamic |\n|---|---|---|---|")
    for r in (2, 4, 8, 16):
        d, st = makespan(in_order, r, per_tile), static_strips(grid, r, per_tile)
        p("| %d | %.3f | %.3f | %.2f |" % (r, d, st, st / d))
    if check:
        cc21, cc11 = med(check, "2x1", "cpu_s"), med(check, "1x1", "cpu_s")
        n2 = math.ceil(320 / 64) * math.ceil(240 / 64)
        pred = c_tiny + c11 * (320 * 240) / (w * h) + n2 * per_tile
        p("\n**Check** on another measurement, 320x240 (not used to fit): the model gives %.2f CPU-s for 2 ranks "
          "(start-up %.2f + a quarter of the tracing %.2f + %d tiles x %.1f ms); measured %.2f CPU-s (%+.0f%%); "
          "one process x 1 thread measured %.2f.\n"
          % (pred, c_tiny, c11 * (320 * 240) / (w * h), n2, 1000 * per_tile, cc21, 100 * (pred / cc21 - 1), cc11))

    # 4K: the cost per pixel of each measured tile, scaled to 3840 x 2160 in 64-pixel tiles
    W, H, T = 3840, 2160, 64
    dens = {}
    for t, c in zip(tiles, costs):
        dens[(int(t["x0"]) // 64, int(t["y0"]) // 64)] = c / ((int(t["x1"]) - int(t["x0"])) * (int(t["y1"]) - int(t["y0"])))
    k_costs = []
    for y in range(0, H, T):
        for x in range(0, W, T):
            sx = min(int((x + T / 2) * w / W) // 64, (w - 1) // 64)
            sy = min(int((y + T / 2) * h / H) // 64, (h - 1) // 64)
            k_costs.append(dens[(sx, sy)] * min(T, W - x) * min(T, H - y))
    k_bytes = W * H * 32 + len(k_costs) * 8
    k_write = (w_write / k) * W * H / (w * h)  # rank 0's encode + write, CPU, scaled by pixels
    k_one = t_prep + sum(k_costs) + k_write
    p("\n## The model at 8, 64 and 512 ranks\n")
    p("T(N) = start-up %.2f s + parse/prepare %.3f s + max(makespan(tiles, N), bytes / B) + rank 0's write; "
      "4K frame: %d tiles, %.0f s of one-core tracing (the measured cost per pixel, tile by tile), write %.2f s "
      "(scaled from the measured one); B = %.0f Gbit/s into rank 0; one thread a rank (with T threads a rank, "
      "a tile takes about 1/T as long). Speed-up against one process on one core.\n"
      % (c_tiny, t_prep, len(k_costs), sum(k_costs), k_write, a.bandwidth_gbit))
    p("| ranks | 4K frame s | speed-up | bound by | 1 000 frames, tiles shared per frame (povtrace) h | speed-up | frames spread over ranks (not implemented) h | speed-up |")
    p("|---|---|---|---|---|---|---|---|")
    for r in (1, 2, 8, 64, 512):
        ms = makespan(k_costs, r, per_tile)
        comm = k_bytes / bw
        frame = t_prep + max(ms, comm) + k_write
        bound = "tracing" if ms >= comm else "rank 0's network"
        if max(k_costs) + per_tile > 0.5 * ms:
            bound = "the largest tiles"
        anim = c_tiny + 1000 * frame
        spread = c_tiny + math.ceil(1000 / r) * k_one
        p("| %d | %.1f | %.1f | %s | %.2f | %.1f | %.2f | %.1f |"
          % (r, c_tiny + frame, k_one / (c_tiny + frame), bound, anim / 3600, 1000 * k_one / anim, spread / 3600,
             1000 * k_one / spread))
    p("\nWith 512 ranks a 4K frame has 4 tiles a rank: %.0f MB a frame must reach rank 0 (%.2f s at %.0f Gbit/s, "
      "overlapped with tracing) and rank 0 encodes and writes alone. For an animation, giving each rank whole "
      "frames would scale further (no per-frame barrier, every rank writes), but povtrace shares the tiles of "
      "one frame at a time.\n" % (k_bytes / 1e6, k_bytes / bw, a.bandwidth_gbit))
    text = "\n".join(out) + "\n"
    open(os.path.join(a.dir, "README.md"), "w").write(text)
    print(text)


if __name__ == "__main__":
    main()
