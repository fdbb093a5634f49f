// actmap._core: the compiled, private half of the actmap package. python/actmap re-exports a
// typed API over it.

#include "bind.hpp"

#include "actmap/errors.hpp"
#include "actmap/version.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
    m.doc() = "actmap native core (private: use the actmap package)";
    m.attr("__version__") = actmap::version();

    // One Python exception class per C++ error type; every bad-input error is a ValueError.
    // pybind11 tries translators in reverse registration order, so bases go first.
    py::register_exception<actmap::InputError>(m, "InputError", PyExc_ValueError);
    py::object input_error = m.attr("InputError");
    py::register_exception<actmap::MapError>(m, "MapError", input_error);
    py::register_exception<actmap::RobotError>(m, "RobotError", input_error);
    py::register_exception<actmap::GridError>(m, "GridError", input_error);
    py::register_exception<actmap::PddlError>(m, "PddlError", input_error);
    py::register_exception<actmap::PlanningError>(m, "PlanningError", PyExc_RuntimeError);

    actmap::bindings::bind_grid(m);
    actmap::bindings::bind_actuation(m);
    actmap::bindings::bind_planning(m);
    actmap::bindings::bind_coverage(m);
}
