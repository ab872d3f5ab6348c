#pragma once

// A scenario matrix (docs/batch.md): a base scenario and axes that vary
// parts of it by RFC 6901 JSON pointer, expanded into the cases of a batch
// run as the full product of the axes, narrowed by include-only and exclude
// rules, and split into shards for job schedulers.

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

// An end-of-manoeuvre figure of the index: `column` (an all.csv column) of
// the state manoeuvre `manoeuvre` (1-based) ended in.
struct MatrixFigure {
  std::string name;
  int manoeuvre = 1;
  std::string column;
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
// throws ScenarioError with every problem.
Matrix load_matrix(const std::filesystem::path& file);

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

// "K/N" with 1 <= K <= N; throws InputError (source "command line", field
// `option`) otherwise.
Shard parse_shard(std::string_view text, std::string_view option = "--shard");

std::vector<BatchCase> select_shard(const std::vector<BatchCase>& cases, Shard shard);

}  // namespace f111
