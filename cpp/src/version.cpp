#include "actmap/version.hpp"

namespace actmap {

std::string version() { return ACTMAP_VERSION; }

} // namespace actmap
