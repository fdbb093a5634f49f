#include "bind.hpp"

namespace actmap::bindings {

void bind_grid(py::module_& /*m*/) {}

} // namespace actmap::bindings
