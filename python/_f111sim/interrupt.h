#pragma once

// Ctrl-C during a long call: the flight polls FlightObserver::stop_requested
// once a step; every kStepsPerPoll steps this takes the GIL and runs
// Python's pending signal handlers (PyErr_CheckSignals). When one raises
// (KeyboardInterrupt for Ctrl-C) the flight ends with status interrupted,
// and once the GIL is back raise_if_interrupted() raises that exception.
// Only the main thread receives signals, so other threads never poll and
// never contend for the GIL.

#include <pybind11/pybind11.h>

namespace f111::python {

namespace py = pybind11;

// Whether the calling thread (holding the GIL) is Python's main thread.
bool on_main_thread();

class InterruptPoll {
 public:
  // A step is some tens of microseconds: 256 steps poll every few
  // milliseconds, at a negligible cost.
  static constexpr long kStepsPerPoll = 256;

  explicit InterruptPoll(bool enabled) : enabled_(enabled) {}
  // Called without the GIL.
  bool requested();
  // Called with the GIL: throws py::error_already_set when a handler raised.
  void raise_if_interrupted() const;

 private:
  bool enabled_;
  long steps_ = 0;
  bool interrupted_ = false;
};

}  // namespace f111::python
