#include "actmap/actuation/robot_model.hpp"

#include "actmap/errors.hpp"

#include <unordered_set>

namespace actmap::actuation {

namespace {

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

/// wp_<digits>_<digits>, any case: the waypoint naming rule (WaypointGrid::waypoint_name).
bool is_waypoint_name(const std::string& name) {
    if (name.size() < 6 || (name[0] != 'w' && name[0] != 'W') ||
        (name[1] != 'p' && name[1] != 'P') || name[2] != '_') {
        return false;
    }
    std::size_t i = 3;
    for (int part = 0; part < 2; ++part) {
        const std::size_t first = i;
        while (i < name.size() && is_digit(name[i])) {
            ++i;
        }
        if (i == first || (part == 0 && (i == name.size() || name[i++] != '_'))) {
            return false;
        }
    }
    return i == name.size();
}

/// `name` as echoed in a message, cut to 60 characters (a hostile name can be megabytes long).
std::string shown(const std::string& name) {
    return name.size() <= 60 ? name : name.substr(0, 60) + "...";
}

} // namespace

std::string robot_name_problem(const std::string& name) {
    if (name.empty()) {
        return "a robot name must not be empty";
    }
    if (name.size() > kMaxRobotName) {
        return "is " + std::to_string(name.size()) + " characters long (at most " +
               std::to_string(kMaxRobotName) + ")";
    }
    bool pddl = is_letter(name[0]);
    for (std::size_t i = 1; pddl && i < name.size(); ++i) {
        pddl = is_letter(name[i]) || is_digit(name[i]) || name[i] == '_' || name[i] == '-';
    }
    if (!pddl) {
        return "not a PDDL name (a letter, then letters, digits, '_' or '-')";
    }
    if (is_waypoint_name(name)) {
        return "clashes with the waypoint naming scheme wp_<row>_<col>";
    }
    return "";
}

std::string pddl_name(const std::string& name) {
    std::string out = name;
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') {
            c = static_cast<char>(c - 'A' + 'a');
        }
    }
    return out;
}

void check_robot_names(const std::vector<std::string>& names) {
    std::unordered_set<std::string> seen;
    for (const std::string& name : names) {
        const std::string problem = robot_name_problem(name);
        if (!problem.empty()) {
            throw RobotError("robot '" + shown(name) + "': " + problem);
        }
        if (!seen.insert(pddl_name(name)).second) {
            throw RobotError("robot '" + name +
                             "': duplicate robot name (PDDL is case-insensitive)");
        }
    }
}

} // namespace actmap::actuation
