// Reserved-word lookup: the lexer reads one identifier-shaped word and asks here
// whether it is a keyword. An open-addressing hash table (FNV-1a, linear probing,
// load < 1/4) is built at compile time from the X-macro list in grammar/keywords.hpp,
// so a lookup is one hash of the word and, on average, about one comparison.
#include <array>
#include <cstdint>
#include <string_view>

#include "parser/token.hpp"

namespace pov::parse {

namespace {
#define POVTRACE_KW_NAME(name) std::string_view(#name),
constexpr std::string_view kNames[] = {std::string_view(""), POVTRACE_KEYWORDS(POVTRACE_KW_NAME)};
#undef POVTRACE_KW_NAME
constexpr std::size_t kCount = sizeof(kNames) / sizeof(kNames[0]);
static_assert(kCount == static_cast<std::size_t>(Kw::count), "keyword names and enum disagree");

constexpr std::size_t longest_name() {
    std::size_t n = 0;
    for (const auto& k : kNames) n = k.size() > n ? k.size() : n;
    return n;
}
constexpr std::size_t kLongest = longest_name();

constexpr std::size_t kSlots = 2048;  // power of two, > 4 x keywords
static_assert(kSlots > 4 * kCount);

constexpr std::uint32_t hash_word(std::string_view s) {
    std::uint32_t h = 2166136261u;
    for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    return h;
}

// slot -> keyword index (0 = empty)
constexpr std::array<std::uint16_t, kSlots> build_table() {
    std::array<std::uint16_t, kSlots> t{};
    for (std::size_t i = 1; i < kCount; ++i) {
        std::size_t s = hash_word(kNames[i]) & (kSlots - 1);
        while (t[s] != 0) s = (s + 1) & (kSlots - 1);
        t[s] = static_cast<std::uint16_t>(i);
    }
    return t;
}
constexpr std::array<std::uint16_t, kSlots> kTable = build_table();

// Every keyword must find itself (also catches a name listed twice: the second
// copy would be unreachable).
constexpr bool table_is_complete() {
    for (std::size_t i = 1; i < kCount; ++i) {
        std::size_t s = hash_word(kNames[i]) & (kSlots - 1);
        while (kTable[s] != 0 && kNames[kTable[s]] != kNames[i]) s = (s + 1) & (kSlots - 1);
        if (kTable[s] != i) return false;
    }
    return true;
}
static_assert(table_is_complete(), "a keyword is listed twice in grammar/keywords.hpp");
}  // namespace

Kw keyword_from_text(std::string_view text) {
    if (text.empty() || text.size() > kLongest) return Kw::none;
    std::size_t s = hash_word(text) & (kSlots - 1);
    for (;;) {
        const std::uint16_t i = kTable[s];
        if (i == 0) return Kw::none;
        if (kNames[i] == text) return static_cast<Kw>(i);
        s = (s + 1) & (kSlots - 1);
    }
}

const char* keyword_name(Kw k) {
    const auto i = static_cast<std::size_t>(k);
    return i < kCount ? kNames[i].data() : "";  // string literals: NUL-terminated
}

}  // namespace pov::parse
