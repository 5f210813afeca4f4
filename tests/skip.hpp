#pragma once
// A Catch2 test whose prerequisite is missing on this machine calls skip_test(): ctest sees the
// marker in its output (SKIP_REGULAR_EXPRESSION, tests/CMakeLists.txt) and counts the test as
// skipped instead of passed.
#include <iostream>

namespace test_support {
inline void skip_test(const char* reason) { std::cout << "POVTRACE_SKIPPED: " << reason << std::endl; }
}  // namespace test_support
