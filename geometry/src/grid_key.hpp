#pragma once
// Integer grid coordinates packed into one 64-bit key (three signed 21-bit fields: +-2^20 cells
// per axis), for the spatial hashes of geometry/.
#include <cmath>
#include <cstdint>

namespace ontoplan::geometry::detail {

constexpr std::int64_t gridFieldBits = 21;
constexpr std::int64_t gridFieldMask = (std::int64_t{1} << gridFieldBits) - 1;
constexpr std::int64_t gridFieldOffset = std::int64_t{1} << (gridFieldBits - 1);

inline std::int64_t packGrid(std::int64_t x, std::int64_t y, std::int64_t z) {
  return ((x + gridFieldOffset) & gridFieldMask) |
         (((y + gridFieldOffset) & gridFieldMask) << gridFieldBits) |
         (((z + gridFieldOffset) & gridFieldMask) << (2 * gridFieldBits));
}

/// Field i (0: x, 1: y, 2: z) of a packed key.
inline std::int64_t gridField(std::int64_t key, int i) {
  return ((key >> (i * gridFieldBits)) & gridFieldMask) - gridFieldOffset;
}

/// The grid cell of size `cell` holding coordinate v.
inline std::int64_t gridCell(double v, double cell) {
  return static_cast<std::int64_t>(std::floor(v / cell));
}

}  // namespace ontoplan::geometry::detail
