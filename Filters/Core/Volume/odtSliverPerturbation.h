// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSliverPerturbation.h
 * @brief Sliver perturbation post-process (Tournois, Srinivasan, Alliez 2009):
 *        move free vertices of slivers until every tetrahedron with a free
 *        vertex has all its dihedral angles above a bound.
 *
 * A round: for the tets whose smallest dihedral angle is below the bound and
 * that have a free (non-boundary) vertex, worst first, one free vertex per
 * sliver is chosen so that no two chosen vertices are neighbours (their moves
 * are then nearly independent). Each chosen vertex is moved by one of the
 * perturbation rules of Tournois et al., rotating with the round:
 *  - along the gradient of the sliver's squared circumradius (grow its
 *    circumsphere: the sliver is flipped away),
 *  - along the gradient of its volume (away from the opposite face),
 *  - a random direction (the last resort),
 * by a step of 5% to 30% of the vertex's mean edge length, kept inside the
 * domain by the BoundaryGuard. All moves of the round are re-triangulated in
 * one constrained Delaunay triangulation (batching: not one per move). A move
 * is kept only if the smallest dihedral angle around the moved vertex got
 * better; the others are undone and the kept ones re-triangulated. A round
 * that would increase the number of slivers is undone entirely. So the output
 * is always the constrained Delaunay triangulation of its vertices, and the
 * boundary vertices never move.
 *
 * Work is bounded: at most `maxRounds` rounds of at most two triangulations
 * each. Tets whose four vertices are all on the boundary cannot be fixed by
 * moving free vertices; they are counted apart (`lockedSlivers`).
 */
#ifndef odtSliverPerturbation_h
#define odtSliverPerturbation_h

#include "odtBoundaryGuard.h"
#include "odtDensity.h"
#include "odtLBFGS.h"
#include "odtTriangulator.h"
#include "odtTypes.h"
#include "odtVisitor.h"

#include <cstdint>
#include <string>
#include <vector>

namespace odt
{

struct SliverParameters
{
  /// Smallest acceptable dihedral angle, degrees. Default 15, range (0, 60].
  double angleBound = 15.0;
  /// Round budget (each at most two triangulations). Default 60, range [0, ∞).
  int maxRounds = 60;
  /// Seed of the random last-resort moves. Default 0.
  std::uint64_t randomSeed = 0;

  /// Empty when usable, else the reason.
  std::string check() const;
};

struct SliverOutcome
{
  StopReason reason = StopReason::Converged; ///< Converged: no fixable sliver left
  int rounds = 0;
  int movesTried = 0;
  int movesKept = 0;
  int slivers = 0;       ///< tets below the bound with a free vertex, at the end
  int lockedSlivers = 0; ///< tets below the bound whose 4 vertices are on the boundary
  double seconds = 0.0;
};

/**
 * Perturbs the free vertices (index >= mesh.numberOfBoundaryPoints) of
 * `mesh` in place; `density` (ρ per point) is updated for moved points.
 * `visitor` (may be null) gets the progress (rounds over maxRounds) and is
 * polled once per round (ShouldAbort: StopReason::Aborted).
 */
SliverOutcome PerturbSlivers(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  Triangulator& triangulator, const BoundaryGuard& guard, const SliverParameters& parameters,
  Visitor* visitor = nullptr);

class IncrementalTriangulator;

/**
 * The same post-process on the persistent mesh of an incremental
 * triangulator (odtIncrementalTriangulator.h), which the driver uses by
 * default: slivers worst first, and for each a free vertex (rotating with
 * the round) whose candidate moves (the same rules and steps) are scored
 * with its connectivity kept, then tried on the true constrained Delaunay
 * triangulation, repaired around that vertex only
 * (IncrementalTriangulator::MoveVertex): the best four first, the others
 * only when none of those helps. The best move that
 * raises the smallest dihedral angle of the vertex's star and of the tets
 * the move made is kept; the others are undone. A sliver for which four
 * rounds found no improving move is given up. Stops when no sliver with a
 * free vertex is left, after `maxRounds` rounds, after three rounds in a
 * row that did not lower the number of slivers, or after 8 trial moves per
 * free vertex in all. `mesh` must be the
 * triangulator's last result (it is synchronised first, a no-op then) and
 * is read back from it.
 */
SliverOutcome PerturbSliversLocally(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  IncrementalTriangulator& triangulator, const BoundaryGuard& guard, const SliverParameters& parameters,
  Visitor* visitor = nullptr);

/// The perturbation rules' first direction for the vertex in `slot` of the
/// tet with `corners`: the gradient of the squared circumradius R² at it
/// (grow the circumsphere: flip the sliver away), by central differences of
/// step 1e-7·meanEdge, unnormalised (2h·∇R²). Shared with the local
/// relocation (odtSliverRelocation.cxx).
Vec3 CircumradiusGrowth(const Vec3 corners[4], int slot, double meanEdge);

} // namespace odt

#endif
