#pragma once
/// \file
/// Error types of the actmap core.
///
/// Bad input (a missing map file, a negative radius, a malformed PDDL file, ...) throws one of
/// the `InputError` subclasses below; all derive from `std::invalid_argument`, so the Python
/// bindings surface them as `ValueError` subclasses (`actmap.MapError`, ...). Messages name the
/// file, line, robot or key at fault and what was expected. Outcomes of a search that are not
/// input errors ("unsolvable", "limit reached") are results, not exceptions; a file the system
/// refuses to let the library write is a `WriteError`.

#include <cstring>
#include <stdexcept>
#include <string>

namespace actmap {

/// Base of all bad-input errors of the library.
class InputError : public std::invalid_argument {
  public:
    using std::invalid_argument::invalid_argument;
};

/// A map file or occupancy array that cannot be used: missing, unreadable, unknown format, empty.
class MapError : public InputError {
  public:
    using InputError::InputError;
};

/// A robot model that does not fit its map: bad radius, start outside the image or in an obstacle,
/// duplicate name.
class RobotError : public InputError {
  public:
    using InputError::InputError;
};

/// A waypoint-grid parameter out of range (spacing < 1, ...).
class GridError : public InputError {
  public:
    using InputError::InputError;
};

/// PDDL text outside the supported subset or malformed; the message names file, line and column.
class PddlError : public InputError {
  public:
    using InputError::InputError;
};

/// A domain failure of planning that is not bad input (e.g. an internal limit that cannot be met).
class PlanningError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A file the library writes could not be written (disk full, a file-size limit, a quota, no
/// permission): not bad input but the system's refusal, with the file and the errno it gave.
/// The Python bindings raise it as the matching `OSError` subclass, filename set.
class WriteError : public std::runtime_error {
  public:
    WriteError(const std::string& path, int code)
        : std::runtime_error(path + ": " + std::strerror(code)), path_(path), code_(code) {}
    const std::string& path() const noexcept { return path_; }
    int code() const noexcept { return code_; }

  private:
    std::string path_;
    int code_;
};

} // namespace actmap
