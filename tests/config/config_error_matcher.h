// Test helper: the message of the ConfigError a call throws.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "flatslide/yaml_fields.h"

namespace flatslide {

// The ConfigError message `call` throws; fails the test if it throws none.
inline std::string config_error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError";
  return "";
}

}  // namespace flatslide
