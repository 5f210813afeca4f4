#pragma once
// A whole binary file in memory, for the readers that parse bytes themselves (PNG and GIF
// palettes, df3 density files). The readers take the bytes, so the fuzz target
// (tests/fuzz/file_fuzz.cpp) and the tests can hand them any buffer.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pov::tex {

// Appends the file's bytes to `out`. False with a reason in `error` when it cannot be opened
// or is larger than `limit` bytes.
bool read_file_bytes(const std::string& path, std::vector<std::uint8_t>& out, std::string& error,
                     std::size_t limit = std::size_t(1) << 28);

}  // namespace pov::tex
