// The memory budget (scene/memory_budget.hpp): a scene that grows without end stops with an
// error at the directive that was growing, and the program goes on with its memory back.
#include <catch2/catch.hpp>

#include <memory>
#include <new>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "scene/memory_budget.hpp"

using namespace test_parser;
namespace memory = pov::memory;

namespace {
// Sets a limit for one test and restores "no limit" afterwards, whatever happens.
struct Limit {
    explicit Limit(std::size_t bytes) { memory::set_limit(bytes); }
    ~Limit() { memory::set_limit(0); }
};
}  // namespace

TEST_CASE("operator new is counted and refuses what would pass the limit", "[parser][memory]") {
    const std::size_t before = memory::live();
    {
        auto block = std::make_unique<char[]>(1 << 20);
        block[0] = 1;
        CHECK(memory::live() >= before + (1 << 20));
        CHECK(memory::peak() >= memory::live());
    }
    CHECK(memory::live() < before + (1 << 20));
    const Limit limit(memory::live() + (8u << 20));
    CHECK_THROWS_AS(std::make_unique<char[]>(16u << 20), std::bad_alloc);
    CHECK(::operator new(16u << 20, std::nothrow) == nullptr);
    auto small = std::make_unique<char[]>(1 << 20);  // within the limit: still fine
    CHECK(small != nullptr);
}

TEST_CASE("a string doubled in #while (1) stops at its #declare with the limit in the message", "[parser][memory]") {
    const Limit limit(memory::live() + (64u << 20));
    const std::string err = parse_error(
        "#version 3.7;\n"
        "#declare S = \"0123456789abcdef\";\n"
        "#while (1)\n"
        "  #declare S = concat(S, S);\n"
        "#end\n");
    CHECK_THAT(err, Catch::StartsWith("test.pov:4:3: error: the scene needs more memory than the limit of "));
    CHECK_THAT(err, Catch::Contains("#declare S = concat(S, S);\n  ^"));
}

TEST_CASE("objects built by a loop without end stop at the #while", "[parser][memory]") {
    const Limit limit(memory::live() + (32u << 20));
    const std::string err = parse_error(
        "#version 3.7;\n"
        "union {\n"
        "  #while (1) sphere { 0, 1 pigment { rgb 1 } } #end\n"
        "}\n");
    CHECK_THAT(err, Catch::StartsWith("test.pov:3:3: error: the scene needs more memory than the limit of "));
}

TEST_CASE("after a refused scene the next one parses", "[parser][memory]") {
    {
        const Limit limit(memory::live() + (16u << 20));
        CHECK_FALSE(parse_error("#version 3.7;\n#declare A = array[100000000];\n").empty());
    }
    CHECK(parse_error("#version 3.7;\n#declare A = array[1000];\nsphere { 0, 1 }\n").empty());
}

TEST_CASE("memory sizes: K M G T, powers of 1024, malformed ones refused", "[parser][memory]") {
    std::size_t b = 1;
    REQUIRE(memory::parse_size("0", b));
    CHECK(b == 0);
    REQUIRE(memory::parse_size("512M", b));
    CHECK(b == (std::size_t(512) << 20));
    REQUIRE(memory::parse_size("4G", b));
    CHECK(b == (std::size_t(4) << 30));
    REQUIRE(memory::parse_size("3kB", b));
    CHECK(b == 3072);
    for (const char* bad : {"", "-1", "12X", "G", "1.5G", "99999999999999T"}) {
        INFO(bad);
        CHECK_FALSE(memory::parse_size(bad, b));
    }
    CHECK(memory::default_limit() > (std::size_t(64) << 20));
}
