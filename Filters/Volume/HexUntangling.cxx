#include "HexUntangling.h"

#include "FoldoverFreeEnergy.h"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace cm
{

namespace
{

// One hex corner: its vertex, its three neighbours (HexCornerNeighbours order) and 1/h of its hex.
struct CornerElement
{
  int Corner;
  std::array<int, 3> Neighbour;
  double InverseSize;
};

class UntanglingEnergy
{
public:
  // The points with movable[v] set are free, the elements the corners of the hexes with a free point.
  UntanglingEnergy(const HexMesh& mesh, const std::vector<char>& movable, double volumeWeight)
    : Points(mesh.Points)
    , Free(mesh.Points.size(), -1)
    , VolumeWeight(volumeWeight)
  {
    for (size_t v = 0; v < mesh.Points.size(); ++v)
    {
      this->Free[v] = movable[v] ? this->NumberOfFree++ : -1;
    }
    int used = 0;
    for (size_t h = 0; h < mesh.Hexes.size(); ++h)
    {
      bool moves = false;
      for (int v : mesh.Hexes[h])
      {
        moves = moves || movable[v];
      }
      if (!moves)
      {
        continue;
      }
      ++used;
      // The hex's size: its mean edge length in the placement (defined for inverted hexes too, unlike a volume).
      double length = 0.0;
      for (int c = 0; c < 8; ++c)
      {
        for (int i = 0; i < 3; ++i)
        {
          length += (mesh.Points[mesh.Hexes[h][HexCornerNeighbours[c][i]]] - mesh.Points[mesh.Hexes[h][c]]).norm();
        }
      }
      length /= 24.0;
      this->MeanSize += length;
      for (int c = 0; c < 8; ++c)
      {
        CornerElement element{ mesh.Hexes[h][c], {}, length > 0.0 ? 1.0 / length : 1.0 };
        for (int i = 0; i < 3; ++i)
        {
          element.Neighbour[i] = mesh.Hexes[h][HexCornerNeighbours[c][i]];
        }
        this->Elements.push_back(element);
      }
    }
    this->MeanSize /= std::max(used, 1);
  }

  int Size() const { return 3 * this->NumberOfFree; }
  long long NumberOfElements() const { return static_cast<long long>(this->Elements.size()); }
  double MeanHexSize() const { return this->MeanSize; }

  Eigen::VectorXd Gather() const
  {
    Eigen::VectorXd x(this->Size());
    for (size_t v = 0; v < this->Points.size(); ++v)
    {
      if (this->Free[v] >= 0)
      {
        x.segment<3>(3 * this->Free[v]) = this->Points[v];
      }
    }
    return x;
  }
  void Scatter(const Eigen::VectorXd& x)
  {
    for (size_t v = 0; v < this->Points.size(); ++v)
    {
      if (this->Free[v] >= 0)
      {
        this->Points[v] = x.segment<3>(3 * this->Free[v]);
      }
    }
  }
  const std::vector<Eigen::Vector3d>& Positions() const { return this->Points; }

  // det J of every corner, in units of the hex's size cubed.
  double MinDeterminant(int* inverted = nullptr) const
  {
    double smallest = std::numeric_limits<double>::infinity();
    int count = 0;
    for (const CornerElement& e : this->Elements)
    {
      const double d = this->Jacobian(e).determinant();
      smallest = std::min(smallest, d);
      count += d > 0.0 ? 0 : 1;
    }
    if (inverted)
    {
      *inverted = count;
    }
    return smallest;
  }

  // Σ f_ε over the corners at the points Scatter set, and its gradient with respect to the free coordinates.
  double Evaluate(double epsilon, Eigen::VectorXd* gradient)
  {
    ++this->Evaluations;
    if (gradient)
    {
      gradient->setZero(this->Size());
    }
    double total = 0.0;
    Eigen::Matrix3d derivative;
    for (const CornerElement& e : this->Elements)
    {
      total += FoldoverFreeElementEnergy<3>(this->Jacobian(e), epsilon, this->VolumeWeight,
        gradient ? &derivative : nullptr);
      if (!gradient)
      {
        continue;
      }
      // J's column i is (x_i − x_c) / h: ∂f/∂x_i is column i of ∂f/∂J over h, ∂f/∂x_c minus their sum.
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int i = 0; i < 3; ++i)
      {
        const Eigen::Vector3d g = derivative.col(i) * e.InverseSize;
        sum += g;
        if (const int f = this->Free[e.Neighbour[i]]; f >= 0)
        {
          gradient->segment<3>(3 * f) += g;
        }
      }
      if (const int f = this->Free[e.Corner]; f >= 0)
      {
        gradient->segment<3>(3 * f) -= sum;
      }
    }
    return total;
  }

  int Evaluations = 0;

private:
  Eigen::Matrix3d Jacobian(const CornerElement& e) const
  {
    Eigen::Matrix3d j;
    for (int i = 0; i < 3; ++i)
    {
      j.col(i) = (this->Points[e.Neighbour[i]] - this->Points[e.Corner]) * e.InverseSize;
    }
    return j;
  }

  std::vector<Eigen::Vector3d> Points;
  std::vector<int> Free; // free index of each point, −1 when fixed
  int NumberOfFree = 0;
  std::vector<CornerElement> Elements;
  double VolumeWeight;
  double MeanSize = 0.0;
};

// The ε sequence on one region (Algorithm 1 of the paper) from `epsilon`: with σ the relative decrease of F_ε over
// the last minimization (at least minimumDecrease; the paper's is 0.1) and μ = (1 − σ) χ(D_min, ε),
// ε = 2 √(μ (μ − D_min)) while D_min < μ. Stops when nothing is inverted, after StallIterations rounds without
// fewer inverted corners, or at the work limit. Returns the inverted corners left.
int UntangleRegion(UntanglingEnergy& energy, const HexUntanglingOptions& options, double minimumDecrease,
  double epsilon, long long workLimit, HexUntanglingStatistics& statistics)
{
  const int evaluationsBefore = energy.Evaluations;
  const long long workBefore = statistics.CornerEvaluations;
  int corners = 0;
  double minDeterminant = energy.MinDeterminant(&corners);
  int fewest = corners, sinceFewest = 0;
  for (int outer = 0; outer < options.OuterIterations && corners > 0 && sinceFewest < options.StallIterations &&
       statistics.CornerEvaluations < workLimit;
       ++outer)
  {
    ++statistics.OuterIterations;
    const double before = energy.Evaluate(epsilon, nullptr);
    LbfgsOptions lbfgs;
    lbfgs.Iterations = options.InnerIterations;
    lbfgs.Memory = options.Memory;
    lbfgs.FirstStep = 0.1 * energy.MeanHexSize();
    Eigen::VectorXd x = energy.Gather();
    statistics.InnerIterations += MinimizeLbfgs(
      [&](const Eigen::VectorXd& point, Eigen::VectorXd& gradient) {
        energy.Scatter(point);
        return energy.Evaluate(epsilon, &gradient);
      },
      x, lbfgs);
    energy.Scatter(x);
    const double after = energy.Evaluate(epsilon, nullptr);
    const double sigma = std::max(1.0 - after / before, minimumDecrease);
    minDeterminant = energy.MinDeterminant(&corners);
    statistics.CornerEvaluations = workBefore + (energy.Evaluations - evaluationsBefore) * energy.NumberOfElements();
    sinceFewest = corners < fewest ? 0 : sinceFewest + 1;
    fewest = std::min(fewest, corners);
    epsilon = FoldoverFreeNextEpsilon(epsilon, minDeterminant, sigma);
  }
  statistics.EnergyEvaluations += energy.Evaluations;
  return corners;
}

// The free points within `rings` hex rings of the inverted hexes (rings < 0: every free point).
std::vector<char> RegionAroundInverted(const HexMesh& mesh, int numFixed, int rings)
{
  std::vector<char> movable(mesh.Points.size(), 0), inRegion(mesh.Points.size(), 0);
  for (size_t h = 0; h < mesh.Hexes.size(); ++h)
  {
    if (rings < 0 || HexMinCornerScaledJacobian(mesh, static_cast<int>(h)) <= 0.0)
    {
      for (int v : mesh.Hexes[h])
      {
        inRegion[v] = 1;
      }
    }
  }
  for (int ring = 0; ring < rings; ++ring)
  {
    std::vector<char> grown = inRegion;
    for (const auto& hex : mesh.Hexes)
    {
      if (std::any_of(hex.begin(), hex.end(), [&](int v) { return inRegion[v] != 0; }))
      {
        for (int v : hex)
        {
          grown[v] = 1;
        }
      }
    }
    inRegion = std::move(grown);
  }
  for (size_t v = static_cast<size_t>(std::max(numFixed, 0)); v < mesh.Points.size(); ++v)
  {
    movable[v] = inRegion[v];
  }
  return movable;
}

} // namespace

bool UntangleHexMeshGlobally(HexMesh& mesh, int numFixed, const HexUntanglingOptions& options,
  HexUntanglingStatistics& statistics)
{
  const auto start = std::chrono::steady_clock::now();
  statistics = HexUntanglingStatistics();
  int inverted = 0;
  double smallest = 0.0;
  HexQualityCensus(mesh, inverted, smallest);
  statistics.InvertedBefore = statistics.InvertedAfter = inverted;
  HexMesh current = mesh;
  // Only the points near inverted hexes move (the rest of the mesh is fine and would only cost time, and its
  // energy would hide the inverted ones' decrease in σ); a region that cannot be untangled is grown.
  // (rings, σ floor): fast first, then the paper's 0.1 on wider regions where that stalls.
  const std::pair<int, double> passes[] = { { 3, options.MinimumDecrease }, { 6, 0.1 }, { 12, 0.1 }, { -1, 0.1 } };
  const long long workLimit = static_cast<long long>(options.WorkPerCorner * 8.0 * mesh.Hexes.size());
  // Every pass starts from ε of the input's smallest determinant: a pass that stalled did so with its ε near 0,
  // where the barrier holds the last corners just below det 0; a smooth energy again lets them through.
  double startEpsilon = 0.0;
  for (const auto& [rings, minimumDecrease] : passes)
  {
    if (inverted == 0 || statistics.CornerEvaluations >= workLimit)
    {
      break;
    }
    UntanglingEnergy energy(current, RegionAroundInverted(current, numFixed, rings),
      std::clamp(options.VolumeWeight, 0.0, 1.0));
    if (energy.Size() == 0)
    {
      break;
    }
    ++statistics.Regions;
    if (startEpsilon == 0.0)
    {
      const double minDeterminant = energy.MinDeterminant();
      startEpsilon = FoldoverFreeFirstEpsilon(minDeterminant);
    }
    UntangleRegion(energy, options, minimumDecrease, startEpsilon, workLimit, statistics);
    HexMesh trial = current;
    trial.Points = energy.Positions();
    int now = 0;
    HexQualityCensus(trial, now, smallest);
    if (now < inverted)
    {
      current = std::move(trial);
      inverted = now;
    }
  }
  if (inverted < statistics.InvertedBefore)
  {
    mesh.Points = current.Points;
    statistics.InvertedAfter = inverted;
  }
  statistics.Ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return statistics.InvertedAfter == 0;
}

} // namespace cm
