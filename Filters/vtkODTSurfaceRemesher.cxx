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

#include "odtConstants.h"
#include "odtRepairSurface.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"
#include "odtParallel.h"
#include "odtVTKAdaptors.h"

#include <memory>

vtkStandardNewMacro(vtkODTSurfaceRemesher);

namespace
{

/// The filter's properties as the core's parameters (TargetEdgeLength in
/// the input's units; RequestData scales it).
odt::SurfaceRemeshParameters ToCoreParameters(vtkODTSurfaceRemesher* self)
{
  odt::SurfaceRemeshParameters p;
  p.numberOfPoints = self->GetNumberOfSurfacePoints();
  p.targetEdgeLength = self->GetTargetEdgeLength();
  p.featureAngle = self->GetFeatureAngle();
  p.iterations = self->GetNumberOfIterations();
  p.relaxationSteps = self->GetRelaxationSteps();
  p.densityFloor = self->GetDensityFloor();
  p.maximumMemory = self->GetMaximumMemory();
  p.surfaceRepair.mode = static_cast<odt::SurfaceRepairParameters::Mode>(self->GetSurfaceRepair());
  p.surfaceRepair.tolerance = self->GetSurfaceTolerance();
  return p;
}

} // namespace

void vtkODTSurfaceRemesher::SetCoreParameters(const odt::SurfaceRemeshParameters& p)
{
  this->SetNumberOfSurfacePoints(p.numberOfPoints);
  this->SetTargetEdgeLength(p.targetEdgeLength);
  this->SetFeatureAngle(p.featureAngle);
  this->SetNumberOfIterations(p.iterations);
  this->SetRelaxationSteps(p.relaxationSteps);
  this->SetDensityFloor(p.densityFloor);
  this->SetMaximumMemory(p.maximumMemory);
  this->SetSurfaceRepair(static_cast<int>(p.surfaceRepair.mode));
  this->SetSurfaceTolerance(p.surfaceRepair.tolerance);
}

odt::SurfaceRemeshParameters vtkODTSurfaceRemesher::GetCoreParameters()
{
  return ToCoreParameters(this);
}

vtkODTSurfaceRemesher::vtkODTSurfaceRemesher()
{
  this->SetCoreParameters(odt::SurfaceRemeshParameters());
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkODTSurfaceRemesher::~vtkODTSurfaceRemesher() = default;

int vtkODTSurfaceRemesher::FillInputPortInformation(int port, vtkInformation* info)
{
  return odt::vtkadaptors::FillInputAndGridPortInformation(port, info, "vtkPolyData");
}

int vtkODTSurfaceRemesher::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  odt::vtkadaptors::RequestSurfaceAndGrid(inputVector);
  return 1;
}

int vtkODTSurfaceRemesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* densityGrid = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  // An abort of an earlier execution must not stop this one (VTK leaves the
  // flag set).
  this->SetAbortExecute(0);
  // Under MPI rank 0 remeshes the whole surface; the others stay empty.
  const vtkSmartPointer<vtkPolyData> whole = odt::vtkadaptors::GatherPolyDataToRankZero(input);
  if (!whole)
  {
    return 1;
  }
  input = whole;

  odt::SurfaceRemeshParameters parameters = ToCoreParameters(this);
  std::string problem = parameters.check();
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid parameters: " << problem);
    return 0;
  }
  odt::vtkadaptors::InputSurface surface;
  if (!odt::vtkadaptors::ReadSurface(input, surface, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  odt::vtkadaptors::AlgorithmVisitor progress(this);
  odt::SurfaceRepairReport repair;
  {
    odt::PartVisitor repairing(&progress, 0.0, 0.0);
    odt::RepairedSurface repaired = odt::RepairSurface(surface.unit, parameters.surfaceRepair, &repairing);
    repair = repaired.report;
    if (repair.aborted)
    {
      vtkWarningMacro("Aborted while repairing the surface: no output.");
      return 1;
    }
    if (!repair.error.empty())
    {
      vtkErrorMacro("Surface repair failed: " << repair.error);
      return 0;
    }
    if (!repair.untouched)
    {
      vtkWarningMacro("The surface was broken and is " << odt::DescribeRepair(repair));
      odt::vtkadaptors::ReplaceByRepaired(surface, repaired.surface);
    }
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
    densityGrid, surface.bounds, surface.normalisation, parameters.densityFloor, problem, warning);
  std::unique_ptr<odt::vtkadaptors::ImageDensity> volumeDensity;
  // The selected array must exist whenever a grid is given, also when its
  // SurfaceDensity is used instead: a wrong name is the user's mistake.
  vtkDataArray* rho =
    densityGrid && problem.empty() ? odt::vtkadaptors::SelectedDensityArray(this, densityGrid, problem) : nullptr;
  if (rho && !surfaceDensity)
  {
    volumeDensity = odt::vtkadaptors::MakeImageDensity(
      densityGrid, rho, surface.bounds, surface.normalisation, parameters.densityFloor, problem, warning);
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
    volumeDensity ? static_cast<const odt::DensityField&>(*volumeDensity) : uniform, odt::SurfaceDensityExponent);
  const odt::DensityField& density =
    surfaceDensity ? static_cast<const odt::DensityField&>(*surfaceDensity) : fromVolume;

  parameters.targetEdgeLength /= surface.normalisation.scale;
  const odt::SurfaceRemeshResult result = odt::RemeshSurface(surface.unit, density, parameters, &progress);
  if (result.aborted)
  {
    vtkWarningMacro("Aborted while remeshing the surface: no output.");
    return 1;
  }
  if (!result.error.empty())
  {
    vtkErrorMacro("Remeshing failed: " << result.error);
    return 0;
  }

  // Corners are input vertices: their coordinates are kept bit for bit.
  odt::SurfaceMesh userSurface = result.surface;
  const vtkIdType np = static_cast<vtkIdType>(userSurface.points.size());
  vtkNew<vtkUnsignedCharArray> featureType;
  featureType->SetName("FeatureType");
  featureType->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    const int source = result.sourceVertex[i];
    userSurface.points[i] =
      source >= 0 ? surface.userPoints[source] : surface.normalisation.FromUnit(userSurface.points[i]);
    featureType->SetValue(i, static_cast<unsigned char>(result.kinds[i]));
  }
  odt::vtkadaptors::WriteSurface(userSurface, output);
  output->GetPointData()->AddArray(featureType);
  vtkNew<vtkDoubleArray> minAngle;
  minAngle->SetName("MinAngle");
  const std::vector<double> angles = odt::TriangleMinAngles(result.surface);
  minAngle->SetNumberOfTuples(static_cast<vtkIdType>(angles.size()));
  for (std::size_t c = 0; c < angles.size(); ++c)
  {
    minAngle->SetValue(static_cast<vtkIdType>(c), angles[c]);
  }
  output->GetCellData()->AddArray(minAngle);
  output->GetCellData()->SetActiveScalars("MinAngle");
  vtkFieldData* fd = output->GetFieldData();
  using odt::vtkadaptors::AddFieldValue;
  AddFieldValue(fd, "MinTriangleAngle", result.after.minAngle);
  AddFieldValue(fd, "MeanMinTriangleAngle", result.after.meanMinAngle);
  AddFieldValue(fd, "InputMinTriangleAngle", result.before.minAngle);
  AddFieldValue(fd, "InputMeanMinTriangleAngle", result.before.meanMinAngle);
  AddFieldValue(fd, "FeatureEdges", result.featureEdges);
  AddFieldValue(fd, "FeatureCurves", result.featureCurves);
  AddFieldValue(fd, "Corners", result.corners);
  AddFieldValue(fd, "FilledNoiseSpots", result.filledNoiseSpots);
  AddFieldValue(fd, "TargetEdgeLength", result.targetEdgeLength * surface.normalisation.scale);
  odt::vtkadaptors::WriteRepairFieldData(repair, fd);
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
  os << indent << "MaximumMemory: " << this->MaximumMemory << (this->MaximumMemory > 0 ? " MB" : " (the memory available)")
     << "\n";
  os << indent << "SurfaceRepair: " << this->SurfaceRepair << " (0 Off, 1 Auto, 2 Wrap)\n";
  os << indent << "SurfaceTolerance: " << this->SurfaceTolerance << "\n";
}
