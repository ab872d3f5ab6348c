#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "f111/common/error.h"
#include "f111/common/input_file.h"
#include "f111/common/units.h"
#include "f111/track/track.h"
#include "track_rows.h"

namespace f111 {
namespace {

using track_detail::Quantity;
using track_detail::RowTable;

// A CSV header name, the quantity it holds and the factor from its unit to
// the file unit of that quantity (t_s, tas_mps, phi_deg, h_ft, an_g, xe_m,
// ye_m). The names all.csv uses are first; docs/tracks.md lists them all.
struct HeaderName {
  std::string_view name;
  Quantity quantity;
  double to_file_unit;
};

constexpr HeaderName kHeaderNames[] = {
    {"t_s", Quantity::kTime, 1.0},
    {"time_s", Quantity::kTime, 1.0},
    {"tas_mps", Quantity::kTas, 1.0},
    {"tas_ref_mps", Quantity::kTas, 1.0},
    {"v_mps", Quantity::kTas, 1.0},
    {"velocity_mps", Quantity::kTas, 1.0},
    {"tas_kn", Quantity::kTas, kMpsPerKnot},
    {"phi_deg", Quantity::kBank, 1.0},
    {"phi_ref_deg", Quantity::kBank, 1.0},
    {"bank_deg", Quantity::kBank, 1.0},
    {"phi_rad", Quantity::kBank, kDegPerRad},
    {"bank_rad", Quantity::kBank, kDegPerRad},
    {"h_ft", Quantity::kAltitude, 1.0},
    {"h_ref_ft", Quantity::kAltitude, 1.0},
    {"altitude_ft", Quantity::kAltitude, 1.0},
    {"h_m", Quantity::kAltitude, kFeetPerMetre},
    {"altitude_m", Quantity::kAltitude, kFeetPerMetre},
    {"an_g", Quantity::kNormalAccel, 1.0},
    {"an_ref_g", Quantity::kNormalAccel, 1.0},
    {"normal_accel_g", Quantity::kNormalAccel, 1.0},
    {"xe_m", Quantity::kXe, 1.0},
    {"xe_ref_m", Quantity::kXe, 1.0},
    {"x_m", Quantity::kXe, 1.0},
    {"north_m", Quantity::kXe, 1.0},
    {"ye_m", Quantity::kYe, 1.0},
    {"ye_ref_m", Quantity::kYe, 1.0},
    {"y_m", Quantity::kYe, 1.0},
    {"east_m", Quantity::kYe, 1.0},
};

struct TextLine {
  int number = 0;
  std::string_view text;  // comment removed, trimmed
};

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && is_space(text.front())) {
    text.remove_prefix(1);
  }
  while (!text.empty() && is_space(text.back())) {
    text.remove_suffix(1);
  }
  return text;
}

std::string lower_case(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

// The first line of `text`, which then starts after it: LF, CR LF and
// CR-only (old Mac) line ends all end a line.
std::string_view next_line(std::string_view& text) {
  const std::size_t end = text.find_first_of("\r\n");
  const std::string_view line = text.substr(0, end);
  const std::size_t next =
      end == std::string_view::npos ? end : end + (text.substr(end, 2) == "\r\n" ? 2 : 1);
  text = next == std::string_view::npos ? std::string_view{} : text.substr(next);
  return line;
}

// The data lines of a file: '#' starts a comment; blank lines are skipped.
std::vector<TextLine> data_lines(std::string_view text) {
  std::vector<TextLine> lines;
  int number = 0;
  while (!text.empty()) {
    ++number;
    std::string_view line = next_line(text);
    line = trim(line.substr(0, line.find('#')));
    if (!line.empty()) {
      lines.push_back(TextLine{number, line});
    }
  }
  return lines;
}

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t position = 0;
  while (position < line.size()) {
    const std::size_t start = line.find_first_not_of(" \t\r\v\f", position);
    if (start == std::string_view::npos) {
      break;
    }
    const std::size_t end = std::min(line.find_first_of(" \t\r\v\f", start), line.size());
    tokens.push_back(line.substr(start, end - start));
    position = end;
  }
  return tokens;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> tokens;
  while (true) {
    const std::size_t comma = line.find(',');
    tokens.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) {
      return tokens;
    }
    line.remove_prefix(comma + 1);
  }
}

std::optional<double> parse_number(std::string_view token) {
  if (!token.empty() && token.front() == '+') {
    token.remove_prefix(1);
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size()) {
    return std::nullopt;
  }
  return value;
}

// A row or header line's four cells, as the format separates them.
template <typename Cell>
std::string join_cells(const std::array<Cell, 4>& cells, std::string_view separator) {
  return fmt::format("{}", fmt::join(cells, separator));
}

std::string kind_columns(TrackKind kind, std::string_view separator = ", ") {
  std::array<std::string_view, 4> names;
  const auto quantities = track_detail::kind_quantities(kind);
  std::transform(quantities.begin(), quantities.end(), names.begin(), track_detail::canonical_name);
  return join_cells(names, separator);
}

std::string line_source(const RowTable& table, int line) {
  return fmt::format("{}:{}", table.file, line);
}

void add_row(RowTable& table, const TextLine& line, const std::vector<std::string_view>& tokens,
             const std::array<std::size_t, 4>& token_of_column) {
  std::array<double, 4> row{};
  for (std::size_t column = 0; column < 4; ++column) {
    const std::string_view token = tokens[token_of_column[column]];
    const std::optional<double> value = parse_number(token);
    if (!value) {
      throw InputError(InputErrorDetail{line_source(table, line.number), table.fields[column],
                                        std::string(token), "a number", "not a number"});
    }
    row[column] = *value * table.factors[column];
  }
  table.rows.push_back(row);
  table.lines.push_back(line.number);
}

void check_token_count(const RowTable& table, const TextLine& line, std::size_t count,
                       std::size_t expected, std::string_view what) {
  if (count != expected) {
    throw InputError(
        InputErrorDetail{line_source(table, line.number), "columns", std::to_string(count),
                         fmt::format("{} {}", expected, what),
                         fmt::format("wrong number of columns in row '{}'", line.text)});
  }
}

const HeaderName* find_header_name(std::string_view name) {
  const std::string lowered = lower_case(name);
  for (const HeaderName& header : kHeaderNames) {
    if (header.name == lowered) {
      return &header;
    }
  }
  return nullptr;
}

std::string accepted_header_names() {
  std::string names;
  for (const HeaderName& header : kHeaderNames) {
    names += (names.empty() ? "" : ", ") + std::string(header.name);
  }
  return names;
}

// The kind whose four quantities are exactly these, if any.
std::optional<TrackKind> kind_with_quantities(std::vector<Quantity> quantities) {
  std::sort(quantities.begin(), quantities.end());
  for (TrackKind kind : track_detail::kAllTrackKinds) {
    auto expected = track_detail::kind_quantities(kind);
    std::sort(expected.begin(), expected.end());
    if (std::equal(expected.begin(), expected.end(), quantities.begin(), quantities.end())) {
      return kind;
    }
  }
  return std::nullopt;
}

[[noreturn]] void throw_header(const RowTable& table, const TextLine& header, TrackKind kind,
                               const std::vector<Quantity>& found) {
  const std::optional<TrackKind> looks_like = kind_with_quantities(found);
  const std::string problem =
      looks_like ? fmt::format("the columns are those of kind {}, not {}",
                               track_kind_name(*looks_like), track_kind_name(kind))
                 : fmt::format("the columns do not match a {} track", track_kind_name(kind));
  throw InputError(InputErrorDetail{
      line_source(table, header.number), "header", std::string(header.text),
      fmt::format("time and the {} triplet: {}", track_kind_name(kind), kind_columns(kind)),
      problem + " (see docs/tracks.md)"});
}

// A comment line before the data naming four known columns (as write_track
// writes "# t_s tas_mps phi_deg h_ft") declares what the columns hold; the
// last such line counts.
std::optional<TextLine> declared_columns(std::string_view text) {
  std::optional<TextLine> declared;
  int number = 0;
  while (!text.empty()) {
    ++number;
    const std::string_view line = trim(next_line(text));
    if (line.empty()) {
      continue;
    }
    if (line.front() != '#') {
      break;
    }
    const std::string_view comment = trim(line.substr(1));
    const auto names = split_whitespace(comment);
    const bool all_known = std::all_of(names.begin(), names.end(), [](std::string_view name) {
      return find_header_name(name) != nullptr;
    });
    if (names.size() == 4 && all_known) {
      declared = TextLine{number, comment};
    }
  }
  return declared;
}

void check_declared_columns(const RowTable& table, const TextLine& declared, TrackKind kind) {
  std::vector<Quantity> found;
  for (std::string_view name : split_whitespace(declared.text)) {
    found.push_back(find_header_name(name)->quantity);
  }
  const auto expected = track_detail::kind_quantities(kind);
  if (!std::equal(expected.begin(), expected.end(), found.begin(), found.end())) {
    throw_header(table, declared, kind, found);
  }
}

RowTable read_four_column(const std::vector<TextLine>& lines, RowTable table, TrackKind kind,
                          const std::optional<TextLine>& declared) {
  if (declared) {
    check_declared_columns(table, *declared, kind);
  }
  const auto quantities = track_detail::kind_quantities(kind);
  for (std::size_t column = 0; column < 4; ++column) {
    table.fields[column] =
        fmt::format("column {} ({})", column + 1, track_detail::canonical_name(quantities[column]));
  }
  const std::string what = fmt::format("whitespace-separated columns: {}", kind_columns(kind));
  for (const TextLine& line : lines) {
    const auto tokens = split_whitespace(line.text);
    check_token_count(table, line, tokens.size(), 4, what);
    add_row(table, line, tokens, {0, 1, 2, 3});
  }
  return table;
}

std::array<std::size_t, 4> map_header(RowTable& table, const TextLine& header, TrackKind kind,
                                      const std::vector<std::string_view>& names) {
  std::vector<Quantity> found;
  std::vector<const HeaderName*> headers;
  for (std::string_view name : names) {
    const HeaderName* known = find_header_name(name);
    if (known == nullptr) {
      throw InputError(InputErrorDetail{line_source(table, header.number), "header column",
                                        std::string(name), accepted_header_names(),
                                        "unknown column name"});
    }
    if (std::find(found.begin(), found.end(), known->quantity) != found.end()) {
      throw InputError(InputErrorDetail{
          line_source(table, header.number), "header column", std::string(name),
          "one column per quantity",
          fmt::format("a second {} column", track_detail::canonical_name(known->quantity))});
    }
    found.push_back(known->quantity);
    headers.push_back(known);
  }
  const auto quantities = track_detail::kind_quantities(kind);
  std::array<std::size_t, 4> token_of_column{};
  for (std::size_t column = 0; column < 4; ++column) {
    const auto at = std::find(found.begin(), found.end(), quantities[column]);
    if (at == found.end() || found.size() != 4) {
      throw_header(table, header, kind, found);
    }
    const auto token = static_cast<std::size_t>(at - found.begin());
    token_of_column[column] = token;
    table.fields[column] = fmt::format("column {} ({})", token + 1, names[token]);
    table.factors[column] = headers[token]->to_file_unit;
  }
  return token_of_column;
}

RowTable read_csv(const std::vector<TextLine>& lines, RowTable table, TrackKind kind) {
  const TextLine& header = lines.front();
  const auto names = split_commas(header.text);
  if (parse_number(names.front())) {
    throw InputError(InputErrorDetail{
        line_source(table, header.number), "header", std::string(header.text),
        fmt::format("a header row naming the columns with units, e.g. {}", kind_columns(kind)),
        "a CSV track needs a header row"});
  }
  const auto token_of_column = map_header(table, header, kind, names);
  const std::string what =
      fmt::format("comma-separated values, as the header on line {}", header.number);
  for (std::size_t index = 1; index < lines.size(); ++index) {
    const auto tokens = split_commas(lines[index].text);
    check_token_count(table, lines[index], tokens.size(), names.size(), what);
    add_row(table, lines[index], tokens, token_of_column);
  }
  return table;
}

// A UTF-8 byte-order mark (some editors write one) is not data; a NUL
// byte is a damaged or binary file.
std::string_view checked_text(std::string_view text, const std::filesystem::path& source) {
  if (const std::optional<TextProblem> problem = find_nul_byte(text)) {
    throw InputError(InputErrorDetail{source.string(), fmt::format("line {}", problem->line),
                                      fmt::format("column {}", problem->column), problem->allowed,
                                      problem->message});
  }
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  return text.substr(0, 3) == kByteOrderMark ? text.substr(3) : text;
}

RowTable read_rows(std::string_view text, const std::filesystem::path& source, TrackKind kind) {
  text = checked_text(text, source);
  RowTable table;
  table.file = source.string();
  const std::vector<TextLine> lines = data_lines(text);
  const bool csv = !lines.empty() && lines.front().text.find(',') != std::string_view::npos;
  return csv ? read_csv(lines, std::move(table), kind)
             : read_four_column(lines, std::move(table), kind, declared_columns(text));
}

std::string read_file_text(const std::filesystem::path& file) {
  return read_input_file(file, "a readable track file", kMaxDataFileBytes);
}

}  // namespace

Track parse_track(std::string_view text, const std::filesystem::path& source, TrackKind kind) {
  return track_detail::checked_track(read_rows(text, source, kind), kind,
                                     track_detail::track_rules(kind));
}

Track read_track(const std::filesystem::path& file, TrackKind kind) {
  return parse_track(read_file_text(file), file, kind);
}

Track parse_waypoints(std::string_view text, const std::filesystem::path& source, TrackKind kind) {
  return track_detail::checked_track(read_rows(text, source, kind), kind,
                                     track_detail::waypoint_rules());
}

Track read_waypoints(const std::filesystem::path& file, TrackKind kind) {
  return parse_waypoints(read_file_text(file), file, kind);
}

void write_track(std::ostream& out, const Track& track, TrackFileFormat format) {
  const RowTable table = track_detail::rows_from_track(track);
  const std::string_view separator = format == TrackFileFormat::kCsv ? "," : " ";
  if (format == TrackFileFormat::kFourColumn) {
    out << "# f111sim reference track, kind " << track_kind_name(track.kind)
        << " (DSTO-RR-0129 §5 four-column free format)\n# ";
  }
  out << kind_columns(track.kind, separator) << '\n';
  for (const auto& row : table.rows) {
    std::array<std::string, 4> texts;
    std::transform(row.begin(), row.end(), texts.begin(), track_detail::number_text);
    out << join_cells(texts, separator) << '\n';
  }
}

}  // namespace f111
