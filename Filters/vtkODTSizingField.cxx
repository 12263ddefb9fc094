// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTSizingField.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "odtConstants.h"
#include "odtSizingField.h"
#include "odtSurfaceCheck.h"
#include "odtParallel.h"
#include "odtVTKAdaptors.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkODTSizingField);

namespace
{

/// The filter's properties as the core's parameters (lengths in the
/// input's units; RequestData scales them to the core's normalised ones).
odt::SizingFieldParameters ToCoreParameters(vtkODTSizingField* self)
{
  odt::SizingFieldParameters p;
  p.featureScale = self->GetFeatureScale();
  p.gradation = self->GetGradation();
  p.minimumSize = self->GetMinimumSize();
  p.maximumSize = self->GetMaximumSize();
  p.sampleSpacing = self->GetSurfaceSampleSpacing();
  p.minimumPoleAngle = self->GetMinimumPoleAngle();
  p.dimensions = self->GetDimensions()[0];
  p.gridSpacing = self->GetSampleSpacing();
  p.margin = self->GetMargin();
  p.maximumMemory = self->GetMaximumMemory();
  return p;
}

/// check(), and every component of Dimensions in the range of its entry.
std::string CheckParameters(vtkODTSizingField* self, const odt::SizingFieldParameters& p)
{
  std::string why = p.check();
  const auto& entry = *odt::FindParameter(odt::SizingFieldParameterTable(), "Dimensions");
  for (int a = 0; a < 3 && why.empty() && p.gridSpacing == 0.0; ++a)
  {
    if (!entry.range.Contains(self->GetDimensions()[a]))
    {
      why = "Dimensions must be in " + entry.range.ToString() + " along every axis (got " +
        std::to_string(self->GetDimensions()[0]) + " " + std::to_string(self->GetDimensions()[1]) + " " +
        std::to_string(self->GetDimensions()[2]) + ")";
    }
  }
  return why;
}

/// The lengths of `p` divided by `scale` (the core's normalised units).
odt::SizingFieldParameters Scaled(odt::SizingFieldParameters p, double scale)
{
  p.minimumSize /= scale;
  p.maximumSize /= scale;
  p.sampleSpacing /= scale;
  p.gridSpacing /= scale;
  return p;
}

} // namespace

void vtkODTSizingField::SetCoreParameters(const odt::SizingFieldParameters& p)
{
  this->SetFeatureScale(p.featureScale);
  this->SetGradation(p.gradation);
  this->SetMinimumSize(p.minimumSize);
  this->SetMaximumSize(p.maximumSize);
  this->SetSurfaceSampleSpacing(p.sampleSpacing);
  this->SetMinimumPoleAngle(p.minimumPoleAngle);
  this->SetDimensions(p.dimensions, p.dimensions, p.dimensions);
  this->SetSampleSpacing(p.gridSpacing);
  this->SetMargin(p.margin);
  this->SetMaximumMemory(p.maximumMemory);
}

odt::SizingFieldParameters vtkODTSizingField::GetCoreParameters()
{
  return ToCoreParameters(this);
}

vtkODTSizingField::vtkODTSizingField()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetCoreParameters(odt::SizingFieldParameters());
}

vtkODTSizingField::~vtkODTSizingField() = default;

int vtkODTSizingField::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  return 0;
}

int vtkODTSizingField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  // With Dimensions the extent is known now; origin and spacing follow from
  // the input's bounds in RequestData (as in vtkSignedDistance). With
  // SampleSpacing the extent depends on the bounds: the input is brought up
  // to date here to get them (a provisional extent fixed later in
  // RequestData breaks downstream consumers that ask for an exact extent,
  // and ParaView re-runs RequestInformation without re-executing, so the
  // provisional extent would stick). Bad input gives a one-point extent
  // here and the error in RequestData.
  int extent[6] = { 0, 0, 0, 0, 0, 0 };
  double origin[3] = { 0, 0, 0 }, spacing[3] = { 1, 1, 1 };
  if (this->SampleSpacing > 0.0 && std::isfinite(this->SampleSpacing))
  {
    int port = 0;
    vtkAlgorithm* upstream = this->GetNumberOfInputConnections(0) ? this->GetInputAlgorithm(0, 0, port) : nullptr;
    if (upstream)
    {
      upstream->Update(port);
    }
    vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
    double bounds[6] = { 1, -1, 1, -1, 1, -1 };
    if (input && input->GetNumberOfPoints() > 0)
    {
      input->GetBounds(bounds);
    }
    // Under MPI each rank has a piece: every rank must announce the extent
    // of the whole surface's grid (odtParallel.h).
    odt::vtkadaptors::UniteBoundsOverRanks(bounds);
    if (bounds[0] <= bounds[1])
    {
      const odt::UniformGrid grid = odt::SizingGrid(bounds, ToCoreParameters(this), this->Dimensions);
      for (int a = 0; a < 3; ++a)
      {
        extent[2 * a + 1] = grid.dimensions[a] - 1;
        origin[a] = grid.origin[a];
        spacing[a] = grid.spacing[a];
      }
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a + 1] = std::max(this->Dimensions[a], 1) - 1;
    }
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
  return 1;
}

int vtkODTSizingField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();
  // An abort of an earlier execution must not stop this one (VTK leaves the
  // flag set).
  this->SetAbortExecute(0);
  // Under MPI rank 0 computes the whole grid from the whole surface; the
  // others stay empty.
  const vtkSmartPointer<vtkPolyData> whole = odt::vtkadaptors::GatherPolyDataToRankZero(input);
  if (!whole)
  {
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    output->SetExtent(const_cast<int*>(empty));
    return 1;
  }
  input = whole;

  // --- Read and convert ----------------------------------------------------
  const odt::SizingFieldParameters parameters = ToCoreParameters(this);
  std::string problem = CheckParameters(this, parameters);
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid parameters: " << problem);
    return 0;
  }
  odt::vtkadaptors::InputSurface read;
  if (!odt::vtkadaptors::ReadSurface(input, read, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  odt::SurfaceMesh& surface = read.unit;
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(surface);
  if (!report.ok)
  {
    vtkErrorMacro("Invalid surface: " << report.message);
    return 0;
  }
  for (const std::string& w : report.warnings)
  {
    vtkWarningMacro("Surface: " << w);
  }
  // The grid in the input's units (as in RequestInformation), and the same
  // grid in the core's normalised units.
  double bounds[6];
  input->GetBounds(bounds);
  const odt::UniformGrid grid = odt::SizingGrid(bounds, parameters, this->Dimensions);
  if (static_cast<double>(grid.dimensions[0]) * grid.dimensions[1] * grid.dimensions[2] >
    odt::MaximumSizingGridPoints)
  {
    vtkErrorMacro("Invalid parameters: the grid would have "
      << grid.dimensions[0] << " x " << grid.dimensions[1] << " x " << grid.dimensions[2]
      << " points (more than 50 million): use a larger SampleSpacing or smaller Dimensions.");
    return 0;
  }
  const double scale = read.normalisation.scale;
  odt::UniformGrid unitGrid = grid;
  unitGrid.origin = read.normalisation.ToUnit(grid.origin);
  unitGrid.spacing = grid.spacing / scale;

  // --- The core ------------------------------------------------------------
  odt::vtkadaptors::AlgorithmVisitor visitor(this);
  const odt::SizingFieldResult result =
    odt::ComputeSizingField(surface, unitGrid, Scaled(parameters, scale), &visitor);
  if (result.aborted)
  {
    vtkWarningMacro("Aborted while computing the sizing field: no output.");
    return 1;
  }
  if (!result.error.empty())
  {
    vtkErrorMacro("Sizing field failed: " << result.error);
    return 0;
  }

  // --- Output --------------------------------------------------------------
  const int extent[6] = { 0, grid.dimensions[0] - 1, 0, grid.dimensions[1] - 1, 0, grid.dimensions[2] - 1 };
  // The same extent as in RequestInformation. Set again (with UPDATE_EXTENT,
  // to which the executive crops the output when downstream asks for an
  // exact extent) in case the input changed without a new information pass.
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
  output->SetExtent(const_cast<int*>(extent));
  output->SetOrigin(grid.origin.data());
  output->SetSpacing(grid.spacing.data());
  const vtkIdType n = static_cast<vtkIdType>(grid.size());
  const auto newArray = [n](const char* name) {
    auto a = vtkSmartPointer<vtkDoubleArray>::New();
    a->SetName(name);
    a->SetNumberOfTuples(n);
    return a;
  };
  auto sizing = newArray("Sizing");
  auto density = newArray("Density");
  auto surfaceDensity = newArray("SurfaceDensity");
  auto lfs = newArray("LocalFeatureSize");
  double smallest = VTK_DOUBLE_MAX, biggest = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    smallest = std::min(smallest, result.sizing[i]);
    biggest = std::max(biggest, result.sizing[i]);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double mu = result.sizing[i];
    const double ratio = smallest / mu; // in (0, 1], 1 where μ is smallest
    sizing->SetValue(i, mu * scale);
    // ρ = (μ_min/μ)^5 and ρ_s = ρ^(4/5): h ∝ ρ^(-1/5) gives h ∝ μ.
    density->SetValue(i, std::pow(ratio, odt::EnergyLengthPower));
    surfaceDensity->SetValue(i, std::pow(ratio, odt::EnergyLengthPower - 1));
    lfs->SetValue(i, result.lfs[i] * scale);
  }
  output->GetPointData()->AddArray(sizing);
  output->GetPointData()->AddArray(surfaceDensity);
  output->GetPointData()->AddArray(lfs);
  output->GetPointData()->SetScalars(density);

  double lfsMin = VTK_DOUBLE_MAX, lfsMax = 0.0;
  for (double l : result.samples.lfs)
  {
    lfsMin = std::min(lfsMin, l * scale);
    lfsMax = std::max(lfsMax, l * scale);
  }
  vtkFieldData* fd = output->GetFieldData();
  using odt::vtkadaptors::AddFieldValue;
  AddFieldValue(fd, "FeatureScale", parameters.featureScale);
  AddFieldValue(fd, "Gradation", parameters.gradation);
  AddFieldValue(fd, "MinimumPoleAngle", parameters.minimumPoleAngle);
  AddFieldValue(fd, "MinimumSize", result.minimumSize * scale);
  AddFieldValue(fd, "MaximumSize", result.maximumSize * scale);
  AddFieldValue(fd, "SurfaceSampleSpacing", result.sampleSpacing * scale);
  AddFieldValue(fd, "SurfaceSamples", static_cast<double>(result.samples.points.size()));
  AddFieldValue(fd, "Poles", static_cast<double>(result.samples.poles.size()));
  AddFieldValue(fd, "MinimumLocalFeatureSize", lfsMin);
  AddFieldValue(fd, "MaximumLocalFeatureSize", lfsMax);
  AddFieldValue(fd, "MinimumSizing", smallest * scale);
  AddFieldValue(fd, "MaximumSizing", biggest * scale);
  this->UpdateProgress(1.0);
  return 1;
}

vtkTypeBool vtkODTSizingField::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return odt::vtkadaptors::KeepRanksInStep(this->Superclass::ProcessRequest(request, inputVector, outputVector));
}

int vtkODTSizingField::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  // Each rank's own piece of the surface, gathered in RequestData.
  odt::vtkadaptors::RequestSurfacePiece(inputVector[0]->GetInformationObject(0));
  return 1;
}

void vtkODTSizingField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureScale: " << this->FeatureScale << "\n";
  os << indent << "Gradation: " << this->Gradation << "\n";
  os << indent << "MinimumSize: " << this->MinimumSize << (this->MinimumSize == 0.0 ? " (automatic)" : "") << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << (this->MaximumSize == 0.0 ? " (automatic)" : "") << "\n";
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " " << this->Dimensions[2]
     << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << (this->SampleSpacing == 0.0 ? " (use Dimensions)" : "")
     << "\n";
  os << indent << "SurfaceSampleSpacing: " << this->SurfaceSampleSpacing
     << (this->SurfaceSampleSpacing == 0.0 ? " (automatic)" : "") << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
  os << indent << "MinimumPoleAngle: " << this->MinimumPoleAngle << (this->MinimumPoleAngle == 0.0 ? " (off)" : "")
     << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << (this->MaximumMemory > 0 ? " MB" : " (the memory available)")
     << "\n";
}
