// Wall-clock timing of the steps that filters and commands report (timings_ms in the JSON). Pure C++.
#pragma once

#include <chrono>

namespace cm
{

/// Milliseconds elapsed since `start` on the steady clock.
inline double MillisecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace cm
