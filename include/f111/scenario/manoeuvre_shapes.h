#pragma once

// The "manoeuvres" array of a scenario file. Each entry is an object with
// "type" (a name of manoeuvre_type_names()) and the design parameters of
// that manoeuvre, keyed exactly as the spec struct's fields (visit_fields
// in f111/manoeuvre/specs.h). The key set, value types and required keys
// come from visit_fields; ranges and the report's consistency rules come
// from check_spec, whose problems are given the JSON pointer of the field.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "f111/manoeuvre/specs.h"
#include "f111/scenario/scenario_problem.h"

namespace f111 {

// Reads every entry of the array at `pointer` (already checked to be an
// array). A well-formed entry is appended to `out` and checked with
// check_spec; an entry with a problem in its keys or value types is
// reported and not checked further (its spec would hold stand-in values).
// When `pointers` is given it receives the JSON pointer of each spec
// appended to `out`.
void read_manoeuvres(const nlohmann::json& array, const std::string& pointer,
                     std::vector<ManoeuvreSpec>& out, std::vector<ScenarioProblem>& problems,
                     std::vector<std::string>* pointers = nullptr);

// Reads the track of every general manoeuvre of `specs` (whose entries are
// at `pointers`), its track_file relative to the folder of `source`, into
// the spec. A file read_track rejects is a problem at ".../track_file" with
// the reader's message (file, line); a track the spec does not fit (kind,
// duration_s) one at the field.
void load_general_tracks(std::vector<ManoeuvreSpec>& specs,
                         const std::vector<std::string>& pointers,
                         const std::filesystem::path& source,
                         std::vector<ScenarioProblem>& problems);

// The folder-relative path of a general manoeuvre's track: track_file
// against the folder of `source` (unchanged when absolute).
std::filesystem::path resolved_track_file(const std::string& track_file,
                                          const std::filesystem::path& source);

// Reads one entry; nothing when it has any problem.
std::optional<ManoeuvreSpec> read_manoeuvre(const nlohmann::json& entry, const std::string& pointer,
                                            std::vector<ScenarioProblem>& problems);

// check_spec's problems with JSON pointers under `pointer`.
std::vector<ScenarioProblem> spec_problems_at(const ManoeuvreSpec& spec,
                                              const std::string& pointer);

// JSON Schema definitions: "manoeuvre" (one entry, dispatching on "type"
// to the others) and one per manoeuvre type, named as the type; to be put
// in the document's "$defs".
nlohmann::json manoeuvre_schema_definitions();

// What a field of a manoeuvre means, for the schema and the docs (empty
// if the field has no description, which a test forbids).
std::string manoeuvre_field_description(std::string_view type_name, std::string_view field);

}  // namespace f111
