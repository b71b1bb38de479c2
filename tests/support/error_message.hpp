#pragma once
// The message of the DataError a piece of code throws, for tests that check what it says.

#include <string>

#include "sumonav/core/errors.hpp"

namespace sumonav::test {

/// What the DataError `f()` throws says, or "" when it throws none (any other exception
/// passes through).
template <typename F>
std::string data_error(F f) {
  try {
    f();
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sumonav::test
