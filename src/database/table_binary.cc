#include "f111/database/table_binary.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "f111/common/error.h"

namespace f111 {
namespace {

// Little-endian throughout, whatever the host, so that the generator writes
// the same bytes everywhere and the committed files can be checked.
constexpr std::array<char, 8> kMagic = {'F', '1', '1', '1', 'T', 'B', 'L', '\n'};
constexpr std::uint64_t kLane1 = 0x9E3779B185EBCA87ULL;
constexpr std::uint64_t kLane2 = 0xC2B2AE3D27D4EB4FULL;

std::uint64_t load_u64(const char* p) {
  std::uint64_t value = 0;
  std::memcpy(&value, p, sizeof value);
  if constexpr (std::endian::native == std::endian::big) {
    std::uint64_t swapped = 0;
    for (int i = 0; i < 8; ++i) {
      swapped = (swapped << 8) | ((value >> (8 * i)) & 0xFFU);
    }
    value = swapped;
  }
  return value;
}

std::uint64_t mix(std::uint64_t lane, std::uint64_t word) {
  return std::rotl(lane ^ (word * kLane2), 31) * kLane1;
}

class Writer {
 public:
  void u8(std::uint8_t value) { bytes_.push_back(static_cast<char>(value)); }
  void u32(std::uint32_t value) { unsigned_bytes(value, 4); }
  void u64(std::uint64_t value) { unsigned_bytes(value, 8); }
  void f64(double value) { u64(std::bit_cast<std::uint64_t>(value)); }
  void text(std::string_view value) {
    u64(value.size());
    bytes_.append(value);
  }
  void numbers(std::span<const double> values) {
    u64(values.size());
    for (const double value : values) {
      f64(value);
    }
  }
  std::string take() { return std::move(bytes_); }

 private:
  void unsigned_bytes(std::uint64_t value, int count) {
    for (int i = 0; i < count; ++i) {
      bytes_.push_back(static_cast<char>((value >> (8 * i)) & 0xFFU));
    }
  }
  std::string bytes_;
};

// Bounds-checked reading: a truncated or damaged file is refused, never
// read past its end.
class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}

  std::uint8_t u8() { return static_cast<std::uint8_t>(*take(1)); }
  std::uint32_t u32() {
    const char* p = take(4);
    std::uint32_t value = 0;
    for (int i = 3; i >= 0; --i) {
      value = (value << 8) | static_cast<unsigned char>(p[i]);
    }
    return value;
  }
  std::uint64_t u64() { return load_u64(take(8)); }
  std::string text() {
    const std::size_t n = count(1);
    return std::string(take(n), n);
  }
  std::vector<double> numbers() {
    const std::size_t n = count(8);
    const char* p = take(n * 8);
    std::vector<double> values(n);
    for (std::size_t i = 0; i < n; ++i) {
      values[i] = std::bit_cast<double>(load_u64(p + 8 * i));
    }
    return values;
  }
  bool at_end() const { return offset_ == bytes_.size(); }

 private:
  // Reads an element count and checks that that many elements fit.
  std::size_t count(std::size_t element_size) {
    const std::uint64_t n = u64();
    if (n > (bytes_.size() - offset_) / element_size) {
      throw BinaryTableRefused(fmt::format("truncated (a count of {} at byte {})", n, offset_ - 8));
    }
    return static_cast<std::size_t>(n);
  }
  const char* take(std::size_t n) {
    if (n > bytes_.size() - offset_) {
      throw BinaryTableRefused(fmt::format("truncated at byte {}", offset_));
    }
    const char* p = bytes_.data() + offset_;
    offset_ += n;
    return p;
  }

  std::string_view bytes_;
  std::size_t offset_ = 0;
};

void write_table(Writer& out, const Table& table) {
  out.text(table.name());
  out.text(table.units());
  out.text(table.description());
  out.u32(static_cast<std::uint32_t>(table.dimensions()));
  for (const TableAxis& axis : table.axes()) {
    out.u8(static_cast<std::uint8_t>(axis.kind));
    out.numbers(axis.breakpoints);
  }
  out.numbers(table.data());
}

AxisKind read_axis_kind(Reader& in) {
  const std::uint8_t kind = in.u8();
  if (kind >= kAxisKindCount) {
    throw BinaryTableRefused(fmt::format("unknown axis kind {}", kind));
  }
  return static_cast<AxisKind>(kind);
}

Table read_table(Reader& in) {
  std::string name = in.text();
  std::string units = in.text();
  std::string description = in.text();
  const std::uint32_t dimensions = in.u32();
  if (dimensions > kMaxTableDimensions) {
    throw BinaryTableRefused(fmt::format("table {} has {} dimensions", name, dimensions));
  }
  std::vector<TableAxis> axes;
  for (std::uint32_t d = 0; d < dimensions; ++d) {
    const AxisKind kind = read_axis_kind(in);
    axes.push_back(TableAxis{kind, in.numbers()});
  }
  std::vector<double> data = in.numbers();
  // The constructor applies the same shape and value checks as the JSON path.
  return Table(std::move(name), std::move(units), std::move(axes), std::move(data),
               std::move(description));
}

// json_text null: the bytes were embedded at build time (the built-in
// database), so the JSON they were made from is not at hand to compare.
void check_header(Reader& in, const std::string_view* json_text) {
  std::array<char, 8> magic{};
  for (char& c : magic) {
    c = static_cast<char>(in.u8());
  }
  if (magic != kMagic) {
    throw BinaryTableRefused("not an f111sim binary table file");
  }
  const std::uint32_t version = in.u32();
  if (version != kBinaryTableVersion) {
    throw BinaryTableRefused(
        fmt::format("binary table version {}, this build reads {}", version, kBinaryTableVersion));
  }
  const std::uint64_t size = in.u64();
  const std::uint64_t checksum = in.u64();
  if (json_text != nullptr &&
      (size != json_text->size() || checksum != table_text_checksum(*json_text))) {
    throw BinaryTableRefused("stale: made from a different JSON file (size or checksum differs)");
  }
}

}  // namespace

std::filesystem::path binary_table_path(const std::filesystem::path& json_file) {
  std::filesystem::path path = json_file;
  path += ".bin";
  return path;
}

std::uint64_t table_text_checksum(std::string_view bytes) {
  // Four independent lanes over 32-byte blocks, so that hashing a 3 MB file
  // costs well under a millisecond.
  std::array<std::uint64_t, 4> lanes = {kLane1, kLane2, ~kLane1, ~kLane2};
  std::size_t i = 0;
  for (; i + 32 <= bytes.size(); i += 32) {
    for (std::size_t k = 0; k < 4; ++k) {
      lanes[k] = mix(lanes[k], load_u64(bytes.data() + i + 8 * k));
    }
  }
  std::uint64_t tail = 0;
  for (std::size_t k = i; k < bytes.size(); ++k) {
    tail = tail * 131 + static_cast<unsigned char>(bytes[k]) + 1;
  }
  std::uint64_t hash = bytes.size() * kLane1;
  for (const std::uint64_t lane : lanes) {
    hash = mix(hash, lane);
  }
  hash = mix(hash, tail);
  return hash ^ (hash >> 29);
}

std::string encode_binary_table_set(const TableSet& set, std::string_view json_text) {
  Writer out;
  for (const char c : kMagic) {
    out.u8(static_cast<std::uint8_t>(c));
  }
  out.u32(kBinaryTableVersion);
  out.u64(json_text.size());
  out.u64(table_text_checksum(json_text));
  out.text(set.variant());
  out.text(set.description());
  out.text(set.provenance());
  out.text(set.metadata_json() == "{}" ? std::string() : set.metadata_json());
  out.u64(set.size());
  for (const auto& [name, table] : set.tables()) {
    write_table(out, table);
  }
  const std::string body = out.take();
  Writer trailer;
  trailer.u64(table_text_checksum(body));
  return body + trailer.take();
}

namespace {

TableSet decode_table_set(std::string_view bytes, const std::string_view* json_text,
                          const std::string& source) {
  if (bytes.size() < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
    throw BinaryTableRefused("not an f111sim binary table file");
  }
  if (bytes.size() < kMagic.size() + 8 ||
      load_u64(bytes.data() + bytes.size() - 8) !=
          table_text_checksum(bytes.substr(0, bytes.size() - 8))) {
    throw BinaryTableRefused("damaged (its own checksum does not match)");
  }
  Reader in(bytes.substr(0, bytes.size() - 8));
  check_header(in, json_text);
  TableSet set(source);
  set.set_variant(in.text());
  set.set_description(in.text());
  set.set_provenance(in.text());
  const std::string metadata = in.text();
  if (!metadata.empty()) {
    set.set_metadata_json(metadata);
  }
  const std::uint64_t tables = in.u64();
  for (std::uint64_t t = 0; t < tables; ++t) {
    set.add(read_table(in));
  }
  if (!in.at_end()) {
    throw BinaryTableRefused("trailing bytes after the last table");
  }
  return set;
}

}  // namespace

TableSet decode_binary_table_set(std::string_view bytes, std::string_view json_text,
                                 const std::string& source) {
  return decode_table_set(bytes, &json_text, source);
}

TableSet decode_embedded_table_set(std::string_view bytes, const std::string& source) {
  return decode_table_set(bytes, nullptr, source);
}

}  // namespace f111
