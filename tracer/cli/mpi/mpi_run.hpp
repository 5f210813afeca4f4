#pragma once
#include <string>
#include <vector>

namespace pov::cli {

// povtrace under mpirun (built with -DPOVTRACE_MPI=ON; docs/mpi.md): every rank parses and
// prepares each frame, the ranks take image tiles from a shared counter (dynamic assignment),
// and rank 0 assembles and writes the image, byte-identical to a one-process render. With one
// rank it is the ordinary run().
int run_mpi(int& argc, char**& argv, const std::vector<std::string>& args);

}  // namespace pov::cli
