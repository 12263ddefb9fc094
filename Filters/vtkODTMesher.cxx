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

#include "odtMesher.h"
#include "odtQuality.h"
#include "odtSurfaceCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkODTMesher);

namespace
{

/// ρ read from a vtkImageData by cubic B-spline interpolation, seen by the
/// core in normalised coordinates.
class ImageDensity : public odt::DensityField
{
public:
  ImageDensity(vtkImageData* coefficients, const odt::Normalisation& normalisation, double floor, double maximum)
    : Normalisation(normalisation)
    , Floor(floor)
    , Maximum(maximum)
  {
    this->Interpolator->SetSplineDegree(3);
    this->Interpolator->SetBorderModeToClamp();
    this->Interpolator->Initialize(coefficients);
    this->Interpolator->Update();
    coefficients->GetBounds(this->Bounds);
  }

  double Evaluate(const odt::Vec3& unitPoint) const override
  {
    odt::Vec3 p = this->Normalisation.FromUnit(unitPoint);
    // Outside the grid the nearest grid value is used (clamped position).
    for (int k = 0; k < 3; ++k)
    {
      p[k] = std::clamp(p[k], this->Bounds[2 * k], this->Bounds[2 * k + 1]);
    }
    double value = 0.0;
    double point[3] = { p[0], p[1], p[2] };
    this->Interpolator->Interpolate(point, &value);
    return std::isfinite(value) ? std::max(value, this->Floor) : this->Floor;
  }

  // Interpolating cubic B-splines overshoot the samples a little.
  double UpperBound() const override { return 1.25 * this->Maximum; }

private:
  vtkNew<vtkImageBSplineInterpolator> Interpolator;
  odt::Normalisation Normalisation;
  double Floor;
  double Maximum;
  double Bounds[6];
};

/// Forwards the core's progress and abort polling to the algorithm.
class AlgorithmVisitor : public odt::MesherVisitor
{
public:
  explicit AlgorithmVisitor(vtkODTMesher* self)
    : Self(self)
  {
  }
  void OnProgress(double fraction, const char* stage) override
  {
    this->Self->SetProgressText(stage);
    this->Self->UpdateProgress(fraction);
  }
  bool ShouldAbort() override { return this->Self->GetAbortExecute() != 0; }

private:
  vtkODTMesher* Self;
};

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
  this->SetNumberOfOutputPorts(2);
  // Default density array: the active point scalars of port 1.
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkODTMesher::~vtkODTMesher() = default;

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
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

int vtkODTMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkImageData* densityGrid = vtkImageData::GetData(inputVector[1], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* history = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  history->Initialize();

  // --- The boundary surface ------------------------------------------------
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    vtkErrorMacro("Empty input: a closed triangle surface (polygons) is required.");
    return 0;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("The input surface has non-finite (NaN or infinite) coordinates at point " << i << ".");
      return 0;
    }
  }
  vtkNew<vtkPolyData> surfaceOnly;
  surfaceOnly->SetPoints(input->GetPoints());
  surfaceOnly->SetPolys(input->GetPolys());
  surfaceOnly->SetStrips(input->GetStrips());
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surfaceOnly);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  // Exactly coincident points are merged; nearly coincident ones are left to
  // the surface check, which reports what they cause.
  vtkNew<vtkStaticCleanPolyData> clean;
  clean->SetInputConnection(triangulate->GetOutputPort());
  clean->ToleranceIsAbsoluteOn();
  clean->SetAbsoluteTolerance(0.0);
  clean->ConvertLinesToPointsOff();
  clean->ConvertPolysToLinesOff();
  clean->ConvertStripsToPolysOff();
  clean->Update();
  vtkPolyData* surface = clean->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro("The input has no non-degenerate polygons.");
    return 0;
  }

  std::vector<odt::Vec3> userPoints(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3];
    surface->GetPoint(i, p);
    userPoints[i] = odt::Vec3(p[0], p[1], p[2]);
  }
  const odt::Normalisation normalisation = odt::Normalisation::FromPoints(userPoints);
  odt::SurfaceMesh boundary;
  boundary.points.reserve(userPoints.size());
  for (const odt::Vec3& p : userPoints)
  {
    boundary.points.push_back(normalisation.ToUnit(p));
  }
  {
    vtkCellArray* polys = surface->GetPolys();
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n == 3)
      {
        boundary.triangles.push_back(
          { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
      }
    }
  }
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

  // --- The density ---------------------------------------------------------
  odt::UniformDensity uniform;
  std::unique_ptr<ImageDensity> imageDensity;
  if (densityGrid)
  {
    vtkDataArray* rho = this->GetInputArrayToProcess(0, inputVector);
    if (!rho)
    {
      rho = densityGrid->GetPointData()->GetScalars();
    }
    if (!rho || densityGrid->GetNumberOfPoints() == 0)
    {
      vtkErrorMacro("The density grid (port 1) has no point scalar array to use as the density.");
      return 0;
    }
    if (rho->GetNumberOfComponents() != 1)
    {
      vtkErrorMacro("The density array '" << (rho->GetName() ? rho->GetName() : "") << "' has "
                                          << rho->GetNumberOfComponents()
                                          << " components; a scalar (1 component) is required.");
      return 0;
    }
    double maximum = 0.0;
    for (vtkIdType i = 0; i < rho->GetNumberOfTuples(); ++i)
    {
      const double v = rho->GetTuple1(i);
      if (!std::isfinite(v) || v < 0.0)
      {
        vtkErrorMacro("The density array has a " << (std::isfinite(v) ? "negative" : "non-finite") << " value ("
                                                 << v << ") at grid point " << i
                                                 << "; the density must be finite and non-negative.");
        return 0;
      }
      maximum = std::max(maximum, v);
    }
    if (!(maximum > 0.0))
    {
      vtkErrorMacro("The density array is zero everywhere; the density must be positive somewhere.");
      return 0;
    }
    double gridBounds[6], domainBounds[6];
    densityGrid->GetBounds(gridBounds);
    surface->GetBounds(domainBounds);
    double covered = 1.0;
    for (int k = 0; k < 3; ++k)
    {
      const double lo = std::max(gridBounds[2 * k], domainBounds[2 * k]);
      const double hi = std::min(gridBounds[2 * k + 1], domainBounds[2 * k + 1]);
      const double extent = domainBounds[2 * k + 1] - domainBounds[2 * k];
      if (hi < lo || (hi == lo && extent > 0.0))
      {
        vtkErrorMacro("The density grid (bounds " << gridBounds[0] << ".." << gridBounds[1] << ", " << gridBounds[2]
                                                  << ".." << gridBounds[3] << ", " << gridBounds[4] << ".."
                                                  << gridBounds[5] << ") does not overlap the domain.");
        return 0;
      }
      if (extent > 0.0)
      {
        covered *= (hi - lo) / extent;
      }
    }
    if (covered < 1.0 - 1e-9)
    {
      vtkWarningMacro("The density grid covers only " << 100.0 * covered
                                                      << "% of the domain's bounding box; outside the grid the "
                                                         "nearest grid value is used.");
    }
    vtkNew<vtkImageData> grid;
    grid->CopyStructure(densityGrid);
    grid->GetPointData()->SetScalars(rho);
    vtkNew<vtkImageBSplineCoefficients> coefficients;
    coefficients->SetInputData(grid);
    coefficients->SetSplineDegree(3);
    coefficients->SetBorderModeToClamp();
    coefficients->SetOutputScalarTypeToDouble();
    coefficients->Update();
    imageDensity = std::make_unique<ImageDensity>(
      coefficients->GetOutput(), normalisation, this->DensityFloor * maximum, maximum);
  }
  const odt::DensityField& density =
    imageDensity ? static_cast<const odt::DensityField&>(*imageDensity) : uniform;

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
  AlgorithmVisitor visitor(this);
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
    points->SetPoint(i, userPoints[i].data());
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
}
