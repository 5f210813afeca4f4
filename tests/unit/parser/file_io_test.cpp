#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "helpers.hpp"
#include "parser/load_scene.hpp"

using namespace test_parser;
namespace fs = std::filesystem;

namespace {
// A fresh folder under the system temp folder, removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const char* name) {
        path = fs::temp_directory_path() / (std::string("povtrace-io-") + name + "-" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string file(const char* n) const { return (path / n).string(); }
};

pov::parse::ParseOptions io_options(const TempDir& d, std::vector<std::string>* messages) {
    pov::parse::ParseOptions o;
    o.write_dirs.push_back({d.path.string(), true});
    // #debug output only (the test scenes omit #version and assumed_gamma, which warns)
    o.message_sink = [messages](const std::string& m) {
        if (m.find(": warning: ") == std::string::npos) messages->push_back(m);
    };
    return o;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string error_of(const std::string& text, const pov::parse::ParseOptions& o) {
    try {
        pov::parse::load_scene_from_string(text, "io.pov", o);
    } catch (const pov::SceneError& e) {
        return e.format();
    }
    return "";
}
}  // namespace

TEST_CASE("#write then #read gives back strings, floats and vectors", "[io]") {
    TempDir d("roundtrip");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    const std::string f = d.file("data.txt");
    // writes literals separated by commas, as POV-Ray's manual shows for data files
    pov::parse::load_scene_from_string(
        "#fopen Out \"" + f + "\" write\n"
        "#write (Out, \"\\\"hello\\\",\", 0.1, \",\", -2.5e-7, \",\", <1, -2, 3.25>, \",\", 1/3, \"\\n\")\n"
        "#fclose Out\n",
        "io.pov", o);
    // 1/3 and 0.1 are written exactly (shortest round-trip form), not with %g's 6 digits
    CHECK(slurp(f) == "\"hello\",0.1,-2.5e-07,<1,-2,3.25>,0.3333333333333333\n");

    auto s = pov::parse::load_scene_from_string(
        "#fopen In \"" + f + "\" read\n"
        "#read (In, S, A, B, V, T)\n"
        "#debug concat(S, \"|\", str(A, 0, 3), \"|\", str(B * 1e7, 0, 3), \"|\", str(T * 3, 0, 6))\n"
        "sphere { V, A }\n",
        "io.pov", o);
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0] == "hello|0.100|-2.500|1.000000");
    const auto& sp = std::get<pov::Sphere>(s.objects.at(0).geometry);
    CHECK(sp.center == pov::Vec3(1, -2, 3.25));
    CHECK(sp.radius == 0.1);  // exactly: the text read back is the double written
}

TEST_CASE("append adds to a file, defined() turns false after the last value", "[io]") {
    TempDir d("append");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    const std::string f = d.file("list.txt");
    pov::parse::load_scene_from_string(
        "#for (I, 1, 3)\n"
        "  #fopen Out \"" + f + "\" append\n"
        "  #write (Out, I * 10, \",\\n\")\n"
        "  #fclose Out\n"
        "#end\n", "io.pov", o);
    CHECK(slurp(f) == "10,\n20,\n30,\n");
    // the manual's loop: #while (defined(F)) #read (F, V) ... #end
    pov::parse::load_scene_from_string(
        "#declare Sum = 0; #declare N = 0;\n"
        "#fopen In \"" + f + "\" read\n"
        "#while (defined(In))\n"
        "  #read (In, V)\n"
        "  #declare Sum = Sum + V; #declare N = N + 1;\n"
        "#end\n"
        "#debug concat(str(N, 0, 0), \" \", str(Sum, 0, 0))\n"
        // the end of the file closed In; #fclose of it is accepted, as in POV-Ray
        // (language/fileio/fileio.pov does this)
        "#fclose In\n", "io.pov", o);
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0] == "3 60");
    // #fclose of a name never opened: nothing to do, as in POV-Ray
    CHECK(error_of("#fclose Never_Opened\n", o).empty());
}

TEST_CASE("#write and #read take their commas optionally, as POV-Ray does", "[io][compat]") {
    TempDir d("commas");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    const std::string f = d.file("c.txt");
    // portfolio/html_gen.inc writes `#write(HTMLFile Header1)`
    pov::parse::load_scene_from_string("#declare H = \"<b>\";\n#fopen Out \"" + f + "\" write\n"
                                       "#write(Out H \"1,\" 2 \",\" <3, 4> \"\\n\")\n#fclose Out\n",
                                       "io.pov", o);
    CHECK(slurp(f) == "<b>1,2,<3,4>\n");
    const std::string g = d.file("g.txt");
    { std::ofstream(g) << "5, 6, 7"; }
    pov::parse::load_scene_from_string("#fopen In \"" + g + "\" read\n#read (In A B, C)\n"
                                       "#debug str(A * 100 + B * 10 + C, 0, 0)\n", "io.pov", o);
    REQUIRE(msgs.size() == 1);
    CHECK(msgs[0] == "567");
    CHECK(error_of("#fopen In \"" + g + "\" read\n#read (In, A, , B)\n", o).find("io.pov:2:15: error: expected an identifier") !=
          std::string::npos);
}

TEST_CASE("write truncates an existing file", "[io]") {
    TempDir d("truncate");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    const std::string f = d.file("t.txt");
    { std::ofstream(f) << "old contents that must go"; }
    pov::parse::load_scene_from_string("#fopen W \"" + f + "\" write #write (W, \"new\") #fclose W", "io.pov", o);
    CHECK(slurp(f) == "new");
}

TEST_CASE("writes outside the permitted folders are refused with the location and path", "[io][errors]") {
    TempDir d("refuse");
    TempDir other("refuse-other");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    const std::string outside = other.file("x.txt");
    std::string e = error_of("#version 3.7;\n#fopen W \"" + outside + "\" write\n", o);
    CHECK(e.find("io.pov:2:10: error: writing to \"" + outside + "\" is not allowed") != std::string::npos);
    CHECK_FALSE(fs::exists(outside));
    // `..` cannot climb out of a permitted folder
    const std::string climb = d.file("../") + other.path.filename().string() + "/y.txt";
    e = error_of("#fopen W \"" + climb + "\" append\n", o);
    CHECK(e.find("is not allowed") != std::string::npos);
    CHECK_FALSE(fs::exists(other.file("y.txt")));
    // a symbolic link inside the folder cannot lead out of it
    fs::create_directory_symlink(other.path, d.path / "link");
    e = error_of("#fopen W \"" + d.file("link") + "/z.txt\" write\n", o);
    CHECK(e.find("is not allowed") != std::string::npos);
    CHECK_FALSE(fs::exists(other.file("z.txt")));
    // subfolders of a permitted folder are permitted; with subfolders = false only the folder itself
    fs::create_directory(d.path / "sub");
    CHECK(error_of("#fopen W \"" + d.file("sub") + "/ok.txt\" write\n", o).empty());
    auto flat = o;
    flat.write_dirs = {{d.path.string(), false}};
    CHECK(error_of("#fopen W \"" + d.file("flat.txt") + "\" write\n", flat).empty());
    CHECK(error_of("#fopen W \"" + d.file("sub") + "/no.txt\" write\n", flat).find("is not allowed") != std::string::npos);
    // no permitted folder at all: every write is refused; "/" permits every folder
    pov::parse::ParseOptions none;
    none.message_sink = [](const std::string&) {};
    CHECK(error_of("#fopen W \"" + d.file("n.txt") + "\" write\n", none).find("is not allowed") != std::string::npos);
    none.write_dirs = {{"/", true}};
    CHECK(error_of("#fopen W \"" + other.file("u.txt") + "\" write\n", none).empty());
}

TEST_CASE("file I/O errors", "[io][errors]") {
    TempDir d("errors");
    std::vector<std::string> msgs;
    const auto o = io_options(d, &msgs);
    CHECK(error_of("#fopen F \"no-such-file-povtrace.txt\" read\n", o)
              .find("io.pov:1:10: error: cannot find file \"no-such-file-povtrace.txt\" to read") != std::string::npos);
    CHECK(error_of("#fopen F \"x.txt\" readwrite\n", o).find("io.pov:1:18: error: expected read, write or append") !=
          std::string::npos);
    CHECK(error_of("#read (Nothing, A)\n", o).find("io.pov:1:8: error: file identifier 'Nothing' is not open") !=
          std::string::npos);
    // #fclose of another kind of value: POV-Ray ignores it; a warning here
    {
        std::vector<std::string> all;
        auto w = o;
        w.message_sink = [&all](const std::string& m) { all.push_back(m); };
        CHECK(error_of("#declare X = 1;\n#fclose X\n", w).empty());
        std::string joined;
        for (const auto& m : all) joined += m;
        CHECK(joined.find("io.pov:2:9: warning: #fclose: 'X' is not a file identifier") != std::string::npos);
    }
    CHECK(error_of("#fclose 5\n", o).find("io.pov:1:9: error: expected a file identifier") != std::string::npos);
    // a data file holds literals only; the error points into the data file
    const std::string f = d.file("bad.txt");
    { std::ofstream(f) << "1, 2,\n  foo\n"; }
    CHECK(error_of("#fopen F \"" + f + "\" read #read (F, A, B, C)\n", o).find(f + ":2:3: error: #read: expected a float") !=
          std::string::npos);
    // reading a file opened for writing
    CHECK(error_of("#fopen F \"" + d.file("w.txt") + "\" write #read (F, A)\n", o).find("opened for writing") !=
          std::string::npos);
    // libFuzzer finding: a directive met while #write reads its arguments closes the file
    // (this wrote through a null stream).
    CHECK(error_of("#fopen Out \"" + d.file("c.txt") + "\" write\n#write (Out, \"a\",\n#fclose Out\n\"b\")\n", o)
              .find("io.pov:2:9: error: file 'Out' was closed while #write read its arguments") != std::string::npos);
}

TEST_CASE("load_scene lets a scene write into its own folder", "[io]") {
    TempDir d("scenedir");
    const std::string scene = d.file("s.pov");
    { std::ofstream(scene) << "#fopen W \"" << d.file("out.txt") << "\" write #write (W, \"ok\") #fclose W\n"; }
    pov::parse::ParseOptions o;  // no write_dirs given: the scene's folder is added by load_scene
    o.message_sink = [](const std::string&) {};
    REQUIRE_NOTHROW(pov::parse::load_scene(scene, o));
    CHECK(slurp(d.file("out.txt")) == "ok");
}
