#pragma once

#include <stdexcept>
#include <string>

namespace f111 {

// Where a bad value came from and what would have been accepted. Every
// input error in f111sim carries one, so that a message always names the
// file (or command-line option), the field, the offending value and the
// allowed range or set.
struct InputErrorDetail {
  std::string source;   // file path, "command line", or a component name
  std::string field;    // JSON path, table/axis name, option name
  std::string value;    // the offending value, as text
  std::string allowed;  // what is allowed, e.g. "0 to 65000 ft"
  std::string problem;  // optional extra explanation
};

// Bad user input: a value out of range, a malformed file, an unknown key.
// The app maps it to exit status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(InputErrorDetail detail);
  const InputErrorDetail& detail() const { return detail_; }

 private:
  InputErrorDetail detail_;
};

// A failure while computing with valid input (no trim, divergence, NaN).
// The app maps it to exit status 1 during a run, 2 for trim requests.
class ComputationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Formats a detail as one readable line:
//   "<source>: <field> = <value>: <problem>; allowed: <allowed>"
std::string format_input_error(const InputErrorDetail& detail);

}  // namespace f111
