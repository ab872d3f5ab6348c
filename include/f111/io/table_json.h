#pragma once

// The JSON-value side of the "f111sim-tables/1" files (docs/tables.md), kept
// out of database/table.h and table_io.h so that the core's headers carry no
// JSON library: parsing an already-read document, the document as a JSON
// value, and a TableSet's metadata as a JSON object. Part of the full
// f111sim::f111sim target (the functions themselves live with the rest of
// the table reader, in src/database/table_io.cc).

#include <nlohmann/json.hpp>
#include <string>

#include "f111/database/table.h"
#include "f111/database/table_io.h"

namespace f111 {

// Validates an already-parsed document; source_name names it in errors.
TableSet parse_table_set(const nlohmann::json& j, const std::string& source_name);

// The document as JSON (same content as the text save_table_set writes).
nlohmann::json to_json(const TableSet& set);

// The file's free-form "metadata" object (an empty object if none).
inline nlohmann::json table_metadata(const TableSet& set) {
  return nlohmann::json::parse(set.metadata_json());
}

// Throws InputError unless metadata is a JSON object.
inline void set_table_metadata(TableSet& set, const nlohmann::json& metadata) {
  set.set_metadata_json(metadata.dump());
}

}  // namespace f111
