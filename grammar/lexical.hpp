#pragma once
// PEGTL lexical grammar of the POV-Ray scene language: whitespace, nested block
// comments, line comments, numbers, strings, keywords, identifiers, punctuation and
// `#` directive words. The parser tokenises a whole file with `file` and replays the
// tokens (POV-Ray's language is token based: macros replay tokens).
#include <tao/pegtl.hpp>
#include <tao/pegtl/contrib/analyze_traits.hpp>

namespace pov::grammar {

namespace pegtl = tao::pegtl;
// The PEGTL rules this grammar is written with, by name (no using-directive in a header).
using pegtl::any;
using pegtl::at;
using pegtl::blank;
using pegtl::digit;
using pegtl::empty_list;
using pegtl::eof;
using pegtl::eolf;
using pegtl::must;
using pegtl::must_if;
using pegtl::not_one;
using pegtl::one;
using pegtl::opt;
using pegtl::plus;
using pegtl::raise;
using pegtl::seq;
using pegtl::sor;
using pegtl::space;
using pegtl::star;
using pegtl::string;
using pegtl::two;
using pegtl::until;

// ---- whitespace and comments -------------------------------------------------
struct line_comment : seq<two<'/'>, until<eolf>> {};
// A closed block comment, nested ones included. Matched by a counting loop, not by a
// recursive rule: 300 000 nested `/*` (a 600 KB file) overflowed the stack.
struct block_comment_closed {
    using rule_t = block_comment_closed;
    using subs_t = empty_list;
    template <typename Input>
    [[nodiscard]] static bool match(Input& in) {
        if (in.size(2) < 2 || in.peek_char(0) != '/' || in.peek_char(1) != '*') return false;
        std::size_t depth = 0, i = 0;
        const std::size_t n = in.size(std::size_t(-1));
        while (i + 1 < n) {
            const char a = in.peek_char(i), b = in.peek_char(i + 1);
            if (a == '/' && b == '*') {
                ++depth;
                i += 2;
            } else if (a == '*' && b == '/') {
                i += 2;
                if (--depth == 0) {
                    in.bump(i);  // counts the lines inside, for token positions
                    return true;
                }
            } else {
                ++i;
            }
        }
        return false;  // unclosed: nothing consumed, reported where it starts
    }
};
struct unterminated_comment : string<'/', '*'> {};
// Block comments nest, as in POV-Ray. An unclosed one is reported where it starts.
struct block_comment : sor<block_comment_closed, seq<at<string<'/', '*'>>, raise<unterminated_comment>>> {};
struct skip : sor<plus<space>, line_comment, block_comment> {};
struct skips : star<skip> {};

}  // namespace pov::grammar

// For analyze<>(): block_comment_closed consumes input whenever it succeeds.
template <typename Name>
struct tao::pegtl::analyze_traits<Name, pov::grammar::block_comment_closed> : tao::pegtl::analyze_any_traits<> {};

namespace pov::grammar {

// ---- numbers: 1  1.  1.5  .5  1e-3  2.5E+4 ----------------------------------
struct exponent : seq<one<'e', 'E'>, opt<one<'+', '-'>>, plus<digit>> {};
struct number_int_first : seq<plus<digit>, opt<one<'.'>, star<digit>>, opt<exponent>> {};
struct number_dot_first : seq<one<'.'>, plus<digit>, opt<exponent>> {};
struct number : sor<number_int_first, number_dot_first> {};

// ---- strings: "text" with backslash escapes (POV-Ray lets them span lines) -----
struct string_escape : seq<one<'\\'>, any> {};
struct string_char : sor<string_escape, not_one<'"', '\\'>> {};
struct string_body : until<one<'"'>, string_char> {};
struct string_literal : seq<one<'"'>, string_body> {};
struct unterminated_string : one<'"'> {};
// An unclosed string is reported at its opening quote.
struct string_token : sor<string_literal, seq<at<one<'"'>>, raise<unterminated_string>>> {};

// ---- words -------------------------------------------------------------------
// One rule for every word. Whether a word is reserved is decided afterwards by a
// table lookup (parser/keyword_table.cpp), not by trying ~490 keyword rules in turn:
// a sor<> of keywords cost 60% of the lexer's time. Matching the whole word first
// also means `spheres` can never be read as the keyword `sphere` plus `s`.
struct word : pegtl::identifier {};
// `#declare`, `#   debug`: the word after '#' (blanks allowed) names the directive.
struct directive_word : pegtl::identifier {};
struct directive : seq<one<'#'>, star<blank>, directive_word> {};
// A '#' with no word after it (`look_at <0,2,0>#` at the end of a line) is dropped: POV-Ray's
// tokenizer reads the next token after a '#' and, when it is not a directive, reads it as
// usual (source/backend/parser/tokenize.cpp, Parse_Directive).
struct stray_hash : one<'#'> {};

// ---- punctuation ---------------------------------------------------------------
struct punct_two : sor<string<'<', '='>, string<'>', '='>, string<'!', '='>> {};
struct punct_one : one<'{', '}', '(', ')', '[', ']', '<', '>', '=', '!', ',', ';', '?', ':', '+', '-',
                       '*', '/', '&', '|', '.'> {};
struct punctuation : sor<punct_two, punct_one> {};

struct token : sor<directive, stray_hash, number, string_token, punctuation, word> {};
struct end_of_file : eof {};
// A whole source file. Anything that is not a token is reported where it starts.
struct file : seq<skips, star<token, skips>, must<end_of_file>> {};

// ---- error messages (raised by must<>) ----------------------------------
template <typename Rule>
inline constexpr const char* error_message = nullptr;
template <> inline constexpr auto error_message<unterminated_comment> = "unterminated block comment (missing */)";
template <> inline constexpr auto error_message<unterminated_string> = "unterminated string (missing closing \")";
template <> inline constexpr auto error_message<end_of_file> = "unexpected character";

struct errors {
    template <typename Rule>
    static constexpr auto message = error_message<Rule>;
};
template <typename Rule>
using control = must_if<errors>::control<Rule>;

}  // namespace pov::grammar
