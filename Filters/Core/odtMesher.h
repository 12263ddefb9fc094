// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMesher.h
 * @brief The mesh-generation driver: boundary CDT, density sampling, local
 *        ODT by L-BFGS (paper Algorithm 1, steps 2-6).
 *
 * The driver runs stages on a shared state (the points, their density and
 * current triangulation) and reports to a MesherVisitor: progress, the
 * record of every iteration, and a chance to abort. Each stage returns why it
 * stopped (odt::StopReason). Stages:
 *  1. the constrained Delaunay tetrahedralisation of the boundary alone,
 *  2. rejection sampling of the interior points (odtSampler.h),
 *  3. local ODT: L-BFGS on the energy of odtEnergy.h, re-triangulating at
 *     every evaluation. Steiner points TetGen adds (possible with -Y only
 *     inside the domain) become free vertices and L-BFGS restarts with them;
 *     they are counted in MesherResult::steinerPoints.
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

/// Parameters of the mesher, with their defaults.
struct MesherParameters
{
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

  /// Empty when usable, else the reason.
  std::string check() const;
};

/// One row of the convergence history.
struct IterationRecord
{
  int iteration = 0;  ///< counted over the whole run; 0 is the initial state
  int round = 0;      ///< global-optimisation round; 0 for the local phase
  double energy = 0.0;
  double gradientNorm = 0.0;
  int connectivityChanges = 0; ///< vertices whose 1-ring changed since the previous row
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
  std::string error;
  TetMesh mesh;
  std::vector<double> density; ///< ρ at every mesh point
  double energy = 0.0;
  int iterations = 0;
  int evaluations = 0; ///< energy evaluations, i.e. triangulations
  int memoryResets = 0;
  int steinerPoints = 0;
  StopReason stopReason = StopReason::Converged;
  double initialGradientNorm = 0.0;
  double finalGradientNorm = 0.0;
  double initialEnergy = 0.0;
  std::vector<IterationRecord> history;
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

/// Number of vertices whose set of neighbours (1-ring) differs between two
/// triangulations of the same points (the paper's Figure 6(e)).
int CountConnectivityChanges(
  int numberOfPoints, const std::vector<Tetrahedron>& before, const std::vector<Tetrahedron>& after);

} // namespace odt

#endif
