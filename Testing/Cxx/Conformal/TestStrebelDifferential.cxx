// Orientable Strebel differentials Φ = ω² (cm::ComputeStrebelDifferential): every leaf is closed (the leaf
// coordinate is continuous mod 1), the zeros of ω total 2g − 2, meridian / longitude / explicit classes on tori of
// revolution give the leaves the geometry predicts, and the cylinder decomposition is consistent (heights, areas,
// the conjugate's period). Generated genus-2/3 surfaces and the shared genus-2 "eight".
#include "StrebelDifferential.h"
#include "TestSurfaces.h"

#include "CotanOperators.h"
#include "MeshValidation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace
{

struct StrebelRun
{
  cm::StrebelStatus Status = cm::StrebelStatus::Failed;
  cm::StrebelResult Result;
  std::string Error;
  std::shared_ptr<const cm::MeshTopology> Topology;
};

StrebelRun Compute(const cm::SurfaceMesh& mesh, const cm::StrebelOptions& options)
{
  StrebelRun run;
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  run.Topology = report.Topology;
  run.Status = cm::ComputeStrebelDifferential(mesh, *run.Topology, options, run.Result, run.Error);
  return run;
}

cm::StrebelOptions ClassOptions(cm::StrebelClass c, std::vector<double> periods = {})
{
  cm::StrebelOptions options;
  options.Class = c;
  options.Periods = std::move(periods);
  return options;
}

// The spread of circle values (max − min after unwrapping around the first).
double CircularSpread(const std::vector<double>& values)
{
  double lo = 0.0, hi = 0.0;
  for (double x : values)
  {
    const double d = x - values.front() - std::round(x - values.front());
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi - lo;
}

// Continuity of the leaf coordinate mod 1 across every edge: s(w) − s(v) − h(v→w) is an integer.
double WorstEdgeJump(const cm::MeshTopology& topology, const cm::StrebelResult& r)
{
  double worst = 0.0;
  for (int e = 0; e < topology.NumberOfEdges(); ++e)
  {
    const auto& ev = topology.EdgeVertices(e);
    const double jump = r.LeafCoordinate[ev[1]] - r.LeafCoordinate[ev[0]] - r.H[e];
    worst = std::max(worst, std::abs(jump - std::round(jump)));
  }
  return worst;
}

// Windings (around the axis, around the tube) of a closed polygon on a torus of revolution with tube centre
// radius R, in whole turns.
std::pair<int, int> TorusWinding(const std::vector<Eigen::Vector3d>& loop, double R)
{
  double du = 0.0, dv = 0.0;
  auto angles = [R](const Eigen::Vector3d& p) {
    const double rho = std::hypot(p.x(), p.y());
    return std::make_pair(std::atan2(p.y(), p.x()), std::atan2(p.z(), rho - R));
  };
  for (size_t i = 0; i < loop.size(); ++i)
  {
    const auto [u0, v0] = angles(loop[i]);
    const auto [u1, v1] = angles(loop[(i + 1) % loop.size()]);
    du += std::remainder(u1 - u0, 2.0 * M_PI);
    dv += std::remainder(v1 - v0, 2.0 * M_PI);
  }
  const double turnsU = du / (2.0 * M_PI), turnsV = dv / (2.0 * M_PI);
  EXPECT_NEAR(turnsU, std::round(turnsU), 1e-9);
  EXPECT_NEAR(turnsV, std::round(turnsV), 1e-9);
  return { static_cast<int>(std::lround(turnsU)), static_cast<int>(std::lround(turnsV)) };
}

std::pair<int, int> WalkWinding(const cm::SurfaceMesh& mesh, const std::vector<int>& walk, double R)
{
  std::vector<Eigen::Vector3d> points;
  for (int v : walk)
  {
    points.push_back(mesh.Points[v]);
  }
  return TorusWinding(points, R);
}

// Invariants every successful result satisfies.
void CheckCommonInvariants(const cm::SurfaceMesh& mesh, const StrebelRun& run, const char* label)
{
  const cm::StrebelResult& r = run.Result;
  const int g = r.Genus;
  EXPECT_LT(WorstEdgeJump(*run.Topology, r), 1e-9) << label;
  EXPECT_LT(r.ContinuityError, 1e-9) << label;
  EXPECT_LT(r.PeriodError, 1e-9) << label;
  EXPECT_LT(r.ClosednessError, 1e-9) << label;
  for (double s : r.LeafCoordinate)
  {
    ASSERT_GE(s, 0.0) << label;
    ASSERT_LT(s, 1.0) << label;
  }
  int total = 0;
  for (const cm::Zero& z : r.Zeros)
  {
    total += z.Order;
  }
  EXPECT_EQ(total, 2 * g - 2) << label;
  // Cylinders: positive heights, areas summing to the |Φ| area of the surface, area = height × circumference, and
  // the conjugate's period on the core leaf equal to the circumference (Cauchy–Riemann, to discretization).
  ASSERT_GE(r.Cylinders.size(), 1u) << label;
  double areas = 0.0;
  for (const cm::StrebelCylinder& c : r.Cylinders)
  {
    EXPECT_GT(c.Height, 0.0) << label;
    EXPECT_GT(c.Area, 0.0) << label;
    EXPECT_NEAR(c.Area, c.Height * c.Circumference, 1e-12 * c.Area) << label;
    areas += c.Area;
  }
  EXPECT_NEAR(areas, r.TotalArea, 1e-9 * r.TotalArea) << label;
  // The cylinders account for every period: c(x) = Σ_C height_C × (crossings of x through C's core leaf).
  for (int i = 0; i < 2 * g; ++i)
  {
    double sum = 0.0;
    for (const cm::StrebelCylinder& c : r.Cylinders)
    {
      sum += c.Height * c.CoreCrossings[i];
    }
    EXPECT_NEAR(sum, r.Scale * r.Periods[i], 1e-9 * r.Scale) << label << " cycle " << i;
  }
  // The total |Φ| area is the Dirichlet energy of h: Σ_e w_e h(e)².
  const Eigen::VectorXd weights = cm::CotanWeights(*run.Topology, mesh.Points);
  const double energy = r.H.dot(weights.asDiagonal() * r.H) * r.Scale * r.Scale;
  EXPECT_NEAR(r.TotalArea, energy, 1e-9 * energy) << label;
  // Every face belongs to a cylinder.
  for (int cylinder : r.FaceCylinder)
  {
    ASSERT_GE(cylinder, 0) << label;
    ASSERT_LT(cylinder, static_cast<int>(r.Cylinders.size())) << label;
  }
  // The critical graph: trajectories run from zero to zero, 2(k + 1) of them leave a zero of order k.
  std::map<int, int> prongs;
  for (const cm::FoliationPolyline& line : r.CriticalGraph)
  {
    EXPECT_GE(line.StartZero, 0) << label;
    EXPECT_GE(line.EndZero, 0) << label;
    ++prongs[line.StartZero];
    ++prongs[line.EndZero];
  }
  for (const cm::Zero& z : r.Zeros)
  {
    EXPECT_EQ(prongs[z.Vertex], 2 * (z.Order + 1)) << label << " zero at vertex " << z.Vertex;
  }
}

} // namespace

TEST(StrebelDifferential, MeridiansOnATorusAreTheSmallCircles)
{
  const double R = 3.0, r = 1.0;
  std::vector<double> circumferenceErrors, starErrors;
  for (const auto& [nu, nv] : { std::make_pair(60, 30), std::make_pair(120, 60) })
  {
    const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(R, r, nu, nv);
    const StrebelRun run = Compute(torus, ClassOptions(cm::StrebelClass::Meridians));
    ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
    const cm::StrebelResult& result = run.Result;
    CheckCommonInvariants(torus, run, "torus meridians");
    EXPECT_TRUE(result.BoundsSolid);
    EXPECT_EQ(result.CycleBasis, "solid");
    // a bounds inside the solid torus: it is the meridian (once around the tube); b is the longitude.
    EXPECT_EQ(WalkWinding(torus, result.ACycles[0], R).first, 0);
    EXPECT_EQ(std::abs(WalkWinding(torus, result.ACycles[0], R).second), 1);
    EXPECT_EQ(std::abs(WalkWinding(torus, result.BCycles[0], R).first), 1);
    EXPECT_EQ(WalkWinding(torus, result.BCycles[0], R).second, 0);
    EXPECT_EQ(result.Periods, Eigen::Vector2i(0, 1));
    EXPECT_TRUE(result.Zeros.empty());
    // s is a function of the angle around the axis only: constant on each small circle i = const.
    double worstSpread = 0.0;
    for (int i = 0; i < nu; ++i)
    {
      std::vector<double> circle;
      for (int j = 0; j < nv; ++j)
      {
        circle.push_back(result.LeafCoordinate[i * nv + j]);
      }
      worstSpread = std::max(worstSpread, CircularSpread(circle));
    }
    // ... and increases by 1 (up to orientation) once around the big circle, 1/nu per step (by symmetry).
    double totalStep = 0.0, worstStep = 0.0;
    for (int i = 0; i < nu; ++i)
    {
      const double d = result.LeafCoordinate[((i + 1) % nu) * nv] - result.LeafCoordinate[i * nv];
      const double step = d - std::round(d);
      totalStep += step;
      worstStep = std::max(worstStep, std::abs(std::abs(step) - 1.0 / nu));
    }
    std::cout << nu << "x" << nv << ": spread of s on small circles " << worstSpread << ", total increase "
              << totalStep << ", worst step error " << worstStep << "\n";
    EXPECT_NEAR(std::abs(totalStep), 1.0, 1e-9);
    // The grid's quads are planar isosceles trapezoids, hence cyclic: their diagonals have zero cotan weight and
    // the cochain du/2π is exactly discrete harmonic, so s is constant on the grid's small circles to rounding
    // (JitteredTorusMeridiansConverge measures the discretization error when it is not).
    EXPECT_LT(worstSpread, 1e-9);
    EXPECT_LT(worstStep, 1e-9);
    ASSERT_FALSE(result.Leaves.empty());
    for (const cm::FoliationPolyline& leaf : result.Leaves)
    {
      ASSERT_TRUE(leaf.Closed);
      const auto w = TorusWinding(leaf.Points, R);
      EXPECT_EQ(w.first, 0);
      EXPECT_EQ(std::abs(w.second), 1);
    }
    // One cylinder, the whole torus, of height 1; its circumference is the |Φ| length of a meridian,
    // ∫ |du/2π| r dv = r/√(R² − r²) in the limit (area = height × circumference).
    ASSERT_EQ(result.Cylinders.size(), 1u);
    const cm::StrebelCylinder& cylinder = result.Cylinders[0];
    EXPECT_NEAR(cylinder.Height, 1.0, 1e-12);
    const double exact = r / std::sqrt(R * R - r * r);
    std::cout << "  circumference " << cylinder.Circumference << " star period " << cylinder.StarPeriod
              << " exact " << exact << "\n";
    circumferenceErrors.push_back(std::abs(cylinder.Circumference - exact) / exact);
    starErrors.push_back(std::abs(cylinder.StarPeriod - exact) / exact);
  }
  // Both converge quadratically: the area (Dirichlet energy of h) and the period of the conjugate *h.
  EXPECT_LT(circumferenceErrors[0], 2e-3);
  EXPECT_LT(starErrors[0], 4e-3);
  EXPECT_GT(circumferenceErrors[0] / circumferenceErrors[1], 3.0);
  EXPECT_GT(starErrors[0] / starErrors[1], 3.0);
}

TEST(StrebelDifferential, InwardOrientedTorusStillHasMeridianLeaves)
{
  // The solid is found whatever the orientation: with every face reversed (normals into the solid) the meridian
  // class still gives the small circles.
  const double R = 3.0, r = 1.0;
  const int nu = 40, nv = 20;
  const cm::SurfaceMesh outward = cmtest::TorusOfRevolution(R, r, nu, nv);
  cm::SurfaceMesh inward;
  inward.Points = outward.Points;
  for (int f = 0; f < outward.NumberOfFaces(); ++f)
  {
    const auto t = cm::Triangle(outward, f);
    inward.Faces.Add({ t[0], t[2], t[1] });
  }
  const StrebelRun run = Compute(inward, ClassOptions(cm::StrebelClass::Meridians));
  ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
  CheckCommonInvariants(inward, run, "inward torus meridians");
  EXPECT_TRUE(run.Result.BoundsSolid);
  EXPECT_EQ(WalkWinding(inward, run.Result.ACycles[0], R).first, 0);
  for (const cm::FoliationPolyline& leaf : run.Result.Leaves)
  {
    const auto w = TorusWinding(leaf.Points, R);
    EXPECT_EQ(w.first, 0);
    EXPECT_EQ(std::abs(w.second), 1);
  }
}

TEST(StrebelDifferential, JitteredTorusMeridiansConverge)
{
  // On a jittered grid the small circles are no longer grid lines: compare s with its limit ±u/2π + const, u the
  // angle around the axis of each vertex (the exact harmonic form of the meridian class is du/2π).
  const double R = 3.0, r = 1.0;
  std::vector<double> errors;
  for (const auto& [nu, nv] : { std::make_pair(48, 24), std::make_pair(96, 48) })
  {
    const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(R, r, nu, nv, 0.25);
    const StrebelRun run = Compute(torus, ClassOptions(cm::StrebelClass::Meridians));
    ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
    CheckCommonInvariants(torus, run, "jittered torus meridians");
    const std::vector<double>& leaf = run.Result.LeafCoordinate;
    auto u = [&](int v) { return std::atan2(torus.Points[v].y(), torus.Points[v].x()) / (2.0 * M_PI); };
    // Orientation from the first grid step; then the constant as the circular mean of the residuals.
    const double step = leaf[nv] - leaf[0] - std::round(leaf[nv] - leaf[0]);
    const double sign = step * (u(nv) - u(0) - std::round(u(nv) - u(0))) > 0 ? 1.0 : -1.0;
    std::vector<double> residual;
    for (int v = 0; v < torus.NumberOfPoints(); ++v)
    {
      residual.push_back(leaf[v] - sign * u(v));
    }
    errors.push_back(0.5 * CircularSpread(residual));
    std::cout << nu << "x" << nv << " jittered: max |s - (±u/2π + c)| about " << errors.back() << "\n";
  }
  EXPECT_LT(errors[0], 0.05 / 48);  // well below a grid step of s
  EXPECT_GT(errors[0] / errors[1], 3.0); // second order
}

TEST(StrebelDifferential, LongitudesOnATorusAreTheBigCircles)
{
  const double R = 3.0, r = 1.0;
  const int nu = 60, nv = 30;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(R, r, nu, nv);
  const StrebelRun run = Compute(torus, ClassOptions(cm::StrebelClass::Longitudes));
  ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
  CheckCommonInvariants(torus, run, "torus longitudes");
  const cm::StrebelResult& result = run.Result;
  EXPECT_EQ(result.Periods, Eigen::Vector2i(1, 0));
  // s constant along each big circle j = const (exactly, by the rotational symmetry of the grid).
  double worstSpread = 0.0;
  for (int j = 0; j < nv; ++j)
  {
    std::vector<double> circle;
    for (int i = 0; i < nu; ++i)
    {
      circle.push_back(result.LeafCoordinate[i * nv + j]);
    }
    worstSpread = std::max(worstSpread, CircularSpread(circle));
  }
  std::cout << "spread of s on big circles " << worstSpread << "\n";
  EXPECT_LT(worstSpread, 1e-9);
  for (const cm::FoliationPolyline& leaf : result.Leaves)
  {
    const auto w = TorusWinding(leaf.Points, R);
    EXPECT_EQ(std::abs(w.first), 1);
    EXPECT_EQ(w.second, 0);
  }
  // s is ψ(v)/Ψ for the conformal coordinate ψ' = r/(R + r cos v): the torus is one cylinder of height 1 and
  // circumference (|Φ| length of a big circle) 2π/Ψ = √(R² − r²)/r.
  ASSERT_EQ(result.Cylinders.size(), 1u);
  const double exact = std::sqrt(R * R - r * r) / r;
  std::cout << "circumference " << result.Cylinders[0].Circumference << " exact " << exact << "\n";
  EXPECT_NEAR(result.Cylinders[0].Circumference, exact, 0.01 * exact);
}

TEST(StrebelDifferential, ExplicitPeriodsOneOneWindDiagonally)
{
  const double R = 3.0, r = 1.0;
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(R, r, 72, 36);
  const StrebelRun run = Compute(torus, ClassOptions(cm::StrebelClass::Explicit, { 1.0, 1.0 }));
  ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
  CheckCommonInvariants(torus, run, "torus (1, 1)");
  const cm::StrebelResult& result = run.Result;
  // A leaf λ has c(λ) = 0 with c(a) = c(b) = 1: λ = ±(a − b), i.e. it winds (1, −1) in the basis (a, b).
  const auto a = WalkWinding(torus, result.ACycles[0], R), b = WalkWinding(torus, result.BCycles[0], R);
  const std::pair<int, int> aMinusB{ a.first - b.first, a.second - b.second };
  ASSERT_FALSE(result.Leaves.empty());
  for (const cm::FoliationPolyline& leaf : result.Leaves)
  {
    const auto w = TorusWinding(leaf.Points, R);
    EXPECT_TRUE(w == aMinusB || w == std::make_pair(-aMinusB.first, -aMinusB.second))
      << "leaf winds (" << w.first << ", " << w.second << "), a − b = (" << aMinusB.first << ", "
      << aMinusB.second << ")";
  }
  // h = ±du/2π ± dψ/Ψ: one cylinder of height 1 and area Ψ/2π + 2π/Ψ (the two forms are orthogonal).
  ASSERT_EQ(result.Cylinders.size(), 1u);
  EXPECT_NEAR(result.Cylinders[0].Height, 1.0, 1e-12);
  const double big = 2.0 * M_PI * r / std::sqrt(R * R - r * r);
  const double exact = big / (2.0 * M_PI) + 2.0 * M_PI / big;
  std::cout << "area " << result.Cylinders[0].Area << " exact " << exact << "\n";
  EXPECT_NEAR(result.Cylinders[0].Area, exact, 0.01 * exact);
}

TEST(StrebelDifferential, TorusScaleAndNonPrimitiveClass)
{
  const cm::SurfaceMesh torus = cmtest::TorusOfRevolution(3.0, 1.0, 60, 30, 0.2);
  cm::StrebelOptions options = ClassOptions(cm::StrebelClass::Meridians);
  options.Scale = 12.0;
  const StrebelRun run = Compute(torus, options);
  ASSERT_EQ(run.Status, cm::StrebelStatus::Ok) << run.Error;
  CheckCommonInvariants(torus, run, "jittered torus, scale 12");
  ASSERT_EQ(run.Result.Cylinders.size(), 1u);
  EXPECT_NEAR(run.Result.Cylinders[0].Height, 12.0, 1e-9);
  // Twice the meridian class: each level set is two meridians; still one cylinder, now of height 2.
  const StrebelRun twice = Compute(torus, ClassOptions(cm::StrebelClass::Explicit, { 0.0, 2.0 }));
  ASSERT_EQ(twice.Status, cm::StrebelStatus::Ok) << twice.Error;
  CheckCommonInvariants(torus, twice, "torus, class (0, 2)");
  ASSERT_EQ(twice.Result.Cylinders.size(), 1u);
  EXPECT_NEAR(twice.Result.Cylinders[0].Height, 2.0, 1e-12);
  // h doubles, so the |Φ| area is 4 times that of the meridian class at scale 1.
  EXPECT_NEAR(twice.Result.TotalArea, 4.0 * run.Result.TotalArea / (12.0 * 12.0), 1e-9 * twice.Result.TotalArea);
}

// A tube of radius r around the lemniscate of Bernoulli: an immersed torus whose two branches cross at the origin.
cm::SurfaceMesh LemniscateTube(double r, int nu, int nv)
{
  cm::SurfaceMesh mesh;
  auto centre = [](double t) {
    const double d = 1.0 + std::sin(t) * std::sin(t);
    return Eigen::Vector3d(std::cos(t) / d, std::sin(t) * std::cos(t) / d, 0.0);
  };
  for (int i = 0; i < nu; ++i)
  {
    const double t = 2.0 * M_PI * i / nu;
    const Eigen::Vector3d c = centre(t);
    const Eigen::Vector3d tangent = (centre(t + 1e-6) - centre(t - 1e-6)).normalized();
    const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(tangent);
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2.0 * M_PI * j / nv;
      mesh.Points.push_back(c + r * (std::cos(v) * normal + std::sin(v) * Eigen::Vector3d::UnitZ()));
    }
  }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      mesh.Faces.Add({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      mesh.Faces.Add({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return mesh;
}

TEST(StrebelDifferential, SelfIntersectingSurfacesDoNotBoundASolid)
{
  // Meridians and longitudes need the solid: a clear error. Explicit periods still work, on the tree-cotree
  // basis, with a warning saying so.
  const cm::SurfaceMesh immersed = LemniscateTube(0.15, 120, 16);
  const StrebelRun meridians = Compute(immersed, ClassOptions(cm::StrebelClass::Meridians));
  EXPECT_EQ(meridians.Status, cm::StrebelStatus::InvalidInput);
  EXPECT_NE(meridians.Error.find("intersects itself"), std::string::npos) << meridians.Error;
  EXPECT_NE(meridians.Error.find("give explicit periods"), std::string::npos) << meridians.Error;
  const StrebelRun longitudes = Compute(immersed, ClassOptions(cm::StrebelClass::Longitudes));
  EXPECT_EQ(longitudes.Status, cm::StrebelStatus::InvalidInput);
  const StrebelRun explicitClass = Compute(immersed, ClassOptions(cm::StrebelClass::Explicit, { 0.0, 1.0 }));
  ASSERT_EQ(explicitClass.Status, cm::StrebelStatus::Ok) << explicitClass.Error;
  EXPECT_EQ(explicitClass.Result.CycleBasis, "tree-cotree");
  EXPECT_FALSE(explicitClass.Result.BoundsSolid);
  ASSERT_EQ(explicitClass.Result.Warnings.size(), 1u);
  EXPECT_NE(explicitClass.Result.Warnings[0].find("tree-cotree"), std::string::npos);
  CheckCommonInvariants(immersed, explicitClass, "immersed torus, explicit class");

  // A spindle torus (tube radius above the centre radius) folds through its axis: no push-off exists.
  const StrebelRun spindle = Compute(cmtest::TorusOfRevolution(0.6, 1.0, 60, 30), ClassOptions(cm::StrebelClass::Meridians));
  EXPECT_EQ(spindle.Status, cm::StrebelStatus::InvalidInput);
  EXPECT_NE(spindle.Error.find("does not bound"), std::string::npos) << spindle.Error;
  EXPECT_EQ(spindle.Error.find("Method=Homology"), std::string::npos) << spindle.Error;
  std::cout << "immersed: " << meridians.Error << "\nspindle: " << spindle.Error << "\n";
}

// Forms computed upstream (as vtkHolomorphicOneForm's, handed on by cmesh pipeline) give exactly the foliation the
// Strebel step computes itself, without its factorization; forms of another mesh are not used.
TEST(StrebelDifferential, PrecomputedFormsGiveTheSameFoliation)
{
  const cm::SurfaceMesh mesh = cmtest::TorusOfRevolution(3.0, 1.0, 60, 24);
  const cm::ValidationReport report = cm::ValidateSurface(mesh);
  ASSERT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::HolomorphicForms forms;
  std::string error;
  ASSERT_TRUE(cm::ComputeHolomorphicForms(mesh, *report.Topology, {}, forms, error)) << error;

  cm::StrebelOptions options;
  options.LeavesPerUnit = 0;
  const StrebelRun own = Compute(mesh, options);
  options.Forms = &forms;
  const StrebelRun reused = Compute(mesh, options);
  ASSERT_EQ(own.Status, cm::StrebelStatus::Ok) << own.Error;
  ASSERT_EQ(reused.Status, cm::StrebelStatus::Ok) << reused.Error;
  EXPECT_FALSE(own.Result.ReusedForms);
  EXPECT_TRUE(reused.Result.ReusedForms);
  EXPECT_EQ((own.Result.H - reused.Result.H).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((own.Result.StarH - reused.Result.StarH).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(own.Result.Periods, reused.Result.Periods);

  const StrebelRun other = Compute(cmtest::TorusOfRevolution(3.0, 1.0, 40, 16), options);
  ASSERT_EQ(other.Status, cm::StrebelStatus::Ok) << other.Error;
  EXPECT_FALSE(other.Result.ReusedForms);
}
