#include "f111/database/table_io.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <span>
#include <utility>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/input_file.h"
#include "f111/database/table_binary.h"
#include "f111/io/table_json.h"

namespace f111 {
namespace {

using nlohmann::json;

constexpr std::array<std::string_view, 6> kTopLevelKeys = {"format",     "variant",  "description",
                                                           "provenance", "metadata", "tables"};
constexpr std::array<std::string_view, 4> kTableKeys = {"description", "units", "axes", "data"};
constexpr std::array<std::string_view, 3> kAxisKeys = {"name", "units", "breakpoints"};

std::string join(std::span<const std::string_view> words) {
  std::string text;
  for (const std::string_view word : words) {
    text += text.empty() ? "" : ", ";
    text += word;
  }
  return text;
}

std::string all_axis_names() {
  std::string text;
  for (const AxisKind kind : kAllAxisKinds) {
    text += text.empty() ? "" : ", ";
    text += axis_name(kind);
  }
  return text;
}

// Parsing context: the document's name for every error.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(std::string field, std::string value, std::string allowed,
                         std::string problem) const {
    throw InputError(InputErrorDetail{source_, std::move(field), std::move(value),
                                      std::move(allowed), std::move(problem)});
  }

  void expect_type(const json& value, bool ok, const std::string& field,
                   std::string_view expected) const {
    if (!ok) {
      fail(field, value.dump(), std::string(expected),
           fmt::format("expected {}, got {}", expected, value.type_name()));
    }
  }

  const json& object(const json& value, const std::string& field) const {
    expect_type(value, value.is_object(), field, "a JSON object");
    return value;
  }

  void only_keys(const json& object, std::span<const std::string_view> allowed,
                 const std::string& field, std::string_view what) const {
    for (const auto& [key, value] : object.items()) {
      bool known = false;
      for (const std::string_view name : allowed) {
        known = known || key == name;
      }
      if (!known) {
        fail(field.empty() ? key : fmt::format("{}.{}", field, key), key, join(allowed),
             fmt::format("unknown {} key \"{}\"", what, key));
      }
    }
  }

  const json& required(const json& object, std::string_view key, const std::string& field) const {
    const auto found = object.find(key);
    if (found == object.end()) {
      fail(field.empty() ? std::string(key) : field + "." + std::string(key), "(missing)",
           "a value", fmt::format("missing required key \"{}\"", key));
    }
    return *found;
  }

  std::string string(const json& value, const std::string& field) const {
    expect_type(value, value.is_string(), field, "a string");
    return value.get<std::string>();
  }

  std::string optional_string(const json& object, std::string_view key,
                              const std::string& field) const {
    const auto found = object.find(key);
    return found == object.end() ? std::string() : string(*found, field);
  }

  std::vector<double> numbers(const json& value, const std::string& field) const {
    expect_type(value, value.is_array(), field, "an array of numbers");
    std::vector<double> result;
    result.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
      expect_type(value[i], value[i].is_number(), fmt::format("{}[{}]", field, i), "a number");
      result.push_back(value[i].get<double>());
    }
    return result;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

void check_format(const Reader& reader, const json& document) {
  const std::string format = reader.string(reader.required(document, "format", ""), "format");
  if (format == kTableFormat) {
    return;
  }
  const bool same_family = format.rfind("f111sim-tables/", 0) == 0;
  reader.fail("format", format, std::string(kTableFormat),
              same_family ? "unsupported format version" : "not an f111sim table file");
}

void check_table_name(const Reader& reader, const std::string& name) {
  const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!ok) {
    reader.fail("tables." + name, name, "letters, digits and underscores", "invalid table name");
  }
}

TableAxis parse_axis(const Reader& reader, const json& value, const std::string& field) {
  reader.object(value, field);
  reader.only_keys(value, kAxisKeys, field, "axis");
  const std::string name = reader.string(reader.required(value, "name", field), field + ".name");
  const std::optional<AxisKind> kind = axis_from_name(name);
  if (!kind) {
    reader.fail(field + ".name", name, all_axis_names(), "unknown axis name");
  }
  const auto units = value.find("units");
  if (units != value.end()) {
    const std::string text = reader.string(*units, field + ".units");
    if (text != axis_units(*kind)) {
      reader.fail(field + ".units", text, std::string(axis_units(*kind)),
                  fmt::format("axis {} is in {}", name, axis_units(*kind)));
    }
  }
  return TableAxis{
      *kind, reader.numbers(reader.required(value, "breakpoints", field), field + ".breakpoints")};
}

std::vector<double> parse_data(const Reader& reader, const json& value, const std::string& field,
                               const std::vector<TableAxis>& axes) {
  reader.expect_type(value, value.is_array(), field, "an array of numbers");
  std::size_t capacity = 1;
  for (const TableAxis& axis : axes) {
    capacity *= axis.breakpoints.size();
  }
  std::vector<double> data;
  data.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_number()) {
      const std::string where = i < capacity ? " at " + describe_data_index(axes, i) : "";
      reader.fail(fmt::format("{}[{}]", field, i), value[i].dump(), "a number",
                  fmt::format("expected a number{}, got {}", where, value[i].type_name()));
    }
    data.push_back(value[i].get<double>());
  }
  return data;
}

Table parse_table(const Reader& reader, const std::string& name, const json& value) {
  const std::string field = "tables." + name;
  check_table_name(reader, name);
  reader.object(value, field);
  reader.only_keys(value, kTableKeys, field, "table");
  const std::string units = reader.string(reader.required(value, "units", field), field + ".units");
  const std::string description =
      reader.optional_string(value, "description", field + ".description");
  const json& axes_json = reader.required(value, "axes", field);
  reader.expect_type(axes_json, axes_json.is_array(), field + ".axes", "an array of axes");
  std::vector<TableAxis> axes;
  for (std::size_t i = 0; i < axes_json.size(); ++i) {
    axes.push_back(parse_axis(reader, axes_json[i], fmt::format("{}.axes[{}]", field, i)));
  }
  std::vector<double> data =
      parse_data(reader, reader.required(value, "data", field), field + ".data", axes);
  try {
    return Table(name, units, std::move(axes), std::move(data), description);
  } catch (const InputError& error) {
    // The constructor names the table and axis; add the file.
    InputErrorDetail detail = error.detail();
    detail.source = reader.source();
    detail.field = "tables." + detail.field;
    throw InputError(std::move(detail));
  }
}

// Rejects duplicate keys, which nlohmann::json would silently overwrite (a
// generator bug writing a table twice must not go unnoticed).
class DuplicateKeyCheck {
 public:
  explicit DuplicateKeyCheck(std::string source) : source_(std::move(source)) {}

  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        frames_.push_back(Frame{true, {}, {}});
        break;
      case json::parse_event_t::array_start:
        frames_.push_back(Frame{false, {}, {}});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        frames_.pop_back();
        break;
      case json::parse_event_t::key:
        note_key(parsed.get<std::string>());
        break;
      case json::parse_event_t::value:
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool is_object;
    std::string key;
    std::set<std::string> seen;
  };

  void note_key(const std::string& key) {
    Frame& frame = frames_.back();
    if (!frame.seen.insert(key).second) {
      std::string path;
      for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
        path += frames_[i].is_object ? (path.empty() ? "" : ".") + frames_[i].key : "[]";
      }
      path += (path.empty() ? "" : ".") + key;
      throw InputError(InputErrorDetail{source_, path, key, "each key once per object",
                                        fmt::format("duplicate key \"{}\"", key)});
    }
    frame.key = key;
  }

  std::string source_;
  std::vector<Frame> frames_;
};

// Shortest text that reads back as the same double. Negative zero needs a
// fraction, or a JSON reader takes "-0" for the integer 0.
std::string number_text(double value) {
  if (value == 0.0 && std::signbit(value)) {
    return "-0.0";
  }
  return fmt::format("{}", value);
}

std::string string_text(const std::string& text) { return json(text).dump(); }

void append_numbers(std::string& out, std::span<const double> values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += i == 0 ? "" : ", ";
    out += number_text(values[i]);
  }
}

void append_data(std::string& out, const Table& table) {
  const std::span<const double> data = table.data();
  const std::size_t row = table.dimensions() == 0 ? 1 : table.axes().back().breakpoints.size();
  if (data.size() == row) {
    out += "[";
    append_numbers(out, data);
    out += "]";
    return;
  }
  out += "[\n";
  for (std::size_t start = 0; start < data.size(); start += row) {
    out += "        ";
    append_numbers(out, data.subspan(start, row));
    out += start + row < data.size() ? ",\n" : "\n";
  }
  out += "      ]";
}

void append_table(std::string& out, const Table& table) {
  out += "    " + string_text(table.name()) + ": {\n";
  out += "      \"description\": " + string_text(table.description()) + ",\n";
  out += "      \"units\": " + string_text(table.units()) + ",\n";
  out += "      \"axes\": [";
  for (std::size_t d = 0; d < table.dimensions(); ++d) {
    const TableAxis& axis = table.axes()[d];
    out += d == 0 ? "\n" : ",\n";
    out += fmt::format("        {{\"name\": \"{}\", \"units\": \"{}\", \"breakpoints\": [",
                       axis_name(axis.kind), axis_units(axis.kind));
    append_numbers(out, axis.breakpoints);
    out += "]}";
  }
  out += table.dimensions() == 0 ? "],\n" : "\n      ],\n";
  out += "      \"data\": ";
  append_data(out, table);
  out += "\n    }";
}

}  // namespace

TableSet parse_table_set(const nlohmann::json& j, const std::string& source_name) {
  const Reader reader(source_name);
  reader.object(j, "(document)");
  check_format(reader, j);
  reader.only_keys(j, kTopLevelKeys, "", "top-level");
  TableSet set(source_name);
  set.set_variant(reader.optional_string(j, "variant", "variant"));
  set.set_description(reader.optional_string(j, "description", "description"));
  set.set_provenance(reader.optional_string(j, "provenance", "provenance"));
  const auto metadata = j.find("metadata");
  if (metadata != j.end()) {
    set.set_metadata_json(reader.object(*metadata, "metadata").dump());
  }
  const json& tables = reader.object(reader.required(j, "tables", ""), "tables");
  for (const auto& [name, value] : tables.items()) {
    set.add(parse_table(reader, name, value));
  }
  return set;
}

namespace {

// A file mapped read-only (page-cache pages, no copy): the database files
// are megabytes and are read once.
class MappedFile {
 public:
  explicit MappedFile(const std::filesystem::path& file) {
    const int descriptor = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (descriptor < 0) {
      return;
    }
    struct stat info {};
    if (::fstat(descriptor, &info) == 0 && !S_ISREG(info.st_mode)) {
      read_stream(descriptor);  // a pipe or device: no mapping
    } else if (::fstat(descriptor, &info) == 0) {
      size_ = static_cast<std::size_t>(info.st_size);
      opened_ = true;
      if (size_ > 0) {
        void* address =
            ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, descriptor, 0);
        opened_ = address != MAP_FAILED;
        data_ = opened_ ? static_cast<const char*>(address) : nullptr;
      }
    }
    ::close(descriptor);
  }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile() {
    if (data_ != nullptr) {
      ::munmap(const_cast<char*>(data_), size_);
    }
  }
  bool opened() const { return opened_; }
  std::string_view text() const {
    return data_ == nullptr ? std::string_view(copy_) : std::string_view(data_, size_);
  }

 private:
  void read_stream(int descriptor) {
    char buffer[65536];
    ssize_t n = 0;
    while ((n = ::read(descriptor, buffer, sizeof buffer)) > 0) {
      copy_.append(buffer, static_cast<std::size_t>(n));
    }
    opened_ = n == 0;
  }

  std::string copy_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool opened_ = false;
};

// The binary form beside the file, if there is one and it was made from
// exactly this text; otherwise a note saying why it is ignored.
std::optional<TableSet> load_binary_beside(const std::filesystem::path& file,
                                           std::string_view json_text) {
  const std::filesystem::path binary = binary_table_path(file);
  std::error_code error;
  if (!std::filesystem::exists(binary, error)) {
    return std::nullopt;
  }
  std::string reason;
  if (const MappedFile bytes(binary); bytes.opened()) {
    try {
      return decode_binary_table_set(bytes.text(), json_text, file.string());
    } catch (const std::exception& refused) {
      reason = refused.what();
    }
  } else {
    reason = "cannot be read";
  }
  std::cerr << "f111sim: note: " << binary.string() << " ignored (" << reason << "); reading "
            << file.string() << "\n";
  return std::nullopt;
}

}  // namespace

TableSet load_table_set(const std::filesystem::path& file) {
  const std::string source = file.string();
  // What the file is (a regular file of bounded size) is checked before it
  // is read; a binary form made from exactly this text is read instead.
  // The text is mapped, not copied: the files are megabytes.
  const char* const allowed = "a readable f111sim-tables/1 JSON file";
  require_input_file(file, allowed, kMaxDataFileBytes);
  const MappedFile text(file);
  if (!text.opened()) {
    throw InputError(InputErrorDetail{source, "(file)", source, allowed, "cannot be read"});
  }
  if (std::optional<TableSet> binary = load_binary_beside(file, text.text())) {
    return std::move(*binary);
  }
  return parse_table_set_text(text.text(), source);
}

TableSet parse_table_set_text(std::string_view text, const std::string& source) {
  if (const std::optional<TextProblem> problem = check_json_text(text)) {
    throw InputError(
        InputErrorDetail{source, problem->pointer.empty() ? "(JSON)" : problem->pointer,
                         fmt::format("line {}, column {}", problem->line, problem->column),
                         problem->allowed, problem->message});
  }
  json document;
  try {
    document = json::parse(text, DuplicateKeyCheck(source));
  } catch (const json::exception& error) {
    throw InputError(InputErrorDetail{source, "(JSON)", "", "valid JSON",
                                      fmt::format("cannot parse: {}", error.what())});
  }
  return parse_table_set(document, source);
}

nlohmann::json to_json(const TableSet& set) {
  json tables = json::object();
  for (const auto& [name, table] : set.tables()) {
    json axes = json::array();
    for (const TableAxis& axis : table.axes()) {
      axes.push_back({{"name", axis_name(axis.kind)},
                      {"units", axis_units(axis.kind)},
                      {"breakpoints", axis.breakpoints}});
    }
    tables[name] = {{"description", table.description()},
                    {"units", table.units()},
                    {"axes", std::move(axes)},
                    {"data", std::vector<double>(table.data().begin(), table.data().end())}};
  }
  json document = {{"format", kTableFormat},
                   {"variant", set.variant()},
                   {"description", set.description()},
                   {"provenance", set.provenance()},
                   {"tables", std::move(tables)}};
  if (set.metadata_json() != "{}") {
    document["metadata"] = json::parse(set.metadata_json());
  }
  return document;
}

std::string format_table_set(const TableSet& set) {
  std::string out = "{\n";
  out += fmt::format("  \"format\": \"{}\",\n", kTableFormat);
  out += "  \"variant\": " + string_text(set.variant()) + ",\n";
  out += "  \"description\": " + string_text(set.description()) + ",\n";
  out += "  \"provenance\": " + string_text(set.provenance()) + ",\n";
  if (set.metadata_json() != "{}") {
    // Stored as nlohmann::json's compact dump, keys sorted: deterministic too.
    out += "  \"metadata\": " + set.metadata_json() + ",\n";
  }
  out += "  \"tables\": {";
  bool first = true;
  for (const auto& [name, table] : set.tables()) {
    out += first ? "\n" : ",\n";
    append_table(out, table);
    first = false;
  }
  out += first ? "}\n" : "\n  }\n";
  out += "}\n";
  return out;
}

void save_table_set(const TableSet& set, const std::filesystem::path& file) {
  const std::string text = format_table_set(set);
  std::ofstream stream(file, std::ios::binary | std::ios::trunc);
  stream << text;
  stream.close();
  if (!stream) {
    throw InputError(InputErrorDetail{file.string(), "(file)", file.string(), "a writable path",
                                      "cannot write the file"});
  }
}

}  // namespace f111
