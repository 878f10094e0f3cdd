#include "vtkMeshSizeFromSolution.h"

#include "Private/OutOfMemory.h"

#include "Adaptation/SizeFromSolution.h"
#include "Private/PlanarTriangles.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"

#include <cmath>
#include <cstring>
#include <utility>

vtkStandardNewMacro(vtkMeshSizeFromSolution);

vtkMeshSizeFromSolution::vtkMeshSizeFromSolution()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void vtkMeshSizeFromSolution::FillSizeOptions(arm::SizeFromSolutionOptions& o) const
{
  o.TargetError = this->TargetError;
  o.RelativeError = this->RelativeError;
  o.TargetPoints = static_cast<double>(this->TargetNumberOfPoints);
  o.TargetCells = static_cast<double>(this->TargetNumberOfCells);
  o.MinimumSize = this->MinimumSize;
  o.MaximumSize = this->MaximumSize;
  o.MaximumRefinement = this->MaximumRefinement;
  o.MaximumCoarsening = this->MaximumCoarsening;
  o.Gradation = this->Gradation;
}

namespace
{
// The arrays the project's own filters add: never a solution.
bool IsBookkeeping(const char* name)
{
  static const char* const names[] = { "MeshSize", "Metric", "MetricEllipse", "Anisotropy",
    "BoundaryMarker", "InputPointId",
    "vtkValidPointMask", "vtkGhostType", "GlobalIds", "vtkOriginalPointIds" };
  for (const char* own : names)
  {
    if (name && std::strcmp(name, own) == 0)
    {
      return true;
    }
  }
  return false;
}
} // namespace

vtkDataArray* vtkMeshSizeFromSolution::DefaultSolution(vtkPointData* pd)
{
  if (vtkDataArray* scalars = pd->GetScalars())
  {
    if (!IsBookkeeping(scalars->GetName()))
    {
      return scalars;
    }
  }
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (array && !IsBookkeeping(array->GetName()))
    {
      return array;
    }
  }
  return nullptr;
}

void vtkMeshSizeFromSolution::AddEstimate(
  vtkFieldData* fieldData, const arm::SizeFromSolutionResult& result)
{
  const std::pair<const char*, double> values[] = { { "ErrorLevel", result.ErrorLevel },
    { "PredictedNumberOfPoints", std::round(result.PredictedPoints) },
    { "PredictedNumberOfCells", std::round(result.PredictedCells) } };
  for (const auto& [name, value] : values)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    fieldData->RemoveArray(name);
    fieldData->AddArray(array);
  }
}

std::vector<std::vector<double>> vtkMeshSizeFromSolution::ReadSolution(
  vtkInformation* info, vtkPointSet* input, std::string& error)
{
  const char* name = info && info->Has(vtkDataObject::FIELD_NAME())
    ? info->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  int association = info && info->Has(vtkDataObject::FIELD_ASSOCIATION())
    ? info->Get(vtkDataObject::FIELD_ASSOCIATION())
    : vtkDataObject::FIELD_ASSOCIATION_POINTS;
  if (association == vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS)
  {
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  vtkDataArray* u = nullptr;
  // "None" is the ParaView panel's entry for no choice (the XML's
  // none_string, which also keeps the panel's list from starting empty).
  if (name && *name && std::strcmp(name, "None") != 0)
  {
    u = input->GetPointData()->GetArray(name);
  }
  else
  {
    // No array named (pvpython before the input ran, None in the panel, or
    // C++ without SetInputArrayToProcess): the one ParaView's Contour takes.
    u = DefaultSolution(input->GetPointData());
    association = vtkDataObject::FIELD_ASSOCIATION_POINTS;
  }
  if (!u || association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    error = std::string("The input has no point array ") +
      (name ? std::string("named \"") + name + "\"" : std::string("chosen")) +
      " for the solution (SolutionArray).";
    return {};
  }
  std::vector<std::vector<double>> fields(u->GetNumberOfComponents());
  for (int c = 0; c < u->GetNumberOfComponents(); ++c)
  {
    fields[c].resize(u->GetNumberOfTuples());
    for (vtkIdType i = 0; i < u->GetNumberOfTuples(); ++i)
    {
      fields[c][i] = u->GetComponent(i, c);
    }
  }
  return fields;
}

int vtkMeshSizeFromSolution::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return arm_vtk::withinMemory(
    this, outputVector, [&] { return this->Run(request, inputVector, outputVector); });
}

int vtkMeshSizeFromSolution::Run(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  vtkPointSet* output = vtkPointSet::GetData(outputVector, 0);
  output->Initialize();
  arm_vtk::PlanarTriangles mesh;
  const std::string bad = arm_vtk::readPlanarTriangles(input, mesh);
  if (!bad.empty())
  {
    vtkErrorMacro("" << bad);
    return 1;
  }
  std::string error;
  const auto fields = ReadSolution(this->GetInputArrayInformation(0), input, error);
  if (fields.empty())
  {
    vtkErrorMacro("" << error);
    return 1;
  }
  arm::SizeFromSolutionOptions options;
  this->FillSizeOptions(options);
  const arm::SizeFromSolutionResult r =
    arm::sizeFromSolution(mesh.Points, mesh.Triangles, fields, options);
  if (!r.Ok)
  {
    vtkErrorMacro("Mesh Size From Solution failed: " << r.Error);
    return 1;
  }
  if (!r.Warnings.empty())
  {
    vtkWarningMacro("" << r.Warnings.text());
  }
  output->ShallowCopy(input);
  vtkNew<vtkDoubleArray> sizes;
  sizes->SetName("MeshSize");
  sizes->SetNumberOfTuples(static_cast<vtkIdType>(r.Sizes.size()));
  vtkNew<vtkDoubleArray> metric;
  metric->SetName("Metric");
  metric->SetNumberOfComponents(3);
  metric->SetNumberOfTuples(static_cast<vtkIdType>(r.Sizes.size()));
  // The metric as ParaView's Tensor Glyph draws it: an ellipse whose axes
  // are the lengths 1/sqrt(eigenvalue) along the eigenvectors (M^(-1/2) as
  // a 3x3 tensor with no z extent), and the ratio of those lengths.
  vtkNew<vtkDoubleArray> ellipse;
  ellipse->SetName("MetricEllipse");
  ellipse->SetNumberOfComponents(9);
  ellipse->SetNumberOfTuples(static_cast<vtkIdType>(r.Sizes.size()));
  vtkNew<vtkDoubleArray> anisotropy;
  anisotropy->SetName("Anisotropy");
  anisotropy->SetNumberOfTuples(static_cast<vtkIdType>(r.Sizes.size()));
  for (std::size_t i = 0; i < r.Sizes.size(); ++i)
  {
    const auto id = static_cast<vtkIdType>(i);
    sizes->SetValue(id, r.Sizes[i]);
    metric->SetTypedTuple(id, r.Metric[i].data());
    double ratio = 1.0;
    const arm::Sym2 h = arm::metricLengths(r.Metric[i], ratio);
    const double tensor[9] = { h[0], h[1], 0.0, h[1], h[2], 0.0, 0.0, 0.0, 0.0 };
    ellipse->SetTypedTuple(id, tensor);
    anisotropy->SetValue(id, ratio);
  }
  output->GetPointData()->AddArray(ellipse);
  output->GetPointData()->AddArray(anisotropy);
  vtkNew<vtkDoubleArray> estimate;
  estimate->SetName("ErrorEstimate");
  estimate->SetNumberOfTuples(static_cast<vtkIdType>(r.CellError.size()));
  for (std::size_t t = 0; t < r.CellError.size(); ++t)
  {
    estimate->SetValue(static_cast<vtkIdType>(t), r.CellError[t]);
  }
  output->GetPointData()->AddArray(sizes);
  output->GetPointData()->AddArray(metric);
  output->GetCellData()->AddArray(estimate);
  AddEstimate(output->GetFieldData(), r);
  return 1;
}

void vtkMeshSizeFromSolution::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetError: " << this->TargetError << "\n";
  os << indent << "RelativeError: " << this->RelativeError << "\n";
  os << indent << "TargetNumberOfPoints: " << this->TargetNumberOfPoints << "\n";
  os << indent << "TargetNumberOfCells: " << this->TargetNumberOfCells << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "MaximumRefinement: " << this->MaximumRefinement << "\n";
  os << indent << "MaximumCoarsening: " << this->MaximumCoarsening << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
}
