// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTriangulator.h
 * @brief The one interface behind which the (constrained) Delaunay
 *        re-triangulation lives.
 *
 * Re-triangulating the current points is the bottleneck of ODT: it happens at
 * every energy evaluation. Everything else in the core talks to it only
 * through odt::Triangulator, so that an incremental, flip-based update can
 * replace the from-scratch TetGen call without touching the optimiser.
 */
#ifndef odtTriangulator_h
#define odtTriangulator_h

#include "odtBoundaryGuard.h"
#include "odtTypes.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace odt
{

/// Outcome of one triangulation.
enum class TriangulationStatus
{
  Ok,
  /// Some free point lies outside the domain or on top of another point:
  /// TetGen dropped it. The configuration is not a valid mesh of the points.
  PointRejected,
  /// TetGen itself failed (self-intersecting or degenerate boundary, a
  /// crash or an endless loop on this configuration, ...).
  Failed,
  /// The call was stopped on request (abort) before it finished.
  Stopped
};

struct TriangulationResult
{
  TriangulationStatus status = TriangulationStatus::Failed;
  /// Positively oriented tetrahedra on the input point indices, then on the
  /// Steiner points (indices >= number of input points).
  std::vector<Tetrahedron> tets;
  /// Points TetGen had to add to recover the boundary (rare with -Y: only
  /// inside the domain). Appended after the input points.
  std::vector<Vec3> steinerPoints;
  std::string message;
};

class IncrementalTriangulator;

class Triangulator
{
public:
  virtual ~Triangulator() = default;

  /// A triangulator that keeps its mesh between calls
  /// (odtIncrementalTriangulator.h) returns itself, so stages can move single
  /// vertices and read the mesh; others return null.
  virtual IncrementalTriangulator* GetIncremental() { return nullptr; }

  /**
   * Constrained Delaunay tetrahedralisation of `points` whose first
   * `boundary.points.size()` entries are the boundary vertices (the same as
   * in `boundary`, which gives the constraining triangles); the rest are
   * free points inside the domain. Never throws.
   */
  virtual TriangulationResult Triangulate(const std::vector<Vec3>& points) = 0;

  /**
   * Polled (about ten times a second) while TetGen tetrahedralises the
   * boundary alone (a call with no free points, the one long call before an
   * optimisation); false stops it with TriangulationStatus::Stopped. The
   * optimisation's calls are not interrupted: an interrupted evaluation
   * would leave the optimiser without a mesh; abort is polled between its
   * iterations instead.
   */
  void SetKeepGoing(std::function<bool()> keepGoing) { this->KeepGoing = std::move(keepGoing); }

protected:
  std::function<bool()> KeepGoing;
};

/**
 * From-scratch constrained Delaunay tetrahedralisation by TetGen 1.5
 * (switches -pYQ: PLC, boundary preserved without Steiner points on it,
 * quiet), with the PLC of detail::SetTetGenFacets (cavities removed by
 * their hole points; disjoint bodies are all kept, TetGen only carves the
 * space connected to the outside).
 * Every call goes through detail::CallTetGen (odtTetGenCall.h): it
 * runs in a child process with a time limit, so TetGen's errors, failed
 * assertions, crashes and endless loops all become TriangulationStatus::Failed
 * with a reason, never the end of the host.
 *
 * A free point closer than MinimumClearance to a boundary triangle is
 * refused (PointRejected) before TetGen sees it: TetGen's coplanarity
 * tolerance (-T, 1e-8 of the bounding box) would take it for a point on the
 * face, whose recovery then fails. That is the only geometric refusal: a
 * configuration TetGen cannot handle otherwise fails in TetGen, harmlessly.
 * The sampler keeps ten times that distance (odtSampler.h) and the
 * optimiser never moves a point closer to the boundary than it started
 * (odtBoundaryGuard.h), so sampled and optimised points are never refused
 * for their clearance.
 *
 * Time limit: the first call gets DefaultTetGenTimeLimit of its size; later
 * calls TimeLimitFactor × the slowest successful call per point so far times
 * their size, at least MinimumTimeLimit seconds (a configuration on which
 * TetGen loops is given up after a bounded time instead of minutes).
 */
class TetGenTriangulator : public Triangulator
{
public:
  /// `holes`: one point inside each cavity of the domain (the hole points
  /// of SurfaceNesting::HolePoints()); none for a domain without cavities.
  TetGenTriangulator(const std::vector<Triangle>& boundaryTriangles, int numberOfBoundaryPoints,
    const std::vector<Vec3>& holes = {});
  TriangulationResult Triangulate(const std::vector<Vec3>& points) override;

  /// Free points closer than this to the boundary are refused (unit-box
  /// units, i.e. relative to the largest extent of the domain): TetGen's
  /// default -T tolerance.
  static constexpr double MinimumClearance = 1e-8;
  /// Later calls may take this many times the slowest call so far (per point).
  static constexpr double TimeLimitFactor = 25.0;
  /// ... and at least this many seconds.
  static constexpr double MinimumTimeLimit = 5.0;

  /// The scale of the clearance probes of IncrementalTriangulator (whose
  /// caches skip distance queries for vertices that moved less than the
  /// clearance found), relative to the mean boundary edge length.
  static constexpr double ClearanceProbeScale = 1e-3;

private:
  std::vector<Triangle> Triangles;
  std::vector<Vec3> Holes;
  int NumberOfBoundaryPoints;
  std::unique_ptr<BoundaryGuard> Safety; ///< built from the first call's boundary points
  double SecondsPerPoint = 0.0; ///< slowest successful call so far, per point
};

/// Text for TetGen's terminatetetgen() codes.
std::string TetGenErrorMessage(int code);

} // namespace odt

#endif
