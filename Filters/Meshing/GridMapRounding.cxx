// Rounding of the integer grid map (IntegerGridMap.h) to the lattice: the periods on the generator loops (plain,
// even, or the sweepable lattice of genus 1) and the offsets of the zeros to integer points.
#include "IntegerGridMapSteps.h"

#include "HomologyBasis.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace cm
{
namespace gridmap
{

namespace
{

long long ExtendedGcd(long long a, long long b, long long& x, long long& y)
{
  if (b == 0)
  {
    x = a >= 0 ? 1 : -1;
    y = 0;
    return std::llabs(a);
  }
  long long x1 = 0, y1 = 0;
  const long long g = ExtendedGcd(b, a % b, x1, y1);
  x = y1;
  y = x1 - (a / b) * y1;
  return g;
}

// Genus 1 (DESIGN.md §4.7): integer periods (U, V) on the two generator loops such that the leaf class m — the
// primitive combination with zero V-period — has U-period M = 4k > 0 and a class l with V-period g (the number of
// rows) has U-period a multiple of k. (m, l) is a Z-basis of H_1, so these two numbers fix the generator periods.
bool SweepableRounding(const std::vector<std::array<double, 2>>& raw, std::vector<std::array<long long, 2>>& rounded,
  IntegerGridMap& result, std::string& error)
{
  if (raw.size() != 2)
  {
    error = "the sweepable option needs a genus-1 surface (it has genus " + std::to_string(raw.size() / 2) + ")";
    return false;
  }
  const long long v1 = std::llround(raw[0][1]), v2 = std::llround(raw[1][1]);
  long long x = 0, y = 0;
  const long long rows = ExtendedGcd(v1, v2, x, y); // v1 x + v2 y = rows
  if (rows == 0)
  {
    error = "the leaf coordinate has no periods, so its leaves are not closed loops of one class";
    return false;
  }
  long long m1 = v2 / rows, m2 = -v1 / rows; // V-period of m: 0
  double leafPeriod = m1 * raw[0][0] + m2 * raw[1][0];
  if (leafPeriod < 0.0)
  {
    m1 = -m1;
    m2 = -m2;
    leafPeriod = -leafPeriod;
  }
  const long long k = std::max<long long>(1, std::llround(leafPeriod / 4.0));
  const long long leafEdges = 4 * k;
  const double twistPeriod = x * raw[0][0] + y * raw[1][0];
  const long long twist = k * std::llround(twistPeriod / static_cast<double>(k));
  const long long det = m1 * y - m2 * x; // ±1
  rounded.assign(2, { 0, 0 });
  rounded[0] = { (y * leafEdges - m2 * twist) / det, v1 };
  rounded[1] = { (m1 * twist - x * leafEdges) / det, v2 };
  result.LeafEdges = leafEdges;
  result.Rows = rows;
  result.Twist = ((twist % leafEdges) + leafEdges) % leafEdges;
  return true;
}

// Translates of the origin by small integer combinations of the generator periods, enough for the images of a
// zero near another one.
std::vector<std::array<long long, 2>> NearbyPeriodTranslates(const std::vector<std::array<long long, 2>>& periods)
{
  std::vector<std::array<long long, 2>> lattice{ { 0, 0 } };
  for (const auto& g : periods)
  {
    const size_t count = lattice.size();
    for (size_t i = 0; i < count; ++i)
    {
      lattice.push_back({ lattice[i][0] + g[0], lattice[i][1] + g[1] });
      lattice.push_back({ lattice[i][0] - g[0], lattice[i][1] - g[1] });
    }
    if (lattice.size() > 729)
    {
      break; // enough translates for the nearby images
    }
  }
  return lattice;
}

} // namespace

bool RoundPeriods(const SurfaceMesh& mesh, const MeshTopology& topology, const Eigen::MatrixXd& alpha,
  const IntegerGridMapOptions& options, IntegerGridMap& result, PeriodRounding& periodRounding, std::string& error)
{
  const int numEdges = topology.NumberOfEdges();
  // Periods on the tree-cotree generator loops, rounded; θ = Σ r_k θ_k corrects them exactly.
  // θ_k: the harmonic forms of the caller when given (then θ = Σ r_k θ_k is already the energy-minimising
  // correction of the periods and, without zeros, nothing is left to solve), else the dual cochains of fresh
  // tree-cotree generators (harmonically corrected by the solve below).
  const bool harmonicBasis = options.Generators && options.Harmonic && options.Harmonic->rows() == numEdges &&
    options.Harmonic->cols() == static_cast<Eigen::Index>(options.Generators->Loops.size());
  periodRounding.HarmonicBasis = harmonicBasis;
  HomologyGenerators ownGenerators;
  if (!harmonicBasis)
  {
    ownGenerators = TreeCotreeGenerators(topology, mesh.Points);
  }
  const HomologyGenerators& generators = harmonicBasis ? *options.Generators : ownGenerators;
  const Eigen::MatrixXd theta = harmonicBasis ? *options.Harmonic : DualCohomologyBasis(topology, generators);
  const int numLoops = static_cast<int>(generators.Loops.size());
  Eigen::MatrixXd rounding = Eigen::MatrixXd::Zero(numLoops, 2);
  result.GeneratorLoops = generators.Loops;
  for (int k = 0; k < numLoops; ++k)
  {
    Chain chain;
    if (!ChainOfClosedWalk(topology, generators.Loops[k], chain, error))
    {
      return false;
    }
    const Eigen::VectorXd p = Periods(chain, alpha);
    std::array<long long, 2> rounded{};
    for (int c = 0; c < 2; ++c)
    {
      const bool even = c == 0 && (options.EvenLeaves || options.Sweepable);
      rounded[c] = even ? 2 * std::llround(p[c] / 2.0) : std::llround(p[c]);
    }
    result.RawPeriods.push_back({ p[0], p[1] });
    result.GeneratorPeriods.push_back(rounded);
  }
  if (options.Sweepable &&
    !SweepableRounding(result.RawPeriods, result.GeneratorPeriods, result, error))
  {
    return false;
  }
  for (int k = 0; k < numLoops; ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      rounding(k, c) = static_cast<double>(result.GeneratorPeriods[k][c]) - result.RawPeriods[k][c];
    }
  }
  periodRounding.PeriodFix = theta * rounding; // E × 2, closed, integer-period corrections
  return true;
}

void RoundZeroOffsets(const Eigen::MatrixXd& tree, const std::vector<Zero>& zeros, bool separateZeros,
  IntegerGridMap& result)
{
  // Each zero goes to the nearest integer point; with SeparateZeros, to the nearest one at least two grid steps
  // (L1) from every zero placed before it, modulo the period lattice: two zeros one step apart could be joined by
  // two distinct quad edges (one on each sheet of their cones), which no polygon mesh can represent. The plain
  // rounding is kept when no candidate is free.
  result.ZeroShift.assign(zeros.size(), { 0.0, 0.0 });
  const std::vector<std::array<long long, 2>> lattice = NearbyPeriodTranslates(result.GeneratorPeriods);
  std::vector<std::array<long long, 2>> placedZeros{ { 0, 0 } };
  for (size_t k = 1; k < zeros.size(); ++k)
  {
    const double px = tree(zeros[k].Vertex, 0), py = tree(zeros[k].Vertex, 1);
    std::vector<std::pair<double, std::array<long long, 2>>> candidates;
    for (int a = -1; a <= 1; ++a)
    {
      for (int b = -1; b <= 1; ++b)
      {
        const std::array<long long, 2> c{ std::llround(px) + a, std::llround(py) + b };
        candidates.push_back({ std::hypot(c[0] - px, c[1] - py), c });
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
      [](const auto& x, const auto& y) { return x.first < y.first; });
    std::array<long long, 2> chosen = candidates.front().second;
    for (const auto& [distance, c] : candidates)
    {
      if (!separateZeros)
      {
        break;
      }
      bool free = true;
      for (const auto& other : placedZeros)
      {
        for (const auto& l : lattice)
        {
          const long long dx = c[0] - other[0] + l[0], dy = c[1] - other[1] + l[1];
          if (std::llabs(dx) + std::llabs(dy) <= 1)
          {
            free = false;
          }
        }
      }
      if (free)
      {
        chosen = c;
        break;
      }
    }
    placedZeros.push_back(chosen);
    result.ZeroShift[k] = { static_cast<double>(chosen[0]) - px, static_cast<double>(chosen[1]) - py };
  }
}

} // namespace gridmap
} // namespace cm
