// actmap._core: the compiled, private half of the actmap package. python/actmap re-exports a
// typed API over it.

#include "bind.hpp"

#include "actmap/errors.hpp"
#include "actmap/version.hpp"
#include "actmap/worker_threads.hpp"

#include <cstring>

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
    m.doc() = "actmap native core (private: use the actmap package)";
    m.attr("__version__") = actmap::version();
    m.def("worker_threads", &actmap::worker_threads,
          "Threads the core's parallel loops use at most: the hardware threads, at most the CPUs "
          "this process may run on (its affinity), at most ACTMAP_THREADS when that is a "
          "positive integer. Read at each call.");

    // The exception classes are plain Python (actmap._errors), so that the independent
    // validator loads without this module; here each C++ error type is translated to its
    // namesake. Most derived first: a MapError must not be caught as its InputError base.
    // Importing it here also fails loudly at import time if the package is broken, rather
    // than at the first error.
    static py::handle errors = py::module_::import("actmap._errors").release(); // kept for good
    py::register_exception_translator([](std::exception_ptr p) {
        // Messages may quote bytes of a hostile input file: decode with replacement, so that a
        // non-UTF-8 byte never turns a typed error into a UnicodeDecodeError.
        auto raise = [](const char* name, const char* what) {
            py::object message = py::reinterpret_steal<py::object>(
                PyUnicode_DecodeUTF8(what, static_cast<Py_ssize_t>(std::strlen(what)), "replace"));
            PyErr_SetObject(errors.attr(name).ptr(), message.ptr());
        };
        try {
            if (p) {
                std::rethrow_exception(p);
            }
        } catch (const actmap::MapError& e) {
            raise("MapError", e.what());
        } catch (const actmap::RobotError& e) {
            raise("RobotError", e.what());
        } catch (const actmap::GridError& e) {
            raise("GridError", e.what());
        } catch (const actmap::PddlError& e) {
            raise("PddlError", e.what());
        } catch (const actmap::InputError& e) {
            raise("InputError", e.what());
        } catch (const actmap::PlanningError& e) {
            raise("PlanningError", e.what());
        } catch (const actmap::WriteError& e) {
            // OSError(errno, strerror, filename) makes the errno's own subclass, as open() would.
            py::object path =
                py::reinterpret_steal<py::object>(PyUnicode_DecodeFSDefault(e.path().c_str()));
            if (!path)
                return; // the decoding error is set
            py::object error = py::handle(PyExc_OSError)(e.code(), std::strerror(e.code()), path);
            PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
        }
    });

    actmap::bindings::bind_grid(m);
    actmap::bindings::bind_stop_token(m);
    actmap::bindings::bind_actuation(m);
    actmap::bindings::bind_planning(m);
    actmap::bindings::bind_coverage(m);
    actmap::bindings::bind_execution(m);
}
