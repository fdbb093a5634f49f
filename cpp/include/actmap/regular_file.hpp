#pragma once
/// \file
/// Refusing a path that is not a regular file before it is opened: reading a FIFO blocks until
/// someone writes to it (forever, most often), and a device may never end. Every reader of an
/// input file (map image, map yaml and the image it names, Moving AI map, PDDL file) asks this
/// first, so that such a path is a one-line error instead of a hang.

#include <filesystem>
#include <string>
#include <system_error>

namespace actmap {

/// Throws `Error(path + ": not a regular file ...")` when `path` exists (symlinks followed) and
/// is neither a regular file nor a directory (a FIFO, socket or device). A missing path or a
/// directory is left to the caller's own, more specific message.
template <typename Error>
void refuse_special_file(const std::string& path, const std::string& what) {
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status) || std::filesystem::is_directory(status) ||
        std::filesystem::is_regular_file(status)) {
        return;
    }
    throw Error(path + ": not a regular file (a FIFO, socket or device), not read as a " + what);
}

} // namespace actmap
