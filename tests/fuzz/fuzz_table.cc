// libFuzzer target: a database table-set file's text (f111sim-tables/1)
// through the checked JSON reader and the table constructor, then one
// look-up at the middle of every table.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "f111/common/error.h"
#include "f111/database/table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const f111::TableSet set = f111::parse_table_set_text(text, "fuzz.json");
    for (const auto& [name, table] : set.tables()) {
      std::vector<double> point;
      for (const f111::TableAxis& axis : table.axes()) {
        point.push_back(0.5 * (axis.breakpoints.front() + axis.breakpoints.back()));
      }
      (void)table.lookup(point);
    }
  } catch (const f111::InputError&) {
  }
  return 0;
}
