#pragma once
// Source locations and the one error type every layer throws for bad input.
#include <stdexcept>
#include <string>

namespace pov {

struct SourceLoc {
    std::string file;  // as the user named it (or the resolved include path)
    int line = 0;      // 1-based; 0 = unknown
    int column = 0;    // 1-based
};

// An error in the user's input. `what()` is the bare message; `format()` gives
// "file:line:column: error: message", the source line and a caret under the column.
class SceneError : public std::runtime_error {
public:
    SceneError(SourceLoc loc, const std::string& message, std::string source_line = {})
        : std::runtime_error(message), loc_(std::move(loc)), source_line_(std::move(source_line)) {}

    const SourceLoc& loc() const { return loc_; }
    const std::string& source_line() const { return source_line_; }
    std::string format() const;

private:
    SourceLoc loc_;
    std::string source_line_;
};

// Formats a warning the same way (used for POV-Ray's "warn and go on" cases).
std::string format_diagnostic(const SourceLoc& loc, const char* severity, const std::string& message,
                              const std::string& source_line);

}  // namespace pov
