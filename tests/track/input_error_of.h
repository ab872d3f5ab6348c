#pragma once

#include <catch2/catch.hpp>
#include <functional>

#include "f111/common/error.h"

namespace f111::test {

// The detail of the InputError `action` throws; fails the test if it
// throws none.
inline InputErrorDetail input_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.detail();
  }
  FAIL("no InputError thrown");
  return {};
}

}  // namespace f111::test
