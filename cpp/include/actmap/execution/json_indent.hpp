#pragma once
/// \file
/// Indented JSON text written straight to a file from its compact form, the bytes of Python's
/// `json.dumps(value, indent=n)` without Python's pure-Python encoder (which `indent` selects,
/// and which took seconds and hundreds of MB of temporaries for the run folder's route graphs
/// and rmf/tasks.json at 100 robots).
///
/// The input is the compact text `json.dumps(value, separators=(",", ":"))` (the C encoder,
/// ensure_ascii: pure ASCII, a string's quotes escaped as \"). Outside strings each `,` becomes
/// ",\n" and the next line's indent, each `:` ": ", a non-empty `[`/`{` opens a new line one
/// level deeper and its `]`/`}` closes on a line of its own; empty containers stay `[]`/`{}`:
/// what `json.encoder._make_iterencode` writes with `indent` and its default separators.

#include <string>
#include <string_view>

namespace actmap::execution {

/// Writes the indented form of the compact JSON text `compact` (`indent` spaces a level,
/// >= 0) and a final newline to `path` (created or replaced), in blocks. Throws InputError for
/// text that is not compact JSON of that kind (unbalanced brackets, an unterminated string,
/// whitespace outside strings) and WriteError when the file cannot be written.
void write_indented_json(const std::string& path, std::string_view compact, int indent);

/// The same text as a string (what write_indented_json() writes, without the final newline).
std::string indented_json(std::string_view compact, int indent);

} // namespace actmap::execution
