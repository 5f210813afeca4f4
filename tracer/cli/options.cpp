#include "tracer/cli/options.hpp"

#include "scene/memory_budget.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>

namespace pov::cli {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string trim(const std::string& s) {
    size_t b = 0, e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
    return s.substr(b, e - b);
}

std::string unquote(const std::string& s) {
    if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
        return s.substr(1, s.size() - 2);
    return s;
}

double parse_number(const std::string& text, const std::string& what) {
    const std::string t = trim(text);
    double v = 0.0;
    const auto* first = t.data();
    const auto* last = t.data() + t.size();
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (t.empty() || ec != std::errc() || ptr != last)
        throw OptionError("invalid number '" + text + "' for " + what);
    return v;
}

int parse_int(const std::string& text, const std::string& what, int lo, int hi) {
    const double v = parse_number(text, what);
    if (v != static_cast<double>(static_cast<long long>(v)) || v < lo || v > hi)
        throw OptionError(what + " must be a whole number from " + std::to_string(lo) + " to " +
                          std::to_string(hi) + ", not '" + text + "'");
    return static_cast<int>(v);
}

bool parse_bool(const std::string& text, const std::string& what) {
    const std::string v = lower(trim(text));
    if (v == "on" || v == "true" || v == "yes" || v == "1" || v == "+") return true;
    if (v == "off" || v == "false" || v == "no" || v == "0" || v == "-") return false;
    throw OptionError("invalid boolean '" + text + "' for " + what);
}

constexpr int kMaxImageSide = 65536;

// +F<type>: N, N8, N16, E, T, C, P, H (POV-Ray's letters; C = compressed TGA).
void set_file_type(Options& o, const std::string& spec, const std::string& origin) {
    if (spec.empty()) return;  // `+F` alone: output on, default type
    const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(spec[0])));
    const std::string rest = spec.substr(1);
    switch (letter) {
        case 'N': o.file_type = FileType::PNG; break;
        case 'E': o.file_type = FileType::EXR; break;
        case 'T':
        case 'C': o.file_type = FileType::TGA; break;
        case 'P': o.file_type = FileType::PPM; break;
        case 'H': o.file_type = FileType::HDR; break;
        default: throw OptionError("unknown output file type '" + spec + "' in " + origin);
    }
    if (!rest.empty()) {
        const int bits = parse_int(rest, "bits per colour", 5, 16);
        if (o.file_type != FileType::PNG)
            throw OptionError("bits per colour apply to PNG output only ('" + spec + "')");
        o.bits_per_color = bits > 8 ? 16 : 8;
    }
}

// One +X / -X switch; `plus` is the sign. Returns false if the switch is unknown.
bool apply_switch(Options& o, bool plus, const std::string& body, const std::string& arg) {
    auto starts = [&](const char* prefix) {
        const size_t n = std::char_traits<char>::length(prefix);
        return body.size() >= n && lower(body.substr(0, n)) == prefix;
    };
    auto value_after = [&](size_t n) { return body.substr(n); };
    auto& r = o.render;

    // Longer prefixes first.
    if (starts("wt")) { r.threads = parse_int(value_after(2), arg, 1, 512); return true; }
    if (starts("am")) { r.aa_method = trace::AaMethod(parse_int(value_after(2), arg, 1, 3)); return true; }
    if (starts("ag")) { r.aa_gamma = parse_number(value_after(2), arg); return true; }
    if (starts("ua")) { o.output_alpha = o.render.alpha = plus; return true; }
    if (starts("bs") || starts("b")) return true;                       // render block size / buffer: no effect
    if (starts("ga") || starts("gd") || starts("gf") || starts("gr") || starts("gs") || starts("gw") ||
        starts("gp") || starts("g"))
        return true;                                                     // message streams
    if (starts("sp") || starts("ep")) return true;                       // mosaic preview
    if (starts("mv")) return true;                                       // language version default (scene #version wins)
    if (starts("hi") || starts("ht")) return true;                       // histogram
    if (starts("hr")) return true;   // high reproducibility: povtrace's radiosity always is (docs/radiosity.md)
    if (starts("rvp") || starts("rfi") || starts("rfo") || starts("rf")) {
        o.ignored.push_back(arg);    // radiosity vain pretrace, cache file: accepted without effect
        return true;
    }
    // Animation (docs/animation.md): +KFI +KFF +KI +KF +KC, +SF +EF, +STP; partial renders:
    // +SR +ER +SC +EC (the mosaic preview's +SP/+EP are taken above).
    auto& a = o.animation;
    if (starts("kfi")) { a.initial_frame = parse_int(value_after(3), arg, -1000000000, 1000000000); return true; }
    if (starts("kff")) { a.final_frame = parse_int(value_after(3), arg, -1000000000, 1000000000); return true; }
    if (starts("kla")) throw OptionError("clockless animation (" + arg + ") is not supported");
    if (starts("kc")) { a.cyclic = plus; return true; }
    if (starts("ki")) { a.initial_clock = parse_number(value_after(2), arg); return true; }
    if (starts("kf")) { a.final_clock = parse_number(value_after(2), arg); return true; }
    if (starts("stp")) { a.frame_step = parse_int(value_after(3), arg, 1, 1000000000); return true; }
    if (starts("sf")) { a.subset_start = parse_number(value_after(2), arg); return true; }
    if (starts("ef")) { a.subset_end = parse_number(value_after(2), arg); return true; }
    if (starts("sr")) { o.region.start_row = parse_number(value_after(2), arg); return true; }
    if (starts("er")) { o.region.end_row = parse_number(value_after(2), arg); return true; }
    if (starts("sc")) { o.region.start_column = parse_number(value_after(2), arg); return true; }
    if (starts("ec")) { o.region.end_column = parse_number(value_after(2), arg); return true; }
    switch (std::tolower(static_cast<unsigned char>(body[0]))) {
        case 'i':
            o.input = unquote(value_after(1));
            if (o.input.empty()) throw OptionError("+I needs a file name");
            return true;
        case 'o':
            o.output = unquote(value_after(1));
            return true;
        case 'w': r.width = parse_int(value_after(1), "image width (" + arg + ")", 1, kMaxImageSide); return true;
        case 'h':
            r.height = parse_int(value_after(1), "image height (" + arg + ")", 1, kMaxImageSide);
            return true;
        case 'a':
            r.antialias = plus;
            if (plus && body.size() > 1) r.aa_threshold = parse_number(value_after(1), arg);
            return true;
        case 'r': r.aa_depth = parse_int(value_after(1), arg, 1, 9); return true;
        case 'j':
            r.jitter = plus;
            if (plus && body.size() > 1) r.jitter_amount = parse_number(value_after(1), arg);
            return true;
        case 'l': {
            const std::string dir = unquote(value_after(1));
            if (dir.empty()) throw OptionError("+L needs a folder");
            o.library_paths.push_back(dir);
            return true;
        }
        case 'f':
            o.output_to_file = plus;
            if (plus) set_file_type(o, value_after(1), arg);
            return true;
        case 'k':
            if (body.size() > 1 && std::isalpha(static_cast<unsigned char>(body[1]))) return false;
            o.clock = parse_number(value_after(1), arg);
            o.clock_set = true;
            return true;
        case 'q':  // quality: radiosity needs 9 or more (the rest of +Q has no effect)
            if (plus && body.size() > 1 && std::isdigit(static_cast<unsigned char>(body[1])))
                r.quality = parse_int(value_after(1), arg, 0, 11);
            else
                o.ignored.push_back(arg);
            return true;
        case 'c':
            if (body.size() > 1) return false;
            o.continue_trace = plus;
            return true;
        case 'd': case 'p': case 'v': case 'x':
            // display, pause, verbose, abort-on-keypress: nothing to do here
            o.ignored.push_back(arg);
            return true;
        default: return false;
    }
}

// INI keys of POV-Ray 3.7 that choose where messages go or how the scene is bounded: they do
// not change the image (Blender's exporter writes All_File and Bounding_Method in every .ini).
bool no_effect_on_image(const std::string& key) {
    static const char* const keys[] = {
        "all_file", "debug_file", "fatal_file", "render_file", "statistic_file", "warning_file",
        "append_file", "warning_level", "bounding_method", "bsp_baseaccesscost",
        "bsp_childaccesscost", "bsp_isectcost", "bsp_maxdepth", "bsp_misschance",
        "high_reproducibility", "max_image_buffer_memory", "render_block_step",
        "histogram_name", "histogram_grid_size", "histogram_type"};
    return std::find(std::begin(keys), std::end(keys), key) != std::end(keys);
}

}  // namespace

void apply_ini_setting(Options& o, const std::string& raw_key, const std::string& raw_value,
                       const std::string& origin) {
    const std::string key = lower(trim(raw_key));
    const std::string value = unquote(trim(raw_value));
    auto& r = o.render;
    const std::string what = raw_key + " (" + origin + ")";
    if (key == "input_file_name") o.input = value;
    else if (key == "output_file_name") o.output = value;
    else if (key == "width") r.width = parse_int(value, "image width " + what, 1, kMaxImageSide);
    else if (key == "height") r.height = parse_int(value, "image height " + what, 1, kMaxImageSide);
    else if (key == "antialias") r.antialias = parse_bool(value, what);
    else if (key == "antialias_threshold") r.aa_threshold = parse_number(value, what);
    else if (key == "antialias_depth") r.aa_depth = parse_int(value, what, 1, 9);
    else if (key == "sampling_method") r.aa_method = trace::AaMethod(parse_int(value, what, 1, 3));
    else if (key == "antialias_gamma") r.aa_gamma = parse_number(value, what);
    else if (key == "jitter") r.jitter = parse_bool(value, what);
    else if (key == "jitter_amount") r.jitter_amount = parse_number(value, what);
    else if (key == "library_path") o.library_paths.push_back(value);
    else if (key == "output_file_type") set_file_type(o, value, what);
    else if (key == "bits_per_color") {
        const int bits = parse_int(value, what, 5, 16);
        o.bits_per_color = bits > 8 ? 16 : 8;
    } else if (key == "output_to_file") o.output_to_file = parse_bool(value, what);
    else if (key == "output_alpha") o.output_alpha = o.render.alpha = parse_bool(value, what);
    else if (key == "clock") {
        o.clock = parse_number(value, what);
        o.clock_set = true;
    } else if (key == "initial_frame") o.animation.initial_frame = parse_int(value, what, -1000000000, 1000000000);
    else if (key == "final_frame") o.animation.final_frame = parse_int(value, what, -1000000000, 1000000000);
    else if (key == "initial_clock") o.animation.initial_clock = parse_number(value, what);
    else if (key == "final_clock") o.animation.final_clock = parse_number(value, what);
    else if (key == "cyclic_animation") o.animation.cyclic = parse_bool(value, what);
    else if (key == "frame_step") o.animation.frame_step = parse_int(value, what, 1, 1000000000);
    else if (key == "subset_start_frame") o.animation.subset_start = parse_number(value, what);
    else if (key == "subset_end_frame") o.animation.subset_end = parse_number(value, what);
    else if (key == "start_row") o.region.start_row = parse_number(value, what);
    else if (key == "end_row") o.region.end_row = parse_number(value, what);
    else if (key == "start_column") o.region.start_column = parse_number(value, what);
    else if (key == "end_column") o.region.end_column = parse_number(value, what);
    else if (key == "continue_trace") o.continue_trace = parse_bool(value, what);
    else if (key == "work_threads") r.threads = parse_int(value, what, 1, 512);
    else if (key == "quality") r.quality = parse_int(value, what, 0, 11);
    else if (key == "declare") {
        const auto eq = value.find('=');
        if (eq == std::string::npos || eq == 0) throw OptionError("Declare needs Name=Value: '" + value + "'");
        o.declares.emplace_back(trim(value.substr(0, eq)), unquote(trim(value.substr(eq + 1))));
    } else if (key == "display" || key == "verbose" || key == "pause_when_done" ||
               key == "high_reproducibility" || key == "radiosity_vain_pretrace" ||
               key == "radiosity_file_name" || key == "radiosity_from_file" || key == "radiosity_to_file" ||
               key == "bounding" || key == "bounding_threshold" || key == "render_block_size" ||
               key == "test_abort" || key == "test_abort_count" ||
               key == "create_histogram" || key == "display_gamma" || key == "file_gamma" ||
               key == "draw_vistas" || key == "light_buffer" || key == "vista_buffer" ||
               key == "remove_bounds" || key == "split_unions" || key == "preview_start_size" ||
               key == "preview_end_size" || key == "all_console" || key == "debug_console" ||
               key == "fatal_console" || key == "render_console" || key == "statistic_console" ||
               key == "warning_console" || key == "version" || key == "output_file_buffer" ||
               key == "buffer_output" || key == "buffer_size" || key == "render_pattern" ||
               no_effect_on_image(key))
        o.ignored.push_back(raw_key);
    else
        throw OptionError("unknown INI option '" + raw_key + "' in " + origin);
}

void apply_ini_file(Options& o, const std::string& path, const std::string& section) {
    std::ifstream in(path);
    if (!in) throw OptionError("cannot open INI file '" + path + "'");
    std::string line;
    int line_no = 0;
    bool active = section.empty();
    bool seen_section = false;
    while (std::getline(in, line)) {
        ++line_no;
        const auto semi = line.find(';');
        if (semi != std::string::npos) line = line.substr(0, semi);
        line = trim(line);
        if (line.empty()) continue;
        const std::string origin = path + ":" + std::to_string(line_no);
        if (line.front() == '[') {
            const auto close = line.find(']');
            const std::string name = trim(line.substr(1, close == std::string::npos ? std::string::npos : close - 1));
            seen_section = true;
            active = !section.empty() && lower(name) == lower(section);
            continue;
        }
        if (!active || (section.empty() && seen_section)) continue;
        const auto eq = line.find('=');
        if (line[0] == '+' || line[0] == '-') {
            // switches, several to a line as POV-Ray allows ("+kf0.1666 +kff20 +kc declare=fp=0")
            std::string word;
            for (size_t i = 0; i <= line.size(); ++i)
                if (i == line.size() || std::isspace(static_cast<unsigned char>(line[i]))) {
                    if (!word.empty()) apply_argument(o, word);
                    word.clear();
                } else {
                    word += line[i];
                }
            continue;
        }
        if (eq == std::string::npos) {
            apply_argument(o, line);  // a bare file name inside an INI file
            continue;
        }
        apply_ini_setting(o, line.substr(0, eq), line.substr(eq + 1), origin);
    }
}

void apply_argument(Options& o, const std::string& arg) {
    if (arg.empty()) return;
    if (arg == "--help" || arg == "-help" || arg == "-?") { o.show_help = true; return; }
    if (arg == "--version") { o.show_version = true; return; }
    if (arg == "--check") { o.check = true; return; }
    if (arg.rfind("--allow-write=", 0) == 0) {
        const std::string dir = arg.substr(14);
        if (dir.empty()) throw OptionError("--allow-write= needs a folder");
        o.allow_write.push_back(dir);
        return;
    }
    if (arg.rfind("--memory-limit=", 0) == 0) {
        std::size_t bytes = 0;
        if (!memory::parse_size(arg.c_str() + 15, bytes))
            throw OptionError("--memory-limit= needs a size such as 512M or 4G (0 = no limit), not '" + arg.substr(15) + "'");
        o.memory_limit = bytes;
        return;
    }
    if (arg.rfind("--tile=", 0) == 0 || arg == "--tile") {
        const std::string spec = arg.size() > 7 ? arg.substr(7) : std::string();
        const auto slash = spec.find('/');
        if (slash == std::string::npos) throw OptionError("--tile= needs K/N, e.g. --tile=3/16, not '" + spec + "'");
        const int n = parse_int(spec.substr(slash + 1), "the tile count N of --tile=K/N", 1, kMaxImageSide);
        const int k = parse_int(spec.substr(0, slash), "the tile number K of --tile=K/N", 1, n);
        o.tile = std::make_pair(k, n);
        return;
    }
    if (arg == "--merge") { o.merge_requested = true; return; }
    if (arg.rfind("--radiosity-reference=", 0) == 0) {  // docs/radiosity.md, "Reference mode"
        o.render.radiosity_reference = parse_int(arg.substr(22), arg, 1, 1 << 20);
        return;
    }
    if (arg.rfind("--", 0) == 0) throw OptionError("unknown option '" + arg + "' (see --help)");
    if ((arg[0] == '+' || arg[0] == '-') && arg.size() > 1) {
        if (!apply_switch(o, arg[0] == '+', arg.substr(1), arg))
            throw OptionError("unknown option '" + arg + "' (see --help)");
        return;
    }
    const auto eq = arg.find('=');
    if (eq != std::string::npos) {
        apply_ini_setting(o, arg.substr(0, eq), arg.substr(eq + 1), "command line");
        return;
    }
    // file.ini or file.ini[Section]; anything else is the scene file
    std::string name = arg, section;
    if (const auto br = arg.find('['); br != std::string::npos && arg.back() == ']') {
        name = arg.substr(0, br);
        section = arg.substr(br + 1, arg.size() - br - 2);
    }
    const std::string ext = lower(std::filesystem::path(name).extension().string());
    if (ext == ".ini") apply_ini_file(o, name, section);
    else if (o.merge_requested) o.merge_parts.push_back(arg);
    else o.input = arg;
}

Options parse_command_line(const std::vector<std::string>& args) {
    Options o;
    for (const std::string& arg : args) apply_argument(o, arg);
    return o;
}

FileType resolved_file_type(const Options& o) {
    if (o.file_type) return *o.file_type;
    const std::string ext = lower(std::filesystem::path(o.output).extension().string());
    if (ext == ".exr") return FileType::EXR;
    if (ext == ".tga") return FileType::TGA;
    if (ext == ".ppm" || ext == ".pnm") return FileType::PPM;
    if (ext == ".hdr") return FileType::HDR;
    return FileType::PNG;
}

std::string file_extension(FileType t) {
    switch (t) {
        case FileType::EXR: return ".exr";
        case FileType::TGA: return ".tga";
        case FileType::PPM: return ".ppm";
        case FileType::HDR: return ".hdr";
        case FileType::PNG: break;
    }
    return ".png";
}

std::string resolved_output_path(const Options& o) {
    const auto ext_for = file_extension;
    const FileType type = o.file_type.value_or(FileType::PNG);
    if (o.output.empty())
        return std::filesystem::path(o.input).stem().string() + ext_for(type);
    // POV-Ray: an output name ending in a separator is a folder.
    if (o.output.back() == '/')
        return o.output + std::filesystem::path(o.input).stem().string() + ext_for(type);
    return o.output;
}

std::string help_text() {
    return R"(usage: povtrace [options] [file.ini ...] [scene.pov]

Renders a POV-Ray 3.7 scene. Options follow POV-Ray's syntax:
  +I<file>        input scene            +O<file>   output image
  +W<n> +H<n>     image size             +F<t>      output type: N (PNG), N16 (16-bit PNG),
                                                    E (EXR), T (TGA), P (PPM), H (HDR);
                                                    default from the output's extension
  +A[thr] / -A    antialiasing on (threshold, default 0.3) / off
  +AM1 / +AM2     antialiasing method    +R<n>      antialiasing depth (1..9)
  +AM3            povtrace's adaptive antialiasing: samples where the error estimate
                  of a pixel exceeds the threshold, up to 4^R (see README)
  +J[amt] / -J    jitter on (amount) / off
  +L<dir>         add an include folder (repeatable)
  +WT<n>          worker threads (default: all cores)
  +K<clock>       clock value            +UA        write an alpha channel
  +KFI<n> +KFF<n> animate frames n..m    +KI<c> +KF<c>  initial and final clock (0, 1)
  +KC             cyclic animation       +SF<n> +EF<n>  render frames n..m only (or
  +STP<n>         every n-th frame                  fractions 0..1 of the frames)
  +SR +ER +SC +EC start/end row and column (1-based, or fractions 0..1): the rest of
                  the image is written black
  +C              skip a frame or part whose output file exists
  --tile=K/N      render band K of N and write it as <output>.tileKofN.part
  --merge +O<img> [parts]  assemble part files (default <img>.tile*of*.part) into
                  the image, byte for byte as a full render writes it
  (Initial_Frame=, Final_Frame=, Initial_Clock=, Final_Clock=, Cyclic_Animation=,
  Subset_Start_Frame=, Subset_End_Frame=, Frame_Step=, Start_Row=, End_Row=,
  Start_Column=, End_Column=, Continue_Trace= in INI files)
  Declare=Name=Value   declare a float (or string) identifier
  file.ini[sect]  read options from an INI file (Input_File_Name=, Width=, Antialias=on, ...)
  --allow-write=DIR  let #fopen write files in DIR and below (repeatable; / = anywhere).
                  Without it, scenes may write only in the scene's folder, the output
                  image's folder (both with subfolders) and the current folder
  --memory-limit=SIZE  stop with an error at the growing directive when the scene needs
                  more memory than SIZE (K, M, G; 0 = no limit; default: half the
                  machine's memory)
  --radiosity-reference=N  radiosity without its cache: N rays per shading point,
                  one-ray paths for the deeper bounces (slow; a converged image to
                  measure radiosity's error against, see docs/radiosity.md)
  --check         parse only and list every feature of the scene povtrace does not
                  support yet, one line each: file:line:column: unsupported: <feature>
                  (its first use, and how many places use it when several);
                  exit 0 if none, 1 if some, 2 on an error in the scene (reported
                  as in a render)
  --help, --version
Display, pause, verbose and similar options are accepted and ignored.
)";
}

}  // namespace pov::cli
