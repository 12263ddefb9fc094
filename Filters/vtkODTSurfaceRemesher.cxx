// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTSurfaceRemesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"
#include "odtParallel.h"
#include "odtVTKAdaptors.h"

#include <memory>

vtkStandardNewMacro(vtkODTSurfaceRemesher);

namespace
{

void AddFieldValue(vtkPolyData* output, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  output->GetFieldData()->AddArray(a);
}

} // namespace

vtkODTSurfaceRemesher::vtkODTSurfaceRemesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkODTSurfaceRemesher::~vtkODTSurfaceRemesher() = default;

int vtkODTSurfaceRemesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

int vtkODTSurfaceRemesher::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // The whole density grid, on the rank that remeshes (odtParallel.h).
  odt::vtkadaptors::RequestImageOnRankZero(inputVector[1]->GetInformationObject(0));
  // Each rank's own piece of the surface, gathered in RequestData.
  odt::vtkadaptors::RequestSurfacePiece(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkODTSurfaceRemesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* densityGrid = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  // Under MPI rank 0 remeshes the whole surface; the others stay empty.
  const vtkSmartPointer<vtkPolyData> whole = odt::vtkadaptors::GatherPolyDataToRankZero(input);
  if (!whole)
  {
    return 1;
  }
  input = whole;

  odt::vtkadaptors::InputSurface surface;
  std::string problem;
  if (!odt::vtkadaptors::ReadSurface(input, surface, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(surface.unit);
  if (!report.ok)
  {
    vtkErrorMacro("Invalid surface: " << report.message);
    return 0;
  }
  for (const std::string& w : report.warnings)
  {
    vtkWarningMacro("Surface: " << w);
  }

  // ρ_s: SurfaceDensity as given, else ρ^(4/5) of the selected array.
  odt::UniformDensity uniform;
  std::string warning;
  std::unique_ptr<odt::vtkadaptors::ImageDensity> surfaceDensity = odt::vtkadaptors::MakeGivenSurfaceDensity(
    densityGrid, surface.bounds, surface.normalisation, this->DensityFloor, problem, warning);
  std::unique_ptr<odt::vtkadaptors::ImageDensity> volumeDensity;
  if (densityGrid && !surfaceDensity && problem.empty())
  {
    vtkDataArray* rho = this->GetInputArrayToProcess(0, inputVector);
    rho = rho ? rho : densityGrid->GetPointData()->GetScalars();
    volumeDensity = odt::vtkadaptors::MakeImageDensity(
      densityGrid, rho, surface.bounds, surface.normalisation, this->DensityFloor, problem, warning);
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  if (!warning.empty())
  {
    vtkWarningMacro(<< warning);
  }
  const odt::PowerDensity fromVolume(
    volumeDensity ? static_cast<const odt::DensityField&>(*volumeDensity) : uniform, 0.8);
  const odt::DensityField& density =
    surfaceDensity ? static_cast<const odt::DensityField&>(*surfaceDensity) : fromVolume;

  odt::SurfaceRemeshParameters parameters;
  parameters.numberOfPoints = this->NumberOfSurfacePoints;
  parameters.targetEdgeLength = this->TargetEdgeLength / surface.normalisation.scale;
  parameters.featureAngle = this->FeatureAngle;
  parameters.iterations = this->NumberOfIterations;
  parameters.relaxationSteps = this->RelaxationSteps;
  const std::string why = parameters.check();
  if (!why.empty())
  {
    vtkErrorMacro("Invalid parameters: " << why);
    return 0;
  }
  odt::vtkadaptors::AlgorithmVisitor progress(this);
  const odt::SurfaceRemeshResult result = odt::RemeshSurface(surface.unit, density, parameters, &progress);
  if (result.aborted)
  {
    vtkWarningMacro("Aborted: no output.");
    return 1;
  }
  if (!result.error.empty())
  {
    vtkErrorMacro("Remeshing failed: " << result.error);
    return 0;
  }

  const odt::SurfaceMesh& s = result.surface;
  const vtkIdType np = static_cast<vtkIdType>(s.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  vtkNew<vtkUnsignedCharArray> featureType;
  featureType->SetName("FeatureType");
  featureType->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    // Corners are input vertices: their coordinates are kept bit for bit.
    const int source = result.sourceVertex[i];
    const odt::Vec3 p = source >= 0 ? surface.userPoints[source] : surface.normalisation.FromUnit(s.points[i]);
    points->SetPoint(i, p.data());
    featureType->SetValue(i, static_cast<unsigned char>(result.kinds[i]));
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(s.triangles.size()), 3 * static_cast<vtkIdType>(s.triangles.size()));
  for (const odt::Triangle& t : s.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->AddArray(featureType);
  vtkNew<vtkDoubleArray> minAngle;
  minAngle->SetName("MinAngle");
  const std::vector<double> angles = odt::TriangleMinAngles(s);
  minAngle->SetNumberOfTuples(static_cast<vtkIdType>(angles.size()));
  for (std::size_t c = 0; c < angles.size(); ++c)
  {
    minAngle->SetValue(static_cast<vtkIdType>(c), angles[c]);
  }
  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->SetActiveScalars("MinAngle");
  AddFieldValue(output, "MinTriangleAngle", result.after.minAngle);
  AddFieldValue(output, "MeanMinTriangleAngle", result.after.meanMinAngle);
  AddFieldValue(output, "InputMinTriangleAngle", result.before.minAngle);
  AddFieldValue(output, "InputMeanMinTriangleAngle", result.before.meanMinAngle);
  AddFieldValue(output, "FeatureEdges", result.featureEdges);
  AddFieldValue(output, "FeatureCurves", result.featureCurves);
  AddFieldValue(output, "Corners", result.corners);
  AddFieldValue(output, "TargetEdgeLength", result.targetEdgeLength * surface.normalisation.scale);
  return 1;
}

vtkTypeBool vtkODTSurfaceRemesher::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return odt::vtkadaptors::KeepRanksInStep(this->Superclass::ProcessRequest(request, inputVector, outputVector));
}

void vtkODTSurfaceRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSurfacePoints: " << this->NumberOfSurfacePoints << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "NumberOfIterations: " << this->NumberOfIterations << "\n";
  os << indent << "RelaxationSteps: " << this->RelaxationSteps << "\n";
  os << indent << "DensityFloor: " << this->DensityFloor << "\n";
}
