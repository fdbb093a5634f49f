#pragma once

#include <string>

namespace actmap {

/// The library's version, "MAJOR.MINOR.PATCH".
std::string version();

} // namespace actmap
