// Test helper shared by the hex-sweep tests: Strebel differential (Meridians) → quads of its foliation, through
// the math core (what vtkStrebelDifferential → vtkQuadFromFoliation do).
#pragma once

#include "MeshValidation.h"
#include "QuadMeshing.h"
#include "StrebelDifferential.h"

#include <gtest/gtest.h>

#include <string>

namespace cmtest
{

inline cm::QuadMeshingResult StrebelQuads(
  const cm::SurfaceMesh& surface, double targetQuads, bool sweepable, double areaBalance = 0.0)
{
  const cm::ValidationReport report = cm::ValidateSurface(surface);
  EXPECT_FALSE(report.HasErrors()) << report.ErrorMessage();
  cm::StrebelOptions strebelOptions;
  strebelOptions.LeavesPerUnit = 0;
  cm::StrebelResult strebel;
  std::string error;
  EXPECT_EQ(cm::ComputeStrebelDifferential(surface, *report.Topology, strebelOptions, strebel, error),
    cm::StrebelStatus::Ok)
    << error;
  cm::QuadMeshingOptions options;
  options.TargetQuadCount = targetQuads;
  options.Sweepable = sweepable;
  options.AreaBalance = areaBalance;
  cm::QuadMeshingResult quads;
  EXPECT_TRUE(cm::QuadMeshFromForms(
    surface, *report.Topology, -strebel.StarH, strebel.H, strebel.Zeros, options, quads, error))
    << error;
  return quads;
}

/// The quads as a SurfaceMesh.
inline cm::SurfaceMesh QuadSurface(const cm::QuadMesh& quads)
{
  cm::SurfaceMesh mesh;
  mesh.Points = quads.Points;
  for (const auto& q : quads.Quads)
  {
    mesh.Faces.Add(q.begin(), q.end());
  }
  return mesh;
}

} // namespace cmtest
