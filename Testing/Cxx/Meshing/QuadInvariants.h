// Test helpers shared by the quad-mesh filter tests: field-data values and the invariants every Strebel quad
// mesh of a closed genus-g surface must satisfy (DESIGN.md §4.5).
#pragma once

#include "QuadMeshing.h"
#include "vtkQuadFromFoliation.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace cmtest
{

/// Component `component` of the first tuple of the field-data array `name` (NaN, and a test failure, if absent).
inline double Field(vtkDataObject* data, const char* name, int component = 0)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetComponent(0, component) : std::nan("");
}

/// Closed manifold, colourable, Gauss–Bonnet exact, no folds; singular vertices exactly at the zeros of ω (at
/// their positions) with valence 4 + 4·order, Σ(k − 4) = 8(g − 1); the edge output has 2 edges per quad.
inline void CheckQuadInvariants(vtkQuadFromFoliation* filter, int genus)
{
  vtkPolyData* quads = filter->GetOutput(0);
  const cm::QuadMeshingResult* result = filter->GetResult();
  ASSERT_NE(result, nullptr);
  ASSERT_GT(quads->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < quads->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(quads->GetCellType(c), VTK_QUAD);
  }
  EXPECT_EQ(Field(quads, "ClosedManifold"), 1.0);
  EXPECT_EQ(Field(quads, "Colorable"), 1.0);
  EXPECT_EQ(Field(quads, "GaussBonnetResidual"), 0.0);
  EXPECT_EQ(Field(quads, "FoldedQuads"), 0.0);
  int sum = 0, singular = 0;
  vtkDataArray* valence = quads->GetPointData()->GetArray("Valence");
  ASSERT_NE(valence, nullptr);
  for (vtkIdType p = 0; p < quads->GetNumberOfPoints(); ++p)
  {
    const int k = static_cast<int>(valence->GetComponent(p, 0));
    sum += k - 4;
    const int zero = result->Quads.PointZero[p];
    if (zero >= 0)
    {
      ++singular;
      EXPECT_EQ(k, 4 + 4 * result->Zeros[zero].Order);
      const Eigen::Vector3d x(quads->GetPoint(p));
      EXPECT_LT((x - result->Quads.Points[p]).norm(), 1e-12);
    }
    else
    {
      EXPECT_EQ(k, 4) << "regular point " << p;
    }
  }
  EXPECT_EQ(singular, static_cast<int>(result->Zeros.size()));
  EXPECT_EQ(sum, 8 * (genus - 1));
  vtkPolyData* edges = filter->GetOutput(1);
  ASSERT_NE(edges->GetCellData()->GetArray("Color"), nullptr);
  EXPECT_EQ(edges->GetNumberOfCells(), 2 * quads->GetNumberOfCells());
}

} // namespace cmtest
