#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "bindings.h"
#include "columns.h"
#include "errors.h"
#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/io/flight_recorder.h"
#include "f111/io/run_folder.h"
#include "f111/io/summary_json.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "interrupt.h"

namespace f111::python {
namespace {

// Collects the samples, writes the usual files when given a folder, and
// ends the flight when Python has a pending signal (Ctrl-C).
class RunObserver : public FlightObserver {
 public:
  RunObserver(const std::filesystem::path& out_dir, InterruptPoll& poll) : poll_(poll) {
    if (!out_dir.empty()) recorder_.emplace(out_dir);
  }
  void on_sample(const Sample& sample) override {
    columns_.add(sample);
    if (recorder_) recorder_->write(sample);
  }
  bool stop_requested() override { return poll_.requested(); }
  ColumnCollector& columns() { return columns_; }

 private:
  ColumnCollector columns_;
  std::optional<FlightRecorder> recorder_;
  InterruptPoll& poll_;
};

Scenario read_scenario(const DocumentArgument& argument) {
  if (argument.is_file) return load_scenario(argument.file);
  return parse_scenario(argument.document, kDictSource);
}

void apply_rate(Scenario& scenario, std::optional<double> rate_hz) {
  if (!rate_hz) return;
  if (!output_decimation(*rate_hz, scenario.output_rate_hz)) {
    throw_argument_error("run", "rate_hz", fmt::format("{:g}", *rate_hz),
                         "a whole multiple of the scenario's output rate, 10 to 1000 Hz");
  }
  scenario.simulation_rate_hz = *rate_hz;
}

// summary.json's "command" for a run from Python.
constexpr const char* kPythonCommand = "f111sim.run (Python)";

// Whole or not at all (docs/robustness.md, "The folder lifecycle").
void write_summary(const std::filesystem::path& file, const nlohmann::json& summary) {
  write_file_atomically(file, summary.dump(2) + '\n');
}

struct RunArguments {
  DocumentArgument scenario;
  std::filesystem::path out_dir;
  std::filesystem::path data_dir;
  std::optional<double> rate_hz;
  std::optional<std::string> gains;  // replaces the scenario's "controller_gains"
};

// As `f111sim run --gains`: a file is named from the working directory.
void apply_gains(Scenario& scenario, const std::optional<std::string>& gains) {
  if (!gains) return;
  if (*gains == kReportGainSchedule || *gains == kTunedGainSchedule) {
    scenario.controller_gains = *gains;
    return;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(*gains, error)) {
    throw_argument_error("run", "gains", *gains,
                         "\"report\", \"tuned\" or the path of a gain schedule file");
  }
  scenario.controller_gains = std::filesystem::absolute(*gains).lexically_normal().string();
}

struct FlownRun {
  nlohmann::json summary;
  std::unique_ptr<RunObserver> observer;
};

// Everything without the GIL: parse, plan, fly, write.
FlownRun fly_scenario(const RunArguments& arguments, InterruptPoll& poll) {
  Scenario scenario = read_scenario(arguments.scenario);
  apply_rate(scenario, arguments.rate_hz);
  apply_gains(scenario, arguments.gains);
  FlightPlan plan = make_flight_plan(scenario, arguments.data_dir);
  // A writer of the folder as `f111sim run` is: the lock, the earlier
  // run's files removed, the running mark before the CSV files.
  std::optional<FolderLease> lease;
  if (!arguments.out_dir.empty()) {
    prepare_out_folder("run", arguments.out_dir);
    lease.emplace(take_folder(arguments.out_dir, "f111sim.run", kManifestFile, run_output_files(),
                              LockMode::kExclusive));
    write_summary(
        arguments.out_dir / "summary.json",
        {{"status", kRunningStatus}, {"command", kPythonCommand}, {"scenario", scenario.raw}});
  }
  auto observer = std::make_unique<RunObserver>(arguments.out_dir, poll);
  const FlightSummary summary = fly(plan, *observer);
  nlohmann::json summary_json = to_json(summary, scenario.raw);
  summary_json["command"] = kPythonCommand;
  // As the CLI's: the folder the tables were read from, or "built-in".
  summary_json["database_source"] = plan.database->source();
  if (!arguments.out_dir.empty()) write_summary(arguments.out_dir / "summary.json", summary_json);
  return {std::move(summary_json), std::move(observer)};
}

py::dict run_scenario(py::handle scenario, py::handle out, py::handle data_dir,
                      std::optional<double> rate_hz, std::optional<std::string> gains) {
  const RunArguments arguments{read_document_argument(scenario), optional_path(out),
                               optional_path(data_dir), rate_hz, std::move(gains)};
  InterruptPoll poll(on_main_thread());
  FlownRun run;
  {
    py::gil_scoped_release release;
    run = fly_scenario(arguments, poll);
  }
  poll.raise_if_interrupted();
  py::dict result;
  result["summary"] = from_json_value(run.summary);
  result["columns"] = run.observer->columns().take_arrays();
  return result;
}

py::list validate_scenario_argument(py::handle scenario) {
  const DocumentArgument argument = read_document_argument(scenario);
  py::list problems;
  try {
    py::gil_scoped_release release;
    read_scenario(argument);
  } catch (const ScenarioError& error) {
    for (const ScenarioProblem& problem : error.problems()) {
      problems.append(make_problem(error.file(), problem));
    }
  }
  return problems;
}

}  // namespace

py::array owning_array(std::vector<double>&& values) {
  auto owner = std::make_unique<std::vector<double>>(std::move(values));
  const std::size_t size = owner->size();
  const double* data = owner->data();
  // From here the capsule owns the vector (NumPy frees it with the array).
  py::capsule capsule(owner.release(),
                      [](void* vector) { delete static_cast<std::vector<double>*>(vector); });
  py::array array(py::dtype::of<double>(), {size}, {sizeof(double)}, data, capsule);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

void bind_run(py::module_& module) {
  module.def("_run", run_scenario, py::arg("scenario"), py::kw_only(), py::arg("out"),
             py::arg("data_dir"), py::arg("rate_hz"), py::arg("gains") = py::none());
  module.def("_validate", validate_scenario_argument, py::arg("scenario"));
  py::list names;
  for (const Column& column : all_columns()) names.append(py::str(std::string(column.name)));
  module.attr("ALL_COLUMNS") = py::tuple(names);
}

}  // namespace f111::python
