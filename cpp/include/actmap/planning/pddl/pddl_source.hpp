#pragma once
/// \file
/// One PDDL input: its text and the name used in error messages (a path, or "<domain>").

#include <string>

namespace actmap::planning {

/// PDDL text plus the name that error messages cite as `name:line:col`.
struct PddlSource {
    std::string text; ///< the PDDL text
    std::string name; ///< the file path, or "<domain>" / "<problem>" for text

    /// Reads a file; throws actmap::PddlError when it cannot be read.
    static PddlSource from_file(const std::string& path);
    /// Wraps text under a display name.
    static PddlSource from_text(std::string text, std::string name);
};

} // namespace actmap::planning
