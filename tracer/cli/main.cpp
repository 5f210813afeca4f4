// povtrace: a thin layer over pov::cli::run.
#include <string>
#include <vector>

#include "tracer/cli/app.hpp"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return pov::cli::run(args);
}
