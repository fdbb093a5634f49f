#include "actmap/planning/search/search_result.hpp"

namespace actmap::planning {

const char* to_string(SearchStatus status) {
    switch (status) {
    case SearchStatus::solved:
        return "solved";
    case SearchStatus::unsolvable:
        return "unsolvable";
    case SearchStatus::limit_reached:
        return "limit_reached";
    }
    return "limit_reached";
}

} // namespace actmap::planning
