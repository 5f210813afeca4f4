#include <catch2/catch.hpp>
#include <tao/pegtl/contrib/analyze.hpp>

#include "grammar/lexical.hpp"
#include "helpers.hpp"
#include "parser/token.hpp"

using namespace test_parser;
using pov::parse::Kw;
using pov::parse::TokKind;

TEST_CASE("lexical grammar has no rule that can loop without progress", "[grammar]") {
    CHECK(tao::pegtl::analyze<pov::grammar::file>() == 0);
}

TEST_CASE("tokens: numbers, strings, keywords, identifiers, directives", "[grammar]") {
    auto file = pov::parse::tokenize("t", "", "1 .5 1e-3 2.5E+2 7. \"a\\\"b\\n\" spheres sphere _x1 #   debug <= >= != /* a /* nested */ comment */ x");
    std::vector<pov::parse::Token> t;
    for (std::size_t i = 0; i < file->tokens.size(); ++i) t.push_back(file->token(i));
    REQUIRE(t.size() == 15);
    CHECK(t[0].number == 1.0);
    CHECK(t[1].number == 0.5);
    CHECK(t[2].number == 0.001);
    CHECK(t[3].number == 250.0);
    CHECK(t[4].number == 7.0);
    CHECK(t[5].kind == TokKind::String);
    CHECK(t[5].text == "a\"b\n");
    CHECK(t[6].kind == TokKind::Ident);  // `spheres` is not the keyword `sphere`
    CHECK(t[7].kind == TokKind::Keyword);
    CHECK(t[7].kw == Kw::k_sphere);
    CHECK(t[8].kind == TokKind::Ident);
    CHECK(t[9].kind == TokKind::Directive);
    CHECK(t[9].kw == Kw::k_debug);
    CHECK(t[10].op == 'l');
    CHECK(t[11].op == 'g');
    CHECK(t[12].op == 'n');
    CHECK(t[13].kw == Kw::k_x);  // the nested comment was skipped whole
    CHECK(t[14].kind == TokKind::End);
}

TEST_CASE("token locations are 1-based line and column", "[grammar]") {
    auto f = pov::parse::tokenize("t", "", "// comment\n  sphere\n\tbox");
    CHECK(f->tokens[0].line == 2);
    CHECK(f->tokens[0].column == 3);
    CHECK(f->tokens[1].line == 3);
    CHECK(f->tokens[1].column == 2);
}

TEST_CASE("lexical errors carry file:line:column", "[grammar][errors]") {
    const std::string s = parse_error("sphere { 0, 1 }\n#debug \"abc\n");
    CHECK(s.find("test.pov:2:8: error: unterminated string") != std::string::npos);
    const std::string c = parse_error("sphere { 0, 1 }\n  /* open /* nested */ still open\n");
    CHECK(c.find("test.pov:2:3: error: unterminated block comment") != std::string::npos);
    const std::string u = parse_error("sphere { 0, 1 } @");
    CHECK(u.find("test.pov:1:17: error: unexpected character '@'") != std::string::npos);
    const std::string d = parse_error("#frobnicate 1");
    CHECK(d.find("test.pov:1:1: error: unknown directive '#frobnicate'") != std::string::npos);
}

TEST_CASE("block comments nested a million deep neither overflow the stack nor lose lines", "[grammar][errors]") {
    std::string deep;
    for (int i = 0; i < 1000000; ++i) deep += "/*";
    deep += "\n";
    for (int i = 0; i < 1000000; ++i) deep += "*/";
    auto f = pov::parse::tokenize("t", "", deep + "\n  sphere");
    REQUIRE(f->tokens.size() == 2);
    CHECK(f->tokens[0].kw == Kw::k_sphere);
    CHECK(f->tokens[0].line == 3);
    CHECK(f->tokens[0].column == 3);
    // unclosed: reported where the outermost comment starts
    const std::string e = parse_error("sphere { 0, 1 }\n " + deep.substr(0, 2000000) + "\n");
    CHECK(e.find("test.pov:2:2: error: unterminated block comment") != std::string::npos);
}

TEST_CASE("a '#' with no directive word after it is dropped, as in POV-Ray", "[grammar][compat]") {
    // language/image_size.pov ends a line with `look_at <0,2,0>#`
    auto file = pov::parse::tokenize("t", "", "a #\n b # , #");
    std::vector<pov::parse::Token> t;
    for (std::size_t i = 0; i < file->tokens.size(); ++i) t.push_back(file->token(i));
    REQUIRE(t.size() == 4);
    CHECK(t[0].kind == TokKind::Ident);
    CHECK(t[1].kind == TokKind::Ident);
    CHECK(t[1].line == 2);
    CHECK(t[2].op == ',');
    CHECK(t[3].kind == TokKind::End);
    auto p = parse("camera { location -5*z look_at <0,2,0>#\n}\nsphere { 0, 1 }");
    CHECK(p.scene.objects.size() == 1);
    // a word that is no directive is still an error
    CHECK(parse_error("#sphere { 0, 1 }").find("unknown directive '#sphere'") != std::string::npos);
}
