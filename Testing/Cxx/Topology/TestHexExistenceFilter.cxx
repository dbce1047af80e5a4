// vtkHexExistenceCheck: arrays of both outputs, methods, untouched input, and error reporting.
#include "QuadSurfaces.h"
#include "cmMeshConversion.h"
#include "vtkHexExistenceCheck.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <gtest/gtest.h>

#include <sstream>

namespace
{

double Field(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetComponent(0, 0) : -1.0;
}

std::string FieldString(vtkPolyData* data, const char* name)
{
  vtkStringArray* array = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray(name));
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetValue(0) : std::string();
}

struct Messages
{
  std::string Text;
  vtkNew<vtkCallbackCommand> Callback;
  explicit Messages(vtkObject* object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* self, void* text) {
      static_cast<Messages*>(self)->Text += static_cast<const char*>(text);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
};

} // namespace

TEST(HexExistenceFilter, TriangularTubeDoesNotAdmitWitnessIsAMeridian)
{
  vtkSmartPointer<vtkPolyData> input = cm::ToPolyData(cmtest::TorusGrid(4, 3, 3.0, 1.0, M_PI / 2));
  const vtkIdType inputPointArrays = input->GetPointData()->GetNumberOfArrays();
  for (int method : { vtkHexExistenceCheck::Linking, vtkHexExistenceCheck::Homology, vtkHexExistenceCheck::Both })
  {
    vtkNew<vtkHexExistenceCheck> check;
    check->SetInputData(input);
    check->SetMethod(method);
    check->Update();
    EXPECT_EQ(check->GetAdmitsHexMesh(), 0);
    EXPECT_STREQ(check->GetReason(), "odd cycle bounding in the domain");
    vtkPolyData* out = check->GetOutput(0);
    EXPECT_EQ(Field(out, "AdmitsHexMesh"), 0);
    EXPECT_EQ(Field(out, "QuadCount"), 12);
    EXPECT_EQ(FieldString(out, "Reason"), "odd cycle bounding in the domain");
    EXPECT_EQ(Field(out, "EvenQuadCount"), 1);
    EXPECT_EQ(Field(out, "Bipartite"), 0);
    EXPECT_EQ(Field(out, "Colorable"), 1);
    EXPECT_EQ(Field(out, "BoundaryComponents"), 1);
    EXPECT_EQ(Field(out, "DomainComponents"), 1);
    EXPECT_EQ(Field(out, "TotalGenus"), 1);
    EXPECT_EQ(Field(out, "HandleLoopCount"), 1);
    EXPECT_EQ(Field(out, "WitnessLoop"), 0);
    EXPECT_EQ(FieldString(out, "Method"), check->GetMethodAsString());
    EXPECT_EQ(out->GetFieldData()->GetAbstractArray("LinkingMatrix") != nullptr,
      method != vtkHexExistenceCheck::Homology);
    EXPECT_EQ(out->GetNumberOfCells(), 12);
    vtkDataArray* valence = out->GetPointData()->GetArray("Valence");
    ASSERT_NE(valence, nullptr);
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
    {
      EXPECT_EQ(valence->GetComponent(v, 0), 4);
    }
    vtkDataArray* onWitness = out->GetPointData()->GetArray("OnWitness");
    ASSERT_NE(onWitness, nullptr);
    double marked = 0;
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
    {
      marked += onWitness->GetComponent(v, 0);
    }
    EXPECT_EQ(marked, 3);
    ASSERT_NE(out->GetCellData()->GetArray("BoundaryComponent"), nullptr);
    ASSERT_NE(out->GetCellData()->GetArray("DomainComponent"), nullptr);

    vtkPolyData* loops = check->GetOutput(1);
    ASSERT_EQ(loops->GetNumberOfLines(), 1);
    EXPECT_EQ(loops->GetNumberOfPoints(), input->GetNumberOfPoints());
    EXPECT_EQ(loops->GetCellData()->GetArray("EdgeCount")->GetComponent(0, 0), 3);
    EXPECT_EQ(loops->GetCellData()->GetArray("Odd")->GetComponent(0, 0), 1);
    EXPECT_EQ(loops->GetCellData()->GetArray("Witness")->GetComponent(0, 0), 1);
    EXPECT_EQ(loops->GetCellData()->GetArray("HandleLoop")->GetComponent(0, 0), 0);
    vtkNew<vtkIdList> ids;
    loops->GetCellPoints(0, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 4); // closed: first point repeated
    EXPECT_EQ(ids->GetId(0), ids->GetId(3));
  }
  // The input is not modified.
  EXPECT_EQ(input->GetPointData()->GetNumberOfArrays(), inputPointArrays);
  EXPECT_EQ(input->GetFieldData()->GetAbstractArray("AdmitsHexMesh"), nullptr);
}

TEST(HexExistenceFilter, RingOfThreeCubesAdmits)
{
  vtkSmartPointer<vtkPolyData> input = cm::ToPolyData(cmtest::TorusGrid(3, 4, 3.0, 1.0, M_PI / 4));
  vtkNew<vtkHexExistenceCheck> check;
  check->SetInputData(input);
  check->SetMethodToBoth();
  check->Update();
  EXPECT_EQ(check->GetAdmitsHexMesh(), 1);
  EXPECT_EQ(check->GetInputWasInvalid(), -1);
  EXPECT_EQ(FieldString(check->GetOutput(), "Reason"), "admits");
  EXPECT_EQ(Field(check->GetOutput(), "WitnessLoop"), -1);
  vtkPolyData* loops = check->GetOutput(1);
  ASSERT_EQ(loops->GetNumberOfLines(), 1);
  EXPECT_EQ(loops->GetCellData()->GetArray("Odd")->GetComponent(0, 0), 0);
  EXPECT_EQ(loops->GetCellData()->GetArray("Witness")->GetComponent(0, 0), 0);
  std::ostringstream printed;
  check->Print(printed);
  EXPECT_NE(printed.str().find("Method: both"), std::string::npos);
  EXPECT_NE(printed.str().find("TetGenSwitches: pYQ"), std::string::npos);
}

TEST(HexExistenceFilter, BadInputGivesAnErrorAndEmptyOutputs)
{
  cm::SurfaceMesh triangles;
  triangles.Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  triangles.Faces.Add({ 0, 2, 1 });
  triangles.Faces.Add({ 0, 1, 3 });
  triangles.Faces.Add({ 0, 3, 2 });
  triangles.Faces.Add({ 1, 2, 3 });
  vtkNew<vtkHexExistenceCheck> check;
  Messages messages(check);
  check->SetInputData(cm::ToPolyData(triangles));
  check->Update();
  EXPECT_NE(messages.Text.find("4 faces are not quads"), std::string::npos) << messages.Text;
  EXPECT_EQ(check->GetAdmitsHexMesh(), -1);
  EXPECT_EQ(check->GetInputWasInvalid(), 1);
  EXPECT_EQ(check->GetOutput(0)->GetNumberOfCells(), 0);
  EXPECT_EQ(check->GetOutput(1)->GetNumberOfCells(), 0);
  EXPECT_EQ(check->GetResult(), nullptr);

  // Self-intersecting quads.
  const cm::SurfaceMesh cube = cmtest::VoxelBoundary(cmtest::BoxVoxels(1, 1, 1));
  vtkNew<vtkHexExistenceCheck> overlap;
  Messages overlapMessages(overlap);
  overlap->SetInputData(cm::ToPolyData(cmtest::Union(cube, cmtest::Translated(cube, { 0.5, 0.5, 0.5 }))));
  overlap->Update();
  EXPECT_NE(overlapMessages.Text.find("the surface intersects itself"), std::string::npos) << overlapMessages.Text;
  EXPECT_EQ(overlap->GetInputWasInvalid(), 1);
}
