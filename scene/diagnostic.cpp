#include "scene/diagnostic.hpp"

namespace pov {

std::string format_diagnostic(const SourceLoc& loc, const char* severity, const std::string& message,
                              const std::string& source_line) {
    std::string out;
    if (!loc.file.empty()) {
        out += loc.file;
        if (loc.line > 0) out += ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column);
        out += ": ";
    }
    out += severity;
    out += ": ";
    out += message;
    if (!source_line.empty()) {
        out += "\n";
        out += source_line;
        out += "\n";
        // Keep tabs so the caret lines up under the same column in a terminal.
        for (int i = 1; i < loc.column && i - 1 < static_cast<int>(source_line.size()); ++i)
            out += source_line[static_cast<size_t>(i - 1)] == '\t' ? '\t' : ' ';
        out += "^";
    }
    return out;
}

std::string SceneError::format() const { return format_diagnostic(loc_, "error", what(), source_line_); }

}  // namespace pov
