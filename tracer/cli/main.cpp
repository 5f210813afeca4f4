// povtrace: a thin layer over pov::cli::run.
#include <cstdlib>
#include <string>
#include <vector>

#include <unistd.h>

#include "tracer/cli/app.hpp"
#ifdef POVTRACE_MPI
#include "tracer/cli/mpi/mpi_run.hpp"
#endif

namespace {
// glibc's malloc in transparent huge pages (the glibc >= 2.35 tunable): a scene of 10^5 objects
// makes millions of small allocations, and in 4 KiB pages the kernel's page faults were a
// quarter of its parse and prepare time (50 000 spheres from a #while loop: 1.1 s wall before,
// 0.7-1.06 s with it). Tunables are read only when a process starts, so povtrace sets it and
// starts itself once more; an explicit GLIBC_TUNABLES (or POVTRACE_NO_REEXEC) is left alone, and
// if the exec fails the run simply goes on as it is.
void restart_with_huge_page_malloc(char** argv) {
    if (std::getenv("GLIBC_TUNABLES") != nullptr || std::getenv("POVTRACE_NO_REEXEC") != nullptr) return;
    // the executable's own path, so that the process keeps its name (not "exe")
    char self[4096];
    const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    if (n <= 0) return;
    self[n] = '\0';
    if (setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 1) != 0) return;
    execv(self, argv);
    unsetenv("GLIBC_TUNABLES");
}
}  // namespace

int main(int argc, char** argv) {
#ifdef POVTRACE_MPI
    // Started by mpirun (Open MPI, or a PMI launcher): no re-exec under the MPI runtime.
    if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr) {
        std::vector<std::string> args(argv + 1, argv + argc);
        return pov::cli::run_mpi(argc, argv, args);
    }
#endif
    restart_with_huge_page_malloc(argv);
    std::vector<std::string> args(argv + 1, argv + argc);
    return pov::cli::run(args);
}
