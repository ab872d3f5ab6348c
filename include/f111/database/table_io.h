#pragma once

// Reading and writing TableSets as "f111sim-tables/1" JSON files (format in
// docs/tables.md). Reading is strict: every problem is an InputError naming
// the file, the table, the axis or data index and what is wrong. Writing is
// deterministic (fixed key order, shortest round-trip numbers, one row of
// the last axis per line), so generated files can be diffed against
// committed ones.

#include <filesystem>
#include <string>
#include <string_view>

#include "f111/database/table.h"

namespace f111 {

inline constexpr std::string_view kTableFormat = "f111sim-tables/1";

// Reads and validates a file; rejects duplicate keys in any object. If a
// binary form made from exactly this file lies beside it (table_binary.h),
// the tables are read from that instead (bit-identical, much faster); a
// stale or foreign one is ignored with a note on stderr.
TableSet load_table_set(const std::filesystem::path& file);

// The JSON path alone: a table-set file's text checked (common/input_file.h:
// no NUL byte, bounded nesting, finite numbers), parsed with duplicate keys
// rejected, then validated. Throws InputError naming `source_name`.
TableSet parse_table_set_text(std::string_view text, const std::string& source_name);

// The JSON-value forms (parse_table_set of a parsed document, to_json) are
// in io/table_json.h, so that this header stays free of any JSON library.

// The exact text save_table_set writes.
std::string format_table_set(const TableSet& set);

// Throws InputError if the file cannot be written.
void save_table_set(const TableSet& set, const std::filesystem::path& file);

}  // namespace f111
