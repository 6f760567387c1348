// discern.InputError: core::InputError in Python, a subclass of ValueError whose str() is the
// message of the command line ("FILE:LINE:COLUMN: field 'FIELD': MESSAGE") and whose attributes
// file, line, column, field and message hold its parts.
#include "core/error.hpp"
#include "python/bindings.hpp"
#include "python/numpy_arrays.hpp"

namespace discern::python {

void bindErrors(py::module_& m) {
  // The type lives as long as the interpreter (a module attribute holds a reference too).
  static py::handle input_error;
  input_error = py::exception<core::InputError>(m, "InputError", PyExc_ValueError);
  m.attr("InputError").attr("__doc__") =
      "Bad input: a malformed file or argument. str() names the file, the line, the column and "
      "the field, as the discern command line does; the attributes file, line, column, field "
      "and message hold the parts (an empty file or a line of 0 when not known).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(input_error)(toStr(e.what()));
      error.attr("file") = toStr(e.file());
      error.attr("line") = e.line();
      error.attr("column") = e.column();
      error.attr("field") = toStr(e.field());
      error.attr("message") = toStr(e.message());
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
}

}  // namespace discern::python
