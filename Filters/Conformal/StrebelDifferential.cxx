#include "StrebelDifferential.h"

#include "CotanOperators.h"
#include "DomainGeometry.h"
#include "IntegerLattice.h"
#include "LinkingNumbers.h"
#include "SelfIntersections.h"
#include "Timing.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace cm
{

namespace
{

std::string Format(const IntegerMatrix& m)
{
  std::ostringstream text;
  text << m.format(Eigen::IOFormat(0, Eigen::DontAlignCols, " ", "; ", "", "", "[", "]"));
  return text.str();
}

// The exact inverse of a unimodular integer matrix (false when it is not unimodular).
bool UnimodularInverse(const IntegerMatrix& m, IntegerMatrix& inverse)
{
  const int n = static_cast<int>(m.rows());
  const Eigen::MatrixXd real = m.cast<double>();
  Eigen::FullPivLU<Eigen::MatrixXd> lu(real);
  if (!lu.isInvertible() || std::abs(std::abs(lu.determinant()) - 1.0) > 1e-6)
  {
    return false;
  }
  inverse = lu.inverse().array().round().cast<std::int64_t>().matrix();
  return m * inverse == IntegerMatrix::Identity(n, n);
}

} // namespace

const char* StrebelClassName(StrebelClass c)
{
  switch (c)
  {
    case StrebelClass::Meridians: return "meridians";
    case StrebelClass::Longitudes: return "longitudes";
    case StrebelClass::Explicit: return "explicit";
  }
  return "unknown";
}

bool SolidAdaptedBasis(const SurfaceMesh& mesh, const MeshTopology& topology, const HomologyGenerators& generators,
  const Eigen::MatrixXi& intersection, double pushOffFraction, Eigen::MatrixXi& a, Eigen::MatrixXi& b,
  std::string& error)
{
  const int n = static_cast<int>(generators.Loops.size());
  const int g = n / 2;
  // The linking analysis pushes loops "behind" the faces into Ω: orient the surface outward first.
  double volume = 0.0;
  for (int f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    const auto t = Triangle(mesh, f);
    volume += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]])) / 6.0;
  }
  SurfaceMesh flipped;
  std::unique_ptr<MeshTopology> flippedTopology;
  const SurfaceMesh* oriented = &mesh;
  const MeshTopology* orientedTopology = &topology;
  if (volume < 0.0)
  {
    flipped.Points = mesh.Points;
    for (int f = 0; f < mesh.NumberOfFaces(); ++f)
    {
      const auto t = Triangle(mesh, f);
      flipped.Faces.Add({ t[0], t[2], t[1] });
    }
    flippedTopology = std::make_unique<MeshTopology>(flipped.NumberOfPoints(), flipped.Faces);
    oriented = &flipped;
    orientedTopology = flippedTopology.get();
  }
  IntegerMatrix linking;
  const std::vector<std::array<int, 2>> crossings = FindSelfIntersections(mesh, 1);
  if (!crossings.empty())
  {
    error = "the surface intersects itself (faces " + std::to_string(crossings[0][0]) + " and " +
      std::to_string(crossings[0][1]) + " cross), so it does not bound a solid";
    return false;
  }
  try
  {
    const DomainDecomposition domain = DecomposeDomain(*oriented, *orientedTopology);
    (void)domain;
    const LinkingAnalysis analysis(*oriented, generators, pushOffFraction);
    linking = analysis.LinkingMatrix();
  }
  catch (const std::exception& failure)
  {
    // The hex-existence check's advice (its Method option) does not apply here.
    error = std::string("the surface does not bound a solid: ") + failure.what();
    for (const char* hint : { "; use Method=Homology", " (try a smaller push-off fraction or Method=Homology)",
           "; try Method=Homology" })
    {
      const size_t at = error.find(hint);
      if (at != std::string::npos)
      {
        error.erase(at, std::string(hint).size());
      }
    }
    return false;
  }
  const IntegerMatrix inside = IntegerLeftKernel(linking);
  const IntegerMatrix outside = IntegerLeftKernel(IntegerMatrix(linking.transpose()));
  if (inside.rows() != g || outside.rows() != g)
  {
    error = "the linking matrix " + Format(linking) + " of the pushed-off generator loops has " +
      std::to_string(inside.rows()) + " combinations bounding inside and " + std::to_string(outside.rows()) +
      " bounding outside, expected " + std::to_string(g) + " each (the surface intersects itself?)";
    return false;
  }
  const IntegerMatrix form = intersection.cast<std::int64_t>();
  const IntegerMatrix q = inside * form * outside.transpose();
  IntegerMatrix qInverse;
  if (!(inside * form * inside.transpose()).isZero() || !(outside * form * outside.transpose()).isZero() ||
    !UnimodularInverse(q, qInverse))
  {
    error = "the loops bounding inside and outside do not form a symplectic splitting of the homology "
            "(intersection pairing " + Format(q) + "): the surface does not bound a solid in R^3";
    return false;
  }
  // b = Q⁻ᵀ · outside gives a·b = Q Q⁻¹ = Id and keeps b·b = 0.
  const IntegerMatrix bb = qInverse.transpose() * outside;
  if (inside * form * bb.transpose() != IntegerMatrix::Identity(g, g))
  {
    error = "internal error: the adapted basis is not canonical";
    return false;
  }
  if (inside.cwiseAbs().maxCoeff() > 1000000 || bb.cwiseAbs().maxCoeff() > 1000000)
  {
    error = "the adapted homology basis has huge coefficients";
    return false;
  }
  a = inside.cast<int>();
  b = bb.cast<int>();
  return true;
}

namespace
{

// The options that do not depend on the surface.
StrebelStatus CheckOptions(const StrebelOptions& options, std::string& error)
{
  if (options.Mode != StrebelMode::Orientable)
  {
    error = "only the orientable Strebel differential (Mode = Orientable) is implemented";
    return StrebelStatus::InvalidInput;
  }
  if (!(options.Scale > 0.0) || !std::isfinite(options.Scale))
  {
    error = "Scale must be a positive number (leaf rows per unit of the class), got " + std::to_string(options.Scale);
    return StrebelStatus::InvalidInput;
  }
  if (!(options.CriticalLevelTolerance >= 0.0))
  {
    error = "CriticalLevelTolerance must be 0 or positive";
    return StrebelStatus::InvalidInput;
  }
  if (options.LeavesPerUnit < 0)
  {
    error = "LeavesPerUnit must be 0 (no picture) or positive";
    return StrebelStatus::InvalidInput;
  }
  return StrebelStatus::Ok;
}

// The class c: its periods on a_1..a_g, b_1..b_g (explicit, or 1 on the b's for meridians, on the a's for
// longitudes).
StrebelStatus ChooseClass(
  const StrebelOptions& options, int genus, Eigen::VectorXi& c, StrebelResult& result, std::string& error)
{
  const int n = 2 * genus;
  c = Eigen::VectorXi::Zero(n);
  if (options.Class == StrebelClass::Explicit)
  {
    if (static_cast<int>(options.Periods.size()) != n)
    {
      const std::string cycles = genus == 1 ? std::string("a1, b1")
                                            : "a1..a" + std::to_string(genus) + ", b1..b" + std::to_string(genus);
      error = "the explicit class needs " + std::to_string(n) + " periods (on " + cycles + ") for genus " +
        std::to_string(genus) + ", got " + std::to_string(options.Periods.size());
      return StrebelStatus::InvalidInput;
    }
    for (int i = 0; i < n; ++i)
    {
      const double p = options.Periods[i];
      if (!std::isfinite(p) || p != std::round(p) || std::abs(p) > 1e6)
      {
        std::ostringstream text;
        text << "period " << i + 1 << " (" << (i < genus ? "a" : "b") << (i % genus + 1) << ") is " << p
             << ": the class must be integral (only integer periods make every leaf closed)";
        error = text.str();
        return StrebelStatus::InvalidInput;
      }
      c[i] = static_cast<int>(p);
    }
    if (c.isZero())
    {
      error = "the class is zero: h = 0 has no leaves; give at least one nonzero period";
      return StrebelStatus::InvalidInput;
    }
  }
  else
  {
    if (!options.Periods.empty())
    {
      result.Warnings.push_back("the explicit periods are ignored: the class is " +
        std::string(StrebelClassName(options.Class)));
    }
    for (int i = 0; i < genus; ++i)
    {
      c[options.Class == StrebelClass::Meridians ? genus + i : i] = 1;
    }
  }
  return StrebelStatus::Ok;
}

// The canonical basis: adapted to the solid, or the tree-cotree one. `coordinates` (2g × 2g): the cycles a_1..a_g,
// b_1..b_g in the generators.
StrebelStatus ChooseCycles(const SurfaceMesh& mesh, const MeshTopology& topology, const StrebelOptions& options,
  const HolomorphicForms& forms, Eigen::MatrixXi& coordinates, StrebelResult& result, std::string& error)
{
  const int genus = result.Genus;
  const int n = 2 * genus;
  if (options.Class != StrebelClass::Explicit || options.AdaptCyclesToSolid)
  {
    Eigen::MatrixXi inside, outside;
    std::string why;
    if (SolidAdaptedBasis(mesh, topology, forms.Generators, forms.Intersection, options.PushOffFraction, inside,
          outside, why))
    {
      result.BoundsSolid = true;
      result.CycleBasis = "solid";
      coordinates.resize(n, n);
      coordinates << inside, outside;
      for (int i = 0; i < n; ++i)
      {
        std::vector<int> walk =
          CombinedClosedWalk(topology, forms.Generators, coordinates.row(i).transpose());
        if (walk.empty())
        {
          error = "internal error: an adapted basis cycle reduces to a point";
          return StrebelStatus::Failed;
        }
        (i < genus ? result.ACycles : result.BCycles).push_back(std::move(walk));
        result.CycleBounds.push_back(i < genus ? 1 : 2);
      }
    }
    else
    {
      result.SolidError = why;
      if (options.Class != StrebelClass::Explicit)
      {
        error = std::string("the ") + StrebelClassName(options.Class) + " class needs the solid the surface bounds: " +
          why + "; give explicit periods instead";
        return StrebelStatus::InvalidInput;
      }
      result.Warnings.push_back("the surface does not bound a solid (" + why +
        "): the explicit periods refer to the tree-cotree canonical basis");
    }
  }
  if (coordinates.size() == 0)
  {
    result.CycleBasis = "tree-cotree";
    coordinates = forms.CycleCoordinates;
    result.ACycles = forms.ACycles;
    result.BCycles = forms.BCycles;
    result.CycleBounds.assign(n, 0);
  }
  return StrebelStatus::Ok;
}

// h = Σ y_k Harmonic_k with ∮_{cycle i} h = c_i, and its conjugate.
StrebelStatus ComputeHarmonicForm(const MeshTopology& topology, const HolomorphicForms& forms,
  const Eigen::MatrixXi& coordinates, const Eigen::VectorXi& c, StrebelResult& result, std::string& error)
{
  // The periods of Harmonic_k on cycle i are coordinates(i, k), an integer unimodular matrix, so y is an integer
  // vector.
  const Eigen::VectorXd yReal = coordinates.cast<double>().fullPivLu().solve(c.cast<double>());
  const Eigen::VectorXi y = yReal.array().round().cast<int>().matrix();
  if (coordinates * y != c)
  {
    error = "internal error: the canonical cycles' coordinates are not unimodular";
    return StrebelStatus::Failed;
  }
  result.Periods = c;
  result.HarmonicCoordinates = y;
  result.H = forms.Harmonic * y.cast<double>();
  result.StarH = forms.Conjugate(y.cast<double>());
  const Eigen::VectorXd& h = result.H;
  const double hScale = std::max(h.cwiseAbs().maxCoeff(), 1e-300);
  result.ClosednessError = MaxFaceCirculation(topology, h).maxCoeff() / hScale;
  return StrebelStatus::Ok;
}

// Leaf coordinate: integrate h along the spanning tree from the root, mod 1; per edge its integer offset and
// the differences `ds` of s.
StrebelStatus ComputeLeafCoordinate(const MeshTopology& topology, const HolomorphicForms& forms,
  Eigen::VectorXd& ds, StrebelResult& result, std::string& error)
{
  const Eigen::VectorXd& h = result.H;
  const int numVertices = topology.NumberOfVertices();
  std::vector<int> order(numVertices);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
    [&](int u, int v) { return forms.Generators.TreeDepth[u] < forms.Generators.TreeDepth[v]; });
  std::vector<double> unwrapped(numVertices, 0.0);
  for (int v : order)
  {
    const int parent = forms.Generators.TreeParent[v];
    if (parent >= 0)
    {
      const int e = topology.FindEdge(parent, v);
      const double step = topology.EdgeVertices(e)[0] == parent ? h[e] : -h[e];
      unwrapped[v] = unwrapped[parent] + step;
    }
  }
  result.LeafCoordinate.resize(numVertices);
  for (int v = 0; v < numVertices; ++v)
  {
    result.LeafCoordinate[v] = unwrapped[v] - std::floor(unwrapped[v]);
    if (result.LeafCoordinate[v] >= 1.0)
    {
      result.LeafCoordinate[v] = 0.0;
    }
  }
  const std::vector<double>& s = result.LeafCoordinate;
  result.EdgeOffset.resize(topology.NumberOfEdges());
  ds.resize(topology.NumberOfEdges());
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    const double jump = s[ev[0]] + h[e] - s[ev[1]];
    const double rounded = std::round(jump);
    result.EdgeOffset[e] = static_cast<int>(rounded);
    result.ContinuityError = std::max(result.ContinuityError, std::abs(jump - rounded));
    ds[e] = (s[ev[1]] + result.EdgeOffset[e]) - s[ev[0]];
  }
  if (result.ContinuityError > 1e-6)
  {
    error = "the leaf coordinate is not continuous mod 1 (error " + std::to_string(result.ContinuityError) +
      "): the harmonic form does not have integer periods";
    return StrebelStatus::Failed;
  }
  return StrebelStatus::Ok;
}

// The largest error of ∮ h = c_i over the canonical cycles.
StrebelStatus MeasurePeriodError(
  const MeshTopology& topology, const Eigen::VectorXi& c, StrebelResult& result, std::string& error)
{
  const int genus = result.Genus;
  const Eigen::VectorXd& h = result.H;
  for (int i = 0; i < 2 * genus; ++i)
  {
    Chain chain;
    std::string why;
    const std::vector<int>& walk = i < genus ? result.ACycles[i] : result.BCycles[i - genus];
    if (!ChainOfClosedWalk(topology, walk, chain, why))
    {
      error = "internal error: canonical cycle " + std::to_string(i) + ": " + why;
      return StrebelStatus::Failed;
    }
    result.PeriodError = std::max(result.PeriodError, std::abs(Periods(chain, Eigen::MatrixXd(h))[0] - c[i]));
  }
  return StrebelStatus::Ok;
}

void FindZeros(const MeshTopology& topology, const Eigen::VectorXd& ds, StrebelResult& result)
{
  // The zeros of ω are those of h; located on the differences of s (h to rounding) so that they are exactly the
  // critical vertices of the piecewise-linear leaf coordinate.
  result.Zeros = ZerosOfForm(topology, ds);
  for (const Zero& z : result.Zeros)
  {
    if (z.Order < 0)
    {
      result.Warnings.push_back("the leaf coordinate has a local extremum at vertex " + std::to_string(z.Vertex) +
        " (a discretization artefact, e.g. of obtuse triangles): leaves near it are small loops around it");
      break;
    }
  }
}

// The foliation by the level sets of s, cut into cylinders.
StrebelStatus FoliateIntoCylinders(const SurfaceMesh& mesh, const MeshTopology& topology,
  const StrebelOptions& options, const Eigen::VectorXd& ds, std::unique_ptr<CircleValuedFoliation>& foliation,
  StrebelResult& result, std::string& error)
{
  try
  {
    // How precisely each zero's critical value is known: the variation of s over its 1-ring.
    std::vector<double> tolerance;
    if (options.CriticalLevelTolerance > 0.0)
    {
      for (const Zero& z : result.Zeros)
      {
        double ring = 0.0;
        for (int k = 0; k < topology.VertexDegree(z.Vertex); ++k)
        {
          ring = std::max(ring, std::abs(ds[topology.VertexEdge(z.Vertex, k)]));
        }
        tolerance.push_back(options.CriticalLevelTolerance * ring);
      }
    }
    foliation = std::make_unique<CircleValuedFoliation>(
      mesh, topology, result.LeafCoordinate, result.EdgeOffset, result.Zeros, result.H, result.StarH, tolerance);
  }
  catch (const std::exception& failure)
  {
    error = failure.what();
    return StrebelStatus::Failed;
  }
  return StrebelStatus::Ok;
}

// The cylinders' figures (× Scale), their crossings with the canonical cycles, and the critical graph.
void ReportCylinders(const CircleValuedFoliation& foliation, double scale, StrebelResult& result)
{
  const int genus = result.Genus;
  const int n = 2 * genus;
  result.CriticalValues = foliation.CriticalValues();
  result.MergedLevels = foliation.MergedLevels();
  result.LargestLevelSpread = foliation.LargestLevelSpread();
  result.TotalArea = foliation.TotalArea() * scale * scale;
  for (size_t c = 0; c < foliation.Cylinders().size(); ++c)
  {
    const FoliationCylinder& cylinder = foliation.Cylinders()[c];
    StrebelCylinder out;
    for (int i = 0; i < n; ++i)
    {
      out.CoreCrossings.push_back(
        foliation.CoreCrossings(static_cast<int>(c), i < genus ? result.ACycles[i] : result.BCycles[i - genus]));
    }
    out.Height = cylinder.Height * scale;
    out.Circumference = cylinder.Circumference * scale;
    out.Area = cylinder.Area * scale * scale;
    out.StarPeriod = cylinder.StarPeriod * scale;
    out.CoreLevel = cylinder.CoreLevel;
    out.BandComponents = cylinder.BandComponents;
    out.Faces = cylinder.Faces;
    result.Cylinders.push_back(out);
  }
  result.FaceCylinder = foliation.FaceCylinder();
  result.CriticalGraph = foliation.CriticalGraph();
}

} // namespace

StrebelStatus ComputeStrebelDifferential(const SurfaceMesh& mesh, const MeshTopology& topology,
  const StrebelOptions& options, StrebelResult& result, std::string& error)
{
  result = StrebelResult();
  result.Mode = options.Mode;
  result.Class = options.Class;
  result.Scale = options.Scale;
  auto progress = [&](double fraction) {
    if (options.Progress)
    {
      options.Progress(fraction);
    }
  };
  StrebelStatus status = CheckOptions(options, error);
  if (status != StrebelStatus::Ok)
  {
    return status;
  }
  const int genus = topology.Genus();
  result.Genus = genus;
  if (genus < 1)
  {
    error = "surface has genus 0 (a sphere): it carries no nonzero holomorphic quadratic differential, so no "
            "Strebel differential with closed leaves";
    return StrebelStatus::InvalidInput;
  }
  const int n = 2 * genus;
  Eigen::VectorXi c;
  if ((status = ChooseClass(options, genus, c, result, error)) != StrebelStatus::Ok)
  {
    return status;
  }

  // Holomorphic forms: the harmonic basis (dual to the tree-cotree generators) and its conjugates.
  auto clock = std::chrono::steady_clock::now();
  HolomorphicFormsOptions formOptions;
  formOptions.HodgeStar = options.HodgeStar;
  HolomorphicForms computed;
  const bool reuse = options.Forms && options.Forms->Genus == genus &&
    options.Forms->Harmonic.rows() == topology.NumberOfEdges() && options.Forms->Harmonic.cols() == n;
  if (!reuse && !ComputeHolomorphicForms(mesh, topology, formOptions, computed, error))
  {
    return StrebelStatus::Failed;
  }
  const HolomorphicForms& forms = reuse ? *options.Forms : computed;
  result.ReusedForms = reuse;
  result.FormsMs = MillisecondsSince(clock);
  progress(0.4);

  clock = std::chrono::steady_clock::now();
  Eigen::MatrixXi coordinates;
  if ((status = ChooseCycles(mesh, topology, options, forms, coordinates, result, error)) != StrebelStatus::Ok)
  {
    return status;
  }
  result.SolidMs = MillisecondsSince(clock);
  progress(0.5);

  clock = std::chrono::steady_clock::now();
  Eigen::VectorXd ds;
  if ((status = ComputeHarmonicForm(topology, forms, coordinates, c, result, error)) != StrebelStatus::Ok ||
    (status = ComputeLeafCoordinate(topology, forms, ds, result, error)) != StrebelStatus::Ok ||
    (status = MeasurePeriodError(topology, c, result, error)) != StrebelStatus::Ok)
  {
    return status;
  }
  FindZeros(topology, ds, result);
  result.ClassMs = MillisecondsSince(clock);
  progress(0.6);

  // Cylinders.
  clock = std::chrono::steady_clock::now();
  std::unique_ptr<CircleValuedFoliation> foliation;
  if ((status = FoliateIntoCylinders(mesh, topology, options, ds, foliation, result, error)) != StrebelStatus::Ok)
  {
    return status;
  }
  ReportCylinders(*foliation, options.Scale, result);
  result.CylindersMs = MillisecondsSince(clock);
  progress(0.8);

  clock = std::chrono::steady_clock::now();
  if (options.LeavesPerUnit > 0)
  {
    result.Leaves = foliation->HorizontalLeaves(options.LeavesPerUnit);
    result.Trajectories =
      foliation->VerticalTrajectories(options.LeavesPerUnit, std::max(1, options.MaximumTrajectoriesPerCylinder));
  }
  result.PictureMs = MillisecondsSince(clock);
  progress(1.0);
  return StrebelStatus::Ok;
}

} // namespace cm
