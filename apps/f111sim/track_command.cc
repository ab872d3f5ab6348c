#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "command_support.h"
#include "f111/common/error.h"
#include "f111/track/track.h"

namespace f111::app {
namespace {

struct TrackOptions {
  std::string from_run;
  std::string from_waypoints;
  std::string check;
  std::string kind;
  std::string source = "references";
  std::string out;
  std::string format;
  double rate_hz = 0.0;
};

TrackKind parse_kind(const std::string& name) {
  const std::optional<TrackKind> kind = track_kind_from_name(name);
  if (!kind) {
    throw option_error("--kind", name, "vbh, vban, xyh");
  }
  return *kind;
}

TrackSource parse_source(const std::string& name) {
  if (name == "references") {
    return TrackSource::kReferences;
  }
  if (name == "response") {
    return TrackSource::kResponse;
  }
  throw option_error("--source", name, "references, response");
}

// --format, or else the extension of --out: .csv is CSV, anything else the
// report's four-column format.
TrackFileFormat output_format(const TrackOptions& options) {
  if (options.format.empty()) {
    return std::filesystem::path(options.out).extension() == ".csv" ? TrackFileFormat::kCsv
                                                                    : TrackFileFormat::kFourColumn;
  }
  const std::optional<TrackFileFormat> format = track_file_format_from_name(options.format);
  if (!format) {
    throw option_error("--format", options.format, "dat, csv");
  }
  return *format;
}

void print_summary(const std::string& file, const Track& track) {
  std::cout << file << ": valid " << track_kind_name(track.kind) << " track, " << track.size()
            << " points, duration " << track.duration_s() << " s\n";
}

int write_output(const TrackOptions& options, const Track& track) {
  if (options.out.empty()) {
    throw option_error("--out", "", "the track file to write");
  }
  const TrackFileFormat format = output_format(options);
  std::ofstream out(options.out);
  if (!out) {
    throw option_error("--out", options.out, "a writable file", "cannot open for writing");
  }
  write_track(out, track, format);
  out.close();
  if (!out) {
    std::cerr << "f111sim track: writing " << options.out << " failed\n";
    return kExitFailure;
  }
  print_summary(options.out, track);
  return kExitOk;
}

int run_track(const TrackOptions& options) {
  if (options.from_run.empty() && options.from_waypoints.empty() && options.check.empty()) {
    throw CLI::ValidationError("track", "give --from-run, --from-waypoints or --check");
  }
  const TrackKind kind = parse_kind(options.kind);
  if (!options.check.empty()) {
    print_summary(options.check, read_track(options.check, kind));
    return kExitOk;
  }
  if (!options.from_run.empty()) {
    return write_output(options,
                        track_from_run(options.from_run, kind, parse_source(options.source)));
  }
  const Track waypoints = read_waypoints(options.from_waypoints, kind);
  return write_output(options, track_from_waypoints(waypoints, options.rate_hz));
}

}  // namespace

void add_track_command(CLI::App& parent, int* exit_status) {
  const auto [cmd, options] = add_command<TrackOptions>(
      parent, exit_status, "track",
      "Make or check a reference track for a general manoeuvre (report §5): from an earlier\n"
      "run's all.csv (--from-run), from sparse waypoints smoothed by a quintic spline\n"
      "(--from-waypoints, --rate-hz), or check a track file (--check). Formats: the report's\n"
      "four-column free format (dat) or CSV with a header.\n"
      "Exit status 2 for a bad file or option, with the file and line in the message.\nSee " +
          doc_reference("tracks.md") + ".",
      run_track);
  auto* from_run =
      cmd->add_option("--from-run", options->from_run, "all.csv of an earlier f111sim run");
  auto* from_waypoints = cmd->add_option("--from-waypoints", options->from_waypoints,
                                         "Waypoint file (same formats as tracks)");
  auto* check = cmd->add_option("--check", options->check, "Track file to validate");
  from_run->excludes(from_waypoints)->excludes(check);
  from_waypoints->excludes(check);
  cmd->add_option("--kind", options->kind,
                  "Track kind: vbh (V, bank, h), vban (V, bank, an), "
                  "xyh (Xe, Ye, h)")
      ->required();
  auto* source = cmd->add_option("--source", options->source,
                                 "With --from-run: references (the run's reference columns "
                                 "where set, else the response; default) or response");
  source->needs(from_run);
  cmd->add_option("--out", options->out, "Track file to write");
  cmd->add_option("--format", options->format,
                  "Output format: dat (four-column) or csv (default: csv if --out ends in "
                  ".csv, else dat)");
  auto* rate = cmd->add_option("--rate-hz", options->rate_hz,
                               "With --from-waypoints: sample rate of the track in Hz");
  rate->needs(from_waypoints);
  from_waypoints->needs(rate);
}

}  // namespace f111::app
