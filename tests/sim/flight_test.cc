#include "f111/sim/flight.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "f111/common/error.h"
#include "f111/io/flight_recorder.h"
#include "f111/io/summary_json.h"
#include "support/model_fixture.h"

namespace f111 {
namespace {

// Holds the controls it started with, or a fixed stick from a given time.
class HoldControls : public Manoeuvre {
 public:
  HoldControls(double duration_s, double stick_lon_after = NAN, double after_s = 0.0)
      : duration_s_(duration_s), stick_lon_after_(stick_lon_after), after_s_(after_s) {}
  std::string type() const override { return "hold"; }
  double duration_s() const override { return duration_s_; }
  void start(const ManoeuvreStart& start) override {
    inputs_ = start.inputs;
    ++starts_;
    start_altitude_m_ = start.state.airframe.altitude_m;
  }
  ManoeuvreCommand step(const ManoeuvreContext& context) override {
    ManoeuvreCommand command;
    command.inputs = inputs_;
    if (!std::isnan(stick_lon_after_) && context.time_s >= after_s_) {
      command.inputs.stick_lon = stick_lon_after_;
    }
    command.references.altitude_m = start_altitude_m_;
    return command;
  }
  ManoeuvreAxes flown_axes() const override { return {.lateral = false, .throttle = false}; }
  std::unique_ptr<Manoeuvre> clone() const override {
    return std::make_unique<HoldControls>(*this);
  }
  int starts_ = 0;

 private:
  double duration_s_;
  double stick_lon_after_;
  double after_s_;
  PilotInputs inputs_;
  double start_altitude_m_ = 0.0;
};

class Collect : public FlightObserver {
 public:
  void on_sample(const Sample& sample) override { samples.push_back(sample); }
  void on_manoeuvre_end(const ManoeuvreRecord& record) override { ends.push_back(record); }
  std::vector<Sample> samples;
  std::vector<ManoeuvreRecord> ends;
};

FlightPlan appendix_e_plan() {
  FlightPlan plan;
  plan.database = test::shipped_database("windtunnel");
  plan.aircraft.sweep_deg = 26.0;
  plan.trim.mass_kg = 30000.0;
  plan.trim.mach = 0.7;
  plan.trim.altitude_ft = 400.0;
  plan.options.output_rate_hz = 10.0;
  return plan;
}

TEST_CASE("manoeuvres are sequenced as the report's: each ends at t0 + t_d - dt") {
  FlightPlan plan = appendix_e_plan();
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(30.0));
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(50.0));
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  REQUIRE(summary.ok());
  REQUIRE(summary.manoeuvres.size() == 2);
  // Appendix E: "Manoeuvre 1 completed by flight time 29.9833 s", "2 ... 79.9667 s".
  CHECK(summary.manoeuvres[0].end_time_s == Approx(1799.0 / 60.0).epsilon(1e-12));
  CHECK(summary.manoeuvres[1].start_time_s == summary.manoeuvres[0].end_time_s);
  CHECK(summary.manoeuvres[1].end_time_s == Approx(4798.0 / 60.0).epsilon(1e-12));
  CHECK(summary.steps == 1799 + 2999);
  // Output at 10 Hz from t = 0, plus the final state.
  REQUIRE(collect.samples.size() >= 2);
  CHECK(collect.samples[0].time_s == 0.0);
  CHECK(collect.samples[1].time_s == Approx(0.1).epsilon(1e-12));
  CHECK(collect.samples.back().time_s == Approx(4798.0 / 60.0).epsilon(1e-12));
  for (std::size_t i = 1; i + 1 < collect.samples.size(); ++i) {
    CHECK(collect.samples[i].time_s - collect.samples[i - 1].time_s == Approx(0.1).epsilon(1e-9));
  }
  // Continuity: the second manoeuvre starts from the first's end state.
  CHECK(collect.ends[0].end.state.airframe.xe_m == summary.manoeuvres[0].end.state.airframe.xe_m);
  // Fixed trim controls: level flight at 237.7 m/s covers 4798/60 s of ground.
  CHECK(summary.manoeuvres[1].end.state.airframe.xe_m ==
        Approx(237.736 * 4798.0 / 60.0).epsilon(1e-3));
}

TEST_CASE("a diverging flight stops with the reason, the time and the state") {
  FlightPlan plan = appendix_e_plan();
  // Full aft stick from 1 s: α climbs past the tables' range.
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(30.0, -1.0, 1.0));
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  REQUIRE_FALSE(summary.ok());
  INFO(summary.failure->reason);
  CHECK_THAT(summary.failure->reason, Catch::Contains("angle of attack"));
  CHECK(summary.failure->time_s > 1.0);
  CHECK(summary.failure->time_s < 30.0);
  CHECK(summary.failure->manoeuvre == 1);
  REQUIRE_FALSE(collect.samples.empty());
  CHECK(collect.samples.back().time_s <= summary.failure->time_s);
  const nlohmann::json j = to_json(summary);
  CHECK(j["status"] == "failed");
  CHECK(j["failure"]["time_s"].get<double>() == summary.failure->time_s);
  CHECK(j["failure"]["state"].contains("alpha_deg"));
}

TEST_CASE("a trim that cannot be found fails the flight before any step") {
  FlightPlan plan = appendix_e_plan();
  plan.trim.mass_kg = 20000.0;
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(10.0));
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  REQUIRE_FALSE(summary.ok());
  CHECK_THAT(summary.failure->reason, Catch::Contains("trim failed"));
  CHECK(collect.samples.empty());
}

TEST_CASE("invalid rates are refused") {
  FlightPlan plan = appendix_e_plan();
  plan.options.output_rate_hz = 7.0;
  Collect collect;
  CHECK_THROWS_AS(fly(plan, collect), InputError);
  plan.options.output_rate_hz = 120.0;
  CHECK_THROWS_WITH(fly(plan, collect), Catch::Contains("output rate"));
}

TEST_CASE("summary JSON carries the trim, each manoeuvre's end state and the look-up counts") {
  FlightPlan plan = appendix_e_plan();
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(2.0));
  Collect collect;
  const FlightSummary summary = fly(plan, collect);
  const nlohmann::json j = to_json(summary, nlohmann::json{{"title", "test"}});
  CHECK(j["status"] == "ok");
  CHECK(j["scenario"]["title"] == "test");
  CHECK(j["trim"]["converged"] == true);
  REQUIRE(j["manoeuvres"].size() == 1);
  CHECK(j["manoeuvres"][0]["type"] == "hold");
  CHECK(j["manoeuvres"][0]["end_state"]["h_ft"].get<double>() == Approx(400.0).margin(0.5));
  CHECK(j["manoeuvres"][0]["end_state"]["alpha_ref_deg"].is_null());
  CHECK(j["out_of_range_lookups"].is_object());
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_CASE("the recorder streams all.csv and the report's subset files") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "f111sim_recorder_test";
  std::filesystem::remove_all(dir);
  FlightPlan plan = appendix_e_plan();
  plan.manoeuvres.push_back(std::make_unique<HoldControls>(1.0));
  class Record : public FlightObserver {
   public:
    explicit Record(const std::filesystem::path& d) : recorder(d) {}
    void on_sample(const Sample& s) override { recorder.write(s); }
    FlightRecorder recorder;
  } record(dir);
  const FlightSummary summary = fly(plan, record);
  REQUIRE(summary.ok());
  record.recorder.flush();  // rows are buffered (flush_every_rows)
  const std::string all = read_file(dir / "all.csv");
  const std::string header = all.substr(0, all.find('\n'));
  for (const char* column : {"t_s",
                             "manoeuvre",
                             "tas_mps",
                             "mach",
                             "qbar_Pa",
                             "alpha_deg",
                             "beta_deg",
                             "gamma_deg",
                             "theta_deg",
                             "phi_deg",
                             "psi_deg",
                             "heading_deg",
                             "p_radps",
                             "q_radps",
                             "r_radps",
                             "an_g",
                             "xe_m",
                             "ye_m",
                             "h_ft",
                             "mass_kg",
                             "fuel_flow_lbph",
                             "throttle",
                             "throttle_lagged",
                             "stick_lon",
                             "stick_lat",
                             "pedal",
                             "elevator_deg",
                             "aileron_deg",
                             "rudder_deg",
                             "spoiler_deg",
                             "thrust_N",
                             "drag_N",
                             "tas_ref_mps",
                             "alpha_ref_deg",
                             "h_ref_ft",
                             "gamma_ref_deg",
                             "phi_ref_deg",
                             "an_ref_g",
                             "heading_ref_deg"}) {
    INFO(column);
    CHECK(header.find(column) != std::string::npos);
  }
  // 1 s at 10 Hz: samples at 0.0 … 0.9 and the end state at 59/60 s.
  CHECK(record.recorder.rows_written() == 11);
  CHECK(std::count(all.begin(), all.end(), '\n') == 12);
  CHECK(all.find(",nan,") != std::string::npos);  // unused references
  for (const char* file : {"long.csv", "lat.csv", "xyz.csv", "mass.csv", "drag.csv"}) {
    INFO(file);
    const std::string text = read_file(dir / file);
    CHECK(std::count(text.begin(), text.end(), '\n') == 12);
  }
  std::filesystem::remove_all(dir);
  CHECK_THROWS_AS(FlightRecorder("/proc/no/such/dir"), InputError);
}

}  // namespace
}  // namespace f111
