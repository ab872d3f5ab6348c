#include "tune_figures.h"

#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "f111/batch/report.h"
#include "f111/common/output_file.h"
#include "f111/tune/tune.h"

namespace f111::app {
namespace {

constexpr const char* kGainsPlotScript = "f111sim-plot-gains";

// The script's file name for a loop's figure (python/f111plot/gains.py).
std::string figure_name(TunedLoop loop) { return fmt::format("gains_{}.png", to_string(loop)); }

}  // namespace

TuneFigures make_tune_figures(const std::filesystem::path& out_dir) {
  // A figure an earlier tune into this folder left would otherwise be listed
  // (and linked) when this run's script fails before redrawing it.
  std::error_code error;
  for (const TunedLoop loop : kTunedLoops) {
    std::filesystem::remove(out_dir / figure_name(loop), error);
  }
  // The script writes to the same standard output: what this process has
  // printed goes first.
  std::cout.flush();
  std::fflush(stdout);
  TuneFigures figures;
  figures.problems = run_plot_scripts({{kGainsPlotScript, {}}}, out_dir);
  const bool script_ok = figures.problems.empty();
  for (const TunedLoop loop : kTunedLoops) {
    if (std::filesystem::is_regular_file(out_dir / figure_name(loop), error)) {
      figures.files.push_back(figure_name(loop));
    } else if (script_ok) {
      figures.problems.push_back(
          fmt::format("{} exited 0 without writing {}", kGainsPlotScript, figure_name(loop)));
    }
  }
  return figures;
}

std::string figures_markdown(const TuneFigures& figures) {
  std::string out = "\n## Figures\n\n";
  if (figures.skipped) return out + "Not made (`--no-plots`).\n";
  if (!figures.files.empty()) {
    out += fmt::format(
        "Each tuned loop's gains against condition: tuned (solid, each condition's optimum "
        "before the schedule's smoothing) and Table 6's (dashed), one colour per sweep, one "
        "column per altitude (`{}`, docs/tuning.md).\n\n",
        kGainsPlotScript);
  }
  for (const std::string& file : figures.files) out += fmt::format("![{}]({})\n\n", file, file);
  for (const std::string& problem : figures.problems) {
    out += fmt::format("Not made: {}.\n", problem);
  }
  return out;
}

int write_tune_figures(const std::filesystem::path& out_dir, const std::string& report,
                       bool plots) {
  TuneFigures figures;
  if (plots) {
    figures = make_tune_figures(out_dir);
  } else {
    figures.skipped = true;
  }
  write_file_atomically(out_dir / "report.md", report + figures_markdown(figures));
  for (const std::string& problem : figures.problems) {
    fmt::print(stderr, "f111sim tune: figures not made: {}\n", problem);
  }
  if (figures.problems.empty()) return kExitOk;
  fmt::print(stderr,
             "f111sim tune: the schedule, conditions.json, gains.csv and report.md in {} are "
             "complete\n",
             out_dir.string());
  return kExitFailure;
}

}  // namespace f111::app
