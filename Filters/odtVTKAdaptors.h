// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtVTKAdaptors.h
 * @brief Private to the ODT filters: VTK inputs turned into the core's plain
 *        types (the boundary surface in normalised coordinates, a density grid
 *        read by cubic B-spline interpolation), with the same validation and
 *        messages in every filter; and the core's results written as VTK
 *        outputs (meshes, quality arrays, field data, histories), so that
 *        each filter's RequestData only reads, converts, calls the core and
 *        writes.
 */
#ifndef odtVTKAdaptors_h
#define odtVTKAdaptors_h

#include "odtDensity.h"
#include "odtMesher.h"
#include "odtQuality.h"
#include "odtRepairSurface.h"
#include "odtSurfaceRemesher.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include "vtkImageBSplineInterpolator.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <memory>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkFieldData;
class vtkInformation;
class vtkPolyData;
class vtkTable;
class vtkUnstructuredGrid;

namespace odt
{
namespace vtkadaptors
{

/// ρ read from a vtkImageData by cubic B-spline interpolation, seen by the
/// core in normalised coordinates and divided by the grid's maximum (so the
/// core sees values in (0, 1]: a density given as 1e-200 or 1e200 would
/// underflow or overflow the energy's squared gradient norms).
class ImageDensity : public DensityField
{
public:
  /// `coefficients`: the B-spline coefficients of the normalised grid
  /// (vtkImageBSplineCoefficients); `unit`: the grid's maximum, by which the
  /// values were divided.
  ImageDensity(vtkImageData* coefficients, const Normalisation& normalisation, double floor, double maximum,
    double unit = 1.0);
  double Evaluate(const Vec3& unitPoint) const override;
  /// Interpolating cubic B-splines overshoot the samples a little.
  double UpperBound() const override;
  /// The factor from the values the core sees to the grid's: its maximum.
  double GetUnit() const { return this->Unit; }

private:
  vtkSmartPointer<vtkImageData> Coefficients; ///< kept alive for the interpolator
  vtkNew<vtkImageBSplineInterpolator> Interpolator;
  Normalisation Frame;
  double Floor;
  double Maximum;
  double Unit;
  double Bounds[6];
};

/// The core's progress and abort polling (odt::Visitor), forwarded to an
/// algorithm: the core's [0, 1] becomes [start, start + share] of the
/// algorithm's progress, with the core's stage as the progress text; the
/// algorithm's AbortExecute stops the core.
class AlgorithmVisitor : public Visitor
{
public:
  explicit AlgorithmVisitor(vtkAlgorithm* algorithm, double start = 0.0, double share = 1.0);
  void OnProgress(double fraction, const char* stage) override;
  bool ShouldAbort() override;

private:
  vtkAlgorithm* Algorithm;
  double Start, Share;
};

/// The boundary surface of a filter's input, in the core's terms.
struct InputSurface
{
  SurfaceMesh unit;             ///< triangles, points normalised to the unit box
  std::vector<Vec3> userPoints; ///< the same points in the input's coordinates
  /// Per point of `unit`: the input point it is (exact duplicates are
  /// merged into the smallest id, unused points left out; input order is
  /// kept).
  std::vector<vtkIdType> sourcePoint;
  /// Per triangle of `unit`: the input cell (polygon or strip) it comes from.
  std::vector<vtkIdType> sourceCell;
  Normalisation normalisation;
  double bounds[6] = { 0, 0, 0, 0, 0, 0 };
};

/**
 * Checks the point ids of `input`'s polygons and strips, triangulates them,
 * merges exactly coincident points, leaves out unused points and normalises
 * the result. Returns false with `error` set (one sentence) on empty input,
 * non-finite coordinates, a point id out of range, or no polygons. The
 * surface is not validated further: call CheckAndRepairSurface on `unit`.
 */
bool ReadSurface(vtkPolyData* input, InputSurface& surface, std::string& error);

/**
 * Replaces `surface.unit` by `repaired` (RepairSurface's output, normalised
 * coordinates): a repaired point with the coordinates of an input point
 * keeps that point's user coordinates and source id bit for bit, the
 * others get FromUnit and source -1; sourceCell becomes -1 (the repaired
 * triangles are not input cells).
 */
void ReplaceByRepaired(InputSurface& surface, const SurfaceMesh& repaired);

/**
 * FillInputPortInformation of the filters that take `inputType` (a data
 * object class name) on port 0 and an optional density vtkImageData on port
 * 1: 1 for those ports, 0 for any other.
 */
int FillInputAndGridPortInformation(int port, vtkInformation* info, const char* inputType);

/**
 * The point array of `grid` that `algorithm`'s input-array selection 0
 * names (SetInputArrayToProcess(0, 1, 0, FIELD_ASSOCIATION_POINTS, name);
 * ParaView's DensityArray property). The name is looked up in the grid's
 * point data whatever input port the selection records (ParaView's array
 * properties record port 0 unless told otherwise, which made the filters
 * read the surface's arrays, find nothing and silently fall back to the
 * grid's active scalars). No name (or ParaView's "0", which its array
 * properties hold when nothing was chosen because the input had not run
 * yet): the grid's active point scalars. A name the grid does not have, a
 * non-point association, or no active scalars when no name is given:
 * nullptr with `error` saying so and listing the grid's point arrays.
 */
vtkDataArray* SelectedDensityArray(vtkAlgorithm* algorithm, vtkImageData* grid, std::string& error);

/**
 * Validates the density array `rho` of `grid` (one component, finite,
 * non-negative, positive somewhere, overlapping the domain `domainBounds`)
 * and makes the interpolant of its values divided by their maximum, clamped
 * below to floorFraction. Returns nullptr with `error` set when invalid;
 * `warning` is set when the grid covers only part of the domain's bounding box.
 */
std::unique_ptr<ImageDensity> MakeImageDensity(vtkImageData* grid, vtkDataArray* rho, const double domainBounds[6],
  const Normalisation& normalisation, double floorFraction, std::string& error, std::string& warning);

/**
 * The surface density ρ_s a grid gives explicitly: its `SurfaceDensity` point
 * array (vtkODTSizingField makes it), validated like any density. Returns
 * nullptr with `error` empty when the grid (which may be null) has no such
 * array: the caller then uses ρ^(4/5) of its volume density
 * (odt::PowerDensity), the surface density that matches it.
 */
std::unique_ptr<ImageDensity> MakeGivenSurfaceDensity(vtkImageData* grid, const double domainBounds[6],
  const Normalisation& normalisation, double floorFraction, std::string& error, std::string& warning);

// --- Outputs ---------------------------------------------------------------

/// Appends a one-value double array `name` to `data`.
void AddFieldValue(vtkFieldData* data, const char* name, double value);
/// Appends a one-value int array `name` to `data`.
void AddFieldInteger(vtkFieldData* data, const char* name, int value);
/// Appends a one-value string array `name` to `data`.
void AddFieldString(vtkFieldData* data, const char* name, const std::string& value);
/// The surface repair's report (odtRepairSurface.h) as field data:
/// SurfaceRepairs (text), HolesFilled, NonManifoldEdgesResolved,
/// IntersectionsResolved, FacesReoriented, FacesDiscarded, SurfaceDistance.
void WriteRepairFieldData(const SurfaceRepairReport& report, vtkFieldData* data);

/**
 * `mesh` (points in the output's coordinates) as VTK_TETRA cells of
 * `output`, with the cell arrays of `quality` (RadiusRatio,
 * MinDihedralAngle, MaxDihedralAngle, Volume, Sliver below its sliver
 * bound; RadiusRatio active) and its summary in the field data
 * (MinDihedralAngle, MaxDihedralAngle, MeanRadiusRatio, MinRadiusRatio,
 * SliversBelow10, SliversBelow20, SliversBelowBound, LockedSlivers,
 * SliverAngleBound, TotalVolume, NonPositiveTetrahedra).
 */
void WriteTetMesh(const TetMesh& mesh, const MeshQuality& quality, vtkUnstructuredGrid* output);

/// WriteTetMesh, then the point arrays `Density` (ρ per point, × densityUnit:
/// the density grid's maximum, which the core's density is divided by) and
/// `BoundaryPoint` (1 for the locked points, the first
/// mesh.numberOfBoundaryPoints).
void WriteMesherMesh(const TetMesh& mesh, const MeshQuality& quality, const std::vector<double>& density,
  double densityUnit, vtkUnstructuredGrid* output);

/**
 * The driver's report in the field data, energies in the input's units:
 * ODTEnergy, Iterations, StopReason, SteinerPoints, Resamplings, Optimizer,
 * AcceptedRounds, OptimizerEnergy, Delaunay, ImprovementOperations,
 * InsertedPoints, RemovedPoints, LockedSliverInsertions, LockedSliverInsertionDropped,
 * TetsOutsideDihedralTargets.
 */
void WriteMesherFieldData(const MesherResult& mesher, const MesherParameters& parameters,
  const Normalisation& normalisation, double densityUnit, vtkFieldData* fd);

/// The convergence history (one row per iteration: Iteration, Round,
/// Energy, GradientNorm, ConnectivityChanges, Accepted, Seconds,
/// RelativeEnergy, RelativeGradientNorm; energies in the input's units,
/// densityUnit as for WriteMesherMesh) as the columns of `history`.
void WriteHistory(const MesherResult& mesher, const Normalisation& normalisation, double densityUnit,
  vtkTable* history);

/// `surface` (points in the output's coordinates) as the triangles of `output`.
void WriteSurface(const SurfaceMesh& surface, vtkPolyData* output);

/// One column of a history table.
struct HistoryColumn
{
  const char* name;
  bool integer;
  std::vector<double> values;
};

/// The columns as the table's (all of the same length).
void WriteTable(const std::vector<HistoryColumn>& columns, vtkTable* table);

} // namespace vtkadaptors
} // namespace odt

#endif
