// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTMesher.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageBSplineCoefficients.h"
#include "vtkImageBSplineInterpolator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMeshQuality.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include "odtBoundaryOutput.h"
#include "odtMesher.h"
#include "odtVTKAdaptors.h"
#include "odtQuality.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRemesher.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkODTMesher);

namespace
{

/// The boundary remeshing's share of the progress bar.
constexpr double RemeshShare = 0.1;

vtkSmartPointer<vtkDoubleArray> NewDoubleArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

/// Runs one Verdict tet measure on `mesh` and returns its cell array.
vtkSmartPointer<vtkDataArray> VerdictTetMeasure(vtkUnstructuredGrid* mesh, vtkMeshQuality::QualityMeasureTypes measure)
{
  vtkNew<vtkMeshQuality> quality;
  quality->SetInputData(mesh);
  quality->SetTetQualityMeasure(measure);
  quality->SaveCellQualityOn();
  quality->Update();
  return quality->GetOutput()->GetCellData()->GetArray("Quality");
}

} // namespace

vtkODTMesher::vtkODTMesher()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  // Default density array: the active point scalars of port 1.
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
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

  // --- The boundary surface ------------------------------------------------
  odt::vtkadaptors::InputSurface surface;
  std::string problem;
  if (!odt::vtkadaptors::ReadSurface(input, surface, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  const odt::Normalisation& normalisation = surface.normalisation;
  odt::SurfaceMesh& boundary = surface.unit;
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(boundary);
  if (!report.ok)
  {
    vtkErrorMacro("Invalid boundary surface: " << report.message);
    return 0;
  }
  for (const std::string& w : report.warnings)
  {
    vtkWarningMacro("Boundary surface: " << w);
  }
  // Boundary tags and input points of the meshed boundary's triangles and
  // vertices (output 2); checked now, not after a long run.
  std::vector<int> boundaryIds;
  if (!odt::vtkadaptors::ReadBoundaryIds(input, surface, this->BoundaryIdArray, boundaryIds, problem))
  {
    vtkErrorMacro(<< problem);
    return 0;
  }
  std::vector<vtkIdType> boundaryInputPoints = surface.sourcePoint;

  // --- The density ---------------------------------------------------------
  odt::UniformDensity uniform;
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
      densityGrid, rho, surface.bounds, normalisation, this->DensityFloor, problem, warning);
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
  const odt::DensityField& density =
    imageDensity ? static_cast<const odt::DensityField&>(*imageDensity) : uniform;

  // --- Boundary remeshing (optional) ---------------------------------------
  std::vector<odt::Vec3> boundaryUserPoints = surface.userPoints;
  if (this->RemeshBoundary)
  {
    std::string warning;
    surfaceDensity = odt::vtkadaptors::MakeGivenSurfaceDensity(
      densityGrid, surface.bounds, normalisation, this->DensityFloor, problem, warning);
    if (!problem.empty())
    {
      vtkErrorMacro(<< problem);
      return 0;
    }
    const odt::PowerDensity fromVolume(density, 0.8);
    const odt::DensityField& rhoS =
      surfaceDensity ? static_cast<const odt::DensityField&>(*surfaceDensity) : fromVolume;
    odt::SurfaceRemeshParameters remesh;
    remesh.featureAngle = this->FeatureAngle;
    remesh.numberOfPoints = this->NumberOfSurfacePoints > 0
      ? std::max(4, this->NumberOfSurfacePoints)
      : odt::MatchingSurfacePoints(boundary, density, std::max(1, this->NumberOfInteriorPoints));
    if (remesh.numberOfPoints <= 0)
    {
      vtkErrorMacro("Boundary remeshing failed: the input surface could not be tetrahedralised to measure its "
                    "volume; set NumberOfSurfacePoints explicitly.");
      return 0;
    }
    odt::vtkadaptors::AlgorithmVisitor progress(this, 0.0, RemeshShare);
    odt::SurfaceRemeshResult remeshed = odt::RemeshSurface(boundary, rhoS, remesh, &progress);
    if (remeshed.aborted)
    {
      vtkWarningMacro("Aborted while remeshing the boundary: no output.");
      return 1;
    }
    if (!remeshed.error.empty())
    {
      vtkErrorMacro("Boundary remeshing failed: " << remeshed.error);
      return 0;
    }
    vtkDebugMacro("Boundary remeshed: " << remeshed.surface.points.size() << " vertices, minimum angle "
                                        << remeshed.before.minAngle << " -> " << remeshed.after.minAngle);
    if (!boundaryIds.empty())
    {
      boundaryIds = odt::vtkadaptors::TransferBoundaryIds(boundary, boundaryIds, remeshed.surface);
    }
    else
    {
      for (int patch : remeshed.trianglePatch)
      {
        boundaryIds.push_back(patch + 1);
      }
    }
    boundary = std::move(remeshed.surface);
    boundaryUserPoints.resize(boundary.points.size());
    boundaryInputPoints.assign(boundary.points.size(), -1);
    for (std::size_t i = 0; i < boundary.points.size(); ++i)
    {
      // Corners are input vertices: keep their coordinates bit for bit.
      const int source = remeshed.sourceVertex[i];
      boundaryUserPoints[i] = source >= 0 ? surface.userPoints[source] : normalisation.FromUnit(boundary.points[i]);
      boundaryInputPoints[i] = source >= 0 ? surface.sourcePoint[source] : -1;
    }
  }

  // --- Mesh generation -----------------------------------------------------
  odt::MesherParameters parameters;
  parameters.numberOfInteriorPoints = this->NumberOfInteriorPoints;
  parameters.maxIterations = this->MaxIterations;
  parameters.gradientTolerance = this->GradientTolerance;
  parameters.randomSeed = static_cast<std::uint64_t>(this->RandomSeed);
  parameters.lbfgsMemory = this->LBFGSMemory;
  parameters.optimizer = this->Optimizer == AVV ? odt::Optimizer::AVV
    : this->Optimizer == LBFGS                  ? odt::Optimizer::LBFGS
                                                : odt::Optimizer::GlobalODT;
  parameters.globalRounds = this->GlobalRounds;
  parameters.iterationsPerRound = this->IterationsPerRound;
  parameters.finalIterations = this->FinalIterations;
  parameters.perturbationScale = this->PerturbationScale;
  parameters.temperature = this->Temperature;
  parameters.coolingFactor = this->CoolingFactor;
  parameters.sliverPerturbation = this->SliverPerturbation;
  parameters.sliverAngleBound = this->SliverAngleBound;
  parameters.sliverRounds = this->SliverRounds;
  const std::string why = parameters.check();
  if (!why.empty())
  {
    vtkErrorMacro("Invalid parameters: " << why);
    return 0;
  }
  const double remeshed = this->RemeshBoundary ? RemeshShare : 0.0;
  odt::vtkadaptors::AlgorithmVisitor visitor(this, remeshed, 1.0 - remeshed);
  odt::MesherResult result;
  odt::GenerateMesh(boundary, density, parameters, result, &visitor);
  if (!result.error.empty())
  {
    vtkErrorMacro("Mesh generation failed: " << result.error);
    return 0;
  }
  if (result.stopReason == odt::StopReason::Aborted)
  {
    vtkWarningMacro("Aborted after " << result.iterations
                                     << " iterations: the output is a valid but not fully optimised mesh.");
  }
  // Steiner points are normal for non-convex domains (TetGen needs them to
  // recover the boundary without splitting it): no warning, the count is in
  // the field data.
  vtkDebugMacro("TetGen added " << result.steinerPoints << " Steiner point(s), kept as free vertices.");

  // --- Output --------------------------------------------------------------
  const odt::TetMesh& mesh = result.mesh;
  const vtkIdType np = static_cast<vtkIdType>(mesh.points.size());
  const vtkIdType nt = static_cast<vtkIdType>(mesh.tets.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    const odt::Vec3 p = normalisation.FromUnit(mesh.points[i]);
    points->SetPoint(i, p.data());
  }
  // The boundary points are the surface's exactly, not a round trip through
  // the normalisation.
  for (vtkIdType i = 0; i < mesh.numberOfBoundaryPoints; ++i)
  {
    points->SetPoint(i, boundaryUserPoints[i].data());
  }
  output->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(nt, 4 * nt);
  for (const odt::Tetrahedron& t : mesh.tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    cells->InsertNextCell(4, ids);
  }
  output->SetCells(VTK_TETRA, cells);
  const vtkIdType unmatched = odt::vtkadaptors::BuildBoundaryOutput(
    mesh, points, boundary.triangles, boundaryIds, boundaryInputPoints, input->GetPointData(), boundaryOutput);
  if (unmatched > 0)
  {
    vtkWarningMacro(<< unmatched << " boundary faces of the mesh are not triangles of its boundary surface; they "
                                    "have BoundaryId 1.");
  }

  auto densityArray = NewDoubleArray("Density", np);
  vtkNew<vtkUnsignedCharArray> boundaryFlag;
  boundaryFlag->SetName("BoundaryPoint");
  boundaryFlag->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    densityArray->SetValue(i, result.density[i]);
    boundaryFlag->SetValue(i, i < mesh.numberOfBoundaryPoints ? 1 : 0);
  }
  output->GetPointData()->AddArray(densityArray);
  output->GetPointData()->AddArray(boundaryFlag);

  // Verdict where it computes the same quantity: its RadiusRatio is R/(3r),
  // inverted to the paper's 3r/R, and Volume. Verdict's tet MinAngle is not
  // the smallest of the six dihedral angles (on our cube it reads up to 44°
  // too high on a third of the tets), and it has no maximum: both dihedral
  // arrays come from the core's computation over all six edges.
  vtkSmartPointer<vtkDataArray> verdictRadius =
    VerdictTetMeasure(output, vtkMeshQuality::QualityMeasureTypes::RADIUS_RATIO);
  vtkSmartPointer<vtkDataArray> verdictVolume = VerdictTetMeasure(output, vtkMeshQuality::QualityMeasureTypes::VOLUME);
  auto radiusRatio = NewDoubleArray("RadiusRatio", nt);
  auto minDihedral = NewDoubleArray("MinDihedralAngle", nt);
  auto maxDihedral = NewDoubleArray("MaxDihedralAngle", nt);
  auto volume = NewDoubleArray("Volume", nt);
  vtkNew<vtkUnsignedCharArray> sliver;
  sliver->SetName("Sliver");
  sliver->SetNumberOfTuples(nt);
  double minAngle = 180.0, maxAngle = 0.0, sumRatio = 0.0, minRatio = 1.0;
  int below10 = 0, below20 = 0, belowBound = 0, locked = 0;
  for (vtkIdType c = 0; c < nt; ++c)
  {
    const double inverse = verdictRadius->GetTuple1(c);
    radiusRatio->SetValue(c, inverse > 0.0 && std::isfinite(inverse) ? std::min(1.0, 1.0 / inverse) : 0.0);
    volume->SetValue(c, verdictVolume->GetTuple1(c));
    const odt::Tetrahedron& t = mesh.tets[c];
    const odt::TetQuality q =
      odt::ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    minDihedral->SetValue(c, q.minDihedral);
    maxDihedral->SetValue(c, q.maxDihedral);
    const double angle = minDihedral->GetValue(c);
    minAngle = std::min(minAngle, angle);
    maxAngle = std::max(maxAngle, maxDihedral->GetValue(c));
    sumRatio += radiusRatio->GetValue(c);
    minRatio = std::min(minRatio, radiusRatio->GetValue(c));
    below10 += angle < 10.0;
    below20 += angle < 20.0;
    const bool isSliver = angle < this->SliverAngleBound;
    sliver->SetValue(c, isSliver ? 1 : 0);
    belowBound += isSliver;
    locked += isSliver && std::all_of(t.begin(), t.end(), [&](int v) { return v < mesh.numberOfBoundaryPoints; });
  }
  output->GetCellData()->AddArray(radiusRatio);
  output->GetCellData()->AddArray(minDihedral);
  output->GetCellData()->AddArray(maxDihedral);
  output->GetCellData()->AddArray(volume);
  output->GetCellData()->AddArray(sliver);
  output->GetCellData()->SetActiveScalars("RadiusRatio");

  // The energy scales as length^5 and its gradient as length^4 for a fixed
  // density: report both in the input's units.
  const double energyUnit = std::pow(normalisation.scale, 5), gradientUnit = std::pow(normalisation.scale, 4);
  vtkNew<vtkDoubleArray> energy;
  energy->SetName("ODTEnergy");
  energy->InsertNextValue(result.energy * energyUnit);
  vtkNew<vtkIntArray> iterations;
  iterations->SetName("Iterations");
  iterations->InsertNextValue(result.iterations);
  vtkNew<vtkStringArray> stopReason;
  stopReason->SetName("StopReason");
  stopReason->InsertNextValue(odt::ToString(result.stopReason));
  vtkNew<vtkIntArray> steiner;
  steiner->SetName("SteinerPoints");
  steiner->InsertNextValue(result.steinerPoints);
  output->GetFieldData()->AddArray(energy);
  output->GetFieldData()->AddArray(iterations);
  output->GetFieldData()->AddArray(stopReason);
  output->GetFieldData()->AddArray(steiner);
  vtkNew<vtkStringArray> optimizer;
  optimizer->SetName("Optimizer");
  optimizer->InsertNextValue(odt::ToString(parameters.optimizer));
  output->GetFieldData()->AddArray(optimizer);
  vtkNew<vtkIntArray> accepted;
  accepted->SetName("AcceptedRounds");
  accepted->InsertNextValue(result.acceptedRounds);
  output->GetFieldData()->AddArray(accepted);
  const auto addField = [&](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    output->GetFieldData()->AddArray(a);
  };
  addField("OptimizerEnergy", result.optimizerEnergy * energyUnit);
  addField("MinDihedralAngle", nt ? minAngle : 0.0);
  addField("MaxDihedralAngle", maxAngle);
  addField("MeanRadiusRatio", nt ? sumRatio / nt : 0.0);
  addField("MinRadiusRatio", nt ? minRatio : 0.0);
  addField("SliversBelow10", below10);
  addField("SliversBelow20", below20);
  addField("SliversBelowBound", belowBound);
  addField("LockedSlivers", locked);
  addField("SliverAngleBound", this->SliverAngleBound);
  // The boundary the mesh has (remeshed or as given): what limits the tets
  // next to it.
  const odt::TriangleAngleSummary boundaryAngles = odt::SummarizeTriangleAngles(boundary);
  addField("BoundaryRemeshed", this->RemeshBoundary ? 1.0 : 0.0);
  addField("BoundaryMinTriangleAngle", boundaryAngles.minAngle);
  addField("BoundaryMeanMinTriangleAngle", boundaryAngles.meanMinAngle);

  // --- Convergence history -------------------------------------------------
  const vtkIdType rows = static_cast<vtkIdType>(result.history.size());
  vtkNew<vtkIntArray> iterationColumn, roundColumn, changesColumn, acceptedColumn;
  vtkNew<vtkDoubleArray> energyColumn, gradientColumn, secondsColumn;
  const std::pair<vtkDataArray*, const char*> columns[] = { { iterationColumn, "Iteration" },
    { roundColumn, "Round" }, { energyColumn, "Energy" }, { gradientColumn, "GradientNorm" },
    { changesColumn, "ConnectivityChanges" }, { acceptedColumn, "Accepted" }, { secondsColumn, "Seconds" } };
  for (const auto& [column, name] : columns)
  {
    column->SetName(name);
    column->SetNumberOfTuples(rows);
    history->AddColumn(column);
  }
  for (vtkIdType r = 0; r < rows; ++r)
  {
    const odt::IterationRecord& record = result.history[r];
    iterationColumn->SetValue(r, record.iteration);
    roundColumn->SetValue(r, record.round);
    energyColumn->SetValue(r, record.energy * energyUnit);
    gradientColumn->SetValue(r, record.gradientNorm * gradientUnit);
    changesColumn->SetValue(r, record.connectivityChanges);
    acceptedColumn->SetValue(r, record.accepted ? 1 : 0);
    secondsColumn->SetValue(r, record.seconds);
  }
  return 1;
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
  os << indent << "RemeshBoundary: " << (this->RemeshBoundary ? "On" : "Off") << "\n";
  os << indent << "NumberOfSurfacePoints: " << this->NumberOfSurfacePoints << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "BoundaryIdArray: " << (this->BoundaryIdArray ? this->BoundaryIdArray : "(none)") << "\n";
}
