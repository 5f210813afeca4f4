#pragma once
#include <cstdint>

namespace pov::trace {

// Anti-aliasing methods, numbered as on the command line (+AM1, +AM2, +AM3).
enum class AaMethod : int {
    Grid = 1,         // +AM1: POV-Ray's non-recursive supersampling
    Recursive = 2,    // +AM2: POV-Ray's adaptive corner recursion
    ErrorDriven = 3,  // +AM3: povtrace's own error-driven Halton sampling (renderer.cpp)
};

// Options from the command line / INI that shape the render (not the output file).
struct RenderSettings {
    int width = 800;
    int height = 600;
    bool antialias = false;
    double aa_threshold = 0.3;
    AaMethod aa_method = AaMethod::Grid;
    int aa_depth = 3;       // +R
    bool jitter = true;     // +J / -J (only matters when antialiasing)
    double jitter_amount = 1.0;
    double aa_gamma = 2.5;
    int threads = 0;        // 0 = all cores
    int tile_size = 32;     // must not change the image
    bool progress = true;   // percentage of rows on stderr
    bool alpha = false;     // +UA: the background's filter/transmit show as alpha (POV-Ray Output_Alpha)
    // POV-Ray's render block size (+BS, default 32). +AM1 decides supersampling inside
    // such blocks exactly as POV-Ray does; it is fixed by this value, never by tile_size or
    // the thread count, so the image stays identical for any tiling.
    int aa_block_size = 32;
    // +Q / Quality: only its radiosity rule is implemented (radiosity needs quality >= 9).
    int quality = 9;
    // The part of the image traced (+SR +ER +SC +EC, --tile, MPI tiles; docs/animation.md):
    // half-open pixel bounds, x1/y1 < 0 meaning the image's edge. Pixels inside are exactly
    // those of a full render; those outside are left unwritten (the caller blacks them out).
    int region_x0 = 0, region_y0 = 0, region_x1 = -1, region_y1 = -1;
    // --radiosity-reference=N: radiosity without the cache, N rays per shading point at the
    // first bounce and one-ray paths below it (docs/radiosity.md, "Reference mode"); 0: off.
    int radiosity_reference = 0;
};

}  // namespace pov::trace
