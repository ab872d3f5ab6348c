#pragma once

// A scenario matrix (docs/batch.md): a base scenario and axes that vary
// parts of it by RFC 6901 JSON pointer, expanded into the cases of a batch
// run as the full product of the axes, narrowed by include-only and exclude
// rules, and split into shards for job schedulers.

#include <array>
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "f111/scenario/scenario_problem.h"

namespace f111 {

// One axis. A pointer axis puts each of `values` at `pointer`; a patch axis
// (linked: several fields that vary together) applies each of `values`, an
// object {pointer: value, ...}, as a whole. `labels` name the values in
// case ids, rules and the index (by default the value's text, or 1, 2, ...
// for patches).
struct MatrixAxis {
  std::string name;
  std::string pointer;  // empty for a patch axis
  std::vector<nlohmann::json> values;
  std::vector<std::string> labels;
  bool is_patch() const { return pointer.empty(); }
};

// A rule matches a case when, for every axis it names, the case's label on
// that axis is one of the listed labels.
struct MatrixRule {
  struct Term {
    std::size_t axis = 0;
    std::vector<std::string> labels;
  };
  std::vector<Term> terms;
};

// Whether `rule` matches a case with `labels` (one per axis).
bool rule_matches(const MatrixRule& rule, const std::vector<std::string>& labels);

// Where an event figure is taken: the first sample pair where `column`
// crosses `level` (the figure linearly interpolated between them), or the
// sample where `column` is largest or smallest; only samples of manoeuvre
// `from_manoeuvre` (1-based) and later count, every sample when it is 0.
enum class CrossingDirection { kEither, kUp, kDown };
struct FigureEvent {
  enum class Kind { kCrossing, kMaximum, kMinimum };
  Kind kind = Kind::kCrossing;
  std::string column;
  double level = 0.0;
  CrossingDirection direction = CrossingDirection::kEither;
  int from_manoeuvre = 0;
};

// A figure of the index (docs/batch.md, "Figures"): `column` (an all.csv
// column) at the end of manoeuvre `manoeuvre` (1-based), or at an event, or
// the difference of two figures declared before it. `units` is the
// column's own unit (its name's suffix) unless the matrix converts it;
// `scale` takes the column's value to `units`.
struct MatrixFigure {
  enum class Kind { kManoeuvreEnd, kEvent, kDifference };
  std::string name;
  Kind kind = Kind::kManoeuvreEnd;
  std::string column;
  int manoeuvre = 1;
  FigureEvent at;
  std::array<std::size_t, 2> difference{};  // figures[first] - figures[second]
  std::string units;
  double scale = 1.0;
};

// A report table (OUT/<name>.csv and .md) of index figures: one row per
// label of `rows_axis`, and per cell figure one column per label of
// `columns_axis`. `where` fixes every other axis to one label.
struct MatrixTable {
  struct Cell {
    std::size_t figure = 0;
    std::string heading;
  };
  std::string name;
  std::string title;
  std::size_t rows_axis = 0;
  std::size_t columns_axis = 0;
  std::vector<Cell> cells;
  MatrixRule where;
  int digits = 1;
};

// A plotting script run after the tables with the output folder as its
// first argument: a file name found next to the f111sim executable or in
// the source tree's scripts/ folder (docs/batch.md, "Plots").
struct MatrixPlot {
  std::string script;
  std::vector<std::string> args;
};

struct Matrix {
  std::filesystem::path source;       // the matrix file
  std::filesystem::path base_source;  // the base scenario's file (the matrix file when inline)
  std::string title;
  nlohmann::json base;
  std::vector<MatrixAxis> axes;
  std::vector<MatrixRule> include_only;  // empty: every combination
  std::vector<MatrixRule> exclude;
  std::vector<MatrixFigure> figures;
  std::vector<MatrixTable> tables;
  std::vector<MatrixPlot> plots;
};

struct BatchCase {
  int ordinal = 0;  // 1-based position among all the matrix's cases (any shard)
  std::string id;   // ordinal and labels, safe as a folder name: "007-2-C"
  std::vector<std::size_t> value_index;  // per axis
  std::vector<std::string> labels;       // per axis
  nlohmann::json scenario;               // the base with the case's values applied
};

// Every problem of the matrix document at once: unknown keys, bad types,
// pointers that do not resolve in the base (naming the axis and pointer),
// unknown labels in rules, figures naming an unknown column, and every
// generated case's scenario problems (validate_scenario, each message naming
// the case). `source` is the matrix file: a relative base is read from its
// folder.
std::vector<ScenarioProblem> validate_matrix(const nlohmann::json& document,
                                             const std::filesystem::path& source);

// The matrix's structure only (not the generated cases); throws
// ScenarioError (an InputError) listing every structural problem.
Matrix parse_matrix(const nlohmann::json& document, const std::filesystem::path& source);

// Reads, checks (validate_matrix, cases included) and parses a matrix file;
// throws ScenarioError with every problem. With `check_cases` false only
// the file's JSON and the matrix's structure are checked (parse_matrix), so
// that an invalid generated scenario fails its case only.
Matrix load_matrix(const std::filesystem::path& file, bool check_cases = true);

// The cases in product order (the last axis varies fastest), kept when they
// match some include-only rule (or there are none) and no exclude rule.
std::vector<BatchCase> expand_cases(const Matrix& matrix);

// The case ids of a matrix for messages and the index: zero-padded ordinal
// and labels with anything outside [A-Za-z0-9._+] replaced by '_'.
std::string make_case_id(int ordinal, int ordinal_width, const std::vector<std::string>& labels);

// Slice K of N (1-based): the cases whose position in the list is K-1
// modulo N (round-robin, so that slow neighbours of the product are spread
// over the shards).
struct Shard {
  int index = 1;
  int count = 1;
};

// At most as many shards as a matrix may have cases (and --merge joins as
// many as --shard can make).
inline constexpr int kMaxShards = 100000;

// "K/N" with 1 <= K <= N <= kMaxShards; throws InputError (source "command
// line", field `option`) otherwise.
Shard parse_shard(std::string_view text, std::string_view option = "--shard");

std::vector<BatchCase> select_shard(const std::vector<BatchCase>& cases, Shard shard);

}  // namespace f111
