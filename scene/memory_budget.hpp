#pragma once
// The memory budget: a limit on what povtrace allocates with operator new (everything the
// parser and the scene preparation build: strings, arrays, objects, meshes, BVHs), so that a
// runaway scene (`#while (1) #declare S = concat(S, S) #end`) ends with an error at the
// directive that was growing instead of an out-of-memory kill. scene/memory_budget.cpp
// replaces the global operator new/delete of any program that links it (povtrace and its
// test programs): each allocation is counted (its usable size) and one that would pass the
// limit throws std::bad_alloc. The parser turns that into a file:line:column error.
#include <cstddef>

namespace pov::memory {

// 0 = no limit (the default until set). povtrace sets default_limit() unless --memory-limit says otherwise.
void set_limit(std::size_t bytes);
std::size_t limit();
// Bytes allocated through operator new and not yet freed; the highest value seen.
std::size_t live();
std::size_t peak();
// Half of the machine's physical memory.
std::size_t default_limit();
// "512M", "4G", "100000", "0" (K M G T, powers of 1024); false if malformed.
bool parse_size(const char* text, std::size_t& bytes);

}  // namespace pov::memory
