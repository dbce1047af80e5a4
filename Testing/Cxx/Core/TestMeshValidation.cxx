#include "MeshValidation.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using cm::ProblemKind;

namespace
{

cm::SurfaceMesh Torus()
{
  return cmtest::TorusOfRevolution(2.0, 1.0, 12, 8);
}

// Octahedron: the smallest closed genus-0 triangle mesh used here.
cm::SurfaceMesh Octahedron(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero())
{
  cm::SurfaceMesh m;
  m.Points = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  for (auto& p : m.Points)
  {
    p += offset;
  }
  const int faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
    { 3, 1, 5 }, { 0, 3, 5 } };
  for (const auto& f : faces)
  {
    m.Faces.Add({ f[0], f[1], f[2] });
  }
  return m;
}

cm::SurfaceMesh Append(const cm::SurfaceMesh& a, const cm::SurfaceMesh& b)
{
  cm::SurfaceMesh out = a;
  const int shift = a.NumberOfPoints();
  out.Points.insert(out.Points.end(), b.Points.begin(), b.Points.end());
  for (int f = 0; f < b.NumberOfFaces(); ++f)
  {
    std::vector<int> face(b.Faces.Begin(f), b.Faces.Begin(f) + b.Faces.Degree(f));
    for (int& v : face)
    {
      v += shift;
    }
    out.Faces.Add(face.begin(), face.end());
  }
  return out;
}

} // namespace

TEST(MeshValidation, ValidClosedSurfacesHaveNoProblems)
{
  const cm::ValidationReport torus = cm::ValidateSurface(Torus());
  EXPECT_TRUE(torus.Problems.empty()) << torus.ErrorMessage();
  EXPECT_EQ(torus.Summary.Genus(), 1);
  EXPECT_EQ(torus.Summary.EulerCharacteristic, 0);
  const cm::ValidationReport octahedron = cm::ValidateSurface(Octahedron());
  EXPECT_TRUE(octahedron.Problems.empty());
  EXPECT_EQ(octahedron.Summary.Genus(), 0);
  EXPECT_EQ(octahedron.Summary.EulerCharacteristic, 2);
}

TEST(MeshValidation, Empty)
{
  const cm::ValidationReport r = cm::ValidateSurface(cm::SurfaceMesh());
  ASSERT_TRUE(r.Find(ProblemKind::Empty));
  EXPECT_TRUE(r.HasErrors());
}

TEST(MeshValidation, NonFiniteCoordinates)
{
  cm::SurfaceMesh m = Torus();
  m.Points[17].y() = std::numeric_limits<double>::quiet_NaN();
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::NonFiniteCoordinate);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->Where[0], 17);
  EXPECT_NE(p->Message.find("point 17"), std::string::npos) << p->Message;
}

TEST(MeshValidation, OutOfRangeAndRepeatedIds)
{
  cm::SurfaceMesh m = Octahedron();
  m.Faces.Add({ 0, 1, 99 });
  EXPECT_TRUE(cm::ValidateSurface(m).Find(ProblemKind::VertexIdOutOfRange));
  cm::SurfaceMesh r = Octahedron();
  r.Faces.Add({ 0, 0, 1 });
  EXPECT_TRUE(cm::ValidateSurface(r).Find(ProblemKind::RepeatedVertexInFace));
}

TEST(MeshValidation, NonTriangleFaces)
{
  cm::SurfaceMesh m;
  m.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } };
  m.Faces.Add({ 0, 1, 2, 3 });
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::WrongFaceType);
  ASSERT_TRUE(p);
  EXPECT_NE(p->Message.find("vtkTriangleFilter"), std::string::npos);
  cm::ValidationOptions quads;
  quads.Faces = cm::RequiredFaces::Quads;
  quads.RequireClosed = false;
  EXPECT_FALSE(cm::ValidateSurface(m, quads).HasErrors());
}

TEST(MeshValidation, NonManifoldEdge)
{
  cm::SurfaceMesh m = Octahedron();
  m.Points.emplace_back(2, 2, 2);
  m.Faces.Add({ 0, 2, 6 }); // a third face on edge 0-2
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::NonManifoldEdge);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->Count, 1);
  EXPECT_EQ(p->Where, (std::vector<int>{ 0, 2 }));
  EXPECT_NE(p->Message.find("vertices 0-2"), std::string::npos) << p->Message;
}

TEST(MeshValidation, PinchedVertex)
{
  // Two octahedra sharing one vertex: every edge is manifold, the shared vertex has two fans.
  cm::SurfaceMesh a = Octahedron();
  cm::SurfaceMesh m = Append(a, Octahedron(Eigen::Vector3d(2, 0, 0)));
  for (int& v : m.Faces.Indices)
  {
    if (v == 6 + 1)
    {
      v = 0; // the second octahedron's (-1,0,0)+offset = (1,0,0) is vertex 0 of the first
    }
  }
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::NonManifoldVertex);
  ASSERT_TRUE(p) << r.ErrorMessage();
  EXPECT_EQ(p->Where[0], 0);
  EXPECT_FALSE(r.Find(ProblemKind::NonManifoldEdge));
  EXPECT_TRUE(r.Find(ProblemKind::UnusedVertices)); // the replaced copy of the vertex
}

TEST(MeshValidation, FlippedFaceIsInconsistentOrientation)
{
  cm::SurfaceMesh m = Torus();
  std::swap(m.Faces.Indices[3 * 5 + 1], m.Faces.Indices[3 * 5 + 2]);
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::InconsistentOrientation);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->Where[0], 5);
  EXPECT_NE(p->Message.find("1 face is flipped"), std::string::npos) << p->Message;
  EXPECT_FALSE(r.Find(ProblemKind::NonOrientable));
}

TEST(MeshValidation, MoebiusStripIsNonOrientable)
{
  cm::SurfaceMesh m;
  const int n = 12;
  for (int i = 0; i < n; ++i)
  {
    const double a = 2.0 * M_PI * i / n;
    for (int s : { -1, 1 })
    {
      const double w = 0.3 * s;
      m.Points.emplace_back((2 + w * std::cos(a / 2)) * std::cos(a), (2 + w * std::cos(a / 2)) * std::sin(a),
        w * std::sin(a / 2));
    }
  }
  for (int i = 0; i < n; ++i)
  {
    int a = 2 * i, b = 2 * i + 1, c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1)
    {
      std::swap(c, d); // the half twist
    }
    m.Faces.Add({ a, c, d });
    m.Faces.Add({ a, d, b });
  }
  cm::ValidationOptions open;
  open.RequireClosed = false;
  const cm::ValidationReport r = cm::ValidateSurface(m, open);
  EXPECT_TRUE(r.Find(ProblemKind::NonOrientable)) << r.ErrorMessage();
  // A Moebius strip has one boundary loop, running twice around the core circle.
  EXPECT_EQ(r.Summary.BoundaryLoops, 1);
  EXPECT_EQ(r.Topology->BoundaryLoops()[0].size(), static_cast<size_t>(2 * n));
}

TEST(MeshValidation, DegenerateFace)
{
  cm::SurfaceMesh m = Torus();
  m.Points[m.Faces.Vertex(7, 2)] = 0.5 * (m.Points[m.Faces.Vertex(7, 0)] + m.Points[m.Faces.Vertex(7, 1)]);
  const cm::ValidationReport r = cm::ValidateSurface(m);
  const cm::MeshProblem* p = r.Find(ProblemKind::DegenerateFace);
  ASSERT_TRUE(p);
}

TEST(MeshValidation, ComponentsAndBoundary)
{
  const cm::SurfaceMesh two = Append(Octahedron(), Octahedron(Eigen::Vector3d(5, 0, 0)));
  const cm::ValidationReport r = cm::ValidateSurface(two);
  ASSERT_TRUE(r.Find(ProblemKind::MultipleComponents));
  EXPECT_EQ(r.Summary.Components, 2);
  EXPECT_EQ(r.Summary.ComponentGenus, (std::vector<int>{ 0, 0 }));
  cm::ValidationOptions many;
  many.RequireSingleComponent = false;
  EXPECT_FALSE(cm::ValidateSurface(two, many).HasErrors());

  cm::SurfaceMesh open = Octahedron();
  open.Faces.Offsets.pop_back();
  open.Faces.Indices.resize(open.Faces.Indices.size() - 3);
  const cm::ValidationReport o = cm::ValidateSurface(open);
  const cm::MeshProblem* p = o.Find(ProblemKind::OpenSurface);
  ASSERT_TRUE(p);
  EXPECT_EQ(o.Summary.BoundaryLoops, 1);
}
