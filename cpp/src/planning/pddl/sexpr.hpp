#pragma once
// S-expressions of PDDL text with source positions, lower-cased, `;` comments dropped.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace actmap::planning::pddl {

/// Deepest nesting of parentheses the reader accepts. Real PDDL nests a few levels (the IPC
/// files: < 20); the limit keeps every walk over the tree, and the tree's own destructor,
/// within a small thread stack, and hostile input (100,000 nested `(and`) gets a PddlError.
constexpr int max_nesting_depth = 1000;

/// Longest token or name quoted whole in an error message; longer ones are cut (a 50 MB
/// token must not be echoed to stderr).
constexpr std::size_t max_quoted_length = 60;

/// `'text'`, or its first max_quoted_length characters and "..." inside the quotes.
std::string quoted(const std::string& text);

/// One atom or list of a PDDL text, with the line and column (1-based) where it starts.
struct SExpr {
    bool is_list = false;
    std::string atom; // lower-cased token (empty for lists)
    std::vector<SExpr> items;
    int line = 0;
    int col = 0;
};

/// Reads the single top-level list of `text`; throws PddlError "name:line:col: ..." on
/// unbalanced parentheses, trailing text or nesting deeper than max_nesting_depth. `poll`, when
/// given, is called every `poll_interval` lists: it throws to stop the reading (a deadline, a
/// stop flag), so that a huge text is read inside the caller's limits.
SExpr read_sexpr(const std::string& text, const std::string& name,
                 const std::function<void()>& poll = {});

/// How many lists read_sexpr reads between two calls of its `poll`.
constexpr std::size_t poll_interval = 4096;

} // namespace actmap::planning::pddl
