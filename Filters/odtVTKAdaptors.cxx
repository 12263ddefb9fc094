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
  double maximum, double unit)
  : Coefficients(coefficients)
  , Frame(normalisation)
  , Floor(floor)
  , Maximum(maximum)
  , Unit(unit)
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

namespace
{

/// Every point id of every cell of `cells` is in [0, numberOfPoints), and the
/// cell array itself is consistent; otherwise `error` names the first bad cell.
/// Checked before any VTK filter sees the cells: vtkTriangleFilter and the
/// cleaners index the points with them unchecked (a segfault).
bool CheckCellIds(vtkCellArray* cells, vtkIdType numberOfPoints, const char* kind, std::string& error)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return true;
  }
  std::ostringstream m;
  if (!cells->IsValid())
  {
    m << "The input's " << kind << " cell array is inconsistent (corrupt offsets or connectivity).";
    error = m.str();
    return false;
  }
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType cell = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= numberOfPoints)
      {
        m << "The input's " << kind << " cell " << cell << " uses point id " << ids[k] << ", outside the "
          << numberOfPoints << " points (0.." << numberOfPoints - 1 << "): the file is corrupt.";
        error = m.str();
        return false;
      }
    }
  }
  return true;
}

/// Doubles near the largest coordinate must resolve the surface's shortest
/// edge to PrecisionFraction: far from the origin (a unit cube at 1e15, where
/// doubles are 0.125 apart) the input has lost its precision, and interior
/// points rounded to it would invert their tetrahedra.
constexpr double PrecisionFraction = 1e-4;

bool CheckPrecision(const InputSurface& surface, std::string& error)
{
  double largest = 0.0, shortest = VTK_DOUBLE_MAX;
  for (const Vec3& p : surface.userPoints)
  {
    largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  for (const Triangle& t : surface.unit.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      shortest = std::min(shortest, (surface.userPoints[t[k]] - surface.userPoints[t[(k + 1) % 3]]).norm());
    }
  }
  const double resolution = std::nextafter(largest, VTK_DOUBLE_MAX) - largest;
  if (resolution > PrecisionFraction * shortest)
  {
    std::ostringstream m;
    m << "The input's coordinates have lost their precision: at " << largest << " from the origin doubles are "
      << resolution << " apart, more than " << PrecisionFraction << " of the shortest edge (" << shortest
      << "); interior points could not be placed accurately. Translate the surface closer to the origin.";
    error = m.str();
    return false;
  }
  return true;
}

} // namespace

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
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0 ||
    input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    error = "Empty input: a closed triangle surface (polygons) is required.";
    return false;
  }
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  if (numberOfPoints > VTK_INT_MAX / 4)
  {
    error = "The input has too many points (" + std::to_string(numberOfPoints) + ") for the mesher.";
    return false;
  }
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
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
  if (!CheckCellIds(input->GetPolys(), numberOfPoints, "polygon", error) ||
    !CheckCellIds(input->GetStrips(), numberOfPoints, "triangle strip", error))
  {
    return false;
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
  triangulate->Update();
  vtkPolyData* triangles = triangulate->GetOutput();

  // Exactly coincident points are merged into the one with the smallest
  // input id, points no triangle uses are left out, and the rest keep their
  // input order (InputSurface::sourcePoint maps back); triangles that the merge
  // makes degenerate are dropped. Nearly coincident points are left to the
  // surface check, which reports what they cause.
  std::vector<vtkIdType> used;
  std::vector<std::array<vtkIdType, 3>> cells;
  std::vector<vtkIdType> cellSources;
  {
    vtkIdTypeArray* sources = vtkIdTypeArray::SafeDownCast(triangles->GetCellData()->GetArray(InputCellIdArray));
    auto it = vtk::TakeSmartPointer(triangles->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n == 3)
      {
        cells.push_back({ ids[0], ids[1], ids[2] });
        cellSources.push_back(sources ? sources->GetValue(it->GetCurrentCellId()) : -1);
        used.insert(used.end(), ids, ids + 3);
      }
    }
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  vtkPoints* inputPoints = triangles->GetPoints();
  const auto coordinates = [inputPoints](vtkIdType i) {
    double p[3];
    inputPoints->GetPoint(i, p);
    return std::array<double, 3>{ p[0], p[1], p[2] };
  };
  std::vector<std::pair<std::array<double, 3>, vtkIdType>> byPosition;
  byPosition.reserve(used.size());
  for (vtkIdType i : used)
  {
    byPosition.emplace_back(coordinates(i), i);
  }
  std::sort(byPosition.begin(), byPosition.end());
  std::vector<vtkIdType> representative(numberOfPoints, -1);
  for (std::size_t k = 0; k < byPosition.size(); ++k)
  {
    const bool same = k > 0 && byPosition[k].first == byPosition[k - 1].first;
    representative[byPosition[k].second] = same ? representative[byPosition[k - 1].second] : byPosition[k].second;
  }
  std::vector<int> newIndex(numberOfPoints, -1);
  surface.sourcePoint.clear();
  surface.userPoints.clear();
  for (vtkIdType i : used) // in input order
  {
    if (representative[i] == i)
    {
      newIndex[i] = static_cast<int>(surface.sourcePoint.size());
      surface.sourcePoint.push_back(i);
      const std::array<double, 3> p = coordinates(i);
      surface.userPoints.emplace_back(p[0], p[1], p[2]);
    }
  }
  surface.unit.triangles.clear();
  surface.sourceCell.clear();
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    const Triangle t = { newIndex[representative[cells[c][0]]], newIndex[representative[cells[c][1]]],
      newIndex[representative[cells[c][2]]] };
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2])
    {
      surface.unit.triangles.push_back(t);
      surface.sourceCell.push_back(cellSources[c]);
    }
  }
  if (surface.unit.triangles.empty())
  {
    error = "The input has no non-degenerate polygons.";
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    surface.bounds[2 * k] = VTK_DOUBLE_MAX;
    surface.bounds[2 * k + 1] = -VTK_DOUBLE_MAX;
  }
  for (const Vec3& p : surface.userPoints)
  {
    for (int k = 0; k < 3; ++k)
    {
      surface.bounds[2 * k] = std::min(surface.bounds[2 * k], p[k]);
      surface.bounds[2 * k + 1] = std::max(surface.bounds[2 * k + 1], p[k]);
    }
  }
  if (!CheckPrecision(surface, error))
  {
    return false;
  }
  surface.normalisation = Normalisation::FromPoints(surface.userPoints);
  surface.unit.points.clear();
  surface.unit.points.reserve(surface.userPoints.size());
  for (const Vec3& p : surface.userPoints)
  {
    surface.unit.points.push_back(surface.normalisation.ToUnit(p));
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
  // Divided by the maximum before anything else (see ImageDensity).
  vtkNew<vtkDoubleArray> normalised;
  normalised->SetName(rho->GetName());
  normalised->SetNumberOfTuples(rho->GetNumberOfTuples());
  for (vtkIdType i = 0; i < rho->GetNumberOfTuples(); ++i)
  {
    normalised->SetValue(i, rho->GetTuple1(i) / maximum);
  }
  vtkNew<vtkImageData> copy;
  copy->CopyStructure(grid);
  copy->GetPointData()->SetScalars(normalised);
  vtkNew<vtkImageBSplineCoefficients> coefficients;
  coefficients->SetInputData(copy);
  coefficients->SetSplineDegree(3);
  coefficients->SetBorderModeToClamp();
  coefficients->SetOutputScalarTypeToDouble();
  coefficients->Update();
  return std::make_unique<ImageDensity>(coefficients->GetOutput(), normalisation, floorFraction, 1.0, maximum);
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

void ReplaceByRepaired(InputSurface& surface, const SurfaceMesh& repaired)
{
  std::map<std::array<double, 3>, int> inputIndex;
  for (int i = static_cast<int>(surface.unit.points.size()) - 1; i >= 0; --i)
  {
    const Vec3& p = surface.unit.points[i];
    inputIndex[{ p.x(), p.y(), p.z() }] = i;
  }
  std::vector<Vec3> userPoints(repaired.points.size());
  std::vector<vtkIdType> sourcePoint(repaired.points.size(), -1);
  for (std::size_t i = 0; i < repaired.points.size(); ++i)
  {
    const Vec3& p = repaired.points[i];
    const auto it = inputIndex.find({ p.x(), p.y(), p.z() });
    if (it != inputIndex.end())
    {
      userPoints[i] = surface.userPoints[it->second];
      sourcePoint[i] = surface.sourcePoint[it->second];
    }
    else
    {
      userPoints[i] = surface.normalisation.FromUnit(p);
    }
  }
  surface.unit = repaired;
  surface.userPoints = std::move(userPoints);
  surface.sourcePoint = std::move(sourcePoint);
  surface.sourceCell.assign(repaired.triangles.size(), -1);
}

void WriteRepairFieldData(const SurfaceRepairReport& report, vtkFieldData* data)
{
  AddFieldString(data, "SurfaceRepairs", DescribeRepair(report));
  AddFieldInteger(data, "HolesFilled", report.holesFilled);
  AddFieldInteger(data, "NonManifoldEdgesResolved", report.nonManifoldEdgesResolved);
  AddFieldInteger(data, "IntersectionsResolved", report.intersectionsResolved);
  AddFieldInteger(data, "FacesReoriented", report.facesReoriented);
  AddFieldInteger(data, "FacesDiscarded", report.facesDiscarded);
  AddFieldValue(data, "SurfaceDistance", report.surfaceDistance);
  AddFieldValue(data, "WrapAlpha", report.wrapAlpha); // 0 unless wrapped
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
  double densityUnit, vtkUnstructuredGrid* output)
{
  WriteTetMesh(mesh, quality, output);
  const vtkIdType np = static_cast<vtkIdType>(mesh.points.size());
  auto densityArray = NewDoubleArray("Density", np);
  vtkNew<vtkUnsignedCharArray> boundaryFlag;
  boundaryFlag->SetName("BoundaryPoint");
  boundaryFlag->SetNumberOfTuples(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    densityArray->SetValue(i, density[i] * densityUnit);
    boundaryFlag->SetValue(i, i < mesh.numberOfBoundaryPoints ? 1 : 0);
  }
  output->GetPointData()->AddArray(densityArray);
  output->GetPointData()->AddArray(boundaryFlag);
}

void WriteMesherFieldData(const MesherResult& mesher, const MesherParameters& parameters,
  const Normalisation& normalisation, double densityUnit, vtkFieldData* fd)
{
  const double energyUnit = std::pow(normalisation.scale, EnergyLengthPower) * densityUnit;
  AddFieldValue(fd, "ODTEnergy", mesher.energy * energyUnit);
  AddFieldInteger(fd, "Iterations", mesher.iterations);
  AddFieldString(fd, "StopReason", ToString(mesher.stopReason));
  AddFieldInteger(fd, "SteinerPoints", mesher.steinerPoints);
  AddFieldInteger(fd, "Resamplings", mesher.resamplings);
  // How the persistent mesh fared (issue 30): full rebuilds after the first
  // build, by reason, against the triangulations asked for.
  const RelocationStatistics& r = mesher.relocation;
  AddFieldInteger(fd, "Triangulations", static_cast<int>(r.calls));
  AddFieldInteger(fd, "Rebuilds", static_cast<int>(FullRebuilds(r)));
  AddFieldInteger(fd, "RebuildsPointSet", static_cast<int>(r.rebuildsPointSet));
  AddFieldInteger(fd, "RebuildsManyInversions", static_cast<int>(r.rebuildsManyInversions));
  AddFieldInteger(fd, "RebuildsFailedRepair", static_cast<int>(r.rebuildsFailedRepair));
  AddFieldInteger(fd, "RebuildsFromScratch", static_cast<int>(r.rebuildsFromScratch));
  AddFieldInteger(fd, "RebuildsAfterFailure", static_cast<int>(r.rebuildsInitial > 0 ? r.rebuildsInitial - 1 : 0));
  AddFieldInteger(fd, "RegionRetriangulations", static_cast<int>(r.regionRepairs));
  AddFieldInteger(fd, "KeptNonDelaunayFaces", static_cast<int>(r.keptNonDelaunayFaces));
  AddFieldString(fd, "Optimizer", ToString(parameters.optimizer));
  AddFieldInteger(fd, "AcceptedRounds", mesher.acceptedRounds);
  AddFieldValue(fd, "OptimizerEnergy", mesher.optimizerEnergy * energyUnit);
  AddFieldValue(fd, "Delaunay", mesher.delaunay ? 1.0 : 0.0);
  AddFieldInteger(fd, "ImprovementOperations", mesher.improvement.Operations());
  AddFieldValue(fd, "ImprovementReverted", mesher.improvement.reverted ? 1.0 : 0.0);
  AddFieldValue(fd, "ImprovementNarrowed", mesher.improvement.narrowed ? 1.0 : 0.0);
  AddFieldInteger(fd, "InsertedPoints", mesher.improvement.insertions);
  AddFieldInteger(fd, "RemovedPoints", mesher.improvement.contractions);
  AddFieldInteger(fd, "LockedSliverInsertions", mesher.improvement.lockedInsertions);
  AddFieldValue(fd, "LockedSliverInsertionDropped", mesher.improvement.withoutLockedInsertion ? 1.0 : 0.0);
  AddFieldInteger(fd, "TetsOutsideDihedralTargets",
    CountOutsideDihedralRange(
      mesher.mesh, parameters.improvement.minimumDihedralTarget, parameters.improvement.maximumDihedralTarget));
}

void WriteHistory(
  const MesherResult& mesher, const Normalisation& normalisation, double densityUnit, vtkTable* history)
{
  // The energy scales as length^5 and its gradient as length^4 for a fixed
  // density, both linearly with the density: in the input's units.
  const double energyUnit = std::pow(normalisation.scale, EnergyLengthPower) * densityUnit;
  const double gradientUnit = std::pow(normalisation.scale, GradientLengthPower) * densityUnit;
  std::vector<HistoryColumn> columns = { { "Iteration", true, {} }, { "Round", true, {} }, { "Energy", false, {} },
    { "GradientNorm", false, {} }, { "ConnectivityChanges", true, {} }, { "Accepted", true, {} },
    { "Seconds", false, {} }, { "RelativeEnergy", false, {} }, { "RelativeGradientNorm", false, {} },
    { "Rebuilds", true, {} } };
  // E/E0 and |grad E|/|grad E0| against the first row: unit-free, on one
  // chart axis (a log axis shows the gradient's decades).
  const double e0 = mesher.history.empty() ? 0.0 : mesher.history.front().energy;
  const double g0 = mesher.history.empty() ? 0.0 : mesher.history.front().gradientNorm;
  for (const IterationRecord& record : mesher.history)
  {
    const double row[] = { static_cast<double>(record.iteration), static_cast<double>(record.round),
      record.energy * energyUnit, record.gradientNorm * gradientUnit,
      static_cast<double>(record.connectivityChanges), record.accepted ? 1.0 : 0.0, record.seconds,
      e0 > 0.0 ? record.energy / e0 : 1.0, g0 > 0.0 ? record.gradientNorm / g0 : 1.0,
      static_cast<double>(record.rebuilds) };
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
