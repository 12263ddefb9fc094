// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtReferenceSurface.h
 * @brief The input surface of the boundary remesher (odtSurfaceRemesher.h):
 *        its sharp features and the projections onto it.
 *
 * An input edge is a feature when the angle between the normals of its two
 * triangles exceeds `featureAngle` (VTK's convention, as in
 * vtkFeatureEdges). Feature edges form curves; their endpoints, branch points
 * and points where a curve turns by more than `featureAngle` are corners.
 * Noise is dropped at the scale of the remesher's edge length L: feature
 * chains that end without meeting another feature, feature networks shorter
 * in all than ShortestFeatureNetwork·L, and (optionally, NoiseTreatment)
 * the feature edges around patches smaller than SmallestPatchFraction·L²,
 * which merges those patches into their neighbours, and the spots where
 * features crowd (CrowdedFeatureLength), which are cut out and filled by a
 * fan over their rim. The triangles between feature curves form patches.
 * Closest points are found restricted to one patch (through a triangle
 * grid) or to one curve.
 */
#ifndef odtReferenceSurface_h
#define odtReferenceSurface_h

#include "odtTriangleGrid.h"
#include "odtTypes.h"

#include <array>
#include <unordered_map>
#include <vector>

namespace odt
{

/// Feature networks shorter in all than this many edge lengths are noise: a
/// scan's spikes and pits (a CAD part's sharp edges form long closed
/// networks).
constexpr double ShortestFeatureNetwork = 2.0;

/// Patches smaller than this times L² are noise: a scan's sharp bumps, one to
/// four input triangles ringed by feature edges (the femur's 60° test rings
/// 37 patches, every one below 0.13·L², 16 of them below 0.01·L²), whose
/// corners would pin boundary triangles far smaller than L. The fraction is
/// small on purpose: merging the femur's larger ones too (up to 0.02·L²)
/// lets vertices project into the crumpled spots of the scan and the remesh
/// intersects itself, which is why RemeshSurface tries again without the
/// merge when the merged remesh fails its check.
constexpr double SmallestPatchFraction = 0.01;
/// A small patch is kept when its merge would leave open (and so prune) a
/// feature chain longer than this many L to its next branch: it ends a
/// real feature (the end cap of a long thin box), not a scan's ridge.
constexpr double LongestNoiseChain = 5.0;

/// Scan noise below the mesh size: a feature vertex is crowded when more
/// than CrowdedFeatureLength·L of feature edges and at least CrowdedCorners
/// feature corners (branch points, turns sharper than 60°) lie within L of
/// it. The femur's crumpled spots (spikes, pits and tunnels a third to a
/// tenth of L across) reach 7–14 L and 18–42 corners; the CAD shapes of the
/// default benchmark reach 5 L and 2 corners, the hand scan 5.5 L and 2, at
/// 250 to 16000 points. No remesh at L can follow such a spot: its pinned
/// corners leave boundary triangles far smaller than L, and projecting onto
/// it without them folds the remesh.
constexpr double CrowdedFeatureLength = 5.0;
constexpr int CrowdedCorners = 6;
/// The spot that is filled: the input triangles with a vertex within this
/// many L of a crowded vertex. 1.5 was the best of 1, 1.5 and 2 on the
/// femur at seeds 0, 1 and 5 (before the fans' edges were kept out of the
/// features): a nearer rim cuts through the crumple, a farther one spans
/// enough of the bone's curvature to fold the fan.
constexpr double CrowdedSpotReach = 1.5;

/// How much of a scan's noise the reference surface treats; each level
/// includes the ones before it.
enum class NoiseTreatment
{
  None = 0,              ///< the input and its features as they are
  MergeSmallPatches = 1, ///< drop the feature edges around the patches below SmallestPatchFraction·L²
  FillCrowdedSpots = 2   ///< and replace the spots where features crowd by a fan over each rim loop
};

/**
 * Connected components of `triangles` across the edges `isBarrier(a, b)`
 * does not stop: `component` gets each triangle's, numbered from 0 in the
 * order of their first triangle; returns how many. `edgeTriangles` holds
 * every edge's triangles (the second −1 on an open edge). Shared by the
 * patches, the small-patch merge and the crowded spots.
 */
template <class Barrier>
inline int FloodTriangles(const std::vector<Triangle>& triangles,
  const std::unordered_map<EdgeKey, std::array<int, 2>>& edgeTriangles, Barrier isBarrier,
  std::vector<int>& component)
{
  const int nt = static_cast<int>(triangles.size());
  component.assign(nt, -1);
  int components = 0;
  std::vector<int> stack;
  for (int seed = 0; seed < nt; ++seed)
  {
    if (component[seed] >= 0)
    {
      continue;
    }
    const int c = components++;
    component[seed] = c;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const int a = triangles[t][i], b = triangles[t][(i + 1) % 3];
        if (isBarrier(a, b))
        {
          continue;
        }
        const auto& tris = edgeTriangles.at(EdgeKeyOf(a, b));
        const int other = tris[0] == t ? tris[1] : tris[0];
        if (other >= 0 && component[other] < 0)
        {
          component[other] = c;
          stack.push_back(other);
        }
      }
    }
  }
  return components;
}

/// Vertex classification of the remesher's input and output.
enum class SurfaceVertexKind : unsigned char
{
  Face = 0,    ///< on a patch between feature curves
  Feature = 1, ///< on a feature curve
  Corner = 2   ///< an input vertex kept exactly
};

/**
 * The input surface, split into patches by its feature curves, with a grid
 * for closest-point queries restricted to one patch or one curve.
 */
class ReferenceSurface
{
public:
  std::vector<Vec3> Points;
  std::vector<Triangle> Triangles;
  std::vector<int> Patch; ///< per triangle
  std::vector<std::array<int, 2>> Segments;
  std::vector<std::vector<int>> CurveSegments;   ///< per curve: its segments
  std::unordered_map<EdgeKey, int> FeatureCurve; ///< feature edge → curve
  std::vector<SurfaceVertexKind> Kind;           ///< per input vertex
  std::vector<int> Owner; ///< per input vertex: patch (Face), curve (Feature), -1 (Corner)
  int Patches = 0;
  /// Feature edges dropped because they ringed small patches.
  int MergedPatchEdges = 0;
  /// Rim loops of crowded spots filled by a fan (NoiseTreatment::FillCrowdedSpots).
  int FilledSpots = 0;
  /// Per triangle: one of those fans' (empty when none was made); their
  /// edges and rims are never features.
  std::vector<char> Filled;

  /// `edgeLength`: the remesher's target edge length L, the scale below
  /// which features are noise (0 keeps every closed feature network);
  /// `noise`: how much of a scan's noise to treat (NoiseTreatment).
  ReferenceSurface(const SurfaceMesh& surface, double featureAngle, double edgeLength, NoiseTreatment noise);

  /// Closest point of the patch; `normal` (if given) receives the unit
  /// normal of the input triangle it lies on.
  Vec3 ProjectToPatch(const Vec3& p, int patch, Vec3* normal = nullptr) const;
  /**
   * Closest point of the patch among its triangles whose unit normal makes
   * a cosine of at least `minCos` with `facing` (any length); the plain
   * closest point when none does. Where the input folds back closer than
   * the remesher's edge length (a crevice, a thin slit, the two sheets of a
   * thin plate), the plain closest point of a vertex may lie on a wall or
   * on the other sheet, facing away from the surface the vertex's own
   * triangles describe; this keeps it on the sheet they face.
   */
  Vec3 ProjectToPatchFacing(const Vec3& p, int patch, const Vec3& facing, double minCos, Vec3* normal = nullptr) const;
  /// Closest point of the curve.
  Vec3 ProjectToCurve(const Vec3& p, int curve) const;

private:
  TriangleGrid Grid;
  std::vector<Vec3> Normals; ///< per triangle, unit (zero when degenerate)

  /// Closest point of the patch, among the triangles facing `facing` (a unit
  /// vector, or all when null) by at least `minCos`; `triangle` gets the
  /// one it lies on, -1 when none qualified.
  Vec3 ClosestOnPatch(const Vec3& p, int patch, const Vec3* facing, double minCos, Vec3* normal,
    int* triangle = nullptr) const;

  /// Per input edge: its triangles (the second -1 on an open edge).
  using EdgeTriangleMap = std::unordered_map<EdgeKey, std::array<int, 2>>;
  /// Per vertex: its neighbours along feature edges.
  using FeatureGraph = std::vector<std::vector<int>>;

  void FindFeatures(double featureAngle, double edgeLength, NoiseTreatment noise);
  /// Replaces the crowded spots (CrowdedSpot, from `graph`, the feature
  /// graph after DropFeatureNoise) by a fan from the centroid of each rim
  /// loop of the hole they leave (odtCrowdedSpots.cxx); how many loops.
  /// Nothing when the rim is not a set of simple loops.
  int FillCrowdedSpots(const FeatureGraph& graph, const EdgeTriangleMap& edgeTriangles, double edgeLength);
  /// Per input triangle: in a crowded spot (CrowdedFeatureLength,
  /// CrowdedCorners, CrowdedSpotReach), grown by the triangles with two or
  /// three neighbours in it until none is left (an island would close a
  /// bubble, an ear fold the fan).
  std::vector<char> CrowdedSpot(const FeatureGraph& graph, const EdgeTriangleMap& edgeTriangles,
    double edgeLength) const;
  EdgeTriangleMap EdgeTriangles() const;
  /// The edges whose normal angle exceeds the feature angle (none of a fill).
  void FindFeatureEdges(
    const EdgeTriangleMap& edgeTriangles, double cosFeature, FeatureGraph& graph, std::vector<EdgeKey>& edges) const;
  /// Drops the noise: open chains and networks shorter than `shortestFeature`.
  void DropFeatureNoise(double shortestFeature, FeatureGraph& graph, std::vector<EdgeKey>& edges) const;
  /// Removes the chains that end without meeting another feature.
  static void PruneOpenChains(FeatureGraph& graph);
  /// Removes the networks shorter in all than `shortestFeature`.
  void DropShortNetworks(double shortestFeature, FeatureGraph& graph) const;
  /// Removes the feature edges around the patches smaller than
  /// `smallestPatch` in area, so they merge into their neighbours; returns
  /// how many it removed.
  int DropSmallPatches(
    double smallestPatch, double longChain, const EdgeTriangleMap& edgeTriangles, FeatureGraph& graph) const;
  /// Whether feature vertex v (one with feature edges) is a corner: a curve
  /// end, a branch point, or a turn whose cosine is below `cosTurn`.
  bool IsCorner(const FeatureGraph& graph, int v, double cosTurn) const;
  /// Kind of each vertex: corners are curve ends, branch points and turns
  /// sharper than the feature angle.
  void ClassifyVertices(const FeatureGraph& graph, double cosFeature);
  /// Curves: walks from the corners, then around the loops that have none.
  void TraceCurves(const FeatureGraph& graph, const std::vector<EdgeKey>& edges);
  /// Patches: triangles connected through non-feature edges.
  void FloodPatches(const EdgeTriangleMap& edgeTriangles);
  void BuildGrid();
};

} // namespace odt

#endif
