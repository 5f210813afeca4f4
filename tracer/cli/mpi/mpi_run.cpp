#include "tracer/cli/mpi/mpi_run.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <exception>
#include <iostream>
#include <vector>

#include "scene/diagnostic.hpp"
#include "scene/memory_budget.hpp"
#include "tracer/cli/app.hpp"
#include "tracer/cli/image_output.hpp"
#include "tracer/cli/part_file.hpp"
#include "tracer/cli/render_job.hpp"

namespace pov::cli {

namespace {

constexpr int kTagTile = 1;

// The image tiles of one frame: squares of `size` pixels over the render area, row by row.
std::vector<PixelRect> area_tiles(const PixelRect& area, int size) {
    std::vector<PixelRect> tiles;
    for (int y = area.y0; y < area.y1; y += size)
        for (int x = area.x0; x < area.x1; x += size)
            tiles.push_back({x, y, std::min(x + size, area.x1), std::min(y + size, area.y1)});
    return tiles;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

[[noreturn]] void fail(int rank, const std::string& message) {
    std::cerr << "povtrace: error (MPI rank " << rank << "): " << message << "\n";
    std::cerr.flush();
    MPI_Abort(MPI_COMM_WORLD, 1);  // every rank stops: never a partial image
    std::_Exit(1);
}

// POVTRACE_MPI_TEST_EXIT_RANK=r: rank r leaves without a word after its first tile (the test of
// a rank that dies).
bool test_exit_here(int rank) {
    const char* v = std::getenv("POVTRACE_MPI_TEST_EXIT_RANK");
    return v != nullptr && std::atoi(v) == rank;
}

}  // namespace

int run_mpi(int& argc, char**& argv, const std::vector<std::string>& args) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    if (ranks == 1) {
        const int rc = run(args);
        MPI_Finalize();
        return rc;
    }

    Options options;
    try {
        options = parse_command_line(args);
    } catch (const std::exception& e) {
        if (rank == 0) std::cerr << "povtrace: error: " << e.what() << "\n";
        MPI_Finalize();
        return 1;
    }
    if (options.show_help || options.show_version || options.check || options.merge_requested || options.tile ||
        options.input.empty()) {
        // nothing to share: rank 0 alone does it
        const int rc = rank == 0 ? run(args) : 0;
        MPI_Finalize();
        return rc;
    }
    memory::set_limit(options.memory_limit ? *options.memory_limit : memory::default_limit());

    AnimationPlan plan;
    PixelRect area;
    try {
        plan = plan_animation(options.animation);
        area = render_region(options.region, options.render.width, options.render.height);
    } catch (const std::exception& e) {
        if (rank == 0) std::cerr << "povtrace: error: " << e.what() << "\n";
        MPI_Finalize();
        return 1;
    }
    const std::vector<FrameJob> jobs = frame_jobs(options, plan);
    if (rank == 0 && options.output_to_file) {
        try {
            for (const FrameJob& job : jobs) check_output_writable(job.target);
        } catch (const std::exception& e) {
            fail(0, e.what());
        }
    }

    // One shared counter per frame on rank 0: MPI_Fetch_and_op hands out the next tile.
    // (MPI_Win_allocate: on one node Open MPI can serve it from shared memory, without rank 0's help.)
    long long* counters = nullptr;
    MPI_Win win;
    MPI_Win_allocate(MPI_Aint(rank == 0 ? jobs.size() * sizeof(long long) : 0), sizeof(long long), MPI_INFO_NULL,
                     MPI_COMM_WORLD, &counters, &win);
    if (rank == 0)
        for (size_t j = 0; j < jobs.size(); ++j) counters[j] = 0;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Win_lock_all(0, win);

    const int tile_size = 64;
    const std::vector<PixelRect> tiles = area_tiles(area, tile_size);
    const auto start = std::chrono::steady_clock::now();
    unsigned long long bytes_sent = 0, tiles_rendered = 0;
    double prepare_seconds = 0.0, write_seconds = 0.0;
    std::vector<double> tile_log;  // frame, tile, rank, seconds per tile this rank rendered
    for (size_t j = 0; j < jobs.size(); ++j) {
        const FrameJob& job = jobs[j];
        if (rank == 0 && plan.animated)
            std::fprintf(stderr, "povtrace: rendering frame %d of %d (frame_number %d, clock %g) on %d ranks -> %s\n",
                         job.frame - plan.subset_start + 1, plan.total_frames(), job.frame, job.values.clock, ranks,
                         job.target.c_str());
        PreparedFrame frame;
        try {
            frame = prepare_frame(options, job);
        } catch (const SceneError& e) {
            if (rank == 0) std::cerr << e.format() << "\n";
            MPI_Abort(MPI_COMM_WORLD, 1);
        } catch (const std::exception& e) {
            fail(rank, e.what());
        }
        prepare_seconds += frame.parse_seconds + frame.prepare_seconds;
        trace::Image image;  // rank 0: the frame being assembled
        if (rank == 0) {
            image.width = options.render.width;
            image.height = options.render.height;
            image.color.assign(size_t(image.width) * size_t(image.height), RGB(0.0));
            image.alpha.assign(image.color.size(), 1.0);
        }
        std::vector<char> have(rank == 0 ? tiles.size() : 0, 0);
        size_t received = 0;
        std::vector<std::vector<unsigned char>> outbox;
        std::vector<MPI_Request> requests;
        // rank 0 files what arrived between its own tiles
        auto drain = [&](bool wait) {
            while (received < tiles.size()) {
                int flag = 0;
                MPI_Status st;
                if (wait) {
                    MPI_Probe(MPI_ANY_SOURCE, kTagTile, MPI_COMM_WORLD, &st);
                    flag = 1;
                } else {
                    MPI_Iprobe(MPI_ANY_SOURCE, kTagTile, MPI_COMM_WORLD, &flag, &st);
                }
                if (!flag) return;
                int n = 0;
                MPI_Get_count(&st, MPI_BYTE, &n);
                std::vector<unsigned char> msg(static_cast<size_t>(n));
                MPI_Recv(msg.data(), n, MPI_BYTE, st.MPI_SOURCE, kTagTile, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                long long t = -1;
                if (n >= int(sizeof t)) std::memcpy(&t, msg.data(), sizeof t);
                if (t < 0 || size_t(t) >= tiles.size() || have[size_t(t)])
                    fail(0, "a tile arrived twice or out of range from rank " + std::to_string(st.MPI_SOURCE));
                unpack_pixels(image, tiles[size_t(t)], msg.data() + sizeof t, msg.size() - sizeof t);
                have[size_t(t)] = 1;
                ++received;
            }
        };
        bool first = true;
        int shown = -1;  // rank 0's progress, in steps of 10% of the frame's tiles
        while (true) {
            const long long one = 1;
            long long t = 0;
            MPI_Fetch_and_op(&one, &t, MPI_LONG_LONG, 0, MPI_Aint(j), MPI_SUM, win);
            MPI_Win_flush(0, win);
            if (t >= (long long)tiles.size()) break;
            const PixelRect& rect = tiles[size_t(t)];
            trace::RenderSettings rs = settings_for(options, rect);
            rs.progress = false;
            trace::RenderResult result;
            const auto tile_start = std::chrono::steady_clock::now();
            try {
                result = trace::render(*frame.render_scene, rs);
            } catch (const std::exception& e) {
                fail(rank, e.what());
            }
            ++tiles_rendered;
            tile_log.insert(tile_log.end(), {double(j), double(t), double(rank), seconds_since(tile_start)});
            if (rank == 0) {
                const std::vector<unsigned char> px = pack_pixels(result.image, rect);
                unpack_pixels(image, rect, px.data(), px.size());
                have[size_t(t)] = 1;
                ++received;
                drain(false);
                const int pct = int(100 * received / tiles.size()) / 10 * 10;
                if (pct > shown && pct < 100) std::fprintf(stderr, "Rendering: %3d%% (%d ranks)\n", shown = pct, ranks);
            } else {
                std::vector<unsigned char> msg(sizeof t);
                std::memcpy(msg.data(), &t, sizeof t);
                const std::vector<unsigned char> px = pack_pixels(result.image, rect);
                msg.insert(msg.end(), px.begin(), px.end());
                bytes_sent += msg.size();
                outbox.push_back(std::move(msg));
                requests.emplace_back();
                MPI_Isend(outbox.back().data(), int(outbox.back().size()), MPI_BYTE, 0, kTagTile, MPI_COMM_WORLD,
                          &requests.back());
                if (first && test_exit_here(rank)) std::_Exit(3);
            }
            first = false;
        }
        if (rank == 0) {
            drain(true);
            std::fprintf(stderr, "Rendering: 100%% (%d ranks)\n", ranks);
            for (char h : have)
                if (!h) fail(0, "a tile is missing");
            if (options.output_to_file) {
                try {
                    const auto write_start = std::chrono::steady_clock::now();
                    black_outside(image, area);
                    const OutputSpec spec{job.target, resolved_file_type(options), options.bits_per_color,
                                          options.output_alpha};
                    write_image(image, frame.scene->working_gamma(), spec);
                    write_seconds += seconds_since(write_start);
                } catch (const std::exception& e) {
                    fail(0, e.what());
                }
            }
        } else {
            MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
        }
        MPI_Barrier(MPI_COMM_WORLD);
    }
    const double seconds = seconds_since(start);
    // POVTRACE_MPI_TILE_LOG=file: rank 0 writes every tile's render time (frame, tile, rank,
    // seconds), for the load-balance model in bench/mpi.
    if (const char* log = std::getenv("POVTRACE_MPI_TILE_LOG")) {
        int mine_n = int(tile_log.size());
        std::vector<int> counts(static_cast<size_t>(ranks)), offsets(static_cast<size_t>(ranks));
        MPI_Gather(&mine_n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
        std::vector<double> all_log;
        if (rank == 0) {
            int total = 0;
            for (int r = 0; r < ranks; ++r) offsets[size_t(r)] = total, total += counts[size_t(r)];
            all_log.resize(size_t(total));
        }
        MPI_Gatherv(tile_log.data(), mine_n, MPI_DOUBLE, all_log.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                    MPI_COMM_WORLD);
        if (rank == 0) {
            if (FILE* f = std::fopen(log, "w")) {
                std::fprintf(f, "frame,tile,x0,y0,x1,y1,rank,seconds\n");
                for (size_t i = 0; i + 3 < all_log.size(); i += 4) {
                    const PixelRect& r = tiles[size_t(all_log[i + 1])];
                    std::fprintf(f, "%d,%d,%d,%d,%d,%d,%d,%.6f\n", int(all_log[i]), int(all_log[i + 1]), r.x0, r.y0, r.x1,
                                 r.y1, int(all_log[i + 2]), all_log[i + 3]);
                }
                std::fclose(f);
            }
        }
    }
    // per-rank statistics for the bench (docs/mpi.md)
    unsigned long long mine[2] = {tiles_rendered, bytes_sent}, all[2] = {0, 0};
    MPI_Reduce(mine, all, 2, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank == 0)
        std::fprintf(stderr,
                     "povtrace: %zu frame(s), %llu tiles of %d px on %d ranks (rank 0: %llu), %llu bytes sent, "
                     "%.3f s (rank 0: parse+prepare %.3f s, write %.3f s)\n",
                     jobs.size(), all[0], tile_size, ranks, tiles_rendered, all[1], seconds, prepare_seconds,
                     write_seconds);
    MPI_Win_unlock_all(win);
    MPI_Win_free(&win);
    MPI_Finalize();
    return 0;
}

}  // namespace pov::cli
