// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTMesher.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkCellData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "odtBoundaryOutput.h"
#include "odtConstants.h"
#include "odtImproveMesh.h"
#include "odtParallel.h"
#include "odtPipeline.h"
#include "odtPredicates.h"
#include "odtQuality.h"
#include "odtQualityFloor.h"
#include "odtStageProperties.h"
#include "odtVTKAdaptors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkODTMesher);

namespace
{

/// The filter's properties as the core's parameters: the one mapping
/// between the two (the constructor uses its inverse for the defaults).
odt::MesherParameters ToCoreParameters(vtkODTMesher* self)
{
  odt::MesherParameters p;
  odt::vtkadaptors::ReadStageProperties(self, p);
  p.numberOfInteriorPoints = self->GetNumberOfInteriorPoints();
  // In the input's units; RequestData scales them to the core's.
  p.targetEdgeLength = self->GetTargetEdgeLength();
  p.maximumEdgeLength = self->GetMaximumEdgeLength();
  p.densityGradation = self->GetDensityGradation();
  p.boundaryVertexSliding = self->GetBoundaryVertexSliding();
  p.remeshBoundary = self->GetRemeshBoundary();
  p.numberOfSurfacePoints = self->GetNumberOfSurfacePoints();
  p.featureAngle = self->GetFeatureAngle();
  p.surfaceRepair.mode = static_cast<odt::SurfaceRepairParameters::Mode>(self->GetSurfaceRepair());
  p.surfaceRepair.tolerance = self->GetSurfaceTolerance();
  p.shapeSizing = self->GetShapeSizing() != 0;
  return p;
}

/// `mesh` with the mesher's arrays (odt::vtkadaptors::WriteMesherMesh), the
/// cell array RegionId and the point array InputPointId (`inputIds` of the
/// boundary points, -1 for the others).
void WriteMeshArrays(const odt::TetMesh& mesh, const odt::MeshQuality& quality, const std::vector<int>& regions,
  const std::vector<double>& density, double densityUnit, const std::vector<vtkIdType>& inputIds,
  vtkUnstructuredGrid* output)
{
  odt::vtkadaptors::WriteMesherMesh(mesh, quality, density, densityUnit, output);
  vtkNew<vtkIntArray> regionId;
  regionId->SetName("RegionId");
  regionId->SetNumberOfTuples(static_cast<vtkIdType>(regions.size()));
  for (std::size_t c = 0; c < regions.size(); ++c)
  {
    // From 1, as the FEM writers' volume groups (and BoundaryId) are.
    regionId->SetValue(static_cast<vtkIdType>(c), regions[c] + 1);
  }
  output->GetCellData()->AddArray(regionId);
  // int, not vtkIdType: meshio cannot read vtkIdType arrays of legacy .vtk
  // files, and the input has fewer than VTK_INT_MAX points (ReadSurface).
  const vtkIdType np = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkIntArray> inputId;
  inputId->SetName("InputPointId");
  inputId->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    inputId->SetValue(i, static_cast<std::size_t>(i) < inputIds.size() ? static_cast<int>(inputIds[i]) : -1);
  }
  output->GetPointData()->AddArray(inputId);
}

/// `densityUnit`: the density grid's maximum (the core sees ρ / max, see
/// ImageDensity), by which the energies are multiplied back.
void WriteFieldData(const odt::PipelineResult& result, const odt::MesherParameters& parameters,
  const odt::Normalisation& normalisation, double densityUnit, vtkFieldData* fd)
{
  using namespace odt::vtkadaptors;
  WriteMesherFieldData(result.mesher, parameters, normalisation, densityUnit, fd);
  // The boundary the mesh has (remeshed or as given): what limits the tets
  // next to it.
  AddFieldInteger(fd, "Regions", result.mesher.numberOfRegions);
  AddFieldValue(fd, "TargetEdgeLength", result.sizes.edgeLength * normalisation.scale);
  AddFieldInteger(fd, "InteriorPoints", result.sizes.numberOfInteriorPoints);
  AddFieldValue(fd, "BoundaryRemeshed", result.boundaryRemeshed ? 1.0 : 0.0);
  AddFieldValue(fd, "BoundaryMinTriangleAngle", result.boundaryAngles.minAngle);
  AddFieldValue(fd, "BoundaryMeanMinTriangleAngle", result.boundaryAngles.meanMinAngle);
  AddFieldInteger(fd, "BoundaryFilledNoiseSpots", result.remeshing.filledNoiseSpots);
  // NumberOfInteriorPoints is a target the shape may exceed
  // (odtShapeSizing.h): by how much, and why.
  const odt::ShapeSizingReport& shape = result.shape;
  AddFieldInteger(fd, "RequestedInteriorPoints", result.requestedInteriorPoints);
  AddFieldValue(fd, "ShapeRefinedVolumeFraction", shape.refinedVolumeFraction);
  AddFieldValue(fd, "ShapeFlooredVolumeFraction", shape.flooredVolumeFraction);
  AddFieldValue(fd, "ShapeMinimumEdgeLength", shape.minimumShapeSize * normalisation.scale);
  AddFieldValue(fd, "ShapeSizeFloor", shape.floorSize * normalisation.scale);
  AddFieldInteger(fd, "ShapeThinSources", shape.thinSources);
  AddFieldInteger(fd, "ShapeBoundarySources", shape.boundarySources);
  AddFieldValue(fd, "DensityGraded", shape.densitySources > 0 ? 1.0 : 0.0);
  std::string reason = "as asked";
  if (result.sizes.numberOfInteriorPoints > result.requestedInteriorPoints && shape.applied)
  {
    std::ostringstream why;
    why.precision(3);
    why << "raised " << static_cast<double>(result.sizes.numberOfInteriorPoints) /
        std::max(1, result.requestedInteriorPoints)
        << "x by the shape: " << 100.0 * shape.refinedVolumeFraction
        << "% of the volume is thinner than two edge lengths or next to a boundary refined beyond the size asked";
    if (shape.flooredVolumeFraction > 0.0)
    {
      why << "; " << 100.0 * shape.flooredVolumeFraction
          << "% is thinner than the size floor (too thin for an interior layer within the point budget)";
    }
    reason = why.str();
  }
  AddFieldString(fd, "InteriorPointsReason", reason);
  WriteRepairFieldData(result.repair, fd);
  // 1: the wrap's remesh crossed itself and the input was wrapped again with
  // alpha at the edge length (a warning says so).
  AddFieldInteger(fd, "SurfaceRewrapped", result.rewrapped ? 1 : 0);
}

/// Output 2 (odtBoundaryOutput.h) from the pipeline's result; returns the
/// number of boundary faces that match no boundary triangle (0 unless broken).
vtkIdType WriteBoundary(vtkPolyData* input, const odt::vtkadaptors::InputSurface& surface,
  const std::vector<int>& inputBoundaryIds, const odt::PipelineResult& result, const odt::TetMesh& mesh,
  vtkUnstructuredGrid* output, vtkPolyData* boundaryOutput)
{
  // Tags of the meshed boundary's triangles (odtBoundaryOutput.h): from the
  // input array (through the remeshing: closest input triangle), else the
  // remesher's patches, else 1.
  std::vector<int> triangleIds;
  if (!inputBoundaryIds.empty())
  {
    triangleIds = result.boundaryRemeshed || !result.repair.untouched
      ? odt::vtkadaptors::TransferBoundaryIds(surface.unit, inputBoundaryIds, result.boundary)
      : inputBoundaryIds;
  }
  else if (result.boundaryRemeshed)
  {
    for (int patch : result.remeshing.trianglePatch)
    {
      triangleIds.push_back(patch + 1);
    }
  }
  std::vector<vtkIdType> inputPoints(result.boundarySource.size(), -1);
  for (std::size_t i = 0; i < inputPoints.size(); ++i)
  {
    const int source = result.boundarySource[i];
    inputPoints[i] = source >= 0 ? surface.sourcePoint[source] : -1;
  }
  return odt::vtkadaptors::BuildBoundaryOutput(mesh, output->GetPoints(), result.boundary.triangles, triangleIds,
    inputPoints, input->GetPointData(), boundaryOutput);
}

} // namespace

void vtkODTMesher::SetCoreParameters(const odt::MesherParameters& p)
{
  odt::vtkadaptors::WriteStageProperties(this, p);
  this->SetNumberOfInteriorPoints(p.numberOfInteriorPoints);
  this->SetTargetEdgeLength(p.targetEdgeLength);
  this->SetMaximumEdgeLength(p.maximumEdgeLength);
  this->SetDensityGradation(p.densityGradation);
  this->SetBoundaryVertexSliding(p.boundaryVertexSliding);
  this->SetRemeshBoundary(p.remeshBoundary);
  this->SetNumberOfSurfacePoints(p.numberOfSurfacePoints);
  this->SetFeatureAngle(p.featureAngle);
  this->SetSurfaceRepair(static_cast<int>(p.surfaceRepair.mode));
  this->SetSurfaceTolerance(p.surfaceRepair.tolerance);
  this->SetShapeSizing(p.shapeSizing);
}

odt::MesherParameters vtkODTMesher::GetCoreParameters()
{
  return ToCoreParameters(this);
}

vtkODTMesher::vtkODTMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // Default density array: the active point scalars of port 1.
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetCoreParameters(odt::MesherParameters());
}

vtkODTMesher::~vtkODTMesher()
{
  this->SetBoundaryIdArray(nullptr);
}

int vtkODTMesher::FillInputPortInformation(int port, vtkInformation* info)
{
  return odt::vtkadaptors::FillInputAndGridPortInformation(port, info, "vtkPolyData");
}

int vtkODTMesher::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkODTMesher::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Superclass::RequestUpdateExtent(request, inputVector, outputVector);
  odt::vtkadaptors::RequestSurfaceAndGrid(inputVector);
  return 1;
}

int vtkODTMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* densityGrid = vtkImageData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* history = vtkTable::GetData(outputVector, 1);
  vtkPolyData* boundaryOutput = vtkPolyData::GetData(outputVector, 2);
  output->Initialize();
  history->Initialize();
  boundaryOutput->Initialize();
  // An abort of an earlier execution must not stop this one (VTK leaves the
  // flag set).
  this->SetAbortExecute(0);
  // Under MPI the whole surface goes to rank 0, which meshes; the other
  // ranks' outputs stay empty (odtParallel.h).
  const vtkSmartPointer<vtkPolyData> whole = odt::vtkadaptors::GatherPolyDataToRankZero(input);
  if (!whole)
  {
    return 1;
  }
  input = whole;

  // --- Read and convert ----------------------------------------------------
  odt::MesherParameters parameters = ToCoreParameters(this);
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
  odt::vtkadaptors::InputSurface surface;
  if (!odt::vtkadaptors::ReadSurface(input, surface, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  const odt::Normalisation& normalisation = surface.normalisation;
  // Lengths in the core's normalised coordinates.
  parameters.targetEdgeLength /= normalisation.scale;
  parameters.maximumEdgeLength /= normalisation.scale;
  // Boundary tags of the input triangles (output 2); checked now, not after
  // a long run.
  std::vector<int> inputBoundaryIds;
  if (!odt::vtkadaptors::ReadBoundaryIds(input, surface, this->BoundaryIdArray, inputBoundaryIds, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  std::unique_ptr<odt::vtkadaptors::ImageDensity> imageDensity, surfaceDensity;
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
      densityGrid, rho, surface.bounds, normalisation, parameters.densityFloor, problem, warning);
    if (!imageDensity)
    {
      vtkErrorMacro(<< problem);
      return 0;
    }
    if (!warning.empty())
    {
      vtkWarningMacro(<< warning);
    }
    if (parameters.remeshBoundary)
    {
      surfaceDensity = odt::vtkadaptors::MakeGivenSurfaceDensity(
        densityGrid, surface.bounds, normalisation, parameters.densityFloor, problem, warning);
      if (!problem.empty())
      {
        vtkErrorMacro(<< problem);
        return 0;
      }
    }
  }
  odt::UniformDensity uniform;
  const odt::DensityField& density = imageDensity ? static_cast<const odt::DensityField&>(*imageDensity) : uniform;

  // --- The core ------------------------------------------------------------
  odt::vtkadaptors::AlgorithmVisitor visitor(this);
  const odt::PipelineResult result =
    odt::MeshSurface(surface.unit, density, surfaceDensity.get(), parameters, &visitor);
  for (const std::string& w : result.warnings)
  {
    vtkWarningMacro("Boundary surface: " << w);
  }
  if (result.abortedWhileRemeshing)
  {
    vtkWarningMacro("Aborted while remeshing the boundary: no output.");
    return 1;
  }
  if (!result.error.empty())
  {
    vtkErrorMacro(<< result.error);
    return 0;
  }
  const odt::MesherResult& mesher = result.mesher;
  if (mesher.stopReason == odt::StopReason::Aborted && mesher.mesh.tets.empty())
  {
    vtkWarningMacro("Aborted while sampling the interior points: no output.");
    return 1;
  }
  if (mesher.improvement.reverted)
  {
    vtkWarningMacro("The mesh improvement lowered the mean radius ratio from "
      << mesher.improvement.meanRadiusRatioBefore << " to " << mesher.improvement.meanRadiusRatioAfter
      << (mesher.improvement.narrowed ? " even with its targets at the sliver bound" : "")
      << " (it raised the smallest dihedral angles with needle tetrahedra, typically next to thin boundary triangles): the mesh before it is "
         "returned. "
      << (result.boundaryRemeshed
             ? "The boundary is remeshed already: a smaller TargetEdgeLength or more NumberOfInteriorPoints "
               "resolve the thin parts and sharp rims that cause it."
             : parameters.remeshBoundary
             ? "The boundary remeshing failed and the input triangles were kept (see the warning above): "
               "their thin triangles are the usual cause."
             : "Remeshing the boundary (RemeshBoundary) usually fixes the cause."));
  }
  if (!mesher.improvement.error.empty())
  {
    vtkWarningMacro("The mesh improvement did not run: " << mesher.improvement.error);
  }
  if (mesher.stopReason == odt::StopReason::Aborted)
  {
    vtkWarningMacro("Aborted after " << mesher.iterations
                                     << " iterations: the output is a valid but not fully optimised mesh.");
  }
  // Steiner points are normal for non-convex domains (TetGen needs them to
  // recover the boundary without splitting it): no warning, the count is in
  // the field data.
  vtkDebugMacro("TetGen added " << mesher.steinerPoints << " Steiner point(s), kept as free vertices.");

  // --- Write ---------------------------------------------------------------
  // The mesh in the input's coordinates; the boundary points are the
  // input's exactly (corners of a remeshed boundary too), not a round trip
  // through the normalisation (the improvement never moves them: the kept
  // boundary does not slide, the remesher's corners are fixed).
  odt::TetMesh mesh = mesher.mesh;
  for (std::size_t i = 0; i < mesh.points.size(); ++i)
  {
    const int source = i < result.boundarySource.size() ? result.boundarySource[i] : -1;
    const bool unmoved = source >= 0 && mesh.points[i] == result.boundary.points[i];
    mesh.points[i] = unmoved ? surface.userPoints[source] : normalisation.FromUnit(mesh.points[i]);
  }
  // Never a mesh with inverted tets as a success: rounding the interior
  // points to the input's coordinates can flip a flat tet when those
  // coordinates are far from the origin for their size.
  if (const long long flipped = odt::CountNonPositiveTets(mesh.points, mesh.tets); flipped > 0)
  {
    vtkErrorMacro("Mesh generation failed: " << flipped << " of " << mesh.tets.size()
                                             << " tetrahedra are flat or inverted in the input's coordinates "
                                                "(rounding far from the origin); translate the surface closer to "
                                                "the origin.");
    return 0;
  }
  std::vector<vtkIdType> inputIds(mesh.numberOfBoundaryPoints, -1);
  for (int i = 0; i < mesh.numberOfBoundaryPoints; ++i)
  {
    const int source = static_cast<std::size_t>(i) < result.boundarySource.size() ? result.boundarySource[i] : -1;
    inputIds[i] = source >= 0 ? surface.sourcePoint[source] : -1;
  }
  const double densityUnit = imageDensity ? imageDensity->GetUnit() : 1.0;
  const odt::MeshQuality quality = odt::MeasureQuality(mesh, parameters.sliverAngleBound);
  WriteMeshArrays(mesh, quality, mesher.regions, mesher.density, densityUnit, inputIds, output);
  WriteFieldData(result, parameters, normalisation, densityUnit, output->GetFieldData());
  // The verdict (odtQualityFloor.h): the mesh is returned either way, so
  // that a ParaView user can see where it falls short. A miss is an error
  // when the mesher had the means to reach the floor: the stages that aim
  // at it as the defaults have them (sliver perturbation and improvement
  // on, the default optimizer and iteration budget), its own boundary
  // (remeshed) and interior points to place. Otherwise the user's choice
  // bounds the quality and the miss is a warning saying which: the input
  // triangles kept as the boundary (a UV sphere's pole fans can be met by
  // no interior point), no interior point (the boundary's CDT only), a size
  // too coarse for the part (already a warning of its own), or a stage
  // turned off or cut short (a quick run, as the tests make).
  const odt::QualityFloorReport floor = odt::CheckQualityFloor(mesh, quality);
  odt::vtkadaptors::AddFieldInteger(output->GetFieldData(), "QualityMet", floor.met ? 1 : 0);
  const odt::MesherParameters defaults;
  const bool stagesOn = parameters.sliverPerturbation && parameters.qualityImprovement &&
    parameters.optimizer == defaults.optimizer && parameters.maxIterations >= defaults.maxIterations;
  const bool interior = static_cast<int>(mesh.points.size()) > mesh.numberOfBoundaryPoints;
  if (!floor.met && stagesOn && result.boundaryRemeshed && interior && !result.sizeTooCoarse)
  {
    vtkErrorMacro(<< floor.reason << ". The mesh is returned for inspection (cell arrays MinDihedralAngle, "
                                     "RadiusRatio); it is not fit for a simulation.");
  }
  else if (!floor.met)
  {
    vtkWarningMacro(<< floor.reason << " ("
                    << (!stagesOn ? "sliver perturbation or quality improvement off, or a faster optimizer or fewer iterations than the defaults"
                           : !result.boundaryRemeshed ? "the input triangles are kept as the boundary and bound the quality"
                           : result.sizeTooCoarse     ? "the size asked for is too coarse for the part"
                                                      : "no interior point: the tetrahedra are the boundary's")
                    << ").");
  }
  odt::vtkadaptors::WriteHistory(mesher, normalisation, densityUnit, history);
  const vtkIdType unmatched = WriteBoundary(input, surface, inputBoundaryIds, result, mesh, output, boundaryOutput);
  if (unmatched > 0)
  {
    vtkWarningMacro(<< unmatched << " boundary faces of the mesh are not triangles of its boundary surface; they "
                                    "have BoundaryId 1.");
  }
  return 1;
}

vtkTypeBool vtkODTMesher::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  return odt::vtkadaptors::KeepRanksInStep(this->Superclass::ProcessRequest(request, inputVector, outputVector));
}

void vtkODTMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  std::ostringstream text;
  text << indent;
  odt::vtkadaptors::PrintStageProperties(this, os, text.str().c_str());
  os << indent << "NumberOfInteriorPoints: " << this->NumberOfInteriorPoints << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "DensityGradation: " << this->DensityGradation << "\n";
  os << indent << "BoundaryVertexSliding: " << (this->BoundaryVertexSliding ? "On" : "Off") << "\n";
  os << indent << "RemeshBoundary: " << (this->RemeshBoundary ? "On" : "Off") << "\n";
  os << indent << "NumberOfSurfacePoints: " << this->NumberOfSurfacePoints << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "SurfaceRepair: " << this->SurfaceRepair << " (0 Off, 1 Auto, 2 Wrap)\n";
  os << indent << "ShapeSizing: " << this->ShapeSizing << "\n";
  os << indent << "SurfaceTolerance: " << this->SurfaceTolerance << "\n";
  os << indent << "BoundaryIdArray: " << (this->BoundaryIdArray ? this->BoundaryIdArray : "(none)") << "\n";
}
