#include "actmap/planning/pddl/pddl_source.hpp"

#include "actmap/errors.hpp"
#include "actmap/regular_file.hpp"

#include <fstream>
#include <sstream>

namespace actmap::planning {

PddlSource PddlSource::from_file(const std::string& path) {
    refuse_special_file<PddlError>(path, "PDDL file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw PddlError(path + ": cannot open PDDL file");
    std::ostringstream text;
    text << in.rdbuf();
    return PddlSource{text.str(), path};
}

PddlSource PddlSource::from_text(std::string text, std::string name) {
    return PddlSource{std::move(text), std::move(name)};
}

} // namespace actmap::planning
