#pragma once
#include <string>
#include <vector>

#include "parser/load_scene.hpp"
#include "scene/diagnostic.hpp"

namespace test_parser {

// Parses `text` and collects every message (debug output and warnings).
struct Parsed {
    pov::Scene scene;
    std::vector<std::string> messages;
};

inline Parsed parse(const std::string& text, std::vector<std::pair<std::string, std::string>> declares = {}) {
    Parsed out;
    pov::parse::ParseOptions opt;
    opt.declares = std::move(declares);
    opt.message_sink = [&](const std::string& m) { out.messages.push_back(m); };
    out.scene = pov::parse::load_scene_from_string(text, "test.pov", opt);
    return out;
}

// The formatted error of a scene that must fail, or "" if it parsed.
inline std::string parse_error(const std::string& text) {
    try {
        parse(text);
    } catch (const pov::SceneError& e) {
        return e.format();
    }
    return "";
}

inline std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& m : v) s += m;
    return s;
}

}  // namespace test_parser

namespace test_parser {

// Evaluates a float expression through a sphere radius.
inline double eval_float(const std::string& expr, const std::string& prelude = "") {
    auto p = parse(prelude + "\nsphere { 0, " + expr + " }\n");
    return std::get<pov::Sphere>(p.scene.objects.back().geometry).radius;
}

// Evaluates a vector expression through a sphere centre.
inline pov::Vec3 eval_vec(const std::string& expr, const std::string& prelude = "") {
    auto p = parse(prelude + "\nsphere { " + expr + ", 1 }\n");
    return std::get<pov::Sphere>(p.scene.objects.back().geometry).center;
}

// Evaluates a colour through a solid pigment.
inline pov::RGBFT eval_color(const std::string& expr, const std::string& prelude = "") {
    auto p = parse(prelude + "\nsphere { 0, 1 pigment { " + expr + " } }\n");
    return p.scene.objects.back().texture->layers.front().pigment->color;
}

}  // namespace test_parser
