#pragma once

// The figures of an `f111sim tune` output (docs/tuning.md, "Figures"):
// f111sim-plot-gains draws OUT/gains_<loop>.png from OUT/gains.csv, and
// report.md gets a section linking the ones it made.

#include <filesystem>
#include <string>
#include <vector>

namespace f111::app {

struct TuneFigures {
  bool skipped = false;               // --no-plots
  std::vector<std::string> files;     // the figures made, as named in the output folder
  std::vector<std::string> problems;  // why some or all were not made (empty: all were)
};

// Runs f111sim-plot-gains on `out_dir` as a batch runs its plots (found
// beside the executable, f111/batch/report.h), after removing the figures
// an earlier tune left there, so that only this tune's are listed.
TuneFigures make_tune_figures(const std::filesystem::path& out_dir);

// report.md's "Figures" section: a link to each figure made, and why any
// was not.
std::string figures_markdown(const TuneFigures& figures);

// Makes the figures (unless `plots` is false) and rewrites out_dir/report.md
// as `report` and their section. A missing Python or matplotlib, or a
// failing script, is reported on stderr and fails the command (exit 1)
// after everything else is written, as in f111sim batch.
int write_tune_figures(const std::filesystem::path& out_dir, const std::string& report, bool plots);

}  // namespace f111::app
