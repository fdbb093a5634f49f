#include "planning/pddl/sexpr.hpp"

#include "actmap/errors.hpp"

#include <algorithm>
#include <cctype>

namespace actmap::planning::pddl {

namespace {

[[noreturn]] void fail(const std::string& name, int line, int col, const std::string& msg) {
    throw PddlError(name + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + msg);
}

} // namespace

std::string quoted(const std::string& text) {
    if (text.size() <= max_quoted_length)
        return "'" + text + "'";
    // Cut at a UTF-8 character boundary: half a character would make the message invalid
    // UTF-8, which Python cannot even decode into the exception's text (found by fuzzing).
    std::size_t cut = max_quoted_length;
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80)
        --cut;
    return "'" + text.substr(0, cut) + "...' (" + std::to_string(text.size()) + " characters)";
}

SExpr read_sexpr(const std::string& text, const std::string& name,
                 const std::function<void()>& poll) {
    // A NUL byte is no PDDL (a binary file, or a truncated write): refused where it is.
    if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
        const std::size_t newline = text.rfind('\n', nul);
        const auto nul_line = 1 + std::count(text.begin(), text.begin() + nul, '\n');
        const std::size_t nul_col = newline == std::string::npos ? nul + 1 : nul - newline;
        fail(name, static_cast<int>(nul_line), static_cast<int>(nul_col),
             "NUL byte in the text (not a PDDL text file)");
    }
    // Iterative reader (no recursion: deep nesting cannot overflow the stack).
    std::size_t lists = 0;
    std::vector<SExpr> stack;
    SExpr root;
    bool have_root = false;
    int line = 1, col = 1;
    const size_t n = text.size();
    size_t i = 0;
    auto advance = [&](char c) {
        if (c == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    };
    while (i < n) {
        const char c = text[i];
        if (c == ';') {
            while (i < n && text[i] != '\n') {
                ++i;
                ++col;
            }
            continue;
        }
        if (std::isspace(static_cast<unsigned char>(c))) {
            advance(c);
            ++i;
            continue;
        }
        if (c == '(') {
            if (have_root && stack.empty())
                fail(name, line, col, "unexpected text after the closing ')' of the definition");
            if (stack.size() >= static_cast<std::size_t>(max_nesting_depth))
                fail(name, line, col,
                     "parentheses nested deeper than " + std::to_string(max_nesting_depth) +
                         " levels");
            if (poll && ++lists % poll_interval == 0)
                poll();
            SExpr list;
            list.is_list = true;
            list.line = line;
            list.col = col;
            stack.push_back(std::move(list));
            advance(c);
            ++i;
            continue;
        }
        if (c == ')') {
            if (stack.empty())
                fail(name, line, col, "unbalanced parentheses: ')' without a matching '('");
            SExpr done = std::move(stack.back());
            stack.pop_back();
            if (stack.empty()) {
                root = std::move(done);
                have_root = true;
            } else {
                stack.back().items.push_back(std::move(done));
            }
            advance(c);
            ++i;
            continue;
        }
        SExpr atom;
        atom.line = line;
        atom.col = col;
        // A '?' inside a token starts a new one, as in Fast Downward's reader: some IPC
        // files write "(aircraft?a)".
        while (i < n && text[i] != '(' && text[i] != ')' && text[i] != ';' &&
               !std::isspace(static_cast<unsigned char>(text[i])) &&
               !(text[i] == '?' && !atom.atom.empty())) {
            atom.atom.push_back(
                static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))));
            ++i;
            ++col;
        }
        if (stack.empty())
            fail(name, atom.line, atom.col,
                 "expected '(' but found " + quoted(atom.atom) + " outside any list");
        stack.back().items.push_back(std::move(atom));
    }
    if (!stack.empty())
        fail(name, stack.back().line, stack.back().col,
             "unbalanced parentheses: '(' opened here is never closed");
    if (!have_root)
        fail(name, line, col, "empty input: expected (define ...)");
    return root;
}

} // namespace actmap::planning::pddl
