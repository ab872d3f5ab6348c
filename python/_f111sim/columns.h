#pragma once

// The samples of a flight as one array per all.csv column (all_columns()
// of f111/io/sample.h), for run results and a Flight's history.

#include <span>
#include <string>
#include <vector>

#include "bindings.h"
#include "f111/io/sample.h"

namespace f111::python {

class ColumnCollector {
 public:
  ColumnCollector() : columns_(all_columns()), values_(columns_.size()) {}
  void add(const Sample& sample) {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      values_[i].push_back(columns_[i].value(sample));
    }
  }
  // Read-only arrays that take the collected values (no copy), leaving the
  // collector empty; needs the GIL.
  py::dict take_arrays() {
    py::dict arrays;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      arrays[py::str(std::string(columns_[i].name))] = owning_array(std::move(values_[i]));
      values_[i].clear();
    }
    return arrays;
  }
  void clear() {
    for (std::vector<double>& values : values_) values.clear();
  }
  // Read-only copies, the collector keeps its values; needs the GIL.
  py::dict copy_arrays() const {
    py::dict arrays;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      arrays[py::str(std::string(columns_[i].name))] =
          owning_array(std::vector<double>(values_[i]));
    }
    return arrays;
  }

 private:
  std::span<const Column> columns_;
  std::vector<std::vector<double>> values_;
};

}  // namespace f111::python
