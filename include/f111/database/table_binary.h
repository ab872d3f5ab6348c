#pragma once

// A compact binary form of a table file, written beside the JSON by the
// generator ("aero_flighttest.json" -> "aero_flighttest.json.bin"), so that
// loading the database costs milliseconds instead of parsing megabytes of
// JSON (issue 16). The JSON stays the documented, diffable source: a binary
// file is used only if it carries the right magic and version, decodes into
// tables that pass the same validation, and records the size and checksum
// of the exact JSON text beside it. Anything else (stale, foreign, damaged)
// is refused and the JSON is read instead. Format in docs/tables.md.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "f111/database/table.h"

namespace f111 {

inline constexpr std::uint32_t kBinaryTableVersion = 1;

// "<json file>.bin".
std::filesystem::path binary_table_path(const std::filesystem::path& json_file);

// 64-bit checksum of a file's bytes (not cryptographic: it detects a stale
// or mismatched binary, not a forged one).
std::uint64_t table_text_checksum(std::string_view bytes);

// The binary form of set, tied to json_text (the exact text of its JSON file).
std::string encode_binary_table_set(const TableSet& set, std::string_view json_text);

// Why a binary file was refused; what() is one readable line.
class BinaryTableRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Decodes bytes into a TableSet named source. Throws BinaryTableRefused
// if the bytes are not a version-1 binary table file, are damaged, or were
// not made from json_text; throws InputError if a table fails validation.
TableSet decode_binary_table_set(std::string_view bytes, std::string_view json_text,
                                 const std::string& source);

// The same for bytes embedded in the library at build time (the built-in
// database, AircraftDatabase::builtin): the JSON they were made from is not
// at hand, so the size and checksum recorded for it are not compared; the
// magic, the version and the bytes' own checksum are.
TableSet decode_embedded_table_set(std::string_view bytes, const std::string& source);

}  // namespace f111
