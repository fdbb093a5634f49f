#include "bind.hpp"

namespace actmap::bindings {

void bind_planning(py::module_& /*m*/) {}

} // namespace actmap::bindings
