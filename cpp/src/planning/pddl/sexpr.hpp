#pragma once
// S-expressions of PDDL text with source positions, lower-cased, `;` comments dropped.

#include <string>
#include <vector>

namespace actmap::planning::pddl {

/// One atom or list of a PDDL text, with the line and column (1-based) where it starts.
struct SExpr {
    bool is_list = false;
    std::string atom; // lower-cased token (empty for lists)
    std::vector<SExpr> items;
    int line = 0;
    int col = 0;
};

/// Reads the single top-level list of `text`; throws PddlError "name:line:col: ..." on
/// unbalanced parentheses or trailing text.
SExpr read_sexpr(const std::string& text, const std::string& name);

} // namespace actmap::planning::pddl
