// load_scene / load_scene_from_string and the search for POV-Ray's include folder.
#include "parser/load_scene.hpp"

#include <pthread.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>

#include "parser/parser.hpp"

namespace pov::parse {

namespace fs = std::filesystem;

namespace {
void add_unique(std::vector<std::string>& v, const std::string& d) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) return;
    for (const auto& e : v)
        if (e == d) return;
    v.push_back(d);
}

// Library_Path=... lines of a povray.ini (quotes optional).
void read_ini(const std::string& path, std::vector<std::string>& out) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        const auto start = line.find_first_not_of(" \t");
        if (start == std::string::npos || line[start] == ';') continue;
        const std::string key = "library_path";
        std::string lower = line.substr(start, key.size());
        for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (lower != key) continue;
        auto eq = line.find('=', start);
        if (eq == std::string::npos) continue;
        std::string v = line.substr(eq + 1);
        while (!v.empty() && (v.back() == '\r' || v.back() == ' ' || v.back() == '\t')) v.pop_back();
        const auto b = v.find_first_not_of(" \t");
        v = b == std::string::npos ? "" : v.substr(b);
        if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
        add_unique(out, v);
    }
}

struct Job {
    std::shared_ptr<SourceFile> file;
    const ParseOptions* options = nullptr;
    Scene scene;
    std::exception_ptr error;
};

void* run_job(void* arg) {
    Job& job = *static_cast<Job*>(arg);
    try {
        Parser p(*job.options);
        job.scene = p.run(std::move(job.file));
    } catch (...) {
        job.error = std::current_exception();
    }
    return nullptr;
}

// The interpreter recurses once per nesting level (bounded by DepthGuard). It runs on
// a thread with a large stack so that the bound holds with sanitizer-sized frames too;
// the stack is only reserved address space until used.
Scene run_parser(std::shared_ptr<SourceFile> file, const ParseOptions& options) {
    Job job;
    job.file = std::move(file);
    job.options = &options;
    pthread_attr_t attr;
    pthread_t thread;
    bool started = false;
    if (options.parse_stack_bytes != 0 && pthread_attr_init(&attr) == 0) {
        if (pthread_attr_setstacksize(&attr, options.parse_stack_bytes) == 0 &&
            pthread_create(&thread, &attr, run_job, &job) == 0)
            started = true;
        pthread_attr_destroy(&attr);
    }
    if (started)
        pthread_join(thread, nullptr);
    else
        run_job(&job);
    if (job.error) std::rethrow_exception(job.error);
    return std::move(job.scene);
}
}  // namespace

std::vector<std::string> default_library_paths() {
    std::vector<std::string> out;
    if (const char* ini = std::getenv("POVINI")) read_ini(ini, out);
    if (const char* home = std::getenv("HOME")) read_ini(std::string(home) + "/.povray/3.7/povray.ini", out);
    read_ini("/etc/povray/3.7/povray.ini", out);
    read_ini("/usr/local/etc/povray/3.7/povray.ini", out);
    add_unique(out, "/usr/share/povray-3.7/include");
    add_unique(out, "/usr/local/share/povray-3.7/include");
    return out;
}

Scene load_scene(const std::string& path, const ParseOptions& options) {
    std::string text;
    if (!read_text_file(path, text)) throw SceneError(SourceLoc{path, 0, 0}, "cannot open scene file");
    const std::string dir = fs::path(path).parent_path().string();
    // The scene's own folder may be written to (#fopen ... write), as in POV-Ray.
    ParseOptions with_scene_dir = options;
    with_scene_dir.write_dirs.push_back({dir.empty() ? std::string(".") : dir, true});
    return run_parser(tokenize(path, dir, std::move(text)), with_scene_dir);
}

Scene load_scene_from_string(const std::string& text, const std::string& name, const ParseOptions& options) {
    return run_parser(tokenize(name, "", text), options);
}

}  // namespace pov::parse
