// Makes the reference tracks of the report's §5 examples (data/tracks/) as
// the report did: the Table 18 flight (data/scenarios/appendix_e.json, a
// level turn then an altitude change and turn) flown with output at 60 Hz,
// then tracks taken from its all.csv (track_from_run):
//   table18_vbh.dat   the run's V, φ and h references (§5.1, Figure 23)
//   table18_vban.dat  the V and φ references with the response a_n (§5.2:
//                     "the normal acceleration response ... was used as an
//                     initial normal acceleration reference")
//   table18_xyh.dat   the response Xe, Ye and h (§5.3: "the resulting
//                     ground track ... is used as a reference")
//
//   make_table18_tracks SCENARIO OUT_DIR [--check SHIPPED_DIR]
// writes the run (OUT_DIR/appendix_e_60hz/) and the tracks into OUT_DIR;
// with --check, exits 1 unless each track is byte-identical to the one in
// SHIPPED_DIR.
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/io/flight_recorder.h"
#include "f111/scenario/scenario.h"
#include "f111/scenario/scenario_flight.h"
#include "f111/track/track.h"

namespace {

namespace fs = std::filesystem;

// The report's references were its program's 60 Hz steps (§5.3's
// eqs. 51-52 difference consecutive points).
constexpr double kTrackRate_hz = 60.0;

class RecordAll : public f111::FlightObserver {
 public:
  explicit RecordAll(const fs::path& dir) : recorder_(dir) {}
  void on_sample(const f111::Sample& sample) override { recorder_.write(sample); }

 private:
  f111::FlightRecorder recorder_;
};

// Flies the scenario at 60 Hz output; returns the all.csv written.
fs::path fly_at_track_rate(const fs::path& scenario_file, const fs::path& run_dir) {
  f111::Scenario scenario = f111::load_scenario(scenario_file);
  scenario.output_rate_hz = kTrackRate_hz;
  scenario.simulation_rate_hz = kTrackRate_hz;
  f111::FlightPlan plan = f111::make_flight_plan(scenario);
  RecordAll recorder(run_dir);
  const f111::FlightSummary summary = f111::fly(plan, recorder);
  if (!summary.ok()) {
    throw f111::ComputationError("the Table 18 flight failed: " + summary.failure->reason);
  }
  return run_dir / "all.csv";
}

// V and φ from the references, a_n from the response.
f111::Track vban_track(const fs::path& all_csv) {
  const f111::Track references = f111::track_from_run(
      all_csv, f111::TrackKind::kVelocityBankNormalAccel, f111::TrackSource::kReferences);
  f111::Track track = f111::track_from_run(all_csv, f111::TrackKind::kVelocityBankNormalAccel,
                                           f111::TrackSource::kResponse);
  track.tas_mps = references.tas_mps;
  track.bank_rad = references.bank_rad;
  f111::validate_track(track);
  return track;
}

std::string track_text(const f111::Track& track) {
  std::ostringstream out;
  f111::write_track(out, track, f111::TrackFileFormat::kFourColumn);
  return out.str();
}

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct NamedTrack {
  std::string file;
  f111::Track track;
};

int run(const fs::path& scenario_file, const fs::path& out_dir, const fs::path* shipped_dir) {
  fs::create_directories(out_dir);
  const fs::path all_csv = fly_at_track_rate(scenario_file, out_dir / "appendix_e_60hz");
  const std::vector<NamedTrack> tracks = {
      {"table18_vbh.dat", f111::track_from_run(all_csv, f111::TrackKind::kVelocityBankAltitude,
                                               f111::TrackSource::kReferences)},
      {"table18_vban.dat", vban_track(all_csv)},
      {"table18_xyh.dat",
       f111::track_from_run(all_csv, f111::TrackKind::kCartesian, f111::TrackSource::kResponse)},
  };
  int mismatches = 0;
  for (const auto& [name, track] : tracks) {
    const std::string text = track_text(track);
    std::ofstream(out_dir / name, std::ios::binary) << text;
    std::cout << fmt::format("{}: {} rows, {:.4f} s\n", (out_dir / name).string(), track.size(),
                             track.duration_s());
    if (shipped_dir != nullptr && file_text(*shipped_dir / name) != text) {
      std::cerr << fmt::format("{} differs from the regenerated {}\n",
                               (*shipped_dir / name).string(), (out_dir / name).string());
      ++mismatches;
    }
  }
  return mismatches == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const bool check = args.size() == 4 && args[2] == "--check";
  if (args.size() != 2 && !check) {
    std::cerr << "usage: make_table18_tracks SCENARIO OUT_DIR [--check SHIPPED_DIR]\n";
    return 2;
  }
  try {
    const fs::path shipped = check ? fs::path(args[3]) : fs::path();
    return run(args[0], args[1], check ? &shipped : nullptr);
  } catch (const f111::InputError& error) {
    std::cerr << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << error.what() << '\n';
    return 1;
  }
}
