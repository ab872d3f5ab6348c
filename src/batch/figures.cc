#include "f111/batch/figures.h"

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace f111 {
namespace {

bool crosses(double before, double after, double level, CrossingDirection direction) {
  const bool up = before < level && after >= level;
  const bool down = before > level && after <= level;
  switch (direction) {
    case CrossingDirection::kUp:
      return up;
    case CrossingDirection::kDown:
      return down;
    case CrossingDirection::kEither:
      break;
  }
  return up || down;
}

// The reader of column `name`; throws std::out_of_range for an unknown one
// (as column_value).
decltype(Column::value) column_reader(std::string_view name) {
  for (const Column& column : all_columns()) {
    if (column.name == name) return column.value;
  }
  throw std::out_of_range("no output column named " + std::string(name));
}

std::optional<double> difference(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a || !b) return std::nullopt;
  return *a - *b;
}

}  // namespace

void EventTracker::add(int manoeuvre, double watched, double value) {
  if (done_ || manoeuvre < event_.from_manoeuvre) return;
  if (event_.kind == FigureEvent::Kind::kCrossing) {
    add_crossing(watched, value);
  } else {
    add_extremum(watched, value);
  }
  started_ = true;
  previous_watched_ = watched;
  previous_value_ = value;
}

void EventTracker::add_crossing(double watched, double value) {
  if (!started_) {
    if (watched == event_.level) {
      value_ = value;
      done_ = true;
    }
    return;
  }
  if (!crosses(previous_watched_, watched, event_.level, event_.direction)) return;
  const double weight = (event_.level - previous_watched_) / (watched - previous_watched_);
  value_ = previous_value_ + weight * (value - previous_value_);
  done_ = true;
}

void EventTracker::add_extremum(double watched, double value) {
  const bool maximum = event_.kind == FigureEvent::Kind::kMaximum;
  if (started_ && (maximum ? watched <= extreme_ : watched >= extreme_)) return;
  extreme_ = watched;
  value_ = value;
}

CaseFigures::CaseFigures(const std::vector<MatrixFigure>& figures) : figures_(figures) {
  for (const MatrixFigure& figure : figures_) {
    followed_.push_back(figure.kind == MatrixFigure::Kind::kEvent
                            ? std::optional<Followed>(Followed{EventTracker(figure.at),
                                                               column_reader(figure.at.column),
                                                               column_reader(figure.column)})
                            : std::nullopt);
  }
}

void CaseFigures::add(const Sample& sample) {
  for (std::optional<Followed>& followed : followed_) {
    if (!followed) continue;
    followed->tracker.add(sample.manoeuvre, followed->watched(sample), followed->value(sample));
  }
}

std::vector<std::optional<double>> CaseFigures::values(const FlightSummary& summary) const {
  std::vector<std::optional<double>> values(figures_.size());
  for (std::size_t f = 0; f < figures_.size(); ++f) {
    const MatrixFigure& figure = figures_[f];
    switch (figure.kind) {
      case MatrixFigure::Kind::kManoeuvreEnd:
        for (const ManoeuvreRecord& record : summary.manoeuvres) {
          if (record.index == figure.manoeuvre) {
            values[f] = column_value(record.end, figure.column) * figure.scale;
          }
        }
        break;
      case MatrixFigure::Kind::kEvent:
        if (const auto value = followed_[f]->tracker.value()) values[f] = *value * figure.scale;
        break;
      case MatrixFigure::Kind::kDifference:
        // Declared after both of its figures (parse_matrix), so they are set.
        values[f] = difference(values[figure.difference[0]], values[figure.difference[1]]);
        break;
    }
  }
  return values;
}

}  // namespace f111
