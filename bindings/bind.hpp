#pragma once
// Shared helpers of the binding files: one bind_<topic>.cpp per topic registers its classes and
// functions on the module; module.cpp calls them in order.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "actmap/grid/occupancy_view.hpp"

#include <memory>
#include <string>
#include <vector>

namespace actmap::bindings {

namespace py = pybind11;

void bind_grid(py::module_& m);
/// actmap.planning.StopToken (and the main thread's id): before every binding whose
/// signature names the token.
void bind_stop_token(py::module_& m);
void bind_actuation(py::module_& m);
void bind_planning(py::module_& m);
void bind_coverage(py::module_& m);
void bind_execution(py::module_& m);

/// A numpy array that views `data` without copying; `owner` keeps the memory alive.
template <typename T>
py::array_t<T> view_array(const std::vector<ssize_t>& shape, const T* data, py::handle owner) {
    return py::array_t<T>(shape, data, owner);
}

/// A read-only numpy view of C++-owned memory: `owner` (the Python object wrapping the C++
/// result) keeps it alive. Writes would silently change the C++ result, hence read-only.
template <typename T>
py::array readonly_view(const py::dtype& dtype, const std::vector<ssize_t>& shape, const T* data,
                        py::handle owner) {
    py::array out(dtype, shape, data, owner);
    out.attr("setflags")(py::arg("write") = false);
    return out;
}

/// Moves a std::vector into a numpy array of the given shape without copying its buffer: the
/// vector is moved onto the heap and owned by a capsule that frees it with the array.
template <typename T>
py::array_t<T> to_numpy(std::vector<T>&& values, const std::vector<ssize_t>& shape) {
    auto* heap = new std::vector<T>(std::move(values));
    py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(shape, heap->data(), owner);
}

/// A checked, C-contiguous numpy bool matrix and the view of it; `array` keeps the buffer alive
/// (it is the caller's array itself when that is already contiguous: no copy).
struct BoolGrid {
    py::array array;
    grid::OccupancyView view;
};

/// Validates `occupied` (numpy ndarray, dtype bool, 2-D, non-empty) under the GIL; throws
/// MapError naming `what` otherwise.
BoolGrid checked_bool_grid(py::handle occupied, const std::string& what);

} // namespace actmap::bindings
