#pragma once
// refusal(f): the message of the InputError that f throws; a test failure (and "") when f throws
// none.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "baseplan/common/error.h"

namespace baseplan::test {

inline std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "not refused";
  return {};
}

}  // namespace baseplan::test
