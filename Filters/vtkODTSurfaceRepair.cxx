// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTSurfaceRepair.h"

#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "odtRepairSurface.h"
#include "odtSurfaceCheck.h"
#include "odtVTKAdaptors.h"

vtkStandardNewMacro(vtkODTSurfaceRepair);

vtkODTSurfaceRepair::vtkODTSurfaceRepair()
{
  const odt::SurfaceRepairParameters defaults;
  this->SurfaceRepair = static_cast<int>(defaults.mode);
  this->SurfaceTolerance = defaults.tolerance;
}

int vtkODTSurfaceRepair::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->SetAbortExecute(0);

  odt::SurfaceRepairParameters parameters;
  parameters.mode = static_cast<odt::SurfaceRepairParameters::Mode>(this->SurfaceRepair);
  parameters.tolerance = this->SurfaceTolerance;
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
  odt::RepairedSurface repaired = odt::RepairSurface(surface.unit, parameters, &progress);
  const odt::SurfaceRepairReport& report = repaired.report;
  if (report.aborted)
  {
    vtkWarningMacro("Aborted while repairing the surface: no output.");
    return 1;
  }
  if (!report.error.empty())
  {
    vtkErrorMacro("Surface repair failed: " << report.error);
    return 0;
  }
  if (!report.untouched)
  {
    odt::vtkadaptors::ReplaceByRepaired(surface, repaired.surface);
  }
  // Outward, per shell by its nesting depth (a valid input too).
  const odt::SurfaceReport check = odt::CheckAndRepairSurface(surface.unit);
  if (!check.ok)
  {
    vtkErrorMacro("Invalid surface: " << check.message);
    return 0;
  }
  odt::SurfaceMesh user;
  user.points = surface.userPoints;
  user.triangles = surface.unit.triangles;
  odt::vtkadaptors::WriteSurface(user, output);
  vtkNew<vtkIntArray> inputId;
  inputId->SetName("InputPointId");
  inputId->SetNumberOfTuples(static_cast<vtkIdType>(surface.sourcePoint.size()));
  for (std::size_t i = 0; i < surface.sourcePoint.size(); ++i)
  {
    inputId->SetValue(static_cast<vtkIdType>(i), static_cast<int>(surface.sourcePoint[i]));
  }
  output->GetPointData()->AddArray(inputId);
  odt::vtkadaptors::WriteRepairFieldData(report, output->GetFieldData());
  return 1;
}

void vtkODTSurfaceRepair::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SurfaceRepair: " << this->SurfaceRepair << " (0 Off, 1 Auto, 2 Wrap)\n";
  os << indent << "SurfaceTolerance: " << this->SurfaceTolerance << "\n";
}
