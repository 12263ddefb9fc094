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
  /// TetGen itself failed (self-intersecting or degenerate boundary, ...).
  Failed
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
};

/**
 * From-scratch constrained Delaunay tetrahedralisation by TetGen 1.5
 * (switches -pYQ: PLC, boundary preserved without Steiner points on it,
 * quiet). TetGen's fatal errors (thrown as int from terminatetetgen) are
 * caught and turned into TriangulationStatus::Failed with TetGen's reason;
 * odtTetGenTerminate.cxx replaces TetGen 1.5's terminatetetgen(), whose
 * double free would otherwise crash the process before the catch.
 *
 * A free point within 1e-3 mean boundary edge lengths of a boundary triangle
 * is refused (PointRejected) before TetGen sees it: recovering a boundary
 * face that a point (nearly) lies on fails in recoverfacebyflips, and that
 * failure path of Debian's TetGen 1.5 double-frees its memory pools (a crash
 * that no catch can stop). The optimiser keeps points 10 times farther away
 * (odtBoundaryGuard.h), so this only guards against misuse.
 */
class TetGenTriangulator : public Triangulator
{
public:
  explicit TetGenTriangulator(const std::vector<Triangle>& boundaryTriangles, int numberOfBoundaryPoints);
  TriangulationResult Triangulate(const std::vector<Vec3>& points) override;

  /// The clearance below which free points are refused, relative to the
  /// mean boundary edge length.
  static constexpr double SafetyMargin = 1e-3;

private:
  std::vector<Triangle> Triangles;
  int NumberOfBoundaryPoints;
  std::unique_ptr<BoundaryGuard> Safety; ///< built from the first call's boundary points
};

/// Text for TetGen's terminatetetgen() codes.
std::string TetGenErrorMessage(int code);

} // namespace odt

#endif
