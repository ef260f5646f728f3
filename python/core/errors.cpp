// The library's errors as the package's exception classes (python/torslip/_errors.py), so that an
// InputError raised in Python carries the same file, line, column and key as the program prints.
#include <exception>

#include "bindings.hpp"
#include "torslip/errors.hpp"

namespace py = pybind11;

namespace torslip::python {

namespace {

// Raises the package's class `name` with the C++ error's message and the extra arguments.
template <class... Args>
void raise(const char* name, const std::exception& e, Args&&... args) {
  const py::object cls = py::module_::import("torslip._errors").attr(name);
  const py::object error = cls(e.what(), std::forward<Args>(args)...);
  PyErr_SetObject(cls.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise("InputError", e, e.mark().file, e.mark().line, e.mark().column, e.key());
    } catch (const SolverError& e) {
      raise("SolverError", e);
    }
  });
}

}  // namespace torslip::python
