// Exact integer linear algebra for small matrices (linking matrices, homology coordinates): unimodular row
// reduction, integer kernels and Hermite normal forms, and Z2 elimination. Pure C++; entries are 64-bit with
// overflow checks (std::overflow_error), never rounded.
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace cm
{

using IntegerMatrix = Eigen::Matrix<std::int64_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Row Hermite normal form of the integer matrix (its rows span the same lattice): zero rows dropped, leading
/// entries positive and strictly increasing in column, entries above each leading entry in [0, leading).
IntegerMatrix HermiteNormalForm(const IntegerMatrix& rows);

/// A Z-basis of the left kernel {c ∈ Z^m : cᵀ M = 0} of the m × n integer matrix M, as the rows of a matrix in
/// Hermite normal form. Because it comes from a unimodular transformation, it is a basis of the lattice of all
/// integer solutions (not merely of the rational kernel), so its reduction mod 2 is a basis of the mod-2 image.
IntegerMatrix IntegerLeftKernel(const IntegerMatrix& m);

/// Rank over Z2 of the rows (entries taken mod 2).
int RankMod2(const IntegerMatrix& rows);

/// A basis (rows, entries 0/1) of {a ∈ Z2^n : rows · a = 0 mod 2}, the annihilator of the rows' Z2 span.
IntegerMatrix NullSpaceMod2(const IntegerMatrix& rows);

} // namespace cm
