#pragma once
// The message of the ConfigError a call throws, for tests of error messages.
#include <gtest/gtest.h>

#include <string>

#include "hierarch/config/config_error.hpp"

namespace hierarch::test {

/// The message of the ConfigError `f` throws; fails the test when it throws none
/// (any other exception escapes and fails the test too).
template <typename F>
std::string configError(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

}  // namespace hierarch::test
