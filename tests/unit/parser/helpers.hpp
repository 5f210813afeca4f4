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
