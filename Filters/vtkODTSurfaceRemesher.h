// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTSurfaceRemesher
 * @brief   Remeshes a closed triangle surface into near-equilateral triangles
 *          whose size follows a density, keeping sharp edges and corners
 *          exactly (Algorithm 1 step 1 of Chen et al. 2014).
 *
 * The boundary a tetrahedral mesher is given bounds the quality of its
 * output. vtkODTSurfaceRemesher turns a raw surface (CAD or scan STL: long
 * thin triangles, uneven sizes, sharp edges) into one of the same shape whose
 * vertices follow the surface density ρ_s (edge length ∝ ρ_s^(-1/4), as in a
 * 2D centroidal Voronoi tessellation) and whose triangles are close to
 * equilateral. Method (Filters/Core/Surface/odtSurfaceRemesher.h): adaptive
 * isotropic remeshing (edge splits, collapses, Delaunay flips) whose
 * relaxation is the Lloyd step of the density-weighted restricted CVT, every
 * vertex projected back onto the input; the sharp features (FeatureAngle)
 * keep their vertices on them and their corners exactly. vtkODTMesher runs
 * the same remesher first with RemeshBoundary on.
 *
 * Ports:
 * - input 0 (required): vtkPolyData, a closed, manifold, self-intersection
 *   free surface (polygons are triangulated, coincident points merged, the
 *   orientation repaired with a warning). It may have several closed
 *   components (bodies, cavities): each is remeshed, cavities keep facing
 *   inward.
 * - input 1 (optional): vtkImageData density grid read by cubic B-spline
 *   interpolation. Its `SurfaceDensity` point array is ρ_s when present (as
 *   made by vtkODTSizingField); otherwise ρ_s = ρ^(4/5) of the array selected
 *   with SetInputArrayToProcess(0, 1, 0, FIELD_ASSOCIATION_POINTS, name)
 *   (default the active scalars), the surface density matching a volume
 *   density ρ. A selected name the grid does not have is an error (also
 *   when SurfaceDensity is used). Without it ρ_s ≡ 1.
 * - output 0: vtkPolyData of triangles, closed, manifold and outward oriented
 *   (checked, including self-intersections: if the check fails the output is
 *   empty and an error says why). Point array `FeatureType` (0 on a face,
 *   1 on a feature curve, 2 corner), cell array `MinAngle` (degrees), field
 *   data `MinTriangleAngle`, `MeanMinTriangleAngle` (the mean over triangles
 *   of their smallest angle), the same for the input (`InputMinTriangleAngle`,
 *   `InputMeanMinTriangleAngle`), `FeatureEdges`, `FeatureCurves`, `Corners`,
 *   `FilledNoiseSpots` (spots where a scan crumples below the size, its
 *   feature edges and corners crowding within one edge length, cut out and
 *   filled by a fan over their rim: odtReferenceSurface.h) and
 *   `TargetEdgeLength` (the edge length where ρ_s is largest).
 *
 * Parameters: each setter below states its default and range; both come
 * from odt::SurfaceRemeshParameters (SurfaceRemeshParameterTable(), which
 * the ParaView XML and odtmesh follow).
 *
 * @warning Setters do not clamp: a value outside its range makes RequestData
 * fail with an error naming the property.
 *
 * @warning Bad input (empty, non-finite, open, non-manifold, self-intersecting,
 * an invalid density array) gives a vtkErrorMacro message and an empty
 * output, as does a remeshed surface that fails the output check.
 *
 * @warning Progress is reported once per iteration; AbortExecute stops at the
 * next one with an empty output.
 *
 * @sa
 * vtkODTMesher (runs this remesher first, RemeshBoundary),
 * vtkODTSizingField (makes the `SurfaceDensity` array of input 1),
 * vtkFeatureEdges (the same feature angle), vtkODTMeshWriter;
 * docs/algorithm.md
 */
#ifndef vtkODTSurfaceRemesher_h
#define vtkODTSurfaceRemesher_h

#include "vtkFiltersODTModule.h" // for export macro, VTK_ABI_NAMESPACE_BEGIN
#include "vtkPolyDataAlgorithm.h"

namespace odt
{
struct SurfaceRemeshParameters;
}

VTK_ABI_NAMESPACE_BEGIN
class VTKFILTERSODT_EXPORT vtkODTSurfaceRemesher : public vtkPolyDataAlgorithm
{
public:
  static vtkODTSurfaceRemesher* New();
  vtkTypeMacro(vtkODTSurfaceRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Under MPI: the request's status kept in step over the ranks
  /// (odtParallel.h); otherwise the superclass's.
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  using Superclass::ProcessRequest;

  ///@{
  /**
   * Number of output vertices wanted (met within a few percent). Ignored
   * when TargetEdgeLength > 0. Default 2000, range [4, VTK_INT_MAX].
   */
  vtkSetMacro(NumberOfSurfacePoints, int);
  vtkGetMacro(NumberOfSurfacePoints, int);
  ///@}

  ///@{
  /**
   * Edge length where ρ_s is largest, in the input's units; 0 (default)
   * derives it from NumberOfSurfacePoints. Range [0, VTK_DOUBLE_MAX].
   */
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * An edge whose two triangles' normals differ by more than this angle
   * (degrees) is a sharp feature, as in vtkFeatureEdges. Default 60, range
   * [0, 180].
   */
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Split / collapse / flip / relax iterations. Default 10, range [1, ∞).
   */
  vtkSetMacro(NumberOfIterations, int);
  vtkGetMacro(NumberOfIterations, int);
  ///@}

  ///@{
  /**
   * Lloyd relaxation sweeps per iteration. Default 5, range [1, ∞).
   */
  vtkSetMacro(RelaxationSteps, int);
  vtkGetMacro(RelaxationSteps, int);
  ///@}

  ///@{
  /**
   * Interpolated density values below DensityFloor × max(ρ) are raised to
   * it (cubic splines can undershoot to zero or below). Default 1e-6, range
   * [1e-12, 1].
   */
  vtkSetMacro(DensityFloor, double);
  vtkGetMacro(DensityFloor, double);
  ///@}

  ///@{
  /**
   * Memory limit in MB: a run whose peak memory, estimated from the sizes
   * asked for (odtMemory.h), is larger is refused with an error before
   * anything is allocated. 0 (default) = the memory available when the run
   * starts. Range [0, ∞).
   */
  vtkSetMacro(MaximumMemory, double);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  /// Set the density grid (input port 1).
  void SetDensityConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

#ifndef __VTK_WRAP__
  ///@{
  /**
   * All the parameters at once, as the core's struct (odtSurfaceRemesher.h):
   * its member initialisers are this filter's defaults and
   * SurfaceRemeshParameterTable() the properties' ranges (TargetEdgeLength
   * here in the input's units). Values are not clamped: RequestData refuses
   * out-of-range values with an error.
   */
  void SetCoreParameters(const odt::SurfaceRemeshParameters& parameters);
  odt::SurfaceRemeshParameters GetCoreParameters();
  ///@}
#endif

protected:
  vtkODTSurfaceRemesher();
  ~vtkODTSurfaceRemesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are odt::SurfaceRemeshParameters' (set by the constructor).
  int NumberOfSurfacePoints{};
  double TargetEdgeLength{};
  double FeatureAngle{};
  int NumberOfIterations{};
  int RelaxationSteps{};
  double DensityFloor{};
  double MaximumMemory{};

private:
  vtkODTSurfaceRemesher(const vtkODTSurfaceRemesher&) = delete;
  void operator=(const vtkODTSurfaceRemesher&) = delete;
};
VTK_ABI_NAMESPACE_END

#endif
