// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTMesher.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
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
  p.numberOfInteriorPoints = self->GetNumberOfInteriorPoints();
  p.maxIterations = self->GetMaxIterations();
  p.gradientTolerance = self->GetGradientTolerance();
  // A negative seed is kept negative (and refused by check()), not wrapped.
  p.randomSeed = static_cast<std::uint64_t>(std::max(0, self->GetRandomSeed()));
  p.lbfgsMemory = self->GetLBFGSMemory();
  p.optimizer = static_cast<odt::Optimizer>(self->GetOptimizer());
  p.globalRounds = self->GetGlobalRounds();
  p.iterationsPerRound = self->GetIterationsPerRound();
  p.finalIterations = self->GetFinalIterations();
  p.perturbationScale = self->GetPerturbationScale();
  p.temperature = self->GetTemperature();
  p.coolingFactor = self->GetCoolingFactor();
  p.sliverPerturbation = self->GetSliverPerturbation();
  p.sliverAngleBound = self->GetSliverAngleBound();
  p.sliverRounds = self->GetSliverRounds();
  p.qualityImprovement = self->GetQualityImprovement();
  p.improvement.minimumDihedralTarget = self->GetMinimumDihedralTarget();
  p.improvement.maximumDihedralTarget = self->GetMaximumDihedralTarget();
  p.improvement.passes = self->GetImprovementPasses();
  p.boundaryVertexSliding = self->GetBoundaryVertexSliding();
  p.remeshBoundary = self->GetRemeshBoundary();
  p.numberOfSurfacePoints = self->GetNumberOfSurfacePoints();
  p.featureAngle = self->GetFeatureAngle();
  p.densityFloor = self->GetDensityFloor();
  p.maximumMemory = self->GetMaximumMemory();
  return p;
}

/// A property value outside the core's range, that ToCoreParameters cannot
/// carry over as it is (an enumeration out of its values, a negative seed).
std::string UnrepresentableValue(vtkODTMesher* self)
{
  if (self->GetOptimizer() < vtkODTMesher::AVV || self->GetOptimizer() > vtkODTMesher::GLOBAL_ODT)
  {
    return "Optimizer must be 0 (AVV), 1 (LBFGS) or 2 (GlobalODT), got " + std::to_string(self->GetOptimizer());
  }
  if (self->GetRandomSeed() < 0)
  {
    return "RandomSeed must be non-negative, got " + std::to_string(self->GetRandomSeed());
  }
  return {};
}

/// `mesh`, its quality, and the point arrays Density (× densityUnit),
/// BoundaryPoint and InputPointId (`inputIds` of the boundary points, -1
/// for the others).
void WriteMeshArrays(const odt::TetMesh& mesh, const odt::MeshQuality& quality,
  const std::vector<double>& density, double densityUnit, const std::vector<vtkIdType>& inputIds,
  vtkUnstructuredGrid* output)
{
  odt::vtkadaptors::WriteTetMesh(mesh, quality, output);
  const vtkIdType np = static_cast<vtkIdType>(mesh.points.size());
  vtkNew<vtkDoubleArray> densityArray;
  densityArray->SetName("Density");
  densityArray->SetNumberOfTuples(np);
  vtkNew<vtkUnsignedCharArray> boundaryFlag;
  boundaryFlag->SetName("BoundaryPoint");
  boundaryFlag->SetNumberOfTuples(np);
  // int, not vtkIdType: meshio cannot read vtkIdType arrays of legacy .vtk
  // files, and the input has fewer than VTK_INT_MAX points (ReadSurface).
  vtkNew<vtkIntArray> inputId;
  inputId->SetName("InputPointId");
  inputId->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    densityArray->SetValue(i, density[i] * densityUnit);
    boundaryFlag->SetValue(i, i < mesh.numberOfBoundaryPoints ? 1 : 0);
    inputId->SetValue(i, static_cast<std::size_t>(i) < inputIds.size() ? static_cast<int>(inputIds[i]) : -1);
  }
  output->GetPointData()->AddArray(densityArray);
  output->GetPointData()->AddArray(boundaryFlag);
  output->GetPointData()->AddArray(inputId);
}

/// `densityUnit`: the density grid's maximum (the core sees ρ / max, see
/// ImageDensity), by which the energies are multiplied back.
void WriteFieldData(const odt::PipelineResult& result, const odt::MesherParameters& parameters,
  const odt::Normalisation& normalisation, double densityUnit, vtkFieldData* fd)
{
  using namespace odt::vtkadaptors;
  const odt::MesherResult& mesher = result.mesher;
  const double energyUnit = std::pow(normalisation.scale, odt::EnergyLengthPower) * densityUnit;
  AddFieldValue(fd, "ODTEnergy", mesher.energy * energyUnit);
  AddFieldInteger(fd, "Iterations", mesher.iterations);
  AddFieldString(fd, "StopReason", odt::ToString(mesher.stopReason));
  AddFieldInteger(fd, "SteinerPoints", mesher.steinerPoints);
  AddFieldInteger(fd, "Resamplings", mesher.resamplings);
  AddFieldString(fd, "Optimizer", odt::ToString(parameters.optimizer));
  AddFieldInteger(fd, "AcceptedRounds", mesher.acceptedRounds);
  AddFieldValue(fd, "OptimizerEnergy", mesher.optimizerEnergy * energyUnit);
  AddFieldValue(fd, "Delaunay", mesher.delaunay ? 1.0 : 0.0);
  AddFieldInteger(fd, "ImprovementOperations", mesher.improvement.Operations());
  AddFieldInteger(fd, "InsertedPoints", mesher.improvement.insertions);
  AddFieldInteger(fd, "RemovedPoints", mesher.improvement.contractions);
  AddFieldInteger(fd, "TetsOutsideDihedralTargets",
    odt::CountOutsideDihedralRange(mesher.mesh, parameters.improvement.minimumDihedralTarget,
      parameters.improvement.maximumDihedralTarget));
  // The boundary the mesh has (remeshed or as given): what limits the tets
  // next to it.
  AddFieldValue(fd, "BoundaryRemeshed", result.boundaryRemeshed ? 1.0 : 0.0);
  AddFieldValue(fd, "BoundaryMinTriangleAngle", result.boundaryAngles.minAngle);
  AddFieldValue(fd, "BoundaryMeanMinTriangleAngle", result.boundaryAngles.meanMinAngle);
}

void WriteHistory(const odt::MesherResult& mesher, const odt::Normalisation& normalisation, double densityUnit,
  vtkTable* history)
{
  // The energy scales as length^5 and its gradient as length^4 for a fixed
  // density, both linearly with the density: in the input's units.
  const double energyUnit = std::pow(normalisation.scale, odt::EnergyLengthPower) * densityUnit;
  const double gradientUnit = std::pow(normalisation.scale, odt::GradientLengthPower) * densityUnit;
  std::vector<odt::vtkadaptors::HistoryColumn> columns = { { "Iteration", true, {} }, { "Round", true, {} },
    { "Energy", false, {} }, { "GradientNorm", false, {} }, { "ConnectivityChanges", true, {} },
    { "Accepted", true, {} }, { "Seconds", false, {} }, { "RelativeEnergy", false, {} },
    { "RelativeGradientNorm", false, {} } };
  // E/E0 and |grad E|/|grad E0| against the first row: unit-free, on one
  // chart axis (a log axis shows the gradient's decades).
  const double e0 = mesher.history.empty() ? 0.0 : mesher.history.front().energy;
  const double g0 = mesher.history.empty() ? 0.0 : mesher.history.front().gradientNorm;
  for (const odt::IterationRecord& record : mesher.history)
  {
    const double row[] = { static_cast<double>(record.iteration), static_cast<double>(record.round),
      record.energy * energyUnit, record.gradientNorm * gradientUnit,
      static_cast<double>(record.connectivityChanges), record.accepted ? 1.0 : 0.0, record.seconds,
      e0 > 0.0 ? record.energy / e0 : 1.0, g0 > 0.0 ? record.gradientNorm / g0 : 1.0 };
    for (std::size_t c = 0; c < columns.size(); ++c)
    {
      columns[c].values.push_back(row[c]);
    }
  }
  odt::vtkadaptors::WriteTable(columns, history);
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
    triangleIds = result.boundaryRemeshed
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
  this->SetNumberOfInteriorPoints(p.numberOfInteriorPoints);
  this->SetMaxIterations(p.maxIterations);
  this->SetGradientTolerance(p.gradientTolerance);
  this->SetRandomSeed(static_cast<int>(p.randomSeed));
  this->SetLBFGSMemory(p.lbfgsMemory);
  this->SetOptimizer(static_cast<int>(p.optimizer));
  this->SetGlobalRounds(p.globalRounds);
  this->SetIterationsPerRound(p.iterationsPerRound);
  this->SetFinalIterations(p.finalIterations);
  this->SetPerturbationScale(p.perturbationScale);
  this->SetTemperature(p.temperature);
  this->SetCoolingFactor(p.coolingFactor);
  this->SetSliverPerturbation(p.sliverPerturbation);
  this->SetSliverAngleBound(p.sliverAngleBound);
  this->SetSliverRounds(p.sliverRounds);
  this->SetQualityImprovement(p.qualityImprovement);
  this->SetMinimumDihedralTarget(p.improvement.minimumDihedralTarget);
  this->SetMaximumDihedralTarget(p.improvement.maximumDihedralTarget);
  this->SetImprovementPasses(p.improvement.passes);
  this->SetBoundaryVertexSliding(p.boundaryVertexSliding);
  this->SetRemeshBoundary(p.remeshBoundary);
  this->SetNumberOfSurfacePoints(p.numberOfSurfacePoints);
  this->SetFeatureAngle(p.featureAngle);
  this->SetDensityFloor(p.densityFloor);
  this->SetMaximumMemory(p.maximumMemory);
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
  const odt::MesherParameters parameters = ToCoreParameters(this);
  std::string problem = UnrepresentableValue(this);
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
    vtkDataArray* rho = this->GetInputArrayToProcess(0, inputVector);
    if (!rho)
    {
      rho = densityGrid->GetPointData()->GetScalars();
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
  WriteMeshArrays(mesh, quality, mesher.density, densityUnit, inputIds, output);
  WriteFieldData(result, parameters, normalisation, densityUnit, output->GetFieldData());
  WriteHistory(mesher, normalisation, densityUnit, history);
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
  os << indent << "NumberOfInteriorPoints: " << this->NumberOfInteriorPoints << "\n";
  os << indent << "MaxIterations: " << this->MaxIterations << "\n";
  os << indent << "GradientTolerance: " << this->GradientTolerance << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "DensityFloor: " << this->DensityFloor << "\n";
  os << indent << "LBFGSMemory: " << this->LBFGSMemory << "\n";
  os << indent << "Optimizer: "
     << (this->Optimizer == AVV ? "AVV" : this->Optimizer == LBFGS ? "LBFGS" : "GlobalODT") << "\n";
  os << indent << "GlobalRounds: " << this->GlobalRounds << "\n";
  os << indent << "IterationsPerRound: " << this->IterationsPerRound << "\n";
  os << indent << "FinalIterations: " << this->FinalIterations << "\n";
  os << indent << "PerturbationScale: " << this->PerturbationScale << "\n";
  os << indent << "Temperature: " << this->Temperature << "\n";
  os << indent << "CoolingFactor: " << this->CoolingFactor << "\n";
  os << indent << "SliverPerturbation: " << (this->SliverPerturbation ? "on" : "off") << "\n";
  os << indent << "SliverAngleBound: " << this->SliverAngleBound << "\n";
  os << indent << "SliverRounds: " << this->SliverRounds << "\n";
  os << indent << "QualityImprovement: " << (this->QualityImprovement ? "On" : "Off") << "\n";
  os << indent << "MinimumDihedralTarget: " << this->MinimumDihedralTarget << "\n";
  os << indent << "MaximumDihedralTarget: " << this->MaximumDihedralTarget << "\n";
  os << indent << "ImprovementPasses: " << this->ImprovementPasses << "\n";
  os << indent << "BoundaryVertexSliding: " << (this->BoundaryVertexSliding ? "On" : "Off") << "\n";
  os << indent << "RemeshBoundary: " << (this->RemeshBoundary ? "On" : "Off") << "\n";
  os << indent << "NumberOfSurfacePoints: " << this->NumberOfSurfacePoints << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "BoundaryIdArray: " << (this->BoundaryIdArray ? this->BoundaryIdArray : "(none)") << "\n";
  os << indent << "MaximumMemory: " << this->MaximumMemory << (this->MaximumMemory > 0 ? " MB" : " (the memory available)")
     << "\n";
}
