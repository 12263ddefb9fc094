// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtIncrementalTriangulator.h
 * @brief The constrained Delaunay triangulation kept up to date by relocating
 *        vertices instead of rebuilding it: the same odt::Triangulator
 *        interface, so the optimisers do not change.
 *
 * Why: ODT re-triangulates at every energy evaluation, yet from one
 * evaluation to the next only about 1% of the tets change (the cube's
 * convergence history: 492 of 46,500 per iteration on average, 60 of 395
 * iterations change nothing). The first call builds the mesh with TetGen
 * (odtTetrahedralization.h holds it, with adjacency and the boundary
 * triangles as constrained faces); later calls with the same points moved
 * relocate them:
 *  1. Certified skip. Every vertex carries a tolerance (odtRelocationTolerance.h):
 *     a vertex whose move from its reference position is below it cannot
 *     change any orientation or in-sphere sign, so it is moved with no test.
 *  2. Orientation check. The other moved vertices are moved and every tet
 *     of their stars is tested with exact orient3d. A vertex whose move
 *     inverts (or flattens) a tet is put back for now, and so on until no
 *     tet is inverted (putting all back gives the previous, valid mesh).
 *  3. Flip repair (odtDelaunayRepair.h) from the faces of the moved stars:
 *     2-3, 3-2 and 4-4 flips with exact in-sphere tests; constrained faces
 *     are never flipped.
 *  4. The vertices put back are then moved one at a time: stepwise along
 *     their path (to half-way to the first tet that would invert, flips,
 *     again); if that does not reach the target, the small region around
 *     the vertex's star and its target is re-triangulated by a guarded
 *     TetGen call on that region's faces, then flips on its boundary. Faces
 *     left non-Delaunay by the flips ("stuck") get the same local
 *     re-triangulation. Only if that fails, or when so many vertices
 *     inverted that it would cost more than a rebuild, TetGen rebuilds the
 *     whole mesh. Each kind of fallback is counted (GetStatistics()).
 *  5. The tolerances of the vertices whose tests changed are renewed.
 * The result is the constrained Delaunay triangulation of the points (and of
 * the Steiner points the mesh already has), which is what TetGen builds from
 * them, up to the choice among co-spherical ties. Where no constrained
 * Delaunay triangulation with robustly positive tets exists (the Delaunay
 * tet of the four corners of a planar boundary quad is flat; curved and
 * non-convex boundaries), the faces no flip can make Delaunay are kept, as
 * TetGen's own output keeps them (measured: 404 such faces in TetGen's CDT of
 * the torus with 600 points; its flips would make flat tets); such a face
 * away from the boundary first gets a local re-triangulation. After a full
 * rebuild the same flips polish TetGen's output (it is not always flip-stable:
 * 151 of those 404 faces flip away). Testing/Core/TestIncrementalTriangulator
 * compares with TetGen: the same tets wherever TetGen's output is constrained
 * Delaunay (up to ties), elsewhere no flippable non-Delaunay face and no more
 * non-Delaunay faces away from the boundary than TetGen's.
 *
 * Points. The first numberOfBoundaryPoints are the boundary vertices; they
 * must not move (if they do, the mesh is rebuilt). A free point within
 * TetGenTriangulator::MinimumClearance of the boundary, outside the domain or on
 * another point gives TriangulationStatus::PointRejected, as with
 * TetGenTriangulator, and leaves the mesh as it was usable for the next
 * call. Steiner points (TetGen may add some inside non-convex domains, e.g.
 * the torus) are reported in TriangulationResult::steinerPoints after the
 * input points, call after call, until the caller passes them back as
 * points of its own (the driver absorbs them as free vertices): then they
 * become ordinary vertices. Any other change of the number of points
 * rebuilds.
 */
#ifndef odtIncrementalTriangulator_h
#define odtIncrementalTriangulator_h

#include "odtBoundaryGuard.h"
#include "odtDelaunayRepair.h"
#include "odtTetrahedralization.h"
#include "odtTriangulator.h"

#include <array>
#include <cstdint>
#include <memory>
#include <set>
#include <tuple>
#include <vector>

namespace odt
{

class ThreadPool;
namespace detail
{
class TetGenWorker;
}

/// What the relocations did, summed over all calls.
struct RelocationStatistics
{
  long calls = 0;
  long singleMoves = 0;       ///< MoveVertex calls that moved
  long movedVertices = 0;     ///< vertex moves seen (a vertex once per call)
  long certifiedMoves = 0;    ///< of those, skipped as certified
  long checkedMoves = 0;      ///< of those, tested (orientation, in-sphere)
  long flips23 = 0;
  long flips32 = 0;
  long flips44 = 0;
  long invertedVertices = 0;  ///< moves that inverted a tet (put back, then relocated)
  long stepwiseMoves = 0;     ///< inverted moves completed stepwise
  long regionRepairs = 0;     ///< local TetGen re-triangulations that succeeded
  long regionFailures = 0;    ///< local TetGen re-triangulations that failed
  long regionTimeouts = 0;    ///< of those, ended by their time limit (none tried after MaximumRegionTimeouts)
  long regionWorkerStarts = 0; ///< processes started for them (detail::TetGenWorker)
  long stuckFaces = 0;        ///< non-Delaunay faces no flip could remove
  /// Of those (and of the ones a rebuild left), the ones kept: next to the
  /// boundary, which keeps them from being Delaunay (see Repair).
  long keptNonDelaunayFaces = 0;
  long pointsRejected = 0;    ///< calls answered PointRejected
  long rebuilds = 0;          ///< full builds, all reasons (the first included)
  long insertionBuilds = 0;   ///< of those, by inserting the points into the boundary's CDT
  long tetgenBuilds = 0;      ///< of those, by TetGen's CDT of all the points
  long rebuildsInitial = 0;   ///< the first call, or after a failed one
  long rebuildsPointSet = 0;  ///< the number of points or a boundary point changed
  long rebuildsManyInversions = 0; ///< more inverted vertices than a rebuild is worth
  long rebuildsFailedRepair = 0;   ///< a local repair failed
  long rebuildsFromScratch = 0;    ///< after relocation was given up (MaximumFailedRepairRebuilds)
  double seconds = 0.0;
  double tetgenSeconds = 0.0; ///< inside TetGen (rebuilds and regions)
};

/// Full builds after the first one: what a persistent mesh should avoid.
inline long FullRebuilds(const RelocationStatistics& s)
{
  return s.rebuilds > 0 ? s.rebuilds - 1 : 0;
}

struct IncrementalTriangulatorOptions
{
  /// Skip the tests of vertices moved less than their certified tolerance.
  /// Default true (false is for tests and measurements).
  bool certifiedSkip = true;
  /// Stepwise relocation attempts for a vertex whose move inverts a tet,
  /// before the region re-triangulation. Default 8, range [0, ∞); 0 goes
  /// straight to the region.
  int relocationSteps = 8;
  /// Local TetGen re-triangulation of a region as a fallback. Default true;
  /// false goes straight to a full rebuild.
  bool regionRepair = true;
  /// Rebuild instead of relocating when more than this fraction of the free
  /// vertices inverted a tet (a rebuild then costs less than relocating
  /// them one by one). Default 0.25, range [0, 1].
  double rebuildFraction = 0.25;
  /// Flips one repair may make before the faces left are treated as stuck
  /// (re-triangulated locally). Default −1: automatic, 64 × max(1000,
  /// tets / 8) (a guard against cycling, never reached in the tests); 0 sends every non-Delaunay face to the region re-triangulation
  /// (for tests of that path).
  long flipBudget = -1;
  /// Build (and rebuild) the mesh by inserting the free points into the
  /// boundary's CDT (odtPointInsertion.h) instead of TetGen's CDT of all of
  /// them: the same mesh up to ties, a third of TetGen's peak memory. Used
  /// when the boundary's CDT needs no Steiner points. Default true.
  bool ownInsertion = true;
  /// Check the whole mesh (Tetrahedralization::Validate, and no face both
  /// non-Delaunay and flippable) after every call; a failure turns the call
  /// into Failed with the reason. O(T) per call: for tests. Default false.
  bool validate = false;
};

class IncrementalTriangulator : public Triangulator
{
public:
  /// `holes`: one point inside each cavity of the domain, given to every
  /// TetGen build (the local region re-triangulations need none: a region
  /// is closed and lies in the material).
  IncrementalTriangulator(const std::vector<Triangle>& boundaryTriangles, int numberOfBoundaryPoints,
    const IncrementalTriangulatorOptions& options = {}, const std::vector<Vec3>& holes = {});
  ~IncrementalTriangulator() override;

  TriangulationResult Triangulate(const std::vector<Vec3>& points) override;

  /**
   * Moves the free vertex v (an index of the last call's points, not a
   * boundary point) to p and repairs the mesh as Triangulate would with only
   * v moved: for stages that try moves one by one (the sliver
   * perturbation), at the cost of v's neighbourhood instead of the whole
   * mesh. False when p is rejected (too close to the boundary, outside,
   * on another point) or would need a rebuild: then v is back where it was
   * and the mesh is the same constrained Delaunay triangulation as before.
   */
  bool MoveVertex(int v, const Vec3& p);
  /// Tets the last successful MoveVertex created (some may be dead again).
  const std::vector<int>& GetChangedTets() const { return this->Changed; }

  IncrementalTriangulator* GetIncremental() override { return this; }

  /// Threads for the orientation and in-sphere tests (odtThreads.h; none:
  /// this thread only). The result does not depend on their number.
  void SetThreadPool(ThreadPool* pool) { this->Pool = pool; }
  ThreadPool* GetThreadPool() const { return this->Pool; }

  const RelocationStatistics& GetStatistics() const { return this->Statistics; }
  /// The current mesh (its points are the last call's, then the Steiner points).
  const Tetrahedralization& GetMesh() const { return this->Mesh; }
  /// Bytes held by the mesh and the relocation state.
  std::size_t MemoryBytes() const;

private:
  enum class Outcome
  {
    Done,       ///< valid and Delaunay
    Rejected,   ///< PointRejected (RejectReason); the mesh is valid
    Rebuild,    ///< a full rebuild is needed (RebuildReason); the mesh is valid
    NotReached  ///< stepwise relocation stopped short; the mesh is valid
  };

  std::vector<Triangle> Triangles;
  std::vector<Vec3> Holes;
  int NumberOfBoundaryPoints;
  IncrementalTriangulatorOptions Options;
  RelocationStatistics Statistics;
  Tetrahedralization Mesh;
  bool Built = false;
  /// Relocation given up (MaximumFailedRepairRebuilds): TetGen at every call.
  bool FromScratch = false;
  bool BoundaryKnown = false;             ///< the boundary's CDT was computed
  std::vector<Tetrahedron> BoundaryTets; ///< it, when it needs no Steiner point
  ThreadPool* Pool = nullptr;
  int NumberOfInputs = 0; ///< points of the last call; vertices beyond are Steiner points
  std::unique_ptr<BoundaryGuard> Safety;
  /// The process of the region re-triangulations (started at the first).
  std::unique_ptr<detail::TetGenWorker> RegionWorker;

  // Certified relocation: per vertex its reference position, tolerance,
  // the clearance to the boundary known at a reference, and scratch.
  std::vector<Vec3> Reference;
  std::vector<double> Tolerance;
  std::vector<Vec3> ClearanceReference;
  std::vector<double> Clearance;
  std::vector<Vec3> Previous;
  std::vector<Vec3> Target;
  std::vector<float> TetRadius;                ///< per tet slot: ρ of its orientation
  std::vector<std::array<float, 4>> FaceRadius; ///< per tet slot and face: ρ of its in-sphere test
  FaceTester Tester;
  bool ComputeTolerances = true; ///< this call computes radii (see Relocate)
  bool ToleranceProbe = false;   ///< the next call computes them whatever
  int CallsSinceProbe = 0;
  int ProbeInterval; ///< calls between probes (doubles while they do not pay)
  std::vector<std::uint32_t> VertexMark, TetMark;
  std::uint32_t Stamp = 0;

  // Per call.
  std::vector<int> Checked;  ///< vertices tested this call
  std::vector<int> Created;  ///< tets made this call (some dead again)
  std::vector<int> Changed;  ///< Created of the last MoveVertex
  std::vector<int> TetGenCreated; ///< tets of the last region re-triangulation
  std::vector<int> WalkPath;      ///< tets the last point location went through
  struct FaceToQueue
  {
    int tet;
    int face;
    bool undecided; ///< the filter could not tell; else not Delaunay
  };
  /// Per call, per chunk of the affected tets: their faces to queue.
  std::vector<std::vector<FaceToQueue>> FacesToQueue;
  std::string RejectReason;
  /// The five points (sorted) of non-Delaunay faces whose region TetGen
  /// re-triangulated with the face still there: kept without another try
  /// (see Repair). Cleared by a full build.
  std::set<std::array<int, 5>> DomainStuck;
  /// Non-Delaunay faces Repair kept (tet, face, the tet's generation).
  /// Whether a face can be flipped depends on the tets around its edges,
  /// which later flips and re-triangulations change without touching the
  /// face's own two tets, in this call or a later one: RequeueKeptFaces
  /// sends those that became flippable back to the flips at the end of each
  /// relocation (the validate check found such faces left on a bumpy kept
  /// boundary). Reset by a full build.
  struct KeptFace
  {
    int tet, face;
    std::uint32_t generation;
    bool operator<(const KeptFace& o) const
    {
      return std::tie(tet, face, generation) < std::tie(o.tet, o.face, o.generation);
    }
    bool operator==(const KeptFace& o) const { return tet == o.tet && face == o.face && generation == o.generation; }
  };
  std::vector<KeptFace> KeptFaces;
  /// The kept faces that became flippable pushed on `repair` (the others
  /// still non-Delaunay stay listed); whether there were any.
  bool RequeueKeptFaces(DelaunayRepair& repair);
  long RelocationStatistics::*RebuildReason = &RelocationStatistics::rebuildsFailedRepair;

  TriangulationResult Rebuild(const std::vector<Vec3>& points, long RelocationStatistics::*reason);
  enum class Insertion
  {
    Built,
    Rejected,   ///< a point is outside or on another (the mesh is as before)
    Unavailable ///< TetGen builds it instead (the mesh is as before)
  };
  /// The full build by inserting the free points into the boundary's CDT.
  Insertion BuildByInsertion(const std::vector<Vec3>& points, std::string& rejected);
  /// After a full build: the relocation state, the polish, the tolerances.
  void FinishBuild(int numberOfInputs);
  TriangulationResult Output(TriangulationStatus status, const std::string& message = {}) const;
  bool ClearOfBoundary(int v, const Vec3& p);
  /// Steps 1 to 5 for the vertices `moved`, to `targets`.
  Outcome Relocate(const std::vector<int>& moved, const std::vector<Vec3>& targets);
  /// Step 1: the moves within their tolerance made (certified), the others
  /// made and listed in Checked (their old position in Previous).
  void MoveVertices(const std::vector<int>& moved, const std::vector<Vec3>& targets);
  /// Whether this call computes the radii (ComputeTolerances), and the probe.
  void ChooseToleranceComputation(size_t moved);
  /// Step 2: the orientation of the `affected` tets (with their radii);
  /// the Checked vertices (VertexMark checkedStamp) of inverted tets put
  /// back, appended to `back` and marked backStamp, until none is left.
  /// Rebuild (the mesh as before the call) when too many were.
  Outcome PutBackInverted(const std::vector<int>& affected, std::uint32_t checkedStamp, std::uint32_t backStamp,
    std::vector<int>& back);
  /// Step 3's seeds: the in-sphere test of every face of the `affected` tets,
  /// once, with its radius; the non-Delaunay ones pushed on `repair`.
  void SeedFlips(const std::vector<int>& affected, DelaunayRepair& repair);
  /// Step 5 after a relocation: RenewTolerances of the tets created and of
  /// those of the vertices put back (`back`, VertexMark backStamp).
  void RenewAfterRelocation(const std::vector<int>& affected, const std::vector<int>& back, std::uint32_t backStamp);
  /// Flips, then local re-triangulation of the faces left; `budgeted`: with
  /// Options.flipBudget (not for the polish after a rebuild).
  Outcome Repair(DelaunayRepair& repair, bool budgeted = true);
  /// Outcome::Rebuild for a failed local repair (RebuildReason).
  Outcome FailedRepair()
  {
    this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
    return Outcome::Rebuild;
  }
  Outcome MoveInverted(int v, const Vec3& target, DelaunayRepair& repair);
  Outcome MoveStepwise(int v, const Vec3& target, DelaunayRepair& repair);
  bool RetriangulateRegion(std::vector<int> region, int moved, const Vec3& target);
  /// Radii of the tests of `stale` tets recomputed, then the tolerance of
  /// every vertex of a test of `touched` tets renewed (Checked vertices from
  /// scratch). Step 5.
  void RenewTolerances(const std::vector<int>& stale, const std::vector<int>& touched);
  void RenewAllTolerances();
  /// The radii of the orientation of t and of its faces' in-sphere tests.
  void ComputeRadii(int t);
  /// Live tets with a vertex of `vertices` (whose VertexMark is vertexStamp).
  std::vector<int> TetsOf(const std::vector<int>& vertices, std::uint32_t vertexStamp);
  std::uint32_t NextStamp();
  void Accumulate(const DelaunayRepair& repair);
};

} // namespace odt

#endif
