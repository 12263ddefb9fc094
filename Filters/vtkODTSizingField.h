// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTSizingField
 * @brief   Automatic density for vtkODTMesher: a sizing field from the local
 *          feature size of a closed surface (paper section 5.2).
 *
 * vtkODTSizingField computes, on a uniform grid covering the input surface's
 * bounding box plus a small margin, the sizing function
 *
 *     μ(x) = min over surface points y of ( lfs(y)/FeatureScale + Gradation·|x − y| ),
 *
 * clamped to [MinimumSize, MaximumSize], where lfs(y) is the local feature
 * size (distance to the medial axis) of the boundary at y. μ is small where
 * the part is thin or detailed and grows at most Gradation times the distance
 * away from there (μ is Gradation-Lipschitz between neighbouring grid nodes).
 * The output's active point scalars, `Density` = 1/μ⁵, are what vtkODTMesher
 * expects on its port 1 (ODT equidistributes ∫ρ^(3/5), so the tet size
 * follows μ): connect this filter's output to vtkODTMesher's port 1 for a
 * graded mesh without any other step.
 *
 * The local feature size is approximated by the Voronoi poles of a dense
 * sample of the surface (Amenta-Bern), the Voronoi vertices being the
 * circumcentres of TetGen's Delaunay tetrahedralisation of the samples; lfs(y)
 * is the distance from y to the nearest pole. μ on the grid is computed by
 * vector propagation (a Dijkstra-ordered distance transform), not by the
 * quadratic minimum over all samples. See
 * Filters/Core/Sizing/odtSizingField.h for the method, its guarantees and
 * its limits.
 *
 * Ports:
 * - input 0: vtkPolyData, a closed, manifold, self-intersection free
 *   triangle surface (polygons are triangulated and coincident points merged
 *   first; an inconsistently oriented or inward surface is re-oriented with a
 *   warning), as for vtkODTMesher.
 * - output 0: vtkImageData with the point arrays
 *   - `Sizing`: μ, in the input's length units;
 *   - `Density`: 1/μ⁵ normalised so that its maximum is 1 (the active scalars);
 *   - `SurfaceDensity`: 1/μ⁴ normalised so that its maximum is 1 (the density
 *     for a surface mesh of the boundary);
 *   - `LocalFeatureSize`: the raw lfs estimate of the surface sample whose
 *     term gives μ at the node (for inspection: it is the feature size that
 *     controls the node, not a distance to the medial axis from the node);
 *   and the field data `FeatureScale`, `Gradation`, `MinimumPoleAngle`, `MinimumSize`,
 *   `MaximumSize` (the clamps used, automatic ones resolved),
 *   `SurfaceSampleSpacing` (used), `SurfaceSamples`, `Poles`,
 *   `MinimumLocalFeatureSize`, `MaximumLocalFeatureSize` (over the samples),
 *   `MinimumSizing`, `MaximumSizing`.
 *
 * The grid covers the input's bounding box grown by Margin on each side,
 * with Dimensions points per axis or a spacing of SampleSpacing.
 *
 * Parameters: each setter below states its default and range; both come
 * from odt::SizingFieldParameters (SizingFieldParameterTable(), which the
 * ParaView XML and odtmesh follow).
 *
 * @warning Setters do not clamp: bad parameters (FeatureScale or Gradation
 * not positive, negative MinimumSize, MaximumSize or SampleSpacing,
 * MinimumSize > MaximumSize, fewer than 2 points along an axis, too large a
 * grid) are refused when the filter runs, with a vtkErrorMacro message and
 * an empty output, and RequestData returns 0. So is bad input (empty input,
 * open, non-manifold or self-intersecting surface, non-finite coordinates).
 *
 * @warning Sharp convex edges have lfs → 0: it is estimated at about the
 * sample spacing, then clamped by MinimumSize, unless the optional
 * MinimumPoleAngle filter drops those medial-axis branches. Noise of the
 * size of the sample spacing lowers the estimate locally.
 *
 * @warning With SampleSpacing > 0, RequestInformation brings the input up to
 * date to know the grid's dimensions, because downstream consumers (the
 * mesher, ParaView's representations) ask for an exact extent before
 * RequestData runs.
 *
 * @warning Progress is reported and AbortExecute stops the run (with a
 * warning and an empty output).
 *
 * @sa
 * vtkODTMesher and vtkODTMeshOptimizer (`Density` on their port 1),
 * vtkODTSurfaceRemesher (`SurfaceDensity` on its port 1);
 * docs/algorithm.md
 */
#ifndef vtkODTSizingField_h
#define vtkODTSizingField_h

#include "vtkFiltersODTModule.h" // for export macro, VTK_ABI_NAMESPACE_BEGIN
#include "vtkImageAlgorithm.h"

namespace odt
{
struct SizingFieldParameters;
}

VTK_ABI_NAMESPACE_BEGIN
class VTKFILTERSODT_EXPORT vtkODTSizingField : public vtkImageAlgorithm
{
public:
  static vtkODTSizingField* New();
  vtkTypeMacro(vtkODTSizingField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Under MPI: the request's status kept in step over the ranks
  /// (odtParallel.h); otherwise the superclass's.
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  using Superclass::ProcessRequest;

  ///@{
  /**
   * Near the surface μ = lfs/FeatureScale: about 2·FeatureScale elements
   * across a thin wall (whose lfs is half its thickness). Default 1, range
   * (0, ∞) (other values are refused when the filter runs).
   */
  vtkSetMacro(FeatureScale, double);
  vtkGetMacro(FeatureScale, double);
  ///@}

  ///@{
  /**
   * Lipschitz constant of μ: the size grows by at most Gradation times the
   * distance (0.4: by 40% of the distance travelled). Smaller values give a
   * smoother, more uniform field. Default 0.4, range (0, ∞) (refused
   * otherwise).
   */
  vtkSetMacro(Gradation, double);
  vtkGetMacro(Gradation, double);
  ///@}

  ///@{
  /**
   * Lower clamp of μ, in the input's units; bounds the refinement at sharp
   * edges, where the lfs goes to 0. Default 0 = automatic: 1% of the bounding
   * box diagonal. Range [0, ∞), and <= MaximumSize when both are set
   * (refused otherwise).
   */
  vtkSetMacro(MinimumSize, double);
  vtkGetMacro(MinimumSize, double);
  ///@}

  ///@{
  /**
   * Upper clamp of μ, in the input's units. Default 0 = automatic: 15% of
   * the bounding box diagonal (with the automatic MinimumSize a ratio of 15,
   * so Density = (min μ/μ)⁵ stays above 15⁻⁵ = 1.3e-6, vtkODTMesher's
   * default DensityFloor being 1e-6). Range [0, ∞) (refused otherwise).
   */
  vtkSetMacro(MaximumSize, double);
  vtkGetMacro(MaximumSize, double);
  ///@}

  ///@{
  /**
   * Number of grid points along x, y and z (used when SampleSpacing is 0),
   * over the bounding box grown by Margin. Default 64 64 64; each in
   * [2, 1024] (refused otherwise).
   */
  vtkSetVector3Macro(Dimensions, int);
  vtkGetVector3Macro(Dimensions, int);
  ///@}

  ///@{
  /**
   * Grid spacing (the same along every axis), in the input's units: the
   * dimensions then follow from the bounds grown by Margin (grid centred on
   * the box). 0 (the default) uses Dimensions instead. Range [0, ∞) (refused
   * otherwise); grids above 50 million points are refused.
   */
  vtkSetMacro(SampleSpacing, double);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /**
   * Spacing of the dense surface sample whose Voronoi poles give the lfs, in
   * the input's units. Default 0 = automatic: the smallest grid spacing
   * (a 20,000-triangle surface on a 128³ grid gives about 10⁵ samples).
   * Range [0, ∞) (refused otherwise).
   */
  vtkSetMacro(SurfaceSampleSpacing, double);
  vtkGetMacro(SurfaceSampleSpacing, double);
  ///@}

  ///@{
  /**
   * Optional filter of the Voronoi poles by medial-ball angle, in degrees: a
   * pole is used only if the surface normals at the samples on its ball
   * differ by at least this angle. A convex edge of interior dihedral angle
   * φ gives 180° − φ, a thin wall about 180°: 100 stops edges blunter than
   * 80° (a box's right-angle edges) from being refined, and keeps thin walls
   * and sharp wedges. Default 0 (off), range [0, 179] (refused otherwise);
   * values above 109° can lose the centre of round parts.
   */
  vtkSetMacro(MinimumPoleAngle, double);
  vtkGetMacro(MinimumPoleAngle, double);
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

  ///@{
  /**
   * Margin added to the bounding box on each side, as a fraction of its
   * largest extent. Default 0.05, range [0, 1] (refused otherwise).
   */
  vtkSetMacro(Margin, double);
  vtkGetMacro(Margin, double);
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * All the parameters at once, as the core's struct (odtSizingField.h):
   * its member initialisers are this filter's defaults and
   * SizingFieldParameterTable() the properties' ranges (lengths here in the
   * input's units). Values are not clamped: RequestData refuses
   * out-of-range values with an error.
   */
  void SetCoreParameters(const odt::SizingFieldParameters& parameters);
  odt::SizingFieldParameters GetCoreParameters();
  ///@}
#endif

protected:
  vtkODTSizingField();
  ~vtkODTSizingField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are odt::SizingFieldParameters' (set by the constructor).
  double FeatureScale{};
  double Gradation{};
  double MinimumSize{};
  double MaximumSize{};
  int Dimensions[3] = { 0, 0, 0 };
  double SampleSpacing{};
  double SurfaceSampleSpacing{};
  double Margin{};
  double MinimumPoleAngle{};
  double MaximumMemory{};

private:
  vtkODTSizingField(const vtkODTSizingField&) = delete;
  void operator=(const vtkODTSizingField&) = delete;
};
VTK_ABI_NAMESPACE_END

#endif
