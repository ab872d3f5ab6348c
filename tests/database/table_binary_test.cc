#include "f111/database/table_binary.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "database/scratch_files.h"
#include "f111/database/table_io.h"

namespace f111 {
namespace {

using Catch::Matchers::Contains;

const std::filesystem::path kDatabase =
    std::filesystem::path(F111_TEST_SOURCE_DIR) / "data" / "database";

std::filesystem::path scratch_dir() { return test::scratch_dir("database_table_binary"); }
using test::read_text;
using test::write_text;

bool same_bits(std::span<const double> a, std::span<const double> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// Bit for bit, not ==: -0 and +0 compare equal but are different tables.
void require_bit_identical(const TableSet& a, const TableSet& b) {
  REQUIRE(a == b);
  for (const auto& [name, table] : a.tables()) {
    INFO(name);
    const Table& other = b.at(name);
    CHECK(same_bits(table.data(), other.data()));
    for (std::size_t d = 0; d < table.dimensions(); ++d) {
      CHECK(same_bits(table.axes()[d].breakpoints, other.axes()[d].breakpoints));
    }
    CHECK(table.id() == other.id());
  }
  CHECK(a.metadata_json() == b.metadata_json());
}

TEST_CASE("every shipped table file has a binary form that loads bit-identical to its JSON") {
  for (const char* name : {"aero_windtunnel.json", "aero_flighttest.json", "propulsion.json",
                           "mass_properties.json"}) {
    INFO(name);
    const std::filesystem::path file = kDatabase / name;
    const std::string json_text = read_text(file);
    const TableSet from_json = parse_table_set_text(json_text, file.string());
    const TableSet from_binary =
        decode_binary_table_set(read_text(binary_table_path(file)), json_text, file.string());
    require_bit_identical(from_json, from_binary);
    require_bit_identical(from_json, load_table_set(file));
    CHECK(load_table_set(file).source() == file.string());
  }
}

struct Fixture {
  std::filesystem::path json = scratch_dir() / "propulsion.json";
  std::string json_text = read_text(kDatabase / "propulsion.json");
  std::string binary = read_text(binary_table_path(kDatabase / "propulsion.json"));

  Fixture() {
    write_text(json, json_text);
    write_text(binary_table_path(json), binary);
  }
  std::string refusal(const std::string& bytes, const std::string& text) const {
    try {
      decode_binary_table_set(bytes, text, json.string());
    } catch (const BinaryTableRefused& error) {
      return error.what();
    }
    return "(accepted)";
  }
};

TEST_CASE("a binary table file made from another JSON text is refused as stale") {
  const Fixture f;
  std::string edited = f.json_text;
  const std::size_t digit = edited.find("0.765");
  REQUIRE(digit != std::string::npos);
  edited.replace(digit, 5, "0.766");
  CHECK_THAT(f.refusal(f.binary, edited), Contains("stale"));
  // Loading reads the edited JSON, not the stale binary beside it.
  write_text(f.json, edited);
  CHECK(load_table_set(f.json) == parse_table_set_text(edited, f.json.string()));
  CHECK_FALSE(load_table_set(f.json) == parse_table_set_text(f.json_text, f.json.string()));
}

TEST_CASE("a foreign, damaged, truncated or other-version binary is refused") {
  const Fixture f;
  CHECK(f.refusal(f.binary, f.json_text) == "(accepted)");
  CHECK_THAT(f.refusal("{\"format\": \"f111sim-tables/1\"}", f.json_text),
             Contains("not an f111sim binary table file"));
  std::string damaged = f.binary;
  damaged[damaged.size() / 2] ^= 0x10;
  CHECK_THAT(f.refusal(damaged, f.json_text), Contains("damaged"));
  CHECK_THAT(f.refusal(f.binary.substr(0, 100), f.json_text), Contains("damaged"));
  CHECK_THAT(f.refusal("", f.json_text), Contains("not an f111sim binary table file"));
  CHECK_THAT(f.refusal(f.binary.substr(0, 12), f.json_text), Contains("damaged"));
  // A well-formed file of another version: re-encode with the version bumped
  // and the trailing checksum recomputed, so only the version is wrong.
  std::string other = f.binary.substr(0, f.binary.size() - 8);
  other[8] = static_cast<char>(kBinaryTableVersion + 1);
  const std::uint64_t checksum = table_text_checksum(other);
  for (int i = 0; i < 8; ++i) {
    other.push_back(static_cast<char>((checksum >> (8 * i)) & 0xFFU));
  }
  CHECK_THAT(f.refusal(other, f.json_text), Contains("version 2"));
  // Whatever is beside it, load_table_set falls back to the JSON.
  for (const std::string& bad : {std::string("junk"), damaged, other}) {
    write_text(binary_table_path(f.json), bad);
    CHECK(load_table_set(f.json) == parse_table_set_text(f.json_text, f.json.string()));
  }
}

TEST_CASE("a JSON table file without a binary beside it keeps the strict JSON errors") {
  const std::filesystem::path file = scratch_dir() / "broken.json";
  std::filesystem::remove(binary_table_path(file));
  write_text(file, R"({"format": "f111sim-tables/1", "tables": {"t": {"units": "1"}}})");
  CHECK_THROWS_WITH(load_table_set(file), Contains("missing required key \"axes\""));
}

TEST_CASE("the text checksum sees every byte") {
  const std::string text(1000, 'x');
  std::string changed = text;
  for (const std::size_t i :
       {std::size_t{0}, std::size_t{31}, std::size_t{500}, std::size_t{999}}) {
    changed = text;
    changed[i] = 'y';
    CHECK(table_text_checksum(changed) != table_text_checksum(text));
  }
  CHECK(table_text_checksum(text.substr(0, 999)) != table_text_checksum(text));
}

}  // namespace
}  // namespace f111
