#pragma once

// The figures of one case (docs/batch.md, "Figures"): end-of-manoeuvre
// values from the flight summary, event values followed sample by sample
// (the flight is not kept in memory), and differences of the two.

#include <optional>
#include <vector>

#include "f111/batch/matrix.h"
#include "f111/io/sample.h"
#include "f111/sim/flight.h"

namespace f111 {

// One event followed through a flight's samples, given in time order.
class EventTracker {
 public:
  explicit EventTracker(FigureEvent event) : event_(std::move(event)) {}

  // A sample: its manoeuvre (1-based), the event column's value and the
  // figure column's value.
  void add(int manoeuvre, double watched, double value);

  // The figure column at the event: between the two samples either side of
  // the first crossing, linearly interpolated in the event column; at the
  // first sample of the largest (smallest) value for an extremum; empty
  // when the samples never cross the level (a window whose first sample is
  // exactly on the level counts as crossing there).
  std::optional<double> value() const { return value_; }

 private:
  void add_crossing(double watched, double value);
  void add_extremum(double watched, double value);

  FigureEvent event_;
  bool started_ = false;
  bool done_ = false;
  double previous_watched_ = 0.0;
  double previous_value_ = 0.0;
  double extreme_ = 0.0;
  std::optional<double> value_;
};

// The figures of one case in matrix order, each in its unit. The event
// figures' columns are looked up once, not per sample.
class CaseFigures {
 public:
  explicit CaseFigures(const std::vector<MatrixFigure>& figures);
  void add(const Sample& sample);
  std::vector<std::optional<double>> values(const FlightSummary& summary) const;

 private:
  // An event figure's tracker and the readers of its watched and figure
  // columns.
  struct Followed {
    EventTracker tracker;
    decltype(Column::value) watched;
    decltype(Column::value) value;
  };
  const std::vector<MatrixFigure>& figures_;
  std::vector<std::optional<Followed>> followed_;  // per figure; set for events
};

}  // namespace f111
