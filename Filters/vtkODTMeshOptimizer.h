// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTMeshOptimizer
 * @brief   Improves an existing tetrahedral mesh (TetGen's, Gmsh's, any
 *          generator's) by Optimal Delaunay Triangulation, keeping its
 *          boundary and its region interfaces exactly.
 *
 * The interior vertices of the input move by the ODT optimiser of the
 * mesher (vtkODTMesher): local L-BFGS or global ODT (Optimizer), then the
 * sliver perturbation and the mesh-improvement stage when they are on. The
 * connectivity is the constrained Delaunay triangulation of the moved
 * points: the first one is TetGen's, of all the input's points with the
 * boundary faces and interfaces as constraints; the persistent mesh then
 * follows every move (odtIncrementalTriangulator.h). See
 * Filters/Core/Volume/odtOptimizeMesh.h for the core.
 *
 * What is kept: the boundary faces (faces used by one tet) and, where the
 * input has a region array (RegionArray, default `RegionId`), the faces
 * between tets of different regions stay as they are, bit for bit: their
 * vertices do not move and the faces are constraints of every
 * triangulation, so every region keeps its volume and shape.
 *
 * Ports:
 * - input 0 (required): vtkUnstructuredGrid of VTK_TETRA cells, positively
 *   oriented (VTK's vertex order). Other cell types are refused (ParaView's
 *   Tetrahedralize filter splits 3D cells into tets; lower-dimensional cells
 *   are removed with Extract Cells By Type); so are inverted or flat tets, a
 *   face of three tets, a non-manifold boundary (tets touching at an edge or
 *   a vertex only), coincident points, overlapping tets and an empty mesh.
 * - input 1 (optional): vtkImageData whose point array (selected with
 *   SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
 *   name), default: the active scalars) is the density ρ, read as the mesher
 *   reads it (cubic B-splines, floored at DensityFloor × max). Without it
 *   ρ ≡ 1.
 * - output 0: vtkUnstructuredGrid of VTK_TETRA cells: first the locked
 *   vertices (on the boundary or an interface, plus interior vertices too
 *   close to either to move) at their input coordinates, in input order,
 *   then the free ones. The input's point arrays are carried over:
 *   copied for vertices that did not move, else interpolated
 *   (barycentrically) in the input tet containing the new position. The
 *   input's cell arrays are carried over from the input tet containing the
 *   new tet's centroid (each new tet lies in one region, so a region array
 *   stays exact). Arrays named as the quality arrays below are replaced.
 * - output 1: vtkTable, the convergence history (as vtkODTMesher's).
 *
 * Output arrays: those of vtkODTMesher (cell RadiusRatio, MinDihedralAngle,
 * MaxDihedralAngle, Volume, Sliver; point Density, BoundaryPoint (1 on the
 * locked vertices); field ODTEnergy, Iterations, StopReason, SteinerPoints,
 * Optimizer, AcceptedRounds, OptimizerEnergy, Delaunay,
 * ImprovementOperations, InsertedPoints, RemovedPoints, LockedSliverInsertions,
 * LockedSliverInsertionDropped,
 * TetsOutsideDihedralTargets and the quality summary), plus field
 * `InputMinDihedralAngle`, `InputMaxDihedralAngle`, `InputMeanRadiusRatio`,
 * `InputSliversBelow10`, `InputSliversBelow20` (the input's quality, to
 * compare at a glance), `BoundaryFaces`, `InterfaceFaces`,
 * `LockedInteriorVertices` and `UnusedPoints` (input points no tet uses:
 * left out).
 *
 * Parameters: each setter below states its default and range; both come
 * from odt::MeshOptimizerParameters (MeshOptimizerParameterTable(): the
 * mesher's entries of the same names, with QualityImprovement on), which
 * the ParaView XML and odtmesh follow.
 *
 * @warning Setters do not clamp: a value outside its range makes RequestData
 * fail with an error naming the property.
 *
 * @warning Bad input (see input 0) gives a vtkErrorMacro message and an empty
 * output; it never throws into the host application.
 *
 * @warning Long runs report progress and stop at the next iteration when
 * AbortExecute is set, returning the valid mesh reached so far.
 *
 * @sa
 * vtkODTMesher (meshes a surface with the same optimiser),
 * vtkODTSizingField (a density grid for input 1),
 * vtkODTMeshWriter (the output in FEM formats),
 * vtkMeshQuality;
 * docs/algorithm.md
 */
#ifndef vtkODTMeshOptimizer_h
#define vtkODTMeshOptimizer_h

#include "vtkFiltersODTModule.h" // for export macro, VTK_ABI_NAMESPACE_BEGIN
#include "vtkUnstructuredGridAlgorithm.h"

#include <string> // for RegionArray

namespace odt
{
struct MeshOptimizerParameters;
}

VTK_ABI_NAMESPACE_BEGIN
class VTKFILTERSODT_EXPORT vtkODTMeshOptimizer : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkODTMeshOptimizer* New();
  vtkTypeMacro(vtkODTMeshOptimizer, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The optimisers (as vtkODTMesher's).
  enum OptimizerType
  {
    AVV = 0,
    LBFGS = 1,
    GLOBAL_ODT = 2
  };

  ///@{
  /**
   * The optimiser: AVV, LBFGS or GLOBAL_ODT (default: L-BFGS, then
   * simulated-annealing rounds, paper Algorithm 2), as
   * vtkODTMesher::SetOptimizer. Range [AVV, GLOBAL_ODT].
   */
  vtkSetMacro(Optimizer, int);
  vtkGetMacro(Optimizer, int);
  void SetOptimizerToAVV() { this->SetOptimizer(AVV); }
  void SetOptimizerToLBFGS() { this->SetOptimizer(LBFGS); }
  void SetOptimizerToGlobalODT() { this->SetOptimizer(GLOBAL_ODT); }
  ///@}

  ///@{
  /**
   * Iterations of the local phase (L-BFGS or AVV). Default 200, range
   * [0, ∞).
   */
  vtkSetMacro(MaxIterations, int);
  vtkGetMacro(MaxIterations, int);
  ///@}

  ///@{
  /**
   * Relative gradient tolerance of L-BFGS (relative to the input's gradient
   * norm). Default 1e-3, range [0, 1].
   */
  vtkSetMacro(GradientTolerance, double);
  vtkGetMacro(GradientTolerance, double);
  ///@}

  ///@{
  /**
   * Seed of the random choices (global ODT's perturbations, the sliver
   * perturbation's); the same seed gives the same mesh. Default 0, range
   * [0, VTK_INT_MAX].
   */
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// L-BFGS correction pairs. Default 7, range [1, 100].
  vtkSetMacro(LBFGSMemory, int);
  vtkGetMacro(LBFGSMemory, int);
  ///@}

  ///@{
  /**
   * Threads of the energy, its gradient and the triangulation tests; 0 uses
   * all cores. The mesh and the convergence history do not depend on it.
   * Default 0, range [0, 1024].
   */
  vtkSetMacro(NumberOfThreads, int);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Memory limit in MB: a run whose peak memory, estimated from the mesh's
   * size (odtMemory.h), is larger is refused with an error before anything
   * is allocated. 0 (default) = the memory available when the run starts.
   * Range [0, ∞).
   */
  vtkSetMacro(MaximumMemory, double);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  ///@{
  /// GLOBAL_ODT: annealing rounds. Default 20, range [0, ∞).
  vtkSetMacro(GlobalRounds, int);
  vtkGetMacro(GlobalRounds, int);
  ///@}

  ///@{
  /// GLOBAL_ODT: L-BFGS iterations per round. Default 20, range [1, ∞).
  vtkSetMacro(IterationsPerRound, int);
  vtkGetMacro(IterationsPerRound, int);
  ///@}

  ///@{
  /// GLOBAL_ODT: L-BFGS iterations after the last round. Default 30, range
  /// [0, ∞).
  vtkSetMacro(FinalIterations, int);
  vtkGetMacro(FinalIterations, int);
  ///@}

  ///@{
  /// GLOBAL_ODT: largest random move, a fraction of the mean edge length.
  /// Default 0.2, range (0, 1].
  vtkSetMacro(PerturbationScale, double);
  vtkGetMacro(PerturbationScale, double);
  ///@}

  ///@{
  /// GLOBAL_ODT: initial temperature relative to the first local minimum's
  /// energy. Default 2.5e-7, range [0, ∞).
  vtkSetMacro(Temperature, double);
  vtkGetMacro(Temperature, double);
  ///@}

  ///@{
  /// GLOBAL_ODT: temperature factor after a rejected round. Default 0.9,
  /// range (0, 1].
  vtkSetMacro(CoolingFactor, double);
  vtkGetMacro(CoolingFactor, double);
  ///@}

  ///@{
  /// The sliver perturbation after the optimiser. Default on.
  vtkSetMacro(SliverPerturbation, bool);
  vtkGetMacro(SliverPerturbation, bool);
  vtkBooleanMacro(SliverPerturbation, bool);
  ///@}

  ///@{
  /// Its dihedral-angle bound, degrees (also the `Sliver` array's). Default
  /// 15, range (0, 60].
  vtkSetMacro(SliverAngleBound, double);
  vtkGetMacro(SliverAngleBound, double);
  ///@}

  ///@{
  /// Its round budget. Default 60, range [0, ∞).
  vtkSetMacro(SliverRounds, int);
  vtkGetMacro(SliverRounds, int);
  ///@}

  ///@{
  /// Lower bound of the density, relative to its maximum. Default 1e-6,
  /// range [1e-12, 1].
  vtkSetMacro(DensityFloor, double);
  vtkGetMacro(DensityFloor, double);
  ///@}

  ///@{
  /**
   * The mesh-improvement stage after the optimiser (odtImproveMesh.h: edge
   * and multi-face removal, smoothing, contraction, insertion towards the
   * dihedral targets); the boundary and the interfaces are kept exactly
   * whatever it does. The output is then no longer Delaunay in general
   * (field `Delaunay`). Default on.
   */
  vtkSetMacro(QualityImprovement, bool);
  vtkGetMacro(QualityImprovement, bool);
  vtkBooleanMacro(QualityImprovement, bool);
  ///@}

  ///@{
  /// The smallest dihedral angle the improvement aims at, degrees. Default
  /// 30, range (0, 70] (the regular tetrahedron has 70.53°).
  vtkSetMacro(MinimumDihedralTarget, double);
  vtkGetMacro(MinimumDihedralTarget, double);
  ///@}

  ///@{
  /// The largest dihedral angle the improvement aims at, degrees. Default
  /// 135, range (90, 180).
  vtkSetMacro(MaximumDihedralTarget, double);
  vtkGetMacro(MaximumDihedralTarget, double);
  ///@}

  ///@{
  /// Improvement passes per objective. Default 8, range [0, ∞).
  vtkSetMacro(ImprovementPasses, int);
  vtkGetMacro(ImprovementPasses, int);
  ///@}

  ///@{
  /**
   * The cell array of input 0 whose values name the regions (any numbers,
   * one component): the faces between tets of different values are kept
   * like the boundary. Default "RegionId"; when the input has no array of
   * that name the mesh is one region; another name that the input lacks is
   * an error. Empty: one region.
   */
  vtkSetStdStringFromCharMacro(RegionArray);
  vtkGetCharFromStdStringMacro(RegionArray);
  ///@}

  /**
   * Set the density grid (input port 1). Equivalent to
   * SetInputConnection(1, port).
   */
  void SetDensityConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

#ifndef __VTK_WRAP__
  ///@{
  /**
   * All the parameters at once, as the core's struct (odtOptimizeMesh.h):
   * its defaults are this filter's, its table the properties' ranges.
   */
  void SetCoreParameters(const odt::MeshOptimizerParameters& parameters);
  odt::MeshOptimizerParameters GetCoreParameters();
  ///@}
#endif

protected:
  vtkODTMeshOptimizer();
  ~vtkODTMeshOptimizer() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are odt::MeshOptimizerParameters' (set by the constructor).
  int Optimizer{};
  int MaxIterations{};
  double GradientTolerance{};
  int RandomSeed{};
  int LBFGSMemory{};
  int NumberOfThreads{};
  double MaximumMemory{};
  int GlobalRounds{};
  int IterationsPerRound{};
  int FinalIterations{};
  double PerturbationScale{};
  double Temperature{};
  double CoolingFactor{};
  bool SliverPerturbation{};
  double SliverAngleBound{};
  int SliverRounds{};
  double DensityFloor{};
  bool QualityImprovement{};
  double MinimumDihedralTarget{};
  double MaximumDihedralTarget{};
  int ImprovementPasses{};
  std::string RegionArray = "RegionId";

private:
  vtkODTMeshOptimizer(const vtkODTMeshOptimizer&) = delete;
  void operator=(const vtkODTMeshOptimizer&) = delete;
};
VTK_ABI_NAMESPACE_END

#endif
