#include "tracer/cli/check.hpp"

#include <cstdio>
#include <iostream>
#include <set>
#include <vector>

#include "scene/diagnostic.hpp"

namespace pov::cli {

namespace {

struct Use {
    UnsupportedFeature first;
    std::set<std::string> places;  // distinct file:line:column
};

std::string place(const SourceLoc& w) {
    return w.file + ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
}

}  // namespace

int run_check(const std::string& input, parse::ParseOptions options) {
    std::vector<Use> uses;  // in the order of first use
    options.unsupported_sink = [&uses](const UnsupportedFeature& u) {
        for (auto& use : uses)
            if (use.first.feature == u.feature) {
                use.places.insert(place(u.where));
                return;
            }
        uses.push_back(Use{u, {place(u.where)}});
    };
    int code = 0;
    std::string error, note;
    try {
        parse::load_scene(input, options);
    } catch (const CheckStopped& e) {
        note = "povtrace: note: parsing stopped at " + place(e.loc()) + " (" + e.what() +
               "); the scene may use more unsupported features after it";
    } catch (const SceneError& e) {
        error = e.format();
        code = 2;
    } catch (const std::bad_alloc&) {
        error = "povtrace: error: out of memory";
        code = 2;
    } catch (const std::exception& e) {
        error = std::string("povtrace: error: ") + e.what();
        code = 2;
    }
    for (const auto& use : uses) {
        std::string line = place(use.first.where) + ": unsupported: " + use.first.feature;
        if (use.places.size() > 1) line += " (" + std::to_string(use.places.size()) + " places)";
        std::cout << line << "\n";
    }
    std::cout << std::flush;
    if (!note.empty()) std::cerr << note << "\n";
    if (!error.empty()) std::cerr << error << "\n";
    if (code == 0 && !uses.empty()) code = 1;
    return code;
}

}  // namespace pov::cli
