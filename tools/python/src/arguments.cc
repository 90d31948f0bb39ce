#include "arguments.h"

#include "agpush/base/numbers.h"

namespace agpush::python {
namespace {

[[noreturn]] void WrongType(const py::handle& value, const std::string& name, const char* expected) {
  throw py::type_error(name + ": expected " + expected + ", got " +
                       py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>() + " " +
                       py::repr(value).cast<std::string>());
}

}  // namespace

template <typename T>
T IntegerArgument(const py::handle& value, const std::string& name) {
  // numpy's integer scalars are not PyLong but offer __index__.
  if (PyBool_Check(value.ptr()) || !PyIndex_Check(value.ptr())) WrongType(value, name, "an integer");
  const py::int_ whole = py::reinterpret_steal<py::int_>(PyNumber_Index(value.ptr()));
  if (!whole) throw py::error_already_set();
  return base::ParseInteger<T>(py::str(static_cast<py::handle>(whole)).cast<std::string>(), name);
}

template int IntegerArgument<int>(const py::handle&, const std::string&);
template std::int64_t IntegerArgument<std::int64_t>(const py::handle&, const std::string&);
template std::uint64_t IntegerArgument<std::uint64_t>(const py::handle&, const std::string&);

std::optional<std::uint64_t> OptionalSeed(const py::handle& value, const std::string& name) {
  if (value.is_none()) return std::nullopt;
  return IntegerArgument<std::uint64_t>(value, name);
}

bool BoolArgument(const py::handle& value, const std::string& name) {
  if (!PyBool_Check(value.ptr())) WrongType(value, name, "True or False");
  return value.cast<bool>();
}

std::string StringArgument(const py::handle& value, const std::string& name) {
  if (!PyUnicode_Check(value.ptr())) WrongType(value, name, "a str");
  return value.cast<std::string>();
}

std::vector<std::string> StringListArgument(const py::handle& value, const std::string& name) {
  if (!PyList_Check(value.ptr()) && !PyTuple_Check(value.ptr())) WrongType(value, name, "a list of str");
  std::vector<std::string> out;
  for (const py::handle item : value) out.push_back(StringArgument(item, name));
  return out;
}

}  // namespace agpush::python
