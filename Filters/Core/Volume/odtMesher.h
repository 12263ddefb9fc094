// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMesher.h
 * @brief The mesh-generation driver: boundary CDT, density sampling, then one
 *        of three optimisers: local ODT by L-BFGS (paper Algorithm 1), global
 *        ODT (Algorithm 2) or the AVV baseline (eq. 2.3, section 2.3).
 *
 * The driver runs stages on a shared state (the free points, their density
 * and current triangulation) and reports to a MesherVisitor: progress, the
 * record of every iteration, and a chance to abort. Each stage returns why it
 * stopped (odt::StopReason). Stages:
 *  1. the constrained Delaunay tetrahedralisation of the boundary alone;
 *  2. rejection sampling of the interior points (odtSampler.h);
 *  3. the optimiser:
 *     - LBFGS: L-BFGS on the energy of odtEnergy.h, re-triangulating at every
 *       evaluation, trial points kept inside the domain (odtBoundaryGuard.h);
 *     - GlobalODT: LBFGS, then `globalRounds` rounds of simulated annealing:
 *       every free vertex is moved along a random direction by up to
 *       perturbationScale × the mean length of its edges, `iterationsPerRound`
 *       L-BFGS iterations follow, and the round's result is accepted if its
 *       energy E* is lower than the current E, or with probability
 *       exp((E − E*)/(T·E₀)); on rejection T ← coolingFactor·T. The
 *       temperature is relative to E₀, the energy of the first local
 *       minimum, so the same settings behave the same at any scale of the
 *       domain or the density (the paper's absolute T = 1e-4 at E ≈ 403, its
 *       Figure 6 model, is T = 2.5e-7 here). The best state seen is kept, and
 *       `finalIterations` L-BFGS iterations run from it;
 *     - AVV: every free vertex moves to the ρ-weighted average of its incident
 *       circumcentres, Σ|τ|_ρ c_τ / Σ|τ|_ρ with |τ|_ρ = |τ|·mean(ρ), computed
 *       from the determinant form |τ|·c_τ (no division by |τ|); the same
 *       stopping rule as L-BFGS (relative gradient norm or iteration limit).
 *  4. optionally, sliver perturbation (odtSliverPerturbation.h).
 *  Steiner points TetGen adds (possible with -Y only inside the domain)
 *  become free vertices and the stage restarts with them; they are counted in
 *  MesherResult::steinerPoints.
 * All coordinates are normalised (odt::Normalisation); the caller maps back.
 */
#ifndef odtMesher_h
#define odtMesher_h

#include "odtDensity.h"
#include "odtLBFGS.h"
#include "odtTriangulator.h"
#include "odtTypes.h"

#include <cstdint>
#include <string>
#include <vector>

namespace odt
{

/// The optimiser run after the initial sampling.
enum class Optimizer
{
  AVV,      ///< averaged Voronoi vertices (Alliez et al. 2005), the baseline
  LBFGS,    ///< local ODT, paper Algorithm 1
  GlobalODT ///< L-BFGS + simulated annealing, paper Algorithm 2
};

const char* ToString(Optimizer optimizer);

/// Parameters of the mesher, with their defaults.
struct MesherParameters
{
  /// Which optimiser runs. Default GlobalODT.
  Optimizer optimizer = Optimizer::GlobalODT;
  /// Free points sampled inside. 0: the boundary's CDT alone. Default 1000.
  int numberOfInteriorPoints = 1000;
  /// L-BFGS iteration budget. Default 200, range [0, ∞).
  int maxIterations = 200;
  /// Stop when ‖∇E‖ ≤ gradientTolerance·‖∇E(X⁽⁰⁾)‖. Default 1e-3, range [0, 1].
  double gradientTolerance = 1e-3;
  /// Seed of the interior sampling. Default 0.
  std::uint64_t randomSeed = 0;
  /// L-BFGS memory. Default 7, range [1, 100].
  int lbfgsMemory = 7;
  /// Largest coordinate change on the first L-BFGS step after a (re)start,
  /// as a fraction of the mean spacing (V/N)^(1/3). Default 0.1, range (0, 1].
  double initialStepFraction = 0.1;

  /// GlobalODT: annealing rounds M. Default 20, range [0, ∞).
  int globalRounds = 20;
  /// GlobalODT: L-BFGS iterations per round. Default 20, range [1, ∞).
  int iterationsPerRound = 20;
  /// GlobalODT: L-BFGS iterations after the last round, from the best state.
  /// Default 30, range [0, ∞).
  int finalIterations = 30;
  /// GlobalODT: largest perturbation of a vertex, as a fraction of the mean
  /// length of its edges. Default 0.2 (the paper's), range (0, 1].
  double perturbationScale = 0.2;
  /// GlobalODT: initial temperature relative to the first local minimum's
  /// energy. Default 2.5e-7 (the paper's 1e-4 at E ≈ 403), range [0, ∞).
  double temperature = 2.5e-7;
  /// GlobalODT: T ← coolingFactor·T after a rejected round. Default 0.9,
  /// range (0, 1].
  double coolingFactor = 0.9;

  /// Run the sliver perturbation post-process (odtSliverPerturbation.h)
  /// after the optimiser. Default false in the core (vtkODTMesher: true).
  bool sliverPerturbation = false;
  /// Its dihedral-angle bound in degrees. Default 15, range (0, 60].
  double sliverAngleBound = 15.0;
  /// Its round budget. Default 60, range [0, ∞).
  int sliverRounds = 60;

  /// Empty when usable, else the reason.
  std::string check() const;
};

/// One row of the convergence history.
struct IterationRecord
{
  int iteration = 0;  ///< counted over the whole run; 0 is the initial state
  /// 0 for the initial local phase (and AVV); 1..M for the annealing rounds;
  /// M + 1 for the final L-BFGS iterations of GlobalODT.
  int round = 0;
  double energy = 0.0;
  double gradientNorm = 0.0;
  int connectivityChanges = 0; ///< vertices whose incident tets changed since the previous row
  /// Rows of an annealing round: whether the round's result was accepted.
  /// Other rows: true.
  bool accepted = true;
  double seconds = 0.0; ///< since the start of GenerateMesh
};

class MesherVisitor
{
public:
  virtual ~MesherVisitor() = default;
  /// fraction in [0, 1] of the whole run.
  virtual void OnProgress(double /*fraction*/, const char* /*stage*/) {}
  virtual void OnIteration(const IterationRecord& /*record*/) {}
  /// Polled between iterations; true stops the run with StopReason::Aborted.
  virtual bool ShouldAbort() { return false; }
};

struct MesherResult
{
  /// Empty on success; otherwise why no mesh was produced (mesh is empty).
  /// An abort before the optimisation started (while sampling) is not an
  /// error: stopReason is Aborted and the mesh is empty.
  std::string error;
  TetMesh mesh;
  std::vector<double> density; ///< ρ at every mesh point
  double energy = 0.0;
  int iterations = 0;
  int evaluations = 0; ///< energy evaluations, i.e. triangulations
  int memoryResets = 0;
  int steinerPoints = 0;
  /// Samplings of the interior points thrown away because TetGen could not
  /// triangulate them with the boundary (each new one keeps farther from it).
  int resamplings = 0;
  StopReason stopReason = StopReason::Converged;
  double initialGradientNorm = 0.0;
  double finalGradientNorm = 0.0;
  double initialEnergy = 0.0;
  std::vector<IterationRecord> history;
  int acceptedRounds = 0; ///< GlobalODT rounds whose result was accepted
  double localEnergy = 0.0; ///< GlobalODT: energy of the first local minimum
  /// Energy at the end of the optimiser, before sliver perturbation (energy
  /// is that of the output mesh).
  double optimizerEnergy = 0.0;
  /// Sliver perturbation: rounds run, moves kept, tets below the bound with
  /// a free vertex left, tets below the bound with 4 boundary vertices, time.
  int sliverRounds = 0;
  int sliverMovesKept = 0;
  int slivers = 0;
  int lockedSlivers = 0;
  double sliverSeconds = 0.0;
  double seconds = 0.0;
  double triangulationSeconds = 0.0; ///< time spent inside the Triangulator
};

/**
 * Mesh the domain bounded by `boundary` (normalised coordinates, closed,
 * oriented, validated by CheckAndRepairSurface). `triangulator` may be null
 * (TetGen is used). Never throws; on failure `result.error` says why.
 */
void GenerateMesh(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, MesherVisitor* visitor = nullptr, Triangulator* triangulator = nullptr);

/// Number of vertices whose 1-ring (set of incident tetrahedra) differs
/// between two triangulations of the same points (the paper's Figure 6(e)).
int CountConnectivityChanges(
  int numberOfPoints, const std::vector<Tetrahedron>& before, const std::vector<Tetrahedron>& after);

} // namespace odt

#endif
