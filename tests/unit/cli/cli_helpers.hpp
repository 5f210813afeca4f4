// Helpers shared by the end-to-end tests of the povtrace executable: a scratch folder per test
// program, whole-file reads and writes, and running povtrace with its output captured.
#pragma once

#include <unistd.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace povtrace::test {

namespace fs = std::filesystem;

// One folder per test process, so parallel ctest runs never share files.
inline fs::path scratch() {
    const fs::path dir = fs::temp_directory_path() / ("povtrace_cli_tests-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

inline std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

inline void write_file(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}

struct Run {
    int exit_code;
    std::string out, err;
};

// Runs the povtrace built next to the tests with `args` (a shell command line fragment).
inline Run run_povtrace(const std::string& args) {
    const fs::path out = scratch() / "stdout.txt", err = scratch() / "stderr.txt";
    const std::string cmd =
        std::string(POVTRACE_BINARY_DIR) + "/povtrace " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace povtrace::test
