#pragma once
// Python values given as options, checked the way the CLI checks its flags:
// a value of the wrong type is a TypeError naming the option (not
// pybind11's cast error with its build hints), a whole number outside its
// type's range a ValueError "<name>: '<value>' is out of range [min, max]".

#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace agpush::python {

namespace py = pybind11;

/// A Python int (not a bool) that fits T.
template <typename T>
T IntegerArgument(const py::handle& value, const std::string& name);

extern template int IntegerArgument<int>(const py::handle&, const std::string&);
extern template std::int64_t IntegerArgument<std::int64_t>(const py::handle&, const std::string&);
extern template std::uint64_t IntegerArgument<std::uint64_t>(const py::handle&, const std::string&);

/// None, or a seed in [0, 2^64 - 1].
std::optional<std::uint64_t> OptionalSeed(const py::handle& value, const std::string& name);

bool BoolArgument(const py::handle& value, const std::string& name);
std::string StringArgument(const py::handle& value, const std::string& name);
/// A list or tuple of str.
std::vector<std::string> StringListArgument(const py::handle& value, const std::string& name);

}  // namespace agpush::python
