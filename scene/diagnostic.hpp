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

// A use of an SDL feature povtrace does not implement yet. In a render the first one is an
// error ("<feature> is not supported yet"); `povtrace --check` collects them all.
struct UnsupportedFeature {
    std::string feature;      // e.g. "blob", "pigment pattern 'marble'", "fog"
    SourceLoc where;
    std::string source_line;
    std::string detail;       // appended to the message, may be empty
    std::string message() const { return feature + " is not supported yet" + detail; }
};

// Thrown in check mode where the parser cannot go on past an unsupported feature (it has
// been reported to the sink already): parsing stops, the features found so far stand.
class CheckStopped : public SceneError {
public:
    using SceneError::SceneError;
};

// Formats a warning the same way (used for POV-Ray's "warn and go on" cases).
std::string format_diagnostic(const SourceLoc& loc, const char* severity, const std::string& message,
                              const std::string& source_line);

}  // namespace pov
