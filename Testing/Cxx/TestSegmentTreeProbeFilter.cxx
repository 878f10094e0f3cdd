#include "ErrorCatcher.h"
#include "SquareMeshes.h"
#include "vtkSegmentTreeProbeFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCharArray.h"
#include "vtkDelaunay3D.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> mesh(double size, bool hole, double controlSize)
{
  return armtest::meshUnitSquare(size, hole, controlSize, 0.8, 0.2);
}

double linear(const double x[3])
{
  return 2.5 * x[0] - 1.25 * x[1] + 0.5 * x[2] + 3.0;
}

void addField(vtkDataSet* ds)
{
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  vtkNew<vtkIntArray> id;
  id->SetName("label");
  for (vtkIdType i = 0; i < ds->GetNumberOfPoints(); ++i)
  {
    double x[3];
    ds->GetPoint(i, x);
    f->InsertNextValue(linear(x));
    id->InsertNextValue(7);
  }
  ds->GetPointData()->AddArray(f);
  ds->GetPointData()->AddArray(id);
  vtkNew<vtkDoubleArray> cellValue;
  cellValue->SetName("cellIndex");
  for (vtkIdType c = 0; c < ds->GetNumberOfCells(); ++c)
  {
    cellValue->InsertNextValue(static_cast<double>(c));
  }
  ds->GetCellData()->AddArray(cellValue);
}
// Probes `source` at the points of `target` with the default settings.
vtkSmartPointer<vtkDataSet> probe(vtkDataSet* target, vtkDataSet* source)
{
  vtkNew<vtkSegmentTreeProbeFilter> filter;
  filter->SetInputData(target);
  filter->SetSourceData(source);
  filter->Update();
  return filter->GetOutput();
}
} // namespace

TEST(SegmentTreeProbeFilter, LinearFieldIsReproducedAndHolesAreNaN)
{
  auto source = mesh(0.05, true, 0.002); // graded, with a hole
  auto target = mesh(0.03, false, 0.03); // covers the hole too
  addField(source);
  vtkSmartPointer<vtkDataSet> result = probe(target, source);
  vtkDataSet* out = result;
  ASSERT_EQ(out->GetNumberOfPoints(), target->GetNumberOfPoints());
  vtkDataArray* f = out->GetPointData()->GetArray("f");
  vtkDataArray* label = out->GetPointData()->GetArray("label");
  vtkDataArray* mask = out->GetPointData()->GetArray("vtkValidPointMask");
  ASSERT_NE(f, nullptr);
  ASSERT_NE(label, nullptr);
  ASSERT_NE(mask, nullptr);
  ASSERT_NE(out->GetPointData()->GetArray("cellIndex"), nullptr);
  int found = 0;
  int missed = 0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    const bool inHole = x[0] > 0.4 && x[0] < 0.6 && x[1] > 0.4 && x[1] < 0.6;
    if (mask->GetTuple1(i) == 1)
    {
      ++found;
      EXPECT_FALSE(inHole) << x[0] << " " << x[1];
      EXPECT_NEAR(f->GetTuple1(i), linear(x), 1e-12 * std::fabs(linear(x)));
      EXPECT_EQ(label->GetTuple1(i), 7);
    }
    else
    {
      ++missed;
      EXPECT_TRUE(inHole) << x[0] << " " << x[1];
      EXPECT_TRUE(std::isnan(f->GetTuple1(i)));
      EXPECT_EQ(label->GetTuple1(i), 0);
    }
  }
  EXPECT_GT(found, 1000);
  EXPECT_GT(missed, 10);
}

TEST(SegmentTreeProbeFilter, TetrahedraReproduceALinearField)
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto cloud = [&](int n) {
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < n; ++i)
    {
      pts->InsertNextPoint(u(rng), u(rng), u(rng));
    }
    for (int c = 0; c < 8; ++c)
    {
      pts->InsertNextPoint(c & 1, (c >> 1) & 1, (c >> 2) & 1); // the unit cube's corners
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    vtkNew<vtkDelaunay3D> d;
    d->SetInputData(pd);
    d->Update();
    return vtkSmartPointer<vtkUnstructuredGrid>(d->GetOutput());
  };
  auto source = cloud(400);
  auto target = cloud(300);
  addField(source);
  vtkSmartPointer<vtkDataSet> result = probe(target, source);
  vtkDataSet* out = result;
  vtkDataArray* f = out->GetPointData()->GetArray("f");
  vtkDataArray* mask = out->GetPointData()->GetArray("vtkValidPointMask");
  int found = 0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double x[3];
    out->GetPoint(i, x);
    if (mask->GetTuple1(i) == 1)
    {
      ++found;
      EXPECT_NEAR(f->GetTuple1(i), linear(x), 1e-12 * std::fabs(linear(x)));
      continue;
    }
    // A miss must be a point that no source cell holds (vtkDelaunay3D can
    // leave gaps at the hull where it drops flat tetrahedra).
    for (vtkIdType c = 0; c < source->GetNumberOfCells(); ++c)
    {
      source->GetCell(c, cell);
      double closest[3], pcoords[3], dist2, w[4];
      int sub;
      ASSERT_NE(cell->EvaluatePosition(x, closest, sub, pcoords, dist2, w), 1)
        << "point " << i << " is in cell " << c << " but was not found";
    }
  }
  EXPECT_GT(found, 0.9 * out->GetNumberOfPoints());
}

TEST(SegmentTreeProbeFilter, ThreadCountDoesNotChangeTheOutput)
{
  auto source = mesh(0.02, true, 0.001);
  auto target = mesh(0.015, false, 0.015);
  addField(source);
  auto run = [&](int threads) {
    vtkSmartPointer<vtkDoubleArray> result;
    // STDThread: Debian's VTK defaults to the Sequential backend.
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false }, [&]() {
      vtkNew<vtkSegmentTreeProbeFilter> probe;
      probe->SetInputData(target);
      probe->SetSourceData(source);
      probe->Update();
      result = vtkSmartPointer<vtkDoubleArray>::New();
      result->DeepCopy(probe->GetOutput()->GetPointData()->GetArray("f"));
    });
    return result;
  };
  auto one = run(1);
  auto two = run(2);
  ASSERT_EQ(one->GetNumberOfTuples(), two->GetNumberOfTuples());
  for (vtkIdType i = 0; i < one->GetNumberOfTuples(); ++i)
  {
    const double a = one->GetValue(i);
    const double b = two->GetValue(i);
    ASSERT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i;
  }
}

TEST(SegmentTreeProbeFilter, PassArraysAndNullValue)
{
  auto source = mesh(0.1, true, 0.1);
  auto target = mesh(0.1, false, 0.1);
  addField(source);
  vtkNew<vtkSegmentTreeProbeFilter> probe;
  probe->SetInputData(target);
  probe->SetSourceData(source);
  probe->PassPointArraysOn();
  probe->NullValueIsNaNOff();
  probe->SetNullValue(-1.0);
  probe->SetValidPointMaskArrayName("found");
  probe->Update();
  vtkPointData* pd = probe->GetOutput()->GetPointData();
  EXPECT_NE(pd->GetArray("found"), nullptr);
  EXPECT_NE(pd->GetArray("BoundaryMarker"), nullptr); // the input's own, passed
  vtkDataArray* f = pd->GetArray("f");
  bool sawNull = false;
  for (vtkIdType i = 0; i < f->GetNumberOfTuples(); ++i)
  {
    sawNull = sawNull || (pd->GetArray("found")->GetTuple1(i) == 0 && f->GetTuple1(i) == -1.0);
  }
  EXPECT_TRUE(sawNull);
}

TEST(SegmentTreeProbeFilter, BadInputGivesAnErrorAndEmptyOutput)
{
  auto target = mesh(0.1, false, 0.1);
  vtkNew<vtkSegmentTreeProbeFilter> probe;
  vtkNew<ErrorCatcher> errors;
  errors->watch(probe);
  probe->SetInputData(target);
  probe->Update(); // no source
  EXPECT_EQ(probe->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(errors->saw("No source")) << errors->Messages;

  vtkNew<vtkUnstructuredGrid> empty;
  probe->SetSourceData(empty);
  probe->Update();
  EXPECT_EQ(probe->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(errors->saw("no cells")) << errors->Messages;

  vtkNew<vtkPolyData> lines;
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1, 1, 0);
  vtkNew<vtkCellArray> cells;
  const vtkIdType seg[2] = { 0, 1 };
  cells->InsertNextCell(2, seg);
  lines->SetPoints(pts);
  lines->SetLines(cells);
  probe->SetSourceData(lines);
  probe->Update();
  EXPECT_EQ(probe->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(errors->saw("cannot be located")) << errors->Messages;

  auto source = mesh(0.1, false, 0.1);
  source->GetPoints()->SetPoint(0, std::nan(""), 0, 0);
  probe->SetSourceData(source);
  probe->Update();
  EXPECT_EQ(probe->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(errors->saw("non-finite")) << errors->Messages;
}
