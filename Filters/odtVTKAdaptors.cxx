// SPDX-License-Identifier: BSD-3-Clause
#include "odtVTKAdaptors.h"

#include "odtConstants.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkDataArray.h"
#include "vtkImageBSplineCoefficients.h"
#include "vtkCellData.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <map>
#include <cmath>
#include <sstream>

namespace odt
{
namespace vtkadaptors
{
namespace
{
// Internal array of ReadSurface's pipeline; never in an output.
const char* const InputCellIdArray = "odtInputCellId";
}

ImageDensity::ImageDensity(vtkImageData* coefficients, const Normalisation& normalisation, double floor,
  double maximum)
  : Coefficients(coefficients)
  , Frame(normalisation)
  , Floor(floor)
  , Maximum(maximum)
{
  this->Interpolator->SetSplineDegree(3);
  this->Interpolator->SetBorderModeToClamp();
  this->Interpolator->Initialize(coefficients);
  this->Interpolator->Update();
  coefficients->GetBounds(this->Bounds);
}

double ImageDensity::Evaluate(const Vec3& unitPoint) const
{
  Vec3 p = this->Frame.FromUnit(unitPoint);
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

double ImageDensity::UpperBound() const
{
  return 1.25 * this->Maximum;
}

AlgorithmVisitor::AlgorithmVisitor(vtkAlgorithm* algorithm, double start, double share)
  : Algorithm(algorithm)
  , Start(start)
  , Share(share)
{
}

void AlgorithmVisitor::OnProgress(double fraction, const char* stage)
{
  this->Algorithm->SetProgressText(stage);
  this->Algorithm->UpdateProgress(this->Start + this->Share * fraction);
}

bool AlgorithmVisitor::ShouldAbort()
{
  return this->Algorithm->GetAbortExecute() != 0;
}

int FillInputAndGridPortInformation(int port, vtkInformation* info, const char* inputType)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), inputType);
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

bool ReadSurface(vtkPolyData* input, InputSurface& surface, std::string& error)
{
  if (!input || input->GetNumberOfPoints() == 0 || input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    error = "Empty input: a closed triangle surface (polygons) is required.";
    return false;
  }
  for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream m;
      m << "The input surface has non-finite (NaN or infinite) coordinates at point " << i << ".";
      error = m.str();
      return false;
    }
  }
  vtkNew<vtkPolyData> surfaceOnly;
  surfaceOnly->SetPoints(input->GetPoints());
  surfaceOnly->SetPolys(input->GetPolys());
  surfaceOnly->SetStrips(input->GetStrips());
  // Cell ids through the triangulation and the merge: the boundary output
  // maps its triangles back to the input's cells. Polygons and strips keep
  // their relative order, after the input's vertices and lines.
  const vtkIdType firstSurfaceCell = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName(InputCellIdArray);
  cellIds->SetNumberOfTuples(surfaceOnly->GetNumberOfCells());
  for (vtkIdType i = 0; i < surfaceOnly->GetNumberOfCells(); ++i)
  {
    cellIds->SetValue(i, firstSurfaceCell + i);
  }
  surfaceOnly->GetCellData()->AddArray(cellIds);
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
  vtkPolyData* cleaned = clean->GetOutput();
  if (cleaned->GetNumberOfPolys() == 0)
  {
    error = "The input has no non-degenerate polygons.";
    return false;
  }
  cleaned->GetBounds(surface.bounds);
  surface.userPoints.resize(cleaned->GetNumberOfPoints());
  surface.sourcePoint.resize(cleaned->GetNumberOfPoints());
  // Input point of each cleaned point, from its coordinates: the merge is
  // exact (tolerance 0) and keeps them bit for bit, while point data through
  // vtkStaticCleanPolyData becomes float (ids above 2^24 would be rounded).
  // Coincident input points map to the first of them.
  std::map<std::array<double, 3>, vtkIdType> firstAt;
  for (vtkIdType i = input->GetNumberOfPoints() - 1; i >= 0; --i)
  {
    std::array<double, 3> p;
    input->GetPoint(i, p.data());
    firstAt[p] = i;
  }
  for (vtkIdType i = 0; i < cleaned->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cleaned->GetPoint(i, p);
    surface.userPoints[i] = Vec3(p[0], p[1], p[2]);
    const auto found = firstAt.find({ p[0], p[1], p[2] });
    surface.sourcePoint[i] = found == firstAt.end() ? -1 : found->second;
  }
  surface.normalisation = Normalisation::FromPoints(surface.userPoints);
  surface.unit.points.clear();
  surface.unit.triangles.clear();
  surface.sourceCell.clear();
  vtkIdTypeArray* keptCells = vtkIdTypeArray::SafeDownCast(cleaned->GetCellData()->GetArray(InputCellIdArray));
  surface.unit.points.reserve(surface.userPoints.size());
  for (const Vec3& p : surface.userPoints)
  {
    surface.unit.points.push_back(surface.normalisation.ToUnit(p));
  }
  // The cleaned output has polygons only: its cell ids are the polygons'.
  auto it = vtk::TakeSmartPointer(cleaned->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      surface.unit.triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
      surface.sourceCell.push_back(keptCells ? keptCells->GetValue(it->GetCurrentCellId()) : -1);
    }
  }
  return true;
}

namespace
{
/// The array name ParaView's array properties hold when nothing was chosen.
constexpr const char* ParaViewUnsetArrayName = "0";
}

vtkDataArray* SelectedDensityArray(vtkAlgorithm* algorithm, vtkImageData* grid, std::string& error)
{
  vtkPointData* pd = grid->GetPointData();
  std::ostringstream arrays;
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    arrays << (a ? ", " : "") << (pd->GetArrayName(a) ? pd->GetArrayName(a) : "(unnamed)");
  }
  const std::string available = pd->GetNumberOfArrays() ? "its point arrays: " + arrays.str() : "it has no point arrays";
  vtkInformation* selection = algorithm->GetInputArrayInformation(0);
  const char* name = selection && selection->Has(vtkDataObject::FIELD_NAME())
    ? selection->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  // ParaView leaves the name at "0" when the density input had not run yet
  // when the filter was created (its array domain knew no arrays then): no
  // choice was made, so the default applies, unless the grid really has an
  // array called "0".
  const bool unchosen = !name || !*name || (std::string(name) == ParaViewUnsetArrayName && !pd->GetArray(name));
  if (!unchosen)
  {
    if (selection->Has(vtkDataObject::FIELD_ASSOCIATION()) &&
      selection->Get(vtkDataObject::FIELD_ASSOCIATION()) != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      error = std::string("The density array '") + name + "' must be a point array of the density grid (port 1).";
      return nullptr;
    }
    vtkDataArray* named = pd->GetArray(name);
    if (!named)
    {
      error = std::string("The density grid (port 1) has no point array '") + name + "' (" + available +
        "): select one of those (Density Array; SetInputArrayToProcess(0, 1, 0, "
        "vtkDataObject::FIELD_ASSOCIATION_POINTS, name)).";
    }
    return named;
  }
  if (!pd->GetScalars())
  {
    error = "The density grid (port 1) has no point scalar array to use as the density: none is selected and it "
            "has no active scalars (" +
      available + ").";
  }
  return pd->GetScalars();
}

std::unique_ptr<ImageDensity> MakeImageDensity(vtkImageData* grid, vtkDataArray* rho, const double domainBounds[6],
  const Normalisation& normalisation, double floorFraction, std::string& error, std::string& warning)
{
  std::ostringstream m;
  if (!rho || grid->GetNumberOfPoints() == 0)
  {
    if (error.empty())
    {
      error = "The density grid (port 1) has no point scalar array to use as the density.";
    }
    return nullptr;
  }
  if (rho->GetNumberOfTuples() != grid->GetNumberOfPoints())
  {
    m << "The density array '" << (rho->GetName() ? rho->GetName() : "") << "' has " << rho->GetNumberOfTuples()
      << " values for the grid's " << grid->GetNumberOfPoints() << " points; it must be a point array of the grid.";
    error = m.str();
    return nullptr;
  }
  if (rho->GetNumberOfComponents() != 1)
  {
    m << "The density array '" << (rho->GetName() ? rho->GetName() : "") << "' has " << rho->GetNumberOfComponents()
      << " components; a scalar (1 component) is required.";
    error = m.str();
    return nullptr;
  }
  double maximum = 0.0;
  for (vtkIdType i = 0; i < rho->GetNumberOfTuples(); ++i)
  {
    const double v = rho->GetTuple1(i);
    if (!std::isfinite(v) || v < 0.0)
    {
      m << "The density array has a " << (std::isfinite(v) ? "negative" : "non-finite") << " value (" << v
        << ") at grid point " << i << "; the density must be finite and non-negative.";
      error = m.str();
      return nullptr;
    }
    maximum = std::max(maximum, v);
  }
  if (!(maximum > 0.0))
  {
    error = "The density array is zero everywhere; the density must be positive somewhere.";
    return nullptr;
  }
  double gridBounds[6];
  grid->GetBounds(gridBounds);
  double covered = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    const double lo = std::max(gridBounds[2 * k], domainBounds[2 * k]);
    const double hi = std::min(gridBounds[2 * k + 1], domainBounds[2 * k + 1]);
    const double extent = domainBounds[2 * k + 1] - domainBounds[2 * k];
    if (hi < lo || (hi == lo && extent > 0.0))
    {
      m << "The density grid (bounds " << gridBounds[0] << ".." << gridBounds[1] << ", " << gridBounds[2] << ".."
        << gridBounds[3] << ", " << gridBounds[4] << ".." << gridBounds[5] << ") does not overlap the domain.";
      error = m.str();
      return nullptr;
    }
    if (extent > 0.0)
    {
      covered *= (hi - lo) / extent;
    }
  }
  std::ostringstream w;
  if (covered < 1.0 - 1e-9)
  {
    w << "The density grid covers only " << 100.0 * covered
      << "% of the domain's bounding box; outside the grid the nearest grid value is used.";
  }
  warning = w.str();
  vtkNew<vtkImageData> copy;
  copy->CopyStructure(grid);
  copy->GetPointData()->SetScalars(rho);
  vtkNew<vtkImageBSplineCoefficients> coefficients;
  coefficients->SetInputData(copy);
  coefficients->SetSplineDegree(3);
  coefficients->SetBorderModeToClamp();
  coefficients->SetOutputScalarTypeToDouble();
  coefficients->Update();
  return std::make_unique<ImageDensity>(
    coefficients->GetOutput(), normalisation, floorFraction * maximum, maximum);
}

std::unique_ptr<ImageDensity> MakeGivenSurfaceDensity(vtkImageData* grid, const double domainBounds[6],
  const Normalisation& normalisation, double floorFraction, std::string& error, std::string& warning)
{
  vtkDataArray* given = grid ? grid->GetPointData()->GetArray("SurfaceDensity") : nullptr;
  if (!given)
  {
    return nullptr;
  }
  std::unique_ptr<ImageDensity> density =
    MakeImageDensity(grid, given, domainBounds, normalisation, floorFraction, error, warning);
  if (!density)
  {
    error = "SurfaceDensity: " + error;
  }
  return density;
}

void AddFieldValue(vtkFieldData* data, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}

void AddFieldInteger(vtkFieldData* data, const char* name, int value)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}

void AddFieldString(vtkFieldData* data, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  data->AddArray(a);
}

namespace
{
vtkSmartPointer<vtkDoubleArray> NewDoubleArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkPoints> NewPoints(const std::vector<Vec3>& points)
{
  auto result = vtkSmartPointer<vtkPoints>::New();
  result->SetDataTypeToDouble();
  result->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    result->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  return result;
}
} // namespace

void WriteTetMesh(const TetMesh& mesh, const MeshQuality& quality, vtkUnstructuredGrid* output)
{
  const vtkIdType nt = static_cast<vtkIdType>(mesh.tets.size());
  output->SetPoints(NewPoints(mesh.points));
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(nt, 4 * nt);
  for (const Tetrahedron& t : mesh.tets)
  {
    const vtkIdType ids[4] = { t[0], t[1], t[2], t[3] };
    cells->InsertNextCell(4, ids);
  }
  output->SetCells(VTK_TETRA, cells);

  const QualitySummary& summary = quality.summary;
  auto radiusRatio = NewDoubleArray("RadiusRatio", nt);
  auto minDihedral = NewDoubleArray("MinDihedralAngle", nt);
  auto maxDihedral = NewDoubleArray("MaxDihedralAngle", nt);
  auto volume = NewDoubleArray("Volume", nt);
  vtkNew<vtkUnsignedCharArray> sliver;
  sliver->SetName("Sliver");
  sliver->SetNumberOfTuples(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    const TetQuality& q = quality.tets[c];
    radiusRatio->SetValue(c, q.radiusRatio);
    minDihedral->SetValue(c, q.minDihedral);
    maxDihedral->SetValue(c, q.maxDihedral);
    volume->SetValue(c, q.volume);
    sliver->SetValue(c, q.minDihedral < summary.sliverBound ? 1 : 0);
  }
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(radiusRatio);
  cd->AddArray(minDihedral);
  cd->AddArray(maxDihedral);
  cd->AddArray(volume);
  cd->AddArray(sliver);
  cd->SetActiveScalars("RadiusRatio");

  vtkFieldData* fd = output->GetFieldData();
  AddFieldValue(fd, "MinDihedralAngle", summary.minDihedral);
  AddFieldValue(fd, "MaxDihedralAngle", summary.maxDihedral);
  AddFieldValue(fd, "MeanRadiusRatio", summary.meanRadiusRatio);
  AddFieldValue(fd, "MinRadiusRatio", summary.minRadiusRatio);
  AddFieldValue(fd, "SliversBelow10", summary.slivers10);
  AddFieldValue(fd, "SliversBelow20", summary.slivers20);
  AddFieldValue(fd, "SliversBelowBound", summary.slivers);
  AddFieldValue(fd, "LockedSlivers", summary.lockedSlivers);
  AddFieldValue(fd, "SliverAngleBound", summary.sliverBound);
  AddFieldValue(fd, "TotalVolume", summary.totalVolume);
  AddFieldValue(fd, "NonPositiveTetrahedra", summary.nonPositive);
}

void WriteMesherMesh(const TetMesh& mesh, const MeshQuality& quality, const std::vector<double>& density,
  vtkUnstructuredGrid* output)
{
  WriteTetMesh(mesh, quality, output);
  const vtkIdType np = static_cast<vtkIdType>(mesh.points.size());
  auto densityArray = NewDoubleArray("Density", np);
  vtkNew<vtkUnsignedCharArray> boundaryFlag;
  boundaryFlag->SetName("BoundaryPoint");
  boundaryFlag->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    densityArray->SetValue(i, density[i]);
    boundaryFlag->SetValue(i, i < mesh.numberOfBoundaryPoints ? 1 : 0);
  }
  output->GetPointData()->AddArray(densityArray);
  output->GetPointData()->AddArray(boundaryFlag);
}

void WriteMesherFieldData(const MesherResult& mesher, const MesherParameters& parameters,
  const Normalisation& normalisation, vtkFieldData* fd)
{
  const double energyUnit = std::pow(normalisation.scale, EnergyLengthPower);
  AddFieldValue(fd, "ODTEnergy", mesher.energy * energyUnit);
  AddFieldInteger(fd, "Iterations", mesher.iterations);
  AddFieldString(fd, "StopReason", ToString(mesher.stopReason));
  AddFieldInteger(fd, "SteinerPoints", mesher.steinerPoints);
  AddFieldString(fd, "Optimizer", ToString(parameters.optimizer));
  AddFieldInteger(fd, "AcceptedRounds", mesher.acceptedRounds);
  AddFieldValue(fd, "OptimizerEnergy", mesher.optimizerEnergy * energyUnit);
  AddFieldValue(fd, "Delaunay", mesher.delaunay ? 1.0 : 0.0);
  AddFieldInteger(fd, "ImprovementOperations", mesher.improvement.Operations());
  AddFieldInteger(fd, "InsertedPoints", mesher.improvement.insertions);
  AddFieldInteger(fd, "RemovedPoints", mesher.improvement.contractions);
  AddFieldInteger(fd, "TetsOutsideDihedralTargets",
    CountOutsideDihedralRange(
      mesher.mesh, parameters.improvement.minimumDihedralTarget, parameters.improvement.maximumDihedralTarget));
}

void WriteHistory(const MesherResult& mesher, const Normalisation& normalisation, vtkTable* history)
{
  // The energy scales as length^5 and its gradient as length^4 for a fixed
  // density: both in the input's units.
  const double energyUnit = std::pow(normalisation.scale, EnergyLengthPower);
  const double gradientUnit = std::pow(normalisation.scale, GradientLengthPower);
  std::vector<HistoryColumn> columns = { { "Iteration", true, {} }, { "Round", true, {} }, { "Energy", false, {} },
    { "GradientNorm", false, {} }, { "ConnectivityChanges", true, {} }, { "Accepted", true, {} },
    { "Seconds", false, {} }, { "RelativeEnergy", false, {} }, { "RelativeGradientNorm", false, {} } };
  // E/E0 and |grad E|/|grad E0| against the first row: unit-free, on one
  // chart axis (a log axis shows the gradient's decades).
  const double e0 = mesher.history.empty() ? 0.0 : mesher.history.front().energy;
  const double g0 = mesher.history.empty() ? 0.0 : mesher.history.front().gradientNorm;
  for (const IterationRecord& record : mesher.history)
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
  WriteTable(columns, history);
}

void WriteSurface(const SurfaceMesh& surface, vtkPolyData* output)
{
  output->SetPoints(NewPoints(surface.points));
  vtkNew<vtkCellArray> polys;
  const vtkIdType n = static_cast<vtkIdType>(surface.triangles.size());
  polys->AllocateExact(n, 3 * n);
  for (const Triangle& t : surface.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
}

void WriteTable(const std::vector<HistoryColumn>& columns, vtkTable* table)
{
  for (const HistoryColumn& column : columns)
  {
    vtkSmartPointer<vtkDataArray> array;
    if (column.integer)
    {
      array = vtkSmartPointer<vtkIntArray>::New();
    }
    else
    {
      array = vtkSmartPointer<vtkDoubleArray>::New();
    }
    array->SetName(column.name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(column.values.size()));
    for (std::size_t r = 0; r < column.values.size(); ++r)
    {
      array->SetTuple1(static_cast<vtkIdType>(r), column.values[r]);
    }
    table->AddColumn(array);
  }
}

} // namespace vtkadaptors
} // namespace odt
