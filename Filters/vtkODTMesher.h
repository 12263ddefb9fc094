// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTMesher
 * @brief   Graded tetrahedral mesh of a closed surface by Optimal Delaunay
 *          Triangulation (Chen, Wang, Levy, Liu, Sun 2014).
 *
 * vtkODTMesher fills the volume enclosed by a closed triangle surface with
 * tetrahedra whose size follows a density ρ, and optimises the interior
 * vertices by minimising the weighted ODT energy (paper eq. 2.5) with L-BFGS
 * (paper Algorithm 1). The boundary vertices and triangles are kept exactly:
 * they are the boundary of the output.
 *
 * Ports:
 * - input 0 (required): vtkPolyData, a closed, manifold, self-intersection
 *   free triangle surface. Polygons are triangulated and coincident points
 *   merged first. An inconsistently oriented surface is re-oriented (with a
 *   warning); inward-facing surfaces are flipped.
 * - input 1 (optional): vtkImageData whose point scalar array (selected with
 *   SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 *   name), default: the active scalars) is the density ρ. It is read through
 *   trivariate cubic B-spline interpolation (vtkImageBSplineCoefficients +
 *   vtkImageBSplineInterpolator). Values are clamped below to
 *   DensityFloor × max(ρ); outside the grid the nearest grid value is used and
 *   a warning says how much of the domain the grid misses. Without this port
 *   ρ ≡ 1.
 * - output 0: vtkUnstructuredGrid of VTK_TETRA cells. The first points are the
 *   input surface's (merged) points in their order, then the interior points.
 *
 * Output arrays:
 * - cell `RadiusRatio`: 3·r/R (inradius r, circumradius R); 1 for the regular
 *   tetrahedron, 0 for a degenerate one. Computed by Verdict (vtkMeshQuality
 *   RadiusRatio, which is R/(3r)) and inverted.
 * - cell `MinDihedralAngle`, `MaxDihedralAngle`: in degrees; the regular
 *   tetrahedron has 70.53° for both. The minimum is Verdict's tet MinAngle;
 *   Verdict has no maximum, which comes from the same formula in the core.
 * - cell `Volume`: signed volume in the input's units (Verdict); positive.
 * - point `Density`: ρ at the vertex (after clamping).
 * - point `BoundaryPoint`: 1 for the locked input surface vertices, else 0.
 * - field `ODTEnergy`: final energy in the input's units (see odtEnergy.h for
 *   the exact quadrature), `Iterations`: L-BFGS iterations done,
 *   `StopReason`: why the optimiser stopped (a string), `SteinerPoints`:
 *   number of points TetGen added (kept as free vertices).
 *
 * Bad input (open, non-manifold or self-intersecting surface, empty input,
 * non-finite coordinates, a missing or invalid density array, a density grid
 * that does not overlap the domain, TetGen failures) gives a vtkErrorMacro
 * message and an empty output; it never throws into the host application.
 * Long runs report progress and stop at the next iteration when
 * AbortExecute is set, returning the (valid) mesh reached so far.
 */
#ifndef vtkODTMesher_h
#define vtkODTMesher_h

#include "vtkFiltersODTModule.h" // for export macro
#include "vtkUnstructuredGridAlgorithm.h"

class VTKFILTERSODT_EXPORT vtkODTMesher : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkODTMesher* New();
  vtkTypeMacro(vtkODTMesher, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Number of interior (free) points sampled inside the surface with
   * probability proportional to ρ. 0 gives the constrained Delaunay
   * tetrahedralisation of the boundary alone. Default 1000, range
   * [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(NumberOfInteriorPoints, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfInteriorPoints, int);
  ///@}

  ///@{
  /**
   * Maximum number of L-BFGS iterations (each one re-triangulates). 0 keeps
   * the random initial points. Default 200, range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(MaxIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Relative gradient tolerance: L-BFGS stops when ‖∇E‖ ≤ GradientTolerance ×
   * ‖∇E(X⁽⁰⁾)‖, the gradient norm of the initial random points. Being
   * relative, it does not depend on the units or the density scale.
   * Default 1e-3, range [0, 1].
   */
  vtkSetClampMacro(GradientTolerance, double, 0.0, 1.0);
  vtkGetMacro(GradientTolerance, double);
  ///@}

  ///@{
  /**
   * Seed of the random sampling of the interior points. The same seed gives
   * the same mesh. Default 0, range [0, VTK_INT_MAX].
   */
  vtkSetClampMacro(RandomSeed, int, 0, VTK_INT_MAX);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /**
   * Lower bound of the density, relative to the maximum of the density grid:
   * interpolated values below DensityFloor × max(ρ) are raised to it (cubic
   * B-splines can undershoot, and ρ must stay positive). Default 1e-6, range
   * [1e-12, 1].
   */
  vtkSetClampMacro(DensityFloor, double, 1e-12, 1.0);
  vtkGetMacro(DensityFloor, double);
  ///@}

  ///@{
  /**
   * Number of L-BFGS correction pairs kept (the memory m of L-BFGS).
   * Default 7, range [1, 100].
   */
  vtkSetClampMacro(LBFGSMemory, int, 1, 100);
  vtkGetMacro(LBFGSMemory, int);
  ///@}

  /**
   * Set the density grid (input port 1). Equivalent to
   * SetInputConnection(1, port).
   */
  void SetDensityConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

protected:
  vtkODTMesher();
  ~vtkODTMesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfInteriorPoints = 1000;
  int MaxIterations = 200;
  double GradientTolerance = 1e-3;
  int RandomSeed = 0;
  double DensityFloor = 1e-6;
  int LBFGSMemory = 7;

private:
  vtkODTMesher(const vtkODTMesher&) = delete;
  void operator=(const vtkODTMesher&) = delete;
};

#endif
