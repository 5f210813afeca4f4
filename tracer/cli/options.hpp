#pragma once
// POV-Ray's command line and INI options, as far as they shape a povtrace run.
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tracer/render/render_settings.hpp"

namespace pov::cli {

enum class FileType { PNG, EXR, TGA, PPM, HDR };

// POV-Ray 3.7's animation options, as given (unset: POV-Ray's defaults, see animation.hpp).
struct AnimationOptions {
    std::optional<int> initial_frame, final_frame;   // +KFI, +KFF
    std::optional<double> initial_clock, final_clock; // +KI, +KF
    bool cyclic = false;                              // +KC
    int frame_step = 1;                               // +STP / Frame_Step
    std::optional<double> subset_start, subset_end;   // +SF, +EF (frames, or fractions in (0,1))
};

// +SR +ER +SC +EC as given: a value in [0,1) (start) or [0,1] (end) is a fraction of the image,
// anything else a 1-based pixel row/column (POV-Ray 3.7).
struct RegionOptions {
    std::optional<double> start_row, end_row, start_column, end_column;
    bool any() const { return start_row || end_row || start_column || end_column; }
};

struct Options {
    std::string input;
    std::string output;               // empty: <input basename>.<ext> in the current folder
    std::optional<FileType> file_type; // +F; unset: from the output's extension, else PNG
    int bits_per_color = 8;           // +FN16 -> 16
    bool output_to_file = true;       // -F: render without writing
    bool output_alpha = false;        // +UA
    std::vector<std::string> library_paths;
    std::vector<std::string> allow_write;  // --allow-write=DIR: #fopen may also write there (and below)
    std::vector<std::pair<std::string, std::string>> declares;
    double clock = 0.0;
    bool clock_set = false;           // +K / Clock= given: clock_on is 1 in a still (POV-Ray)
    AnimationOptions animation;       // +KFI +KFF +KI +KF +KC +SF +EF +STP (docs/animation.md)
    RegionOptions region;             // +SR +ER +SC +EC (docs/animation.md)
    std::optional<std::pair<int, int>> tile;  // --tile K/N: band K of N, written as a part file
    bool merge_requested = false;             // --merge: later bare names are part files
    std::vector<std::string> merge_parts;     // the part files to assemble into +O
    bool continue_trace = false;      // +C: skip frames / parts whose complete output exists
    trace::RenderSettings render;
    bool show_help = false;
    bool show_version = false;
    bool check = false;               // --check: parse only, list every unsupported feature
    std::optional<std::size_t> memory_limit;  // --memory-limit=SIZE; unset: half the machine's memory
    std::vector<std::string> ignored;  // options accepted without effect (for --verbose reporting)
};

// A bad option: the message names it.
class OptionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Parses argv[1..]: +X/-X switches, Key=Value pairs (INI syntax on the command line, e.g.
// Declare=Name=Value), INI files (bare names ending in .ini, optionally file.ini[Section]) and a
// bare scene file name. Later settings override earlier ones, as in POV-Ray.
Options parse_command_line(const std::vector<std::string>& args);

// Applies one argument as parse_command_line does (switch, Key=Value, INI file or scene file).
void apply_argument(Options& options, const std::string& arg);

// Applies one INI-style `Key=Value` setting. `origin` names where it came from, for messages.
void apply_ini_setting(Options& options, const std::string& key, const std::string& value,
                       const std::string& origin);

// Reads an INI file (comments with ';', `[Section]` headers; without a section name only the
// part before the first section is read, as POV-Ray does).
void apply_ini_file(Options& options, const std::string& path, const std::string& section);

// The output file name POV-Ray would choose, and the type it implies.
std::string resolved_output_path(const Options& options);
std::string file_extension(FileType type);  // ".png", ".exr", ...
FileType resolved_file_type(const Options& options);

std::string help_text();

}  // namespace pov::cli
