#include "IntegerLattice.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace cm
{

namespace
{

std::int64_t Checked(__int128 value)
{
  if (value > static_cast<__int128>(INT64_MAX / 4) || value < -static_cast<__int128>(INT64_MAX / 4))
  {
    throw std::overflow_error("integer row reduction overflowed 62 bits");
  }
  return static_cast<std::int64_t>(value);
}

// row[target] -= q * row[source]
void SubtractRow(IntegerMatrix& a, int target, int source, std::int64_t q)
{
  if (q == 0)
  {
    return;
  }
  for (int c = 0; c < a.cols(); ++c)
  {
    a(target, c) = Checked(static_cast<__int128>(a(target, c)) - static_cast<__int128>(q) * a(source, c));
  }
}

// Floor division for a possibly negative numerator and a positive denominator.
std::int64_t FloorDiv(std::int64_t a, std::int64_t b)
{
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0)))
  {
    --q;
  }
  return q;
}

// Unimodular row echelon form on the first `columns` columns of `a` (all columns of `a` are transformed); returns
// the number of pivot rows. Euclid on each column, so only integer operations of determinant ±1 are used.
int EchelonRows(IntegerMatrix& a, int columns)
{
  const int m = static_cast<int>(a.rows());
  int r = 0;
  for (int c = 0; c < columns && r < m; ++c)
  {
    for (;;)
    {
      int pivot = -1;
      for (int i = r; i < m; ++i)
      {
        if (a(i, c) != 0 && (pivot < 0 || std::llabs(a(i, c)) < std::llabs(a(pivot, c))))
        {
          pivot = i;
        }
      }
      if (pivot < 0)
      {
        break; // column is zero below r
      }
      bool others = false;
      for (int i = r; i < m; ++i)
      {
        if (i != pivot && a(i, c) != 0)
        {
          SubtractRow(a, i, pivot, a(i, c) / a(pivot, c));
          others = others || a(i, c) != 0;
        }
      }
      if (!others)
      {
        a.row(r).swap(a.row(pivot));
        if (a(r, c) < 0)
        {
          a.row(r) = -a.row(r);
        }
        ++r;
        break;
      }
    }
  }
  return r;
}

} // namespace

IntegerMatrix HermiteNormalForm(const IntegerMatrix& rows)
{
  IntegerMatrix a = rows;
  const int rank = EchelonRows(a, static_cast<int>(a.cols()));
  a.conservativeResize(rank, a.cols());
  // Reduce the entries above each leading entry into [0, leading).
  for (int r = 0; r < rank; ++r)
  {
    int lead = 0;
    while (a(r, lead) == 0)
    {
      ++lead;
    }
    for (int i = 0; i < r; ++i)
    {
      SubtractRow(a, i, r, FloorDiv(a(i, lead), a(r, lead)));
    }
  }
  return a;
}

IntegerMatrix IntegerLeftKernel(const IntegerMatrix& m)
{
  const int rows = static_cast<int>(m.rows());
  const int cols = static_cast<int>(m.cols());
  IntegerMatrix augmented(rows, cols + rows);
  augmented.leftCols(cols) = m;
  augmented.rightCols(rows).setIdentity();
  const int rank = EchelonRows(augmented, cols);
  const IntegerMatrix kernel = augmented.bottomRightCorner(rows - rank, rows);
  return HermiteNormalForm(kernel);
}

namespace
{

std::vector<std::vector<char>> Mod2Rows(const IntegerMatrix& rows)
{
  std::vector<std::vector<char>> out(rows.rows(), std::vector<char>(rows.cols()));
  for (int i = 0; i < rows.rows(); ++i)
  {
    for (int j = 0; j < rows.cols(); ++j)
    {
      out[i][j] = static_cast<char>(rows(i, j) & 1);
    }
  }
  return out;
}

// Reduced row echelon form over Z2 in place; returns the pivot column of each nonzero row.
std::vector<int> ReduceMod2(std::vector<std::vector<char>>& a, int n)
{
  std::vector<int> pivots;
  int r = 0;
  for (int c = 0; c < n && r < static_cast<int>(a.size()); ++c)
  {
    int pivot = -1;
    for (int i = r; i < static_cast<int>(a.size()); ++i)
    {
      if (a[i][c])
      {
        pivot = i;
        break;
      }
    }
    if (pivot < 0)
    {
      continue;
    }
    std::swap(a[r], a[pivot]);
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
    {
      if (i != r && a[i][c])
      {
        for (int j = 0; j < n; ++j)
        {
          a[i][j] ^= a[r][j];
        }
      }
    }
    pivots.push_back(c);
    ++r;
  }
  a.resize(r);
  return pivots;
}

} // namespace

int RankMod2(const IntegerMatrix& rows)
{
  std::vector<std::vector<char>> a = Mod2Rows(rows);
  return static_cast<int>(ReduceMod2(a, static_cast<int>(rows.cols())).size());
}

IntegerMatrix NullSpaceMod2(const IntegerMatrix& rows)
{
  const int n = static_cast<int>(rows.cols());
  std::vector<std::vector<char>> a = Mod2Rows(rows);
  const std::vector<int> pivots = ReduceMod2(a, n);
  std::vector<char> isPivot(n, 0);
  for (int p : pivots)
  {
    isPivot[p] = 1;
  }
  IntegerMatrix basis(n - static_cast<int>(pivots.size()), n);
  basis.setZero();
  int k = 0;
  for (int free = 0; free < n; ++free)
  {
    if (isPivot[free])
    {
      continue;
    }
    basis(k, free) = 1;
    for (size_t r = 0; r < pivots.size(); ++r)
    {
      basis(k, pivots[r]) = a[r][free];
    }
    ++k;
  }
  return basis;
}

} // namespace cm
