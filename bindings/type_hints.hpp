#pragma once
// Python values that a binding checks itself, typed for the stub. The bindings take some
// arguments as plain objects so that a wrong one raises actmap's named error (naming the
// argument and what it must be) instead of pybind11's "incompatible function arguments";
// `Hinted<Name>` is such an object that accepts any value, as py::object does, but shows
// `Name` as its type in signatures, so that pybind11-stubgen writes a typed _core.pyi.

#include <pybind11/pybind11.h>

namespace actmap::bindings {

namespace py = pybind11;

/// A Python object shown in signatures as the type `Name::name`.
template <typename Name> class Hinted : public py::object {
  public:
    using py::object::object;
    Hinted() = default;
    /// Any value loads: the binding's own checks refuse the wrong ones, by name.
    static bool check_(py::handle) { return true; }
};

namespace hint {
struct Int {
    static constexpr auto name = py::detail::const_name("typing.SupportsIndex");
};
struct Float {
    static constexpr auto name = py::detail::const_name("float");
};
struct OptionalFloat {
    static constexpr auto name = py::detail::const_name("float | None");
};
struct BoolArray {
    static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike");
};
struct OptionalBoolArray {
    static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike | None");
};
struct Path {
    static constexpr auto name = py::detail::const_name("str | os.PathLike[str]");
};
struct Pair {
    static constexpr auto name = py::detail::const_name("tuple[float, float]");
};
struct Robots {
    static constexpr auto name =
        py::detail::const_name("collections.abc.Sequence[actmap.RobotModel]");
};
struct Maps {
    static constexpr auto name = py::detail::const_name("collections.abc.Sequence[ActuationMap]");
};
struct Names {
    static constexpr auto name = py::detail::const_name("collections.abc.Sequence[str] | None");
};
struct Cells {
    static constexpr auto name = py::detail::const_name("numpy.typing.ArrayLike | None");
};
struct KnownMasks {
    static constexpr auto name =
        py::detail::const_name("collections.abc.Sequence[tuple[numpy.typing.NDArray[numpy.bool_], "
                               "numpy.typing.NDArray[numpy.bool_]] | None] | None");
};
} // namespace hint

using PyInt = Hinted<hint::Int>;
using PyFloat = Hinted<hint::Float>;
using PyOptionalFloat = Hinted<hint::OptionalFloat>;
using PyBoolArray = Hinted<hint::BoolArray>;
using PyOptionalBoolArray = Hinted<hint::OptionalBoolArray>;
using PyPath = Hinted<hint::Path>;
using PyPair = Hinted<hint::Pair>;
using PyRobots = Hinted<hint::Robots>;
using PyMaps = Hinted<hint::Maps>;
using PyNames = Hinted<hint::Names>;
using PyCells = Hinted<hint::Cells>;
using PyKnownMasks = Hinted<hint::KnownMasks>;

} // namespace actmap::bindings

namespace pybind11::detail {
template <typename Name> struct handle_type_name<actmap::bindings::Hinted<Name>> {
    static constexpr auto name = Name::name;
};
} // namespace pybind11::detail
