#include "bind.hpp"

namespace actmap::bindings {

void bind_actuation(py::module_& /*m*/) {}

} // namespace actmap::bindings
