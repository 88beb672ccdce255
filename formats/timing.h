// Wall-time measurement for the tools' stage timings (statistics only: never
// part of a data output). Include it in .cpp files only.
#pragma once
#include <chrono>

namespace tmq {

using Clock = std::chrono::steady_clock;

// Milliseconds elapsed on the steady clock since t0.
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace tmq
