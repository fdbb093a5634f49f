#pragma once
// Checked conversion of Python arguments for the geometry bindings. pybind11's own conversion of
// an `int` parameter answers a string or a 2**40 with a TypeError listing every overload
// ("incompatible function arguments"); these take the argument as an object and throw the
// typed error of the topic instead, naming the argument and what it must be.

#include <pybind11/pybind11.h>

#include <cmath>
#include <limits>
#include <string>

namespace actmap::bindings {

namespace py = pybind11;

/// A short repr of `value` for messages (hostile values can be megabytes long).
inline std::string short_repr(py::handle value) {
    std::string text = py::repr(value);
    if (text.size() > 60) {
        text = text.substr(0, 55) + "... (" + std::to_string(text.size()) + " chars)";
    }
    return text;
}

/// `value` as an integer in [lo, hi] (bool refused, numpy integers accepted); throws Error
/// naming `what` otherwise.
template <typename Error>
long long checked_integer(py::handle value, const std::string& what, long long lo, long long hi) {
    if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr())) {
        throw Error(what + " must be an integer, got " + short_repr(value));
    }
    const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
    if (!index) {
        PyErr_Clear();
        throw Error(what + " must be an integer, got " + short_repr(value));
    }
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(index.ptr(), &overflow);
    if (overflow != 0 || v < lo || v > hi) {
        throw Error(what + " " + short_repr(value) + " is out of range [" + std::to_string(lo) +
                    ", " + std::to_string(hi) + "]");
    }
    return v;
}

/// `value` as a 32-bit int (the geometry's pixel and cell type).
template <typename Error> int checked_int(py::handle value, const std::string& what) {
    return static_cast<int>(checked_integer<Error>(value, what, std::numeric_limits<int>::min(),
                                                   std::numeric_limits<int>::max()));
}

/// `value` as a real number (int or float, numpy scalars too; bool and strings refused). Finite
/// unless `allow_non_finite`.
template <typename Error>
double checked_double(py::handle value, const std::string& what, bool allow_non_finite = false) {
    if (PyBool_Check(value.ptr()) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) ||
        (!PyFloat_Check(value.ptr()) && !PyIndex_Check(value.ptr()) &&
         !py::hasattr(value, "__float__"))) {
        throw Error(what + " must be a number, got " + short_repr(value));
    }
    const double v = PyFloat_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
        PyErr_Clear();
        throw Error(what + " must be a number that fits a double, got " + short_repr(value));
    }
    if (!allow_non_finite && !std::isfinite(v)) {
        throw Error(what + " must be a finite number, got " + short_repr(value));
    }
    return v;
}

} // namespace actmap::bindings
