// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtRemesher.h
 * @brief The worker of the surface remesher (odtSurfaceRemesher.h): the
 *        surface being remeshed, its size field, and the class that runs the
 *        iterations, split by operation as Improve/ is:
 *        - odtRemesher.cxx: the iterations, the local refinement and the output;
 *        - odtRemesherSplit.cxx: long edges split at their midpoints;
 *        - odtRemesherCollapse.cxx: short edges (and thin triangles) collapsed;
 *        - odtRemesherFlip.cxx: flips towards the Delaunay triangulation;
 *        - odtRemesherSmooth.cxx: the Lloyd relaxation and the first jitter;
 *        - odtRemesherProject.cxx: the projections onto the input (the
 *          reference surface, odtReferenceSurface.h).
 *        Internal: not installed, not for use elsewhere.
 */
#ifndef odtRemesher_h
#define odtRemesher_h

#include "odtConstants.h"
#include "odtReferenceSurface.h"
#include "odtSurfaceRemesher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

namespace odt
{
namespace remesher
{

inline constexpr double Degree = Pi / 180.0;
/// A vertex is projected onto the input triangles that face within 60° of
/// the normal of its own triangles (cos 60°): where the input folds back
/// closer than the edge length (scan crevices, slits, thin plates), the
/// plain closest point lies on a wall or on the opposite sheet, and
/// triangles across such a fold intersect each other.
inline constexpr double SheetCosine = 0.5;

/// The surface being remeshed (a triangle soup with vertex classes).
struct WorkMesh
{
  std::vector<Vec3> X;
  std::vector<SurfaceVertexKind> Kind;
  std::vector<int> Owner;  ///< patch (Face) or curve (Feature); -1 for corners
  std::vector<int> Source; ///< input vertex or -1
  std::vector<char> Alive;
  std::vector<Triangle> Tris;
  std::vector<int> TriPatch;
  std::unordered_map<EdgeKey, int> Feature; ///< feature edge → curve

  int AddVertex(const Vec3& x, SurfaceVertexKind kind, int owner)
  {
    this->X.push_back(x);
    this->Kind.push_back(kind);
    this->Owner.push_back(owner);
    this->Source.push_back(-1);
    this->Alive.push_back(1);
    return static_cast<int>(this->X.size()) - 1;
  }

  int AliveVertices() const { return static_cast<int>(std::count(this->Alive.begin(), this->Alive.end(), 1)); }

  /// Triangles around each vertex.
  std::vector<std::vector<int>> VertexTriangles() const
  {
    std::vector<std::vector<int>> vt(this->X.size());
    for (int t = 0; t < static_cast<int>(this->Tris.size()); ++t)
    {
      for (int v : this->Tris[t])
      {
        vt[v].push_back(t);
      }
    }
    return vt;
  }
};

/// L(x) = c·(ρ_s(x)/ρ_ref)^(-1/4), times the refinement of the spots where
/// a first result intersected itself.
struct Sizing
{
  struct Spot
  {
    Vec3 centre;
    double radius;
    double factor; ///< at the centre; 1 at the radius, linear in between
  };
  const DensityField& Density;
  double Reference;
  double C;
  /// One list per refinement round; rounds compound, spots of a round do not.
  std::vector<std::vector<Spot>> Spots;
  double operator()(const Vec3& x) const
  {
    const double rho = std::max(this->Density.Evaluate(x), 1e-300);
    double scale = 1.0;
    for (const std::vector<Spot>& round : this->Spots)
    {
      double local = 1.0;
      for (const Spot& s : round)
      {
        const double d = (x - s.centre).norm();
        if (d < s.radius)
        {
          local = std::min(local, s.factor + (1.0 - s.factor) * d / s.radius);
        }
      }
      scale *= local;
    }
    return scale * this->C * std::pow(rho / this->Reference, -0.25);
  }
};

class Remesher
{
public:
  Remesher(const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters,
    NoiseTreatment noise);

  /// c: the target length, or the one that gives numberOfPoints vertices.
  static double InitialEdgeLength(
    const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters);
  /// c raised where the feature curves alone would take more vertices than asked for.
  double WithFeatureVertices(double c, const DensityField& density, const SurfaceRemeshParameters& parameters) const;

  SurfaceRemeshResult Run(Visitor* visitor);

  /**
   * Where the result intersects itself (the input has details, such as a
   * thin tunnel, smaller than the target edge length), halves the edge
   * length around the intersecting triangles of `result` and remeshes a few
   * more iterations. `result` is replaced by the new output.
   */
  void RefineAround(const std::vector<std::array<int, 2>>& pairs, SurfaceRemeshResult& result);

  /// The sheet-consistent projection of a face point onto its patch, as the
  /// relaxation does it (the repair's tidy-up moves vertices with it).
  Vec3 ProjectFace(int patch, const Vec3& p, const Vec3& normal) const;

  /// The target edge length L(x).
  double TargetLength(const Vec3& x) const { return this->Size(x); }

  /// Feature edges of the input dropped as the rings of small patches.
  int MergedPatchEdges() const { return this->Reference.MergedPatchEdges; }
  int FilledSpots() const { return this->Reference.FilledSpots; }

  /// Splitting stops at this many vertices (RemeshSurface sets it from the
  /// count asked for): a size far below what the surface's shape allows (a
  /// box 1e6 long and 1 wide, sized by its volume) made each pass double the
  /// mesh, for minutes.
  double VertexLimit = std::numeric_limits<double>::infinity();

private:
  SurfaceRemeshParameters Parameters;
  ReferenceSurface Reference;
  Sizing Size;
  WorkMesh Mesh;

  // The iterations (odtRemesher.cxx).

  /// One remeshing iteration: split, collapse, flip, relax, flip.
  void Iterate();
  /// Removes what is left of the worst triangles, then settles.
  void CleanUp();
  /// The live part of the mesh into `result`: its surface, vertex kinds,
  /// corner sources and triangle patches.
  void Compact(SurfaceRemeshResult& result);

  // Split (odtRemesherSplit.cxx).

  /// Splits the edges longer than 4/3·L at their midpoints on the input, and
  /// each triangle into the pieces its split edges make; how many edges.
  int SplitLongEdges();
  /// The normal of each edge: the sum of its two triangles' area vectors.
  std::unordered_map<EdgeKey, Vec3> EdgeNormals() const;
  /// Per edge: the vertex splitting it (SplitPoint), -1 when it stays.
  std::unordered_map<EdgeKey, int> SplitPoints(const std::unordered_map<EdgeKey, Vec3>& normals);
  /// The new vertex at the midpoint of the edge k = (a, b) of a triangle of
  /// `patch`, projected onto the input; -1 when the edge stays.
  int SplitPoint(int a, int b, EdgeKey k, int patch, const std::unordered_map<EdgeKey, Vec3>& normals);
  /// The triangles (and their patches) after the splits of `midpoint`.
  void SplitTriangles(
    const std::unordered_map<EdgeKey, int>& midpoint, std::vector<Triangle>& tris, std::vector<int>& patches) const;
  /// Gives the two halves of each split feature edge its curve; how many
  /// edges were split.
  int SplitFeatureEdges(const std::unordered_map<EdgeKey, int>& midpoint);

  // Collapse (odtRemesherCollapse.cxx).

  struct CollapseCandidate
  {
    double length;
    int a, b;
  };

  /// What one CollapseEdges pass knows: the triangles around each vertex
  /// (as at the start of the pass), the vertices next to a collapse (not
  /// collapsed again in the pass) and the triangles collapsed away.
  struct CollapseState
  {
    std::vector<std::vector<int>> vt;
    std::vector<char> touched;
    std::vector<char> dead;

    /// The vertices sharing a live triangle with v, sorted.
    std::vector<int> Neighbours(const WorkMesh& w, int v) const;
  };

  /// Collapses short edges (below 4/5·L) or, with `improveAngles`, the
  /// shortest edge of each triangle with an angle below 30° when that
  /// raises the smallest angle around it.
  int CollapseEdges(bool improveAngles = false);
  /// The edges CollapseEdges tries, shortest first.
  std::vector<CollapseCandidate> CollapseCandidates(bool improveAngles) const;
  /// The end u of the candidate edge k to remove (merged into v): a face
  /// vertex rather than a feature one, a feature vertex only along its own
  /// curve, never a corner. False when neither end may go.
  bool ChooseCollapse(const CollapseCandidate& cand, EdgeKey k, bool featureEdge, int& u, int& v) const;
  /// Whether merging u into v keeps the surface valid (link condition, the
  /// two common neighbours left with three triangles or more, no edge longer
  /// than 4/3·L, or 1.6·L with `improveAngles`, no triangle turned by more
  /// than 30°) and, with
  /// `improveAngles`, raises the smallest angle around it.
  bool CollapseAllowed(const CollapseState& state, int u, int v, const std::vector<int>& nu,
    const std::vector<int>& nv, bool improveAngles) const;
  /// Whether each of the two common neighbours `common` of a collapse keeps
  /// three triangles or more.
  static bool CommonNeighboursKeepValence(const CollapseState& state, const std::vector<int>& common);
  /// Whether no edge from v to the neighbours `nu` of u is longer than
  /// `longest`·L.
  bool CollapseKeepsEdgesShort(int v, const std::vector<int>& nu, double longest) const;
  /// The normal of the stars of u and v together (the sum of their live
  /// triangles' area vectors).
  Vec3 StarNormal(const CollapseState& state, int u, int v) const;
  /// Whether each live triangle of u but the two of the edge, when u moves
  /// to v, turns by at most 30° or ends up facing `star` more closely (see
  /// the body); `newAngle` gets the smallest angle of those triangles after
  /// the move, as far as they were checked.
  bool CollapseKeepsFacing(const CollapseState& state, int u, int v, const Vec3& star, double& newAngle) const;
  /// The smallest angle of the live triangles around u and v.
  double SmallestAngleAround(const CollapseState& state, int u, int v) const;
  /// Merges u into v: the two triangles of the edge k die, u's others take
  /// v, a feature edge's curve moves to v's edges, the neighbourhood is
  /// touched.
  void ApplyCollapse(CollapseState& state, int u, int v, EdgeKey k, bool featureEdge, const std::vector<int>& nu,
    const std::vector<int>& nv);
  /// Drops the triangles marked in `dead`.
  void RemoveDeadTriangles(const std::vector<char>& dead);

  // Flip (odtRemesherFlip.cxx).

  /// What FlipToDelaunay keeps up to date: the two triangles of each edge
  /// (the second -1 on an open edge), the triangles around each vertex (a
  /// count), and the edges to visit, sorted, with those the flips made
  /// appended.
  struct FlipState
  {
    using EdgeTriangles = std::unordered_map<EdgeKey, std::array<int, 2>>;
    EdgeTriangles edges;
    std::vector<int> valence;
    std::vector<EdgeKey> keys;
  };

  /// Flips the edges that are not locally Delaunay where the flip keeps the
  /// shape (never a feature edge), in passes until none flips; how many.
  int FlipToDelaunay();
  /// The state of the first pass, from the mesh.
  FlipState FlipAdjacency() const;
  /// Flips the edge k if it may; 1 when it did, else 0.
  int FlipEdge(FlipState& state, EdgeKey k);
  /// The quad of the triangles t0 and t1 of the edge k, oriented: t0 =
  /// (a, b, c), t1 = (b, a, d). False when there is no such quad.
  bool OrientQuad(EdgeKey k, int t0, int t1, int& a, int& b, int& c, int& d) const;
  /// Whether the pair of triangles (c, a, d), (d, b, c) may replace the pair
  /// (a, b, c), (b, a, d) without changing the shape.
  static bool FlipKeepsShape(const Vec3& xa, const Vec3& xb, const Vec3& xc, const Vec3& xd);
  /// Replaces the edge (a, b) at `edge` of the triangles t0, t1 by (c, d).
  void ApplyFlip(FlipState& state, FlipState::EdgeTriangles::iterator edge, int t0, int t1, int a, int b, int c, int d);

  // Smooth (odtRemesherSmooth.cxx).

  /// One Jacobi sweep of the density-weighted Lloyd step, in the tangent
  /// plane (faces) or along the curve (features), then back onto the input.
  void Relax();
  /// The Lloyd step of the face vertex v, whose triangles are `star` (with
  /// the area vectors `triArea` and centroids `triCentroid` of all
  /// triangles): `moved` gets its new place, unchanged when it stays.
  void RelaxFaceVertex(int v, const std::vector<int>& star, const std::vector<Vec3>& triArea,
    const std::vector<Vec3>& triCentroid, Vec3& moved) const;
  /// The Lloyd step of the feature vertex v along its curve (`star`: its
  /// triangles): `moved` gets its new place, unchanged when it stays.
  void RelaxFeatureVertex(int v, const std::vector<int>& star, Vec3& moved) const;
  /// Moves the vertices to `next`, except those whose move would fold a
  /// triangle (simultaneous moves of neighbours can); repeated a few times
  /// since undoing one move can fold another triangle.
  void ApplyMoves(std::vector<Vec3>& next);
  /// Random moves of the face vertices by up to a fifth of the local edge
  /// length (fixed seed: the output is reproducible). Splitting a regular
  /// input gives a regular right-triangle grid, which is a stationary point
  /// of the Lloyd iteration; this lets the relaxation leave it for the
  /// near-equilateral arrangement.
  void Jitter();
  /// Per vertex: the sum of its triangles' area vectors (zero if none).
  std::vector<Vec3> VertexNormals() const;

  // Project (odtRemesherProject.cxx).

  /// The midpoint m of a split edge on the input: on the edge's curve
  /// (`feature`, `owner` the curve), else on the patch `owner`, facing the
  /// edge's `normal`.
  Vec3 ProjectMidpoint(const Vec3& m, bool feature, int owner, const Vec3& normal) const;
  /// A relaxed face vertex's `target` on its patch, facing `normal` (a unit
  /// vector): `moved` gets it, unless the input triangle it lands on faces
  /// away from `normal`; whether it did.
  bool ProjectRelaxed(const Vec3& target, int patch, const Vec3& normal, Vec3& moved) const;
};

} // namespace remesher
} // namespace odt

#endif
