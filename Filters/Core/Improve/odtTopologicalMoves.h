// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTopologicalMoves.h
 * @brief The two flip families of the improvement stage, as kernels on plain
 *        arrays: edge removal and multi-face removal (Shewchuk, "Two discrete
 *        optimization algorithms for the topological improvement of
 *        tetrahedral meshes", 2002).
 *
 * Edge removal deletes the edge ab and the m tetrahedra around it, and fills
 * their union with 2(m − 2) tetrahedra: a triangulation of the ring of
 * vertices around the edge, each triangle joined to a and to b. m = 3 is the
 * 3-2 flip, m = 4 the 4-4 flip, m = 5 the 5-6 flip, and so on. Of the
 * Catalan(m − 2) triangulations of the ring, the one whose worst tetrahedron
 * is best is found by Klincsek's dynamic programme over the ring's
 * sub-polygons, O(m³) triangle evaluations.
 *
 * Multi-face removal is the inverse: faces "sandwiched" between two
 * vertices a and b (each face f with both tetrahedra f + a and f + b in the
 * mesh) form a triangulated disc; removing a connected set of them that
 * contains a given face, with its 2k tetrahedra, creates the edge ab with
 * one tetrahedron per boundary edge of the set (k + 2 of them for a disc of
 * k faces). One face is the 2-3 flip. The best set is found by Shewchuk's
 * dynamic programme over the tree of sandwiched faces grown from the given
 * one: each face either stops at an edge (a new tetrahedron abe) or takes
 * the neighbour across it.
 *
 * Both kernels return the best replacement they found and its worst quality;
 * whether it improves the cavity (QualityProfile) and is valid
 * (IsValidReplacement) is for the caller to check: the programmes only
 * maximise the worst quality, which rejects inverted results (quality ≤ 0)
 * but not a cavity whose faces would be lost (a sandwiched set around an
 * interior vertex).
 */
#ifndef odtTopologicalMoves_h
#define odtTopologicalMoves_h

#include "odtImproveQuality.h"
#include "odtTypes.h"

#include <vector>

namespace odt
{

struct CavityReplacement
{
  bool found = false;
  std::vector<Tetrahedron> removed; ///< the old tetrahedra (multi-face removal; edge removal: the ring's)
  std::vector<Tetrahedron> added;   ///< the new tetrahedra
  double worst = -1.0;              ///< their worst quality
};

/// Largest ring the edge removal handles (the programme is O(m³); Shewchuk
/// reports rings above 7 as rare in practice and rarely improvable).
constexpr int MaxEdgeRemovalRing = 12;

/**
 * The vertices around the edge (a, b) in the order BestEdgeRemoval wants,
 * from the tetrahedra that contain the edge (in any order): (a, b, ring[i],
 * ring[i + 1 mod m]) is then one of them, positively oriented, and
 * `tetOrder[i]` is its index in `tets`. False when the tetrahedra do not
 * close a ring around the edge (it is on the boundary).
 */
bool OrderRing(const std::vector<Tetrahedron>& tets, int a, int b, std::vector<int>& ring, std::vector<int>& tetOrder);

/**
 * The best triangulation of the ring around the edge (a, b). `ring` lists the
 * m ≥ 3 vertices around the edge in order, so that (a, b, ring[i],
 * ring[i + 1 mod m]) is positively oriented for every i (these are the old
 * tetrahedra). Not found when m < 3 or m > MaxEdgeRemovalRing.
 */
CavityReplacement BestEdgeRemoval(const std::vector<Vec3>& points, int a, int b, const std::vector<int>& ring,
  const QualityMeasure& measure);

/**
 * The best multi-face removal that contains the face `face` (its three
 * vertices, in any order) between the apexes a and b. `starA` and `starB`
 * are the tetrahedra containing a and b (at least; others are ignored). Not
 * found when the face is not sandwiched between a and b.
 */
CavityReplacement BestMultiFaceRemoval(const std::vector<Vec3>& points, int a, int b,
  const std::array<int, 3>& face, const std::vector<Tetrahedron>& starA, const std::vector<Tetrahedron>& starB,
  const QualityMeasure& measure);

} // namespace odt

#endif
