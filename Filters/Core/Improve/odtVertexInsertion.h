// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtVertexInsertion.h
 * @brief Two operations that change the vertex set, as kernels on plain
 *        arrays: vertex insertion into a bad tetrahedron's neighbourhood and
 *        edge contraction (Klingner & Shewchuk 2007, section 3).
 *
 * Insertion: a new vertex p starts at the centroid of the bad tetrahedron.
 * The cavity it replaces is chosen by a dynamic programme over the tree of
 * tetrahedra grown breadth first from the bad one through their faces
 * (within the given neighbourhood): each tetrahedron of the tree either stops
 * at a face (the new tetrahedron p + face) or takes the neighbour across it,
 * whichever has the better worst quality. p is then smoothed in its new star
 * (odtVertexSmoothing.h) and the cavity chosen again from there; the better
 * of the two rounds is returned. The new tetrahedra are positive exactly when
 * p sees every cavity face from inside, which the quality (> 0) demands.
 *
 * Contraction: the edge uv disappears, v is merged into u, the tetrahedra
 * holding both vanish and the others of v's star take u instead. The merged
 * vertex is tried at u, at v and at the midpoint (only at u when u may not
 * move), then smoothed.
 */
#ifndef odtVertexInsertion_h
#define odtVertexInsertion_h

#include "odtImproveQuality.h"
#include "odtTopologicalMoves.h"
#include "odtVertexSmoothing.h"

#include <vector>

namespace odt
{

struct VertexChange : CavityReplacement
{
  Vec3 position = Vec3::Zero(); ///< the new (insertion) or merged (contraction) vertex
};

/**
 * The best insertion of a vertex near `neighbourhood[start]`. The result's
 * `removed` are tetrahedra of `neighbourhood`, `added` refer to the new vertex
 * by the index `newVertex`. The vertex starts at `startPosition` when given
 * (inside `neighbourhood[start]`), else at that tetrahedron's centroid.
 */
VertexChange BestInsertion(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& neighbourhood,
  int start, int newVertex, const QualityMeasure& measure, const Vec3* startPosition = nullptr);

/**
 * The best contraction of the edge (u, v) into u. `cavity` holds every
 * tetrahedron containing u or v; `uMotion` says how u may move (v is
 * removed, so it must be a free vertex).
 */
VertexChange BestContraction(const std::vector<Vec3>& points, int u, int v, const std::vector<Tetrahedron>& cavity,
  const MotionConstraint& uMotion, const QualityMeasure& measure);

} // namespace odt

#endif
