// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSurfaceRepair.h
 * @brief Removes the self-intersections and degenerate triangles of a
 *        remeshed surface by edge collapses, each checked to leave its
 *        neighbourhood free of them.
 *
 * The boundary remesher (odtSurfaceRemesher.h) keeps every vertex on the
 * input and every operation local, but it cannot see whether two triangles
 * far apart along the surface come close in space. Where the input folds
 * back closer than the edge length (the crevices, slits and pockets of a
 * scanned bone, a thin tunnel), a triangle spanning a fold can cut through
 * one on the other side. Refining there does not help when the fold is far
 * finer than the size: smaller triangles follow it deeper and intersect
 * more (the femur scan: crevices 0.001 wide under an edge length of 0.028,
 * 12 intersecting pairs before the first refinement, 81 after the third).
 *
 * So the offending triangles are removed instead: a vertex of one is merged
 * into a neighbour when the triangles it leaves behind (1) keep the surface
 * a closed manifold (link condition, no vertex left with fewer than three
 * triangles), (2) have no angle below 1°, (3) face the same side as the
 * two stars they replace (within 90° of their summed normal) and (4) cross
 * fewer triangles than the ones they replace (the self-intersection check's
 * exact test against every triangle whose box overlaps theirs), none when
 * those crossed none. Where no collapse qualifies, an edge of the triangle
 * is flipped under (2) and (4). The total number of crossings falls with
 * every operation, so the repair ends; the surface bridges the fold with a
 * few longer triangles whose vertices are still input points, as a coarser
 * remeshing of the same shape would. Operations are done shortest edge
 * first, on an independent set per round, until no defect is left or a
 * round changes nothing.
 *
 * Only vertices marked removable are merged away (the remesher's face
 * vertices: feature and corner vertices keep the sharp edges). What cannot
 * be repaired so is left for the caller's check to report.
 *
 * The repair cares only about crossings, so the triangles it leaves may be
 * thin (down to its 1° floor where a vertex was merged into a far
 * neighbour), and the volume mesher, which keeps the boundary, can put no
 * good tetrahedron against a thin boundary triangle (the femur scan's
 * default mesh: 49 of its 83 tetrahedra below 15° with a free vertex touch a
 * boundary vertex of a triangle below 15°). The remesher's own last pass
 * cannot run after the repair: its moves are not checked against crossings.
 * TidyRepairedSurface is its checked replacement: it takes the triangles with
 * an angle below 34° (that pass's bound) within two rings of the vertices
 * marked (the remesher marks all) and, worst first, moves their removable
 * vertices towards the centroid of their dual cells (the remesher's Lloyd
 * step, back onto the input through the caller's projection), else flips the
 * edge opposite their largest angle, else collapses their shortest edge.
 * MergeablePin vertices (the femur scan's crevice rims put corners a tenth
 * of the size apart, and no triangle between them can be good): first every
 * cluster of three or more pins joined by edges shorter than
 * PinLinkFraction·L is contracted into its hub, the member with most
 * neighbours in the cluster, when their stars form a disk and the same
 * checks pass; then a pin may be merged into a fixed neighbour by the
 * collapse, and an edge between two fixed vertices one of which is a pin
 * may be flipped even across patches.
 * Each operation is kept only when the smallest angle around it rises (by
 * 0.1°, so the rounds end), the triangles keep facing their side (the
 * remesher's collapse and flip rules), no edge longer than 1.6 target lengths
 * is made and the changed triangles cross nothing (the same exact test): the
 * surface stays a closed manifold free of self-intersections, its vertices on
 * the input.
 */
#ifndef odtSurfaceRepair_h
#define odtSurfaceRepair_h

#include "odtTypes.h"

#include <functional>
#include <vector>

namespace odt
{

/// Values of the `removable` lists below.
enum SurfaceVertexFreedom : char
{
  FixedVertex = 0,     ///< never moved or merged away (a corner, a feature vertex)
  RemovableVertex = 1, ///< may move on its patch and be merged into any neighbour
  /// Fixed, but may be merged into a fixed neighbour (TidyRepairedSurface
  /// only): a corner or feature vertex that an edge far shorter than the
  /// size joins to another, pinning thin triangles between them.
  MergeablePin = 2
};

/// Two corner or feature vertices joined by an edge shorter than this
/// fraction of the target length may be merged (MergeablePin): the
/// triangles they pin cannot be good, and the shape moves by less than it
/// (the femur at the default size: L/4 left 65 free slivers, 0.4·L 31,
/// L/2 19).
constexpr double PinLinkFraction = 0.5;

struct SurfaceRepairResult
{
  int collapses = 0; ///< vertices merged away
  int rounds = 0;    ///< defect searches done
  /// No degenerate triangle and no self-intersection left.
  bool clean = false;
  /// Per output vertex, the input vertex it is (the removed ones are gone).
  std::vector<int> keptVertices;
  /// Per output vertex: whether it is a vertex of a triangle the repair
  /// changed (TidyRepairedSurface's region).
  std::vector<char> repaired;
};

/// Where a removable vertex may go: the input point for the trial position
/// `p` of a vertex on patch `patch` whose triangles face `normal` (the
/// remesher's sheet-consistent projection).
using SurfaceProjection = std::function<Vec3(int patch, const Vec3& p, const Vec3& normal)>;
/// The target edge length at a point.
using SurfaceSizing = std::function<double(const Vec3& x)>;

struct SurfaceTidyResult
{
  int flips = 0;
  int collapses = 0;
  int moves = 0;
  int rounds = 0;
  /// Per output vertex, the input vertex it is (the removed ones are gone).
  std::vector<int> keptVertices;
};

/**
 * Repairs `surface` (closed, manifold, consistently oriented) in place;
 * `trianglePatch` (one value per triangle, or empty) follows the triangles.
 * `removable[v]` (SurfaceVertexFreedom) says whether vertex v may be merged
 * into a neighbour: only RemovableVertex ones are.
 * At most `maximumRounds` (≥ 1; 20) rounds of collapses.
 */
SurfaceRepairResult RepairSurfaceDefects(SurfaceMesh& surface, std::vector<int>& trianglePatch,
  const std::vector<char>& removable, int maximumRounds = 20);

/**
 * Raises the smallest angles of `surface` (closed, manifold, oriented, free
 * of self-intersections, e.g. as RepairSurfaceDefects leaves it) around the
 * vertices marked in `region` (see the file comment); `trianglePatch`
 * follows the triangles, `removable` as for RepairSurfaceDefects (only
 * those vertices move or are merged away), and a MergeablePin vertex may be
 * merged into a fixed or pinned neighbour by the same checked collapse. At
 * most `maximumRounds` (≥ 1; 10) rounds.
 */
SurfaceTidyResult TidyRepairedSurface(SurfaceMesh& surface, std::vector<int>& trianglePatch,
  const std::vector<char>& removable, const std::vector<char>& region, const SurfaceProjection& project,
  const SurfaceSizing& size, int maximumRounds = 10);

} // namespace odt

#endif
