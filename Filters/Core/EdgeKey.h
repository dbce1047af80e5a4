// A 64-bit key of an undirected edge (or any unordered pair of 32-bit ids) for hash maps. Pure C++.
#pragma once

#include <algorithm>
#include <cstdint>

namespace cm
{

/// The same key for (a, b) and (b, a): the lower id in the high 32 bits, the higher id in the low 32 bits.
inline std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | static_cast<std::uint32_t>(std::max(a, b));
}

} // namespace cm
