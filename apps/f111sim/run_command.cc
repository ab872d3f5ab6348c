#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acmi_export.h"
#include "command_support.h"
#include "f111/common/error.h"
#include "f111/common/output_file.h"
#include "f111/common/utc_time.h"
#include "f111/io/flight_recorder.h"
#include "f111/io/flightgear_fdm.h"
#include "f111/io/run_folder.h"
#include "f111/io/summary_json.h"
#include "f111/scenario/gain_schedule_file.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/sim/pacer.h"

namespace f111::app {
namespace {

struct RunOptions {
  std::string scenario;
  std::string out_dir = "out";
  std::optional<double> rate_hz;
  std::string data_dir;
  std::string acmi;                // Tacview file written from the outputs after the flight
  std::string flightgear;          // HOST:PORT for native-fdm packets
  std::optional<double> realtime;  // simulated seconds per wall second
  std::string gains;               // "report", "tuned" or a schedule file; empty: the scenario's
  std::string command_line;        // for summary.json's "command"
};

// --gains replaces the scenario's "controller_gains"; a file is named from
// the working directory, where the scenario's own key is relative to it.
void apply_gains_option(const std::string& gains, Scenario& scenario) {
  if (gains.empty()) {
    return;
  }
  if (gains == kReportGainSchedule || gains == kTunedGainSchedule) {
    scenario.controller_gains = gains;
    return;
  }
  const std::filesystem::path file(gains);
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw option_error("--gains", gains, "report, tuned, or the path of a gain schedule file",
                       "no such file");
  }
  scenario.controller_gains = std::filesystem::absolute(file).lexically_normal().string();
}

std::string gain_schedule_line(const GainScheduleIdentity& id) {
  if (id.source.empty()) {
    return fmt::format("Gains: {} (Table 6, built in)\n", id.name);
  }
  return fmt::format("Gains: {} ({}, {})\n", id.name, id.source, id.hash);
}

struct HostPort {
  std::string host;
  int port = 0;
};

HostPort parse_host_port(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  const auto bad = [&text] {
    return option_error("--flightgear", text,
                        "HOST:PORT, a host name or address and a port 1 to 65535");
  };
  if (colon == std::string::npos || colon == 0) {
    throw bad();
  }
  HostPort address{text.substr(0, colon), 0};
  const std::string port = text.substr(colon + 1);
  const auto [end, error] = std::from_chars(port.data(), port.data() + port.size(), address.port);
  if (port.empty() || error != std::errc() || end != port.data() + port.size() ||
      address.port < 1 || address.port > 65535) {
    throw bad();
  }
  // "[::1]:5500": the brackets only delimit an IPv6 address.
  if (address.host.size() > 2 && address.host.front() == '[' && address.host.back() == ']') {
    address.host = address.host.substr(1, address.host.size() - 2);
  }
  return address;
}

std::unique_ptr<FlightGearStream> open_flightgear(const std::string& option,
                                                  const Scenario& scenario) {
  if (option.empty()) {
    return nullptr;
  }
  const HostPort address = parse_host_port(option);
  // reference_time was checked when the scenario was read.
  const double reference_time_s = parse_utc_time_s(scenario.reference_time).value_or(0.0);
  return std::make_unique<FlightGearStream>(address.host, address.port, scenario.origin,
                                            reference_time_s);
}

// The samples fly() publishes for a plan flown to its end: the report's
// sequencing makes a manoeuvre of t_d·rate steps end one step early (its
// last sample is the next one's first), a sample goes out every
// rate/output-rate steps, and the last instant is published too.
struct PlannedOutput {
  std::int64_t samples = 0;
  double duration_s = 0.0;
};
PlannedOutput planned_output(const FlightPlan& plan) {
  const double dt_s = 1.0 / plan.options.simulation_rate_hz;
  std::int64_t steps = 0;
  for (const std::unique_ptr<Manoeuvre>& manoeuvre : plan.manoeuvres) {
    steps += std::max<std::int64_t>(0, std::llround(manoeuvre->duration_s() / dt_s) - 1);
  }
  const std::int64_t every =
      std::llround(plan.options.simulation_rate_hz / plan.options.output_rate_hz);
  return {steps / every + 1 + (steps % every != 0 ? 1 : 0), static_cast<double>(steps) * dt_s};
}

// Unpaced, the packets leave as fast as the flight is computed (Appendix E's
// 801 in a few hundredths of a second): one burst. A receiver with a
// default buffer keeps what it holds plus what it reads meanwhile, and
// nothing tells either side what was lost; so say it once, before flying.
void warn_unpaced_flightgear(const FlightPlan& plan, const std::string& address) {
  const PlannedOutput planned = planned_output(plan);
  if (planned.samples <= kFgDefaultReceiveBufferPackets || planned.duration_s <= 0.0) {
    return;
  }
  fmt::print(stderr,
             "f111sim run: warning: --flightgear {} without --realtime sends the flight's {} "
             "packets ({:g} Hz output over {:.4g} s) as fast as it is computed; a receiver with "
             "the default UDP buffer ({} bytes on Linux) holds {} of them and loses those it "
             "does not read in time, unseen by either side. Pace the run with "
             "--realtime[=FACTOR], lower the scenario's output_rate_hz to {:.3g} Hz or less, "
             "or give the receiver a larger buffer ({})\n",
             address, planned.samples, plan.options.output_rate_hz, planned.duration_s,
             kFgDefaultReceiveBuffer_bytes, kFgDefaultReceiveBufferPackets,
             static_cast<double>(kFgDefaultReceiveBufferPackets - 1) / planned.duration_s,
             doc_reference("visualisation.md"));
}

// The --acmi file's folder must exist, and the file must not be one the
// run writes (all.csv, summary.json, ...) or reads: found before flying
// (exit 2).
void check_acmi_option(const std::string& acmi, const std::filesystem::path& out_dir,
                       const std::string& scenario) {
  if (acmi.empty()) {
    return;
  }
  const std::filesystem::path parent = std::filesystem::path(acmi).parent_path();
  if (std::filesystem::is_directory(acmi) ||
      (!parent.empty() && !std::filesystem::is_directory(parent))) {
    throw option_error("--acmi", acmi, "a file path in an existing folder",
                       "not a writable file location");
  }
  std::vector<std::string> own = run_output_files();
  own.insert(own.end(), {kFolderLockFile, kManifestFile});
  for (const std::string& file : own) {
    if (same_file(acmi, out_dir / file)) {
      throw option_error("--acmi", acmi, "a file the run does not write itself",
                         fmt::format("it is the run's own {}", (out_dir / file).string()));
    }
  }
  if (same_file(acmi, scenario)) {
    throw option_error("--acmi", acmi, "a file the run does not read", "it is the scenario file");
  }
}

// The --acmi file when it is in the run folder: the manifest lists it.
std::optional<std::string> acmi_in_folder(const std::string& acmi,
                                          const std::filesystem::path& out_dir) {
  if (acmi.empty()) return std::nullopt;
  const std::filesystem::path file(acmi);
  const std::filesystem::path parent = file.parent_path().empty() ? "." : file.parent_path();
  if (!same_file(parent, out_dir)) return std::nullopt;
  return file.filename().string();
}

// Whole or not at all (a full disk is an OutputError, exit 1).
void write_summary(const std::filesystem::path& file, const FlightSummary& summary,
                   const nlohmann::json& scenario, const nlohmann::json& extra) {
  nlohmann::json document = to_json(summary, scenario);
  document.update(extra);
  write_file_atomically(file, document.dump(2) + '\n');
}

// The folder's mark while the run is at work, written before any other
// output: a reader (export acmi, the plot scripts, Python) refuses it, and
// after a SIGKILL it says so until a rerun replaces it.
void write_running_summary(const std::filesystem::path& file, const std::string& command,
                           const nlohmann::json& scenario) {
  const nlohmann::json document = {{"status", kRunningStatus},
                                   {"command", command},
                                   {"pid", static_cast<long>(getpid())},
                                   {"scenario", scenario}};
  write_file_atomically(file, document.dump(2) + '\n');
}

// summary.json's "realtime" and "flightgear" blocks, for the options given.
nlohmann::json viewer_json(const RealTimePacer* pacer, const FlightGearStream* flightgear,
                           const std::string& address) {
  nlohmann::json out = nlohmann::json::object();
  if (pacer != nullptr) {
    const PacingReport& r = pacer->report();
    out["realtime"] = {{"factor", r.factor},         {"instants", r.instants},
                       {"max_lag_s", r.max_lag_s},   {"mean_lag_s", r.mean_lag_s},
                       {"sim_time_s", r.sim_time_s}, {"wall_time_s", r.wall_time_s}};
  }
  if (flightgear != nullptr) {
    out["flightgear"] = {{"address", address},
                         {"packets_sent", flightgear->sender().packets_sent()},
                         {"send_errors", flightgear->sender().send_errors()}};
  }
  return out;
}

// Prints the run as the report's program did (§6.4): the trim, the
// simulated time while flying, a flight-condition report at the end of
// each manoeuvre; and records every sample.
class ConsoleRun : public FlightObserver {
 public:
  ConsoleRun(const std::filesystem::path& out_dir, UnitSystem units, FlightGearStream* flightgear,
             Console& console)
      : console_(console),
        recorder_(out_dir),
        units_(units),
        terminal_(isatty(fileno(stderr)) != 0),
        flightgear_(flightgear) {}

  void on_trim(const TrimSummary& trim) override { console_.print(trim.BriefReport(units_)); }
  void on_manoeuvre_start(const ManoeuvreRecord& record) override {
    console_.print(fmt::format("Manoeuvre {} ({}) from {:.4f} s\n", record.index, record.type,
                               record.start_time_s));
  }
  void on_sample(const Sample& sample) override {
    recorder_.write(sample);
    if (flightgear_ != nullptr) {
      flightgear_->send(sample);
    }
  }
  void flush() { recorder_.flush(); }
  void on_progress(double time_s, const ManoeuvreRecord& current) override {
    if (terminal_) {
      fmt::print(stderr, "\rSimulation time {:8.1f} s  manoeuvre {} ({})   ", time_s, current.index,
                 current.type);
    }
  }
  void on_manoeuvre_end(const ManoeuvreRecord& record) override {
    clear_progress();
    console_.print(fmt::format("Manoeuvre {} completed by flight time {:.4f} s\n{}", record.index,
                               record.end_time_s, flight_condition_report(record.end, units_)));
  }
  void on_failure(const FlightFailure& failure) override {
    clear_progress();
    fmt::print(stderr, "f111sim run: flight failed at {:.3f} s (manoeuvre {}): {}\n",
               failure.time_s, failure.manoeuvre, failure.reason);
  }
  bool stop_requested() override { return stop_signal() != 0; }

 private:
  void clear_progress() {
    if (terminal_) {
      fmt::print(stderr, "\r{:60}\r", "");
    }
  }
  Console& console_;
  FlightRecorder recorder_;
  UnitSystem units_;  // the console's only (§UNITS); the files stay SI
  bool terminal_;
  FlightGearStream* flightgear_;  // not owned; nullptr for none
};

// As fast as possible, or each sample at its wall-clock instant.
FlightSummary fly_paced(FlightPlan& plan, FlightObserver& observer,
                        std::optional<RealTimePacer>& pacer) {
  if (!pacer) {
    return fly(plan, observer);
  }
  PacedObserver paced(observer, *pacer);
  return fly(plan, paced);
}

int run(const RunOptions& options) {
  Scenario scenario = load_scenario(options.scenario);
  if (options.rate_hz) {
    if (!output_decimation(*options.rate_hz, scenario.output_rate_hz)) {
      throw option_error(
          "--rate-hz", fmt::format("{:g}", *options.rate_hz),
          fmt::format("a whole multiple of the scenario's output rate "
                      "{:g} Hz, {:g} to {:g} Hz",
                      scenario.output_rate_hz, kMinSimulationRate_hz, kMaxSimulationRate_hz),
          "the output samples would not fall on simulation steps");
    }
    scenario.simulation_rate_hz = *options.rate_hz;
  }
  apply_gains_option(options.gains, scenario);
  const std::filesystem::path out_dir = options.out_dir;
  FlightPlan plan = make_flight_plan(scenario, options.data_dir);
  note_database_source("run", *plan.database);
  check_acmi_option(options.acmi, out_dir, options.scenario);
  const std::unique_ptr<FlightGearStream> flightgear =
      open_flightgear(options.flightgear, scenario);
  std::optional<RealTimePacer> pacer;
  if (options.realtime) {
    pacer.emplace(*options.realtime);
  }
  check_output_dir("--out", out_dir);  // after the plan: bad input creates no output
  if (flightgear && !pacer) {
    warn_unpaced_flightgear(plan, options.flightgear);
  }
  std::vector<std::string> outputs = run_output_files();
  if (const std::optional<std::string> acmi = acmi_in_folder(options.acmi, out_dir)) {
    outputs.push_back(*acmi);
  }
  const FolderLease lease =
      take_output_folder(out_dir, "run", kManifestFile, outputs, LockMode::kExclusive);
  watch_stop_signals();
  write_running_summary(out_dir / "summary.json", options.command_line, scenario.raw);
  Console console("run");
  const FlightSummary summary =
      committing_errors(out_dir / "summary.json", options.command_line, [&] {
        ConsoleRun run(out_dir, scenario.units, flightgear.get(), console);
        FlightSummary flown = fly_paced(plan, run, pacer);
        run.flush();  // a write error fails the run before its summary says ok
        nlohmann::json extra =
            viewer_json(pacer ? &*pacer : nullptr, flightgear.get(), options.flightgear);
        extra["command"] = options.command_line;
        // The folder the tables were read from, or "built-in" (docs/cli.md).
        extra["database_source"] = plan.database->source();
        if (!console.lost().empty()) extra["console_lost"] = console.lost();
        write_summary(out_dir / "summary.json", flown, scenario.raw, extra);
        return flown;
      });
  // After the commit: a failed ACMI file fails the command, not the run's summary.
  if (!options.acmi.empty()) {
    export_run_acmi(out_dir, options.acmi);
  }
  console.print(summary.BriefReport());
  console.print(gain_schedule_line(summary.gain_schedule));
  if (pacer) {
    console.print(pacer->report().BriefReport());
  }
  if (flightgear) {
    console.print(fmt::format("FlightGear: {} packets sent to {} ({} send errors)\n",
                              flightgear->sender().packets_sent(), options.flightgear,
                              flightgear->sender().send_errors()));
  }
  console.print(fmt::format("Outputs in {}\n", out_dir.string()));
  return summary.ok() ? kExitOk : kExitFailure;
}

}  // namespace

void add_run_commands(CLI::App& parent, int* exit_status, const std::string& command_line) {
  const auto [cmd, options] = add_command<RunOptions>(
      parent, exit_status, "run",
      "Trim the aircraft and fly the scenario's manoeuvres; write time histories (all.csv and\n"
      "the report's long/lat/xyz/mass/drag subsets) and summary.json into --out.\n"
      "Exit status 1 if the trim or the flight fails (the outputs so far are kept).\nSee " +
          doc_reference("scenarios.md") + ".",
      run);
  options->command_line = command_line;
  cmd->add_option("scenario", options->scenario, "Scenario file (JSON)")->required();
  cmd->add_option("--out", options->out_dir, "Output folder (created if missing; default out)");
  cmd->add_option("--rate-hz", options->rate_hz,
                  "Simulation rate in Hz (default: the scenario's, normally 60)")
      ->check(finite_range(kMinSimulationRate_hz, kMaxSimulationRate_hz));
  add_data_dir_option(*cmd, options->data_dir);
  cmd->add_option("--flightgear", options->flightgear,
                  "Send FlightGear native-fdm (v24) UDP packets, one a sample, to HOST:PORT\n"
                  "(fgfs --native-fdm=socket,in,60,,PORT,udp --fdm=null)");
  cmd->add_option("--realtime", options->realtime,
                  "Fly with the wall clock, FACTOR simulated seconds per second (default 1;\n"
                  "write --realtime=F or put it after the scenario)")
      ->expected(0, 1)
      ->default_str("1")
      ->check(finite_range(kMinRealTimeFactor, kMaxRealTimeFactor));
  cmd->add_option("--gains", options->gains,
                  "Controller gain schedule: report (Table 6 as printed), tuned (f111sim tune's\n"
                  "for the database) or a schedule file; replaces the scenario's "
                  "controller_gains\n(" +
                      doc_reference("gain_schedules.md") + ")");
  cmd->add_option("--acmi", options->acmi,
                  "Also write a Tacview ACMI 2.2 file of the run (as f111sim export acmi)");
}

}  // namespace f111::app
