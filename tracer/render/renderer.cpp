// The image loop: tiles traced in parallel with oneTBB, then POV-Ray's anti-aliasing
// (docs/povray-3.7.md §5). Every sample is a pure function of its image position, and the AA
// decisions are taken on fixed POV-Ray render blocks (RenderSettings::aa_block_size) from
// a first pass over all pixel centres, so neither the thread count nor the tile size can
// change the image.
#include "tracer/render/renderer.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include <unistd.h>

#include "tracer/render/aa_metric.hpp"
#include "tracer/render/constants.hpp"
#include "tracer/render/integrator.hpp"
#include "tracer/render/photons.hpp"
#include "tracer/render/pov_random.hpp"

namespace pov::trace {

namespace {

// Prints "Rendering: NN%" on stderr as the finished share of the image grows: every 1% on a
// terminal (rewriting one line), every 10% on its own line otherwise (logs stay short).
// Printing happens under a mutex so the percentages never appear out of order.
class Progress {
public:
    Progress(bool on, uint64_t total)
        : on_(on), total_(std::max<uint64_t>(total, 1)), tty_(::isatty(2) != 0), step_(tty_ ? 1 : 10) {}
    void add(uint64_t units) {
        if (!on_) return;
        const uint64_t done = done_.fetch_add(units) + units;
        const int pct = int(std::min<uint64_t>(done * 100 / total_, 100)) / step_ * step_;
        if (pct <= shown_.load(std::memory_order_relaxed)) return;
        std::lock_guard<std::mutex> lock(print_);
        if (pct <= shown_.load(std::memory_order_relaxed)) return;
        shown_.store(pct, std::memory_order_relaxed);
        if (tty_) std::fprintf(stderr, "\rRendering: %3d%%%s", pct, pct >= 100 ? "\n" : "");
        else std::fprintf(stderr, "Rendering: %3d%%\n", pct);
        std::fflush(stderr);
    }

private:
    bool on_;
    uint64_t total_;
    bool tty_;
    int step_;
    std::atomic<uint64_t> done_{0};
    std::atomic<int> shown_{-1};
    std::mutex print_;
};

struct Tile {
    int x0, y0, x1, y1;  // half-open
};

std::vector<Tile> make_tiles(int x0, int y0, int x1, int y1, int size) {
    size = std::max(1, size);
    std::vector<Tile> tiles;
    for (int y = y0; y < y1; y += size)
        for (int x = x0; x < x1; x += size)
            tiles.push_back({x, y, std::min(x + size, x1), std::min(y + size, y1)});
    return tiles;
}

// A (w+1) x (h+1) grid of colours addressed from (-1, -1): POV-Ray's pixel block with its
// frame (the row above and the column left of it).
template <class T>
class FramedGrid {
public:
    FramedGrid(int w, int h) : w_(w), h_(h), c_(size_t(w + 1) * (h + 1)) {}
    T& at(int x, int y) { return c_[size_t(y + 1) * (w_ + 1) + (x + 1)]; }

private:
    int w_, h_;
    std::vector<T, HugePageAllocator<T>> c_;
};

TraceColour operator+(const TraceColour& a, const TraceColour& b) {
    return {a.rgb + b.rgb, a.transmit + b.transmit};
}
TraceColour scaled(const TraceColour& a, double s) { return {a.rgb * s, a.transmit * s}; }

class ImageRenderer {
public:
    ImageRenderer(const Integrator& integ, const RenderSettings& s, const AaMetric& metric)
        : integ_(integ), s_(s), metric_(metric), win_(window(s)), progress_(s.progress, work_units(s)) {}

    // The traced part of the image (RenderSettings::region_*), clamped to the image.
    static Tile window(const RenderSettings& s) {
        auto edge = [](int v, int size) { return v < 0 ? size : std::min(v, size); };
        const int x0 = std::clamp(s.region_x0, 0, s.width), y0 = std::clamp(s.region_y0, 0, s.height);
        return {x0, y0, std::max(x0, edge(s.region_x1, s.width)), std::max(y0, edge(s.region_y1, s.height))};
    }

    void run(Image& img) {
        if (win_.x0 >= win_.x1 || win_.y0 >= win_.y1) return;  // an empty region: nothing traced
        if (!s_.antialias) plain(img);
        else if (s_.aa_method == AaMethod::Recursive) adaptive_m2(img);
        else if (s_.aa_method == AaMethod::ErrorDriven) adaptive_m3(img);
        else grid_m1(img);
    }

    RayCounts counts() {
        RayCounts total;
        for (const RayCounts& c : counts_) {
            total.camera += c.camera;
            total.reflected += c.reflected;
            total.refracted += c.refracted;
            total.shadow += c.shadow;
        }
        return total;
    }

private:
    static uint64_t work_units(const RenderSettings& s) {
        const Tile w = window(s);
        const uint64_t px = uint64_t(w.x1 - w.x0) * uint64_t(w.y1 - w.y0);
        return s.antialias ? 2 * px : px;
    }

    // Every sample is made finite before it is stored or averaged: NaN becomes 0 and a colour
    // beyond +-1e30 is held there (a pigment of rgb 1e125 overflows to inf in the lighting, and
    // inf - inf is NaN; 1e30 also stays finite in a float EXR). Found by the render fuzzer.
    static double finite_channel(double v) { return v != v ? 0.0 : std::clamp(v, -1e30, 1e30); }
    TraceColour trace(double x, double y) {
        TraceColour c = integ_.sample(x, y, counts_.local());
        for (int k = 0; k < 3; ++k) c.rgb[k] = finite_channel(c.rgb[k]);
        c.transmit = finite_channel(c.transmit);
        return c;
    }

    // Traces every position of [x0,x1) x [y0,y1) into `out(x, y)` in parallel tiles.
    template <class Out>
    void trace_region(int x0, int y0, int x1, int y1, double dx, double dy, Out&& out) {
        const std::vector<Tile> tiles = make_tiles(x0, y0, x1, y1, s_.tile_size);
        tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
            const Tile& t = tiles[i];
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) out(x, y, trace(x + dx, y + dy));
            progress_.add(uint64_t(t.x1 - t.x0) * uint64_t(t.y1 - t.y0));
        });
    }

    void store(Image& img, int x, int y, const TraceColour& c) {
        const size_t i = size_t(y) * img.width + x;
        img.color[i] = c.rgb;
        img.alpha[i] = 1.0 - c.transmit;
    }

    void plain(Image& img) {
        trace_region(win_.x0, win_.y0, win_.x1, win_.y1, 0.0, 0.0,
                     [&](int x, int y, const TraceColour& c) { store(img, x, y, c); });
    }

    double jitter_scale(double divisor) const {
        if (!s_.jitter) return 0.0;
        return std::clamp(s_.jitter_amount, 0.0, 1.0) / divisor;
    }

    // +AM1: POV-Ray's NonAdaptiveSupersamplingM1, block by block.
    // Pass 1 traces every centre, plus the row above and the column left of the image, straight
    // into the image (transmit in the alpha slot until the block is done): no second whole-
    // image buffer, whose first touch (page zeroing) cost more than tracing a simple scene.
    // A block's frame (the row above it and the column left of it) must be the neighbours'
    // pass-1 centres, but the neighbour may already have overwritten them with its result, so
    // pass 1 also keeps a copy of every row and column that frames a block.
    void grid_m1(Image& img) {
        const int w = s_.width, h = s_.height, n = std::clamp(s_.aa_depth, 1, 9);
        const double js = jitter_scale(n);
        const int bs = std::max(1, s_.aa_block_size);
        const int block_rows = (h + bs - 1) / bs, block_cols = (w + bs - 1) / bs;
        // row_at(r, x): image row r*bs - 1 at x = -1 .. w-1; col_at(c, y): column c*bs - 1 at
        // y = -1 .. h-1. One buffer, so that it gets 2 MiB pages at 1280x960.
        const size_t rows_size = size_t(block_rows) * size_t(w + 1);
        std::vector<TraceColour, HugePageAllocator<TraceColour>> frames(rows_size + size_t(block_cols) * size_t(h + 1));
        auto row_at = [&](int r, int x) -> TraceColour& { return frames[size_t(r) * size_t(w + 1) + size_t(x + 1)]; };
        auto col_at = [&](int c, int y) -> TraceColour& {
            return frames[rows_size + size_t(c) * size_t(h + 1) + size_t(y + 1)];
        };
        // The blocks the window touches, whole, with their frames: a block's result depends only
        // on its own and its frame's centres, so the window's pixels are those of a full render.
        const int bx0 = win_.x0 / bs * bs, by0 = win_.y0 / bs * bs;
        const int bx1 = std::min(w, (win_.x1 + bs - 1) / bs * bs), by1 = std::min(h, (win_.y1 + bs - 1) / bs * bs);
        trace_region(bx0 - 1, by0 - 1, bx1, by1, 0.0, 0.0, [&](int x, int y, const TraceColour& c) {
            if (x < 0 && y < 0) return;
            if ((y + 1) % bs == 0 && y + 1 < h) row_at((y + 1) / bs, x) = c;
            if ((x + 1) % bs == 0 && x + 1 < w) col_at((x + 1) / bs, y) = c;
            if (x >= 0 && y >= 0) {
                const size_t i = size_t(y) * size_t(w) + size_t(x);
                img.color[i] = c.rgb;
                img.alpha[i] = c.transmit;
            }
        });
        const std::vector<Tile> blocks = make_tiles(bx0, by0, bx1, by1, bs);
        tbb::parallel_for(size_t(0), blocks.size(), [&](size_t bi) {
            const Tile& b = blocks[bi];
            const int bw = b.x1 - b.x0, bh = b.y1 - b.y0;
            const int br = b.y0 / bs, bc = b.x0 / bs;
            FramedGrid<TraceColour> px(bw, bh);
            // Each colour in the metric's space, encoded once and again after supersampling.
            FramedGrid<AaMetric::Encoded> enc(bw, bh);
            FramedGrid<char> flag(bw, bh);
            for (int y = -1; y < bh; ++y)
                for (int x = -1; x < bw; ++x) {
                    if (x < 0 && y < 0) continue;
                    TraceColour& c = px.at(x, y);
                    if (y < 0) c = row_at(br, b.x0 + x);
                    else if (x < 0) c = col_at(bc, b.y0 + y);
                    else {
                        const size_t i = size_t(b.y0 + y) * size_t(w) + size_t(b.x0 + x);
                        c = TraceColour{img.color[i], img.alpha[i]};
                    }
                    enc.at(x, y) = metric_.encode(c);
                    // The frame cannot be supersampled from this block: claim it was.
                    flag.at(x, y) = (x < 0 || y < 0) ? 1 : 0;
                }
            auto resample = [&](int x, int y) {
                supersample_m1(b.x0 + x, b.y0 + y, n, js, px.at(x, y));
                enc.at(x, y) = metric_.encode(px.at(x, y));
                flag.at(x, y) = 1;
            };
            for (int y = 0; y < bh; ++y)
                for (int x = 0; x < bw; ++x) {
                    const bool leftdiff = metric_.differs(enc.at(x - 1, y), enc.at(x, y));
                    const bool topdiff = metric_.differs(enc.at(x, y - 1), enc.at(x, y));
                    if (!flag.at(x - 1, y) && leftdiff) resample(x - 1, y);
                    if (!flag.at(x, y - 1) && topdiff) resample(x, y - 1);
                    if (leftdiff || topdiff) resample(x, y);
                }
            for (int y = 0; y < bh; ++y)
                for (int x = 0; x < bw; ++x) store(img, b.x0 + x, b.y0 + y, px.at(x, y));
            progress_.add(uint64_t(bw) * uint64_t(bh));
        });
    }

    // n x n cell centres (jittered), averaged with the centre sample already in `col`.
    void supersample_m1(double x, double y, int n, double js, TraceColour& col) {
        const double step = 1.0 / n;
        const double range = 0.5 - step * 0.5;
        for (double yy = -range; yy <= range + kEpsilon; yy += step)
            for (double xx = -range; xx <= range + kEpsilon; xx += step) {
                double sx = x + xx, sy = y + yy;
                if (js > 0.0) {
                    double rx, ry;
                    povrand::jitter2d(sx, sy, rx, ry);
                    sx += rx * js;
                    sy += ry * js;
                }
                col = col + trace(sx, sy);
            }
        col = scaled(col, 1.0 / (n * n + 1));
    }

    // +AM3: povtrace's own error-driven supersampling (not in POV-Ray; +R gives the budget).
    // Pass 1 traces every pixel centre. A pixel whose centre differs from one of its eight
    // neighbours' by at least threshold / 2 (AA metric) is refined: samples from a
    // low-discrepancy set over the pixel (Halton bases 2 and 3: every prefix is stratified)
    // in doubling batches 4, 8, 16, ... up to 4^R (R <= 5). After each batch the error of the
    // pixel's mean is estimated from the samples' spread in the metric's space (summed over
    // channels), shrunk towards a prior spread of half the neighbour contrast (4 pseudo-
    // samples: a few samples that all miss an edge do not stop it), and taken to fall as
    // n^-3/4 (stratified sampling of an edge; plain random samples would give n^-1/2).
    // Refinement stops when that estimate is below threshold / 4. Pixels are refined from
    // pass-1 values only, so the image does not depend on threads or tiles; +J rotates the
    // point set by a per-pixel amount (hash of the pixel).
    static constexpr double kM3CandidateDivisor = 2.0;
    static constexpr double kM3ErrorDivisor = 4.0;
    static constexpr double kM3PriorSamples = 4.0;
    static constexpr double kM3ErrorExponent = 0.75;

    void adaptive_m3(Image& img) {
        const int w = s_.width, h = s_.height;
        const int max_samples = 1 << (2 * std::clamp(s_.aa_depth, 1, 5));
        const double tol = s_.aa_threshold / kM3ErrorDivisor;
        const double jit = s_.jitter ? std::clamp(s_.jitter_amount, 0.0, 1.0) : 0.0;
        std::vector<TraceColour, HugePageAllocator<TraceColour>> centre(size_t(w) * h);
        std::vector<AaMetric::Encoded, HugePageAllocator<AaMetric::Encoded>> enc(centre.size());
        // The window's centres and their neighbours', which decide which pixels are refined.
        trace_region(std::max(0, win_.x0 - 1), std::max(0, win_.y0 - 1), std::min(w, win_.x1 + 1),
                     std::min(h, win_.y1 + 1), 0.0, 0.0, [&](int x, int y, const TraceColour& c) {
            centre[size_t(y) * w + x] = c;
            enc[size_t(y) * w + x] = metric_.encode(c);
        });
        // The largest metric distance from the pixel's centre to its eight neighbours' (the
        // diagonals catch edges that cut a pixel corner: measured on the bench scenes, 6-11%
        // more rays for 10-20% less error than with four).
        auto contrast = [&](int x, int y) {
            const AaMetric::Encoded& e = enc[size_t(y) * w + x];
            double d = 0.0;
            for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
                for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx)
                    d = std::max(d, metric_.distance(e, enc[size_t(yy) * w + xx]));
            return d;
        };
        const std::vector<Tile> tiles = make_tiles(win_.x0, win_.y0, win_.x1, win_.y1, s_.tile_size);
        tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
            const Tile& t = tiles[i];
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) {
                    const TraceColour& c = centre[size_t(y) * w + x];
                    const double d = contrast(x, y);
                    const bool refine = d >= s_.aa_threshold / kM3CandidateDivisor;
                    store(img, x, y, refine ? refine_m3(x, y, c, d, max_samples, tol, jit) : c);
                }
            progress_.add(uint64_t(t.x1 - t.x0) * uint64_t(t.y1 - t.y0));
        });
    }

    static double radical_inverse(unsigned i, unsigned base) {
        double f = 1.0, r = 0.0;
        for (; i > 0; i /= base) {
            f /= base;
            r += f * double(i % base);
        }
        return r;
    }

    // Pixel (x, y) from its centre sample plus Halton points 1, 2, ... shifted by 1/2 (so that
    // point 0 is the centre) and, with jitter, by a per-pixel rotation.
    TraceColour refine_m3(int x, int y, const TraceColour& centre, double contrast,
                          int max_samples, double tol, double jit) {
        double sx = 0.5, sy = 0.5;  // Halton point 0 lands on the pixel centre
        if (jit > 0.0) {
            Rng r(hash_position(x, y, 0x616d33ull));  // "am3"
            sx += jit * r.next();
            sy += jit * r.next();
        }
        // Sums of the samples in the metric's space, for their spread.
        AaMetric::Encoded s1, s2;
        auto add = [&](const TraceColour& c) {
            const AaMetric::Encoded e = metric_.encode(c);
            s1.r += e.r; s1.g += e.g; s1.b += e.b; s1.t += e.t;
            s2.r += e.r * e.r; s2.g += e.g * e.g; s2.b += e.b * e.b; s2.t += e.t * e.t;
        };
        TraceColour sum = centre;
        add(centre);
        int n = 1;
        const double prior = 0.5 * contrast;
        for (int target = 4; n < max_samples; target = std::min(2 * target, max_samples)) {
            for (; n < target; ++n) {
                double u = radical_inverse(unsigned(n), 2) + sx;
                double v = radical_inverse(unsigned(n), 3) + sy;
                u -= std::floor(u);
                v -= std::floor(v);
                const TraceColour c = trace(x + u - 0.5, y + v - 0.5);
                sum = sum + c;
                add(c);
            }
            auto spread = [n](double a, double q) {
                return std::sqrt(std::max(0.0, (q - a * a / n) / (n - 1)));
            };
            const double sd = spread(s1.r, s2.r) + spread(s1.g, s2.g) + spread(s1.b, s2.b) +
                              spread(s1.t, s2.t);
            const double shrunk = std::sqrt((sd * sd * (n - 1) + prior * prior * kM3PriorSamples) /
                                            (n - 1 + kM3PriorSamples));
            if (shrunk * std::pow(double(n), -kM3ErrorExponent) < tol) break;
        }
        return scaled(sum, 1.0 / n);
    }

    // +AM2: POV-Ray's AdaptiveSupersamplingM2: shared pixel corners, recursive
    // subdivision of each pixel independently.
    void adaptive_m2(Image& img) {
        const int w = s_.width, h = s_.height, depth = std::clamp(s_.aa_depth, 1, 9);
        const int sub = 1 << depth;
        const double js = jitter_scale(double(sub + 1));
        FramedGrid<TraceColour> corners(w, h);  // corner (x, y) stored at (x - 1, y - 1)
        FramedGrid<AaMetric::Encoded> encoded(w, h);
        trace_region(win_.x0, win_.y0, win_.x1 + 1, win_.y1 + 1, -0.5, -0.5, [&](int x, int y, const TraceColour& c) {
            corners.at(x - 1, y - 1) = c;
            encoded.at(x - 1, y - 1) = metric_.encode(c);
        });
        tbb::enumerable_thread_specific<SubdivisionBuffer> buffers(
            [sub] { return SubdivisionBuffer(sub + 1); });
        const std::vector<Tile> tiles = make_tiles(win_.x0, win_.y0, win_.x1, win_.y1, s_.tile_size);
        tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
            const Tile& t = tiles[i];
            SubdivisionBuffer& buf = buffers.local();
            for (int y = t.y0; y < t.y1; ++y)
                for (int x = t.x0; x < t.x1; ++x) {
                    buf.clear();
                    buf.set(0, 0, corners.at(x - 1, y - 1), encoded.at(x - 1, y - 1));
                    buf.set(0, sub, corners.at(x - 1, y), encoded.at(x - 1, y));
                    buf.set(sub, 0, corners.at(x, y - 1), encoded.at(x, y - 1));
                    buf.set(sub, sub, corners.at(x, y), encoded.at(x, y));
                    TraceColour result;
                    subdivide(x, y, 0.5, 0, 0, sub, buf, result, depth - 1, js);
                    store(img, x, y, result);
                }
            progress_.add(uint64_t(t.x1 - t.x0) * uint64_t(t.y1 - t.y0));
        });
    }

    class SubdivisionBuffer {
    public:
        explicit SubdivisionBuffer(int size)
            : size_(size), c_(size_t(size) * size), e_(c_.size()), stamp_(c_.size(), 0) {}
        void clear() { ++gen_; }
        bool sampled(int x, int y) const { return stamp_[idx(x, y)] == gen_; }
        void set(int x, int y, const TraceColour& c, const AaMetric::Encoded& e) {
            c_[idx(x, y)] = c;
            e_[idx(x, y)] = e;
            stamp_[idx(x, y)] = gen_;
        }
        const TraceColour& at(int x, int y) const { return c_[idx(x, y)]; }
        const AaMetric::Encoded& encoded(int x, int y) const { return e_[idx(x, y)]; }

    private:
        size_t idx(int x, int y) const { return size_t(x) + size_t(y) * size_; }
        int size_;
        std::vector<TraceColour> c_;
        std::vector<AaMetric::Encoded> e_;
        std::vector<uint32_t> stamp_;
        uint32_t gen_ = 1;
    };

    void sample_into(SubdivisionBuffer& buf, int bx, int by, double x, double y, double js) {
        if (buf.sampled(bx, by)) return;
        if (js > 0.0) {
            double rx, ry;
            povrand::jitter2d(x, y, rx, ry);
            x += rx * js;
            y += ry * js;
        }
        const TraceColour c = trace(x, y);
        buf.set(bx, by, c, metric_.encode(c));
    }

    void subdivide(double x, double y, double d, int bx, int by, int bstep,
                   SubdivisionBuffer& buf, TraceColour& result, int level, double js) {
        const TraceColour c00 = buf.at(bx, by), c02 = buf.at(bx, by + bstep);
        const TraceColour c20 = buf.at(bx + bstep, by), c22 = buf.at(bx + bstep, by + bstep);
        const int half = bstep / 2;
        const AaMetric::Encoded &e00 = buf.encoded(bx, by), &e02 = buf.encoded(bx, by + bstep);
        const AaMetric::Encoded &e20 = buf.encoded(bx + bstep, by),
                                &e22 = buf.encoded(bx + bstep, by + bstep);
        if (level > 0 && (metric_.differs(e00, e02) || metric_.differs(e00, e20) ||
                          metric_.differs(e00, e22) || metric_.differs(e02, e20) ||
                          metric_.differs(e02, e22) || metric_.differs(e20, e22))) {
            sample_into(buf, bx, by + half, x - d, y, js);
            sample_into(buf, bx + half, by, x, y - d, js);
            sample_into(buf, bx + bstep, by + half, x + d, y, js);
            sample_into(buf, bx + half, by + bstep, x, y + d, js);
            sample_into(buf, bx + half, by + half, x, y, js);
            const double d2 = d * 0.5;
            TraceColour r00, r01, r10, r11;
            subdivide(x - d2, y - d2, d2, bx, by, half, buf, r00, level - 1, js);
            subdivide(x - d2, y + d2, d2, bx, by + half, half, buf, r01, level - 1, js);
            subdivide(x + d2, y - d2, d2, bx + half, by, half, buf, r10, level - 1, js);
            subdivide(x + d2, y + d2, d2, bx + half, by + half, half, buf, r11, level - 1, js);
            result = scaled(r00 + r01 + r10 + r11, 0.25);
        } else {
            result = scaled(c00 + c02 + c20 + c22, 0.25);
        }
    }

    const Integrator& integ_;
    const RenderSettings& s_;
    const AaMetric& metric_;
    Tile win_;
    Progress progress_;
    tbb::enumerable_thread_specific<RayCounts> counts_;
};

}  // namespace

RenderResult render(const RenderScene& scene, const RenderSettings& settings) {
    if (settings.width <= 0 || settings.height <= 0)
        throw std::invalid_argument("render: image size must be positive");
    const auto start = std::chrono::steady_clock::now();
    const Integrator integ(scene, settings);
    const AaMetric metric(settings, scene.scene().working_gamma());

    RenderResult result;
    result.threads = settings.threads > 0 ? settings.threads : tbb::info::default_concurrency();
    Image& img = result.image;
    img.width = settings.width;
    img.height = settings.height;
    // Not zero-filled: every mode writes every pixel, and the pages come zeroed from the kernel.
    img.color.resize(size_t(img.width) * img.height);
    img.alpha.resize(img.color.size());

    ImageRenderer r(integ, settings, metric);
    tbb::task_arena arena(result.threads);
    RayCounts pretrace_rays;  // radiosity's pretrace passes fill its cache first (radiosity.cpp)
    if (Radiosity* rad = integ.radiosity()) arena.execute([&] { rad->pretrace(integ, settings, pretrace_rays); });
    arena.execute([&] { r.run(img); });
    result.rays = r.counts();
    result.rays.camera += pretrace_rays.camera;
    result.rays.reflected += pretrace_rays.reflected;
    result.rays.refracted += pretrace_rays.refracted;
    result.rays.shadow += pretrace_rays.shadow;
    if (const ScenePhotons* p = integ.photons()) {
        result.photons_shot = p->shot();
        result.photons_stored = p->map().size();
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace pov::trace
