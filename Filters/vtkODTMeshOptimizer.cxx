// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTMeshOptimizer.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStaticCellLocator.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include "odtOptimizeMesh.h"
#include "odtQuality.h"
#include "odtStageProperties.h"
#include "odtVTKAdaptors.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkODTMeshOptimizer);

namespace
{

/// The filter's properties as the core's parameters (the constructor uses
/// the inverse, SetCoreParameters, for the defaults).
odt::MeshOptimizerParameters ToCoreParameters(vtkODTMeshOptimizer* self)
{
  odt::MeshOptimizerParameters p;
  odt::vtkadaptors::ReadStageProperties(self, p.stages);
  return p;
}

/// Empty when every cell is a VTK_TETRA, else what there is and how to get
/// tetrahedra from it.
std::string CheckCellTypes(vtkUnstructuredGrid* input)
{
  std::map<int, vtkIdType> others;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int type = input->GetCellType(c);
    if (type != VTK_TETRA)
    {
      ++others[type];
    }
  }
  if (others.empty())
  {
    return {};
  }
  std::ostringstream why;
  why << "The ODT Mesh Optimizer needs a mesh of VTK_TETRA cells only; the input has";
  bool volumetric = false, lower = false;
  for (const auto& [type, count] : others)
  {
    why << " " << count << " " << vtkCellTypes::GetClassNameFromTypeId(type);
    (vtkCellTypes::GetDimension(type) == 3 ? volumetric : lower) = true;
  }
  why << ".";
  if (volumetric)
  {
    why << " ParaView's Tetrahedralize filter splits hexahedra, wedges, pyramids and other 3D cells into "
           "tetrahedra (its output can be optimised).";
  }
  if (lower)
  {
    why << " Cells of lower dimension (boundary triangles, edges, vertices) can be removed with Extract Cells "
           "By Type.";
  }
  return why.str();
}

/// The input's cells as tets, its points normalised, its regions; false
/// with `error` set when there is nothing to optimise.
bool ReadTets(vtkUnstructuredGrid* input, const std::string& regionArray, odt::MeshOptimizerInput& tets,
  odt::Normalisation& normalisation, double bounds[6], std::string& error)
{
  if (!input || input->GetNumberOfCells() == 0 || input->GetNumberOfPoints() == 0)
  {
    error = "The input mesh is empty: it has no tetrahedra.";
    return false;
  }
  if (error = CheckCellTypes(input); !error.empty())
  {
    return false;
  }
  std::vector<odt::Vec3> user(input->GetNumberOfPoints());
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    input->GetPoint(i, user[i].data());
  }
  normalisation = odt::Normalisation::FromPoints(user);
  input->GetBounds(bounds);
  tets.points.resize(user.size());
  for (std::size_t i = 0; i < user.size(); ++i)
  {
    tets.points[i] = normalisation.ToUnit(user[i]);
  }
  vtkNew<vtkIdList> ids;
  tets.tets.resize(input->GetNumberOfCells());
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    input->GetCellPoints(c, ids);
    for (int k = 0; k < 4; ++k)
    {
      tets.tets[c][k] = static_cast<int>(ids->GetId(k));
    }
  }
  if (regionArray.empty())
  {
    return true;
  }
  vtkDataArray* regions = input->GetCellData()->GetArray(regionArray.c_str());
  if (!regions)
  {
    if (regionArray != "RegionId")
    {
      error = "The input has no cell array '" + regionArray + "' (RegionArray).";
      return false;
    }
    return true;
  }
  if (regions->GetNumberOfComponents() != 1)
  {
    error = "The region array '" + regionArray + "' must have one component, it has " +
      std::to_string(regions->GetNumberOfComponents()) + ".";
    return false;
  }
  // Any values: equal values are one region.
  std::map<double, int> index;
  tets.regions.resize(tets.tets.size());
  for (vtkIdType c = 0; c < regions->GetNumberOfTuples(); ++c)
  {
    const double v = regions->GetTuple1(c);
    tets.regions[c] = index.emplace(v, static_cast<int>(index.size())).first->second;
  }
  return true;
}

/// Output arrays that describe the output mesh: the input's of the same
/// names are not carried over.
const std::set<std::string> WrittenArrays = { "RadiusRatio", "MinDihedralAngle", "MaxDihedralAngle", "Volume",
  "Sliver", "Density", "BoundaryPoint" };

/// `from` without the arrays this filter writes itself.
void WithoutWritten(vtkDataSetAttributes* from, vtkDataSetAttributes* to)
{
  to->ShallowCopy(from);
  for (const std::string& name : WrittenArrays)
  {
    to->RemoveArray(name.c_str());
  }
}

/**
 * The input's point and cell data carried to `output`: a vertex at its input
 * position copies its value, a moved one is interpolated in the input tet
 * that contains it (or the nearest, for a position off the input's tets by
 * rounding); a tet copies the values of the input tet containing its
 * centroid.
 */
void CarryData(vtkUnstructuredGrid* input, const std::vector<int>& source, vtkUnstructuredGrid* output)
{
  vtkNew<vtkPointData> inPD;
  WithoutWritten(input->GetPointData(), inPD);
  vtkNew<vtkCellData> inCD;
  WithoutWritten(input->GetCellData(), inCD);
  if (inPD->GetNumberOfArrays() == 0 && inCD->GetNumberOfArrays() == 0)
  {
    return;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(input);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  vtkNew<vtkIdList> ids;
  double pcoords[3], weights[4], closest[3], dist2;
  int subId;
  // The input tet containing x (weights: its barycentric coordinates there).
  const auto locate = [&](double x[3]) {
    vtkIdType c = locator->FindCell(x, 0.0, cell, subId, pcoords, weights);
    if (c < 0)
    {
      locator->FindClosestPoint(x, closest, cell, c, subId, dist2);
      input->GetCell(c, cell);
      cell->EvaluatePosition(closest, nullptr, subId, pcoords, dist2, weights);
    }
    return c;
  };
  const vtkIdType np = output->GetNumberOfPoints();
  vtkPointData* outPD = output->GetPointData();
  vtkNew<vtkPointData> carried;
  carried->InterpolateAllocate(inPD, np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    if (source[i] >= 0)
    {
      carried->CopyData(inPD, source[i], i);
      continue;
    }
    double x[3];
    output->GetPoint(i, x);
    const vtkIdType c = locate(x);
    input->GetCellPoints(c, ids);
    carried->InterpolatePoint(inPD, i, ids, weights);
  }
  for (int a = 0; a < carried->GetNumberOfArrays(); ++a)
  {
    outPD->AddArray(carried->GetAbstractArray(a));
  }
  const vtkIdType nt = output->GetNumberOfCells();
  vtkNew<vtkCellData> cellCarried;
  cellCarried->CopyAllocate(inCD, nt);
  for (vtkIdType t = 0; t < nt; ++t)
  {
    output->GetCellPoints(t, ids);
    double centroid[3] = { 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      double p[3];
      output->GetPoint(ids->GetId(k), p);
      for (int j = 0; j < 3; ++j)
      {
        centroid[j] += 0.25 * p[j];
      }
    }
    cellCarried->CopyData(inCD, locate(centroid), t);
  }
  for (int a = 0; a < cellCarried->GetNumberOfArrays(); ++a)
  {
    output->GetCellData()->AddArray(cellCarried->GetAbstractArray(a));
  }
}

void WriteFieldData(const odt::MeshOptimizerResult& result, const odt::MesherParameters& parameters,
  const odt::Normalisation& normalisation, double densityUnit, vtkFieldData* fd)
{
  using namespace odt::vtkadaptors;
  WriteMesherFieldData(result.mesher, parameters, normalisation, densityUnit, fd);
  AddFieldValue(fd, "InputMinDihedralAngle", result.input.minDihedral);
  AddFieldValue(fd, "InputMaxDihedralAngle", result.input.maxDihedral);
  AddFieldValue(fd, "InputMeanRadiusRatio", result.input.meanRadiusRatio);
  AddFieldValue(fd, "InputSliversBelow10", result.input.slivers10);
  AddFieldValue(fd, "InputSliversBelow20", result.input.slivers20);
  AddFieldValue(fd, "BoundaryFaces", result.boundaryFaces);
  AddFieldValue(fd, "InterfaceFaces", result.interfaceFaces);
  AddFieldValue(fd, "LockedInteriorVertices", result.lockedInteriorVertices);
  AddFieldValue(fd, "UnusedPoints", result.unusedPoints);
}

} // namespace

void vtkODTMeshOptimizer::SetCoreParameters(const odt::MeshOptimizerParameters& parameters)
{
  odt::vtkadaptors::WriteStageProperties(this, parameters.stages);
}

odt::MeshOptimizerParameters vtkODTMeshOptimizer::GetCoreParameters()
{
  return ToCoreParameters(this);
}

vtkODTMeshOptimizer::vtkODTMeshOptimizer()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetCoreParameters(odt::MeshOptimizerParameters());
}

vtkODTMeshOptimizer::~vtkODTMeshOptimizer() = default;

int vtkODTMeshOptimizer::FillInputPortInformation(int port, vtkInformation* info)
{
  return odt::vtkadaptors::FillInputAndGridPortInformation(port, info, "vtkUnstructuredGrid");
}

int vtkODTMeshOptimizer::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

int vtkODTMeshOptimizer::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0], 0);
  vtkImageData* densityGrid = vtkImageData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* history = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  history->Initialize();

  // --- Read and convert ----------------------------------------------------
  const odt::MeshOptimizerParameters parameters = ToCoreParameters(this);
  std::string problem = odt::vtkadaptors::UnrepresentableStageValue(this);
  if (problem.empty())
  {
    problem = parameters.check();
  }
  if (!problem.empty())
  {
    vtkErrorMacro("Invalid parameters: " << problem);
    return 0;
  }
  odt::MeshOptimizerInput tets;
  odt::Normalisation normalisation;
  double bounds[6];
  if (!ReadTets(input, this->RegionArray, tets, normalisation, bounds, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  std::unique_ptr<odt::vtkadaptors::ImageDensity> imageDensity;
  if (densityGrid)
  {
    vtkDataArray* rho = odt::vtkadaptors::SelectedDensityArray(this, densityGrid, problem);
    if (!rho)
    {
      vtkErrorMacro(<< problem);
      return 0;
    }
    std::string warning;
    imageDensity = odt::vtkadaptors::MakeImageDensity(
      densityGrid, rho, bounds, normalisation, parameters.stages.densityFloor, problem, warning);
    if (!imageDensity)
    {
      vtkErrorMacro(<< problem);
      return 0;
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
  }
  odt::UniformDensity uniform;
  const odt::DensityField& density = imageDensity ? static_cast<const odt::DensityField&>(*imageDensity) : uniform;

  // --- The core ------------------------------------------------------------
  odt::vtkadaptors::AlgorithmVisitor visitor(this);
  const odt::MeshOptimizerResult result = odt::OptimizeMesh(tets, density, parameters, &visitor);
  if (!result.error.empty())
  {
    vtkErrorMacro("Mesh optimisation failed: " << result.error);
    return 0;
  }
  const odt::MesherResult& mesher = result.mesher;
  if (mesher.stopReason == odt::StopReason::Aborted)
  {
    vtkWarningMacro("Aborted after " << mesher.iterations
                                     << " iterations: the output is a valid but not fully optimised mesh.");
  }
  if (!mesher.improvement.error.empty())
  {
    vtkWarningMacro("The mesh improvement did not run: " << mesher.improvement.error);
  }
  if (result.unusedPoints > 0)
  {
    vtkWarningMacro(<< result.unusedPoints << " input point(s) used by no tetrahedron were left out.");
  }

  // --- Write ---------------------------------------------------------------
  // Vertices where they were keep the input's coordinates bit for bit (no
  // round trip through the normalisation).
  odt::TetMesh mesh = mesher.mesh;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    mesh.points[i] = result.source[i] >= 0 ? odt::Vec3(input->GetPoint(result.source[i]))
                                           : normalisation.FromUnit(mesh.points[i]);
  }
  const odt::MeshQuality quality = odt::MeasureQuality(mesh, parameters.stages.sliverAngleBound);
  // The core's density is the grid's divided by its maximum.
  const double densityUnit = imageDensity ? imageDensity->GetUnit() : 1.0;
  odt::vtkadaptors::WriteMesherMesh(mesh, quality, mesher.density, densityUnit, output);
  WriteFieldData(result, parameters.stages, normalisation, densityUnit, output->GetFieldData());
  odt::vtkadaptors::WriteHistory(mesher, normalisation, densityUnit, history);
  CarryData(input, result.source, output);
  return 1;
}

void vtkODTMeshOptimizer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  std::ostringstream text;
  text << indent;
  odt::vtkadaptors::PrintStageProperties(this, os, text.str().c_str());
  os << indent << "RegionArray: " << this->RegionArray << "\n";
}
