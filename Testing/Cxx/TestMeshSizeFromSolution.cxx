// The Mesh Size From Solution filter (vtkMeshSizeFromSolution).
#include "ErrorCatcher.h"
#include "FilterMeshes.h"
#include "vtkMeshSizeFromSolution.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using armtest::meshWith;
using armtest::Square;

// u = x^2 with an absolute error 1e-4 asks h = 1.5 sqrt(1e-4) = 0.015.
TEST(MeshSizeFromSolution, SizesMetricAndEstimateOnTheInput)
{
  auto mesh = meshWith(Square, 0.05, [](double x, double) { return x * x; });
  vtkNew<vtkMeshSizeFromSolution> sizes;
  sizes->SetInputData(mesh);
  sizes->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  sizes->SetTargetError(1e-4);
  sizes->SetRelativeError(false);
  sizes->Update();
  vtkPointSet* out = vtkPointSet::SafeDownCast(sizes->GetOutput());
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  vtkDataArray* h = out->GetPointData()->GetArray("MeshSize");
  ASSERT_NE(h, nullptr);
  for (vtkIdType i = 0; i < h->GetNumberOfTuples(); ++i)
  {
    ASSERT_NEAR(h->GetTuple1(i), 0.015, 1e-9) << "point " << i;
  }
  ASSERT_NE(out->GetPointData()->GetArray("Metric"), nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Metric")->GetNumberOfComponents(), 3);
  vtkDataArray* e = out->GetCellData()->GetArray("ErrorEstimate");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->GetNumberOfTuples(), mesh->GetNumberOfCells());
  // The input's own arrays pass through.
  EXPECT_NE(out->GetCellData()->GetArray("Material"), nullptr);
}

TEST(MeshSizeFromSolution, BadInputGivesAnErrorAndAnEmptyOutput)
{
  auto mesh = meshWith(Square, 0.2, [](double x, double y) { return x * y; });
  auto run = [](vtkDataObject* input, const char* array, const std::string& words,
               const std::function<void(vtkMeshSizeFromSolution*)>& set = {}) {
    vtkNew<vtkMeshSizeFromSolution> f;
    vtkNew<ErrorCatcher> errors;
    errors->watch(f);
    f->SetInputData(input);
    f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
    if (set)
    {
      set(f);
    }
    f->Update();
    EXPECT_TRUE(errors->saw(words)) << "expected \"" << words << "\", got: " << errors->Messages;
    EXPECT_EQ(vtkPointSet::SafeDownCast(f->GetOutput())->GetNumberOfPoints(), 0);
  };
  run(mesh, "nope", "no point array named \"nope\"");
  auto nan = vtkSmartPointer<vtkUnstructuredGrid>::New();
  nan->DeepCopy(mesh);
  nan->GetPointData()->GetArray("u")->SetTuple1(2, std::nan(""));
  run(nan, "u", "is nan at point 2");
  auto lifted = vtkSmartPointer<vtkUnstructuredGrid>::New();
  lifted->DeepCopy(mesh);
  lifted->GetPoints()->SetPoint(3, 0.5, 0.5, 0.25);
  run(lifted, "u", "off the plane");
  auto quads = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> qp;
  for (auto c : Square)
  {
    qp->InsertNextPoint(c[0], c[1], 0.0);
  }
  quads->SetPoints(qp);
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  quads->InsertNextCell(VTK_QUAD, 4, quad);
  vtkNew<vtkDoubleArray> qu;
  qu->SetName("u");
  qu->SetNumberOfTuples(4);
  qu->Fill(1.0);
  quads->GetPointData()->AddArray(qu);
  run(quads, "u", "not a triangle");
}

// The output's field data says what a mesh of the sizes will have, for
// ParaView's Information panel: here a count asked, so the prediction is it.
TEST(MeshSizeFromSolution, FieldDataPredictsTheMesh)
{
  auto mesh = meshWith(Square, 0.1, [](double x, double y) { return std::tanh(5.0 * (x - y)); });
  vtkNew<vtkMeshSizeFromSolution> f;
  f->SetInputData(mesh);
  f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  f->SetTargetNumberOfPoints(500);
  f->Update();
  vtkFieldData* fd = vtkPointSet::SafeDownCast(f->GetOutput())->GetFieldData();
  ASSERT_NE(fd->GetArray("PredictedNumberOfPoints"), nullptr);
  EXPECT_NEAR(fd->GetArray("PredictedNumberOfPoints")->GetTuple1(0), 500.0, 1.0);
  ASSERT_NE(fd->GetArray("PredictedNumberOfCells"), nullptr);
  EXPECT_NEAR(fd->GetArray("PredictedNumberOfCells")->GetTuple1(0), 1000.0, 2.0);
  ASSERT_NE(fd->GetArray("ErrorLevel"), nullptr);
  const double level = fd->GetArray("ErrorLevel")->GetTuple1(0);
  EXPECT_GT(level, 0.0);
  // That error level asked directly gives the same sizes, hence the same count.
  vtkNew<vtkMeshSizeFromSolution> direct;
  direct->SetInputData(mesh);
  direct->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  direct->SetRelativeError(false);
  direct->SetTargetError(level);
  direct->Update();
  EXPECT_NEAR(vtkPointSet::SafeDownCast(direct->GetOutput())
                ->GetFieldData()
                ->GetArray("PredictedNumberOfPoints")
                ->GetTuple1(0),
    500.0, 2.0);
}

// u = x^2 + 25 y^2 (Hessian diag(2, 50)) at an absolute error 1e-4: the metric
// asks lengths 1.5 sqrt(1e-4) = 0.015 along x and 0.003 along y, which
// MetricEllipse holds as its axes (xx, yy) and Anisotropy as their ratio, 5.
TEST(MeshSizeFromSolution, MetricEllipseAndAnisotropyForTensorGlyph)
{
  auto mesh = meshWith(Square, 0.05, [](double x, double y) { return x * x + 25.0 * y * y; });
  vtkNew<vtkMeshSizeFromSolution> sizes;
  sizes->SetInputData(mesh);
  sizes->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "u");
  sizes->SetTargetError(1e-4);
  sizes->SetRelativeError(false);
  sizes->SetMaximumRefinement(100.0);
  sizes->Update();
  vtkPointSet* out = vtkPointSet::SafeDownCast(sizes->GetOutput());
  vtkDataArray* ellipse = out->GetPointData()->GetArray("MetricEllipse");
  vtkDataArray* ratio = out->GetPointData()->GetArray("Anisotropy");
  ASSERT_NE(ellipse, nullptr);
  ASSERT_NE(ratio, nullptr);
  ASSERT_EQ(ellipse->GetNumberOfComponents(), 9);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double e[9];
    ellipse->GetTuple(i, e);
    EXPECT_NEAR(e[0], 0.015, 1e-6) << "point " << i;
    EXPECT_NEAR(e[4], 0.003, 1e-6) << "point " << i;
    EXPECT_NEAR(e[1], 0.0, 1e-6) << "point " << i;
    EXPECT_EQ(e[8], 0.0);
    EXPECT_NEAR(ratio->GetTuple1(i), 5.0, 1e-3) << "point " << i;
  }
}
