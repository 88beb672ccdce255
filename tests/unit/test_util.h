// Helpers shared by the unit tests.
#pragma once
#include <gtest/gtest.h>

#include "formats/errors.h"

namespace tmq::test {

// Runs f and returns the tmq::Error it throws; records a test failure (and
// returns an Error with ExitCode::ok) when it throws none.
template <class F>
Error catch_error(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "no tmq::Error thrown";
  return Error(ExitCode::ok, "none");
}

}  // namespace tmq::test
