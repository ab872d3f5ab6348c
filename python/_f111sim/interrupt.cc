#include "interrupt.h"

namespace f111::python {

bool on_main_thread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("get_ident")().equal(threading.attr("main_thread")().attr("ident"));
}

bool InterruptPoll::requested() {
  if (!enabled_ || interrupted_ || ++steps_ % kStepsPerPoll != 0) return interrupted_;
  py::gil_scoped_acquire gil;
  interrupted_ = PyErr_CheckSignals() != 0;
  return interrupted_;
}

void InterruptPoll::raise_if_interrupted() const {
  if (interrupted_) throw py::error_already_set();
}

}  // namespace f111::python
