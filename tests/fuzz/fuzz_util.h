// Shared by the libFuzzer targets (make fuzz, scripts/fuzz.sh): a reader may
// refuse its input with a tmq::Error (that is its job); anything else (another
// exception, a crash, a sanitizer report, a leak) is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/errors.h"

namespace tmq::fuzz {

inline std::string bytes(const uint8_t* data, size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

template <class F>
int refuse_or_accept(F&& f) {
  try {
    f();
  } catch (const tmq::Error&) {
  }
  return 0;
}

}  // namespace tmq::fuzz
