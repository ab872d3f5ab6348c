#include "f111/common/error.h"

#include <utility>

namespace f111 {

std::string format_input_error(const InputErrorDetail& detail) {
  std::string message = detail.source.empty() ? std::string("input") : detail.source;
  message += ": ";
  message += detail.field.empty() ? std::string("value") : detail.field;
  if (!detail.value.empty()) {
    message += " = " + detail.value;
  }
  if (!detail.problem.empty()) {
    message += ": " + detail.problem;
  }
  if (!detail.allowed.empty()) {
    message += "; allowed: " + detail.allowed;
  }
  return message;
}

InputError::InputError(InputErrorDetail detail)
    : std::runtime_error(format_input_error(detail)), detail_(std::move(detail)) {}

}  // namespace f111
