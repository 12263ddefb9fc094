// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtCavity.h
 * @brief The one validity test every improvement operation goes through:
 *        does a new set of tetrahedra fill exactly the cavity of the old one?
 *
 * Each operation of the improvement stage removes a connected set of
 * tetrahedra (the cavity) and puts new ones in its place. The replacement is
 * valid when
 *  1. every new tetrahedron is positively oriented, decided exactly
 *     (odt::TetOrientation), and
 *  2. the oriented boundary faces of the new set are those of the old set
 *     (faces shared by two tetrahedra of a set cancel, since they appear in
 *     opposite orders), and
 *  3. no vertex is lost, except the one an edge contraction removes.
 * (1) and (2) are enough for the new set to tile the cavity exactly: at any
 * point not on a face, the number of new tetrahedra covering it equals the
 * winding number of their boundary around it, and that boundary is the old
 * one, whose winding number is 1 inside the cavity and 0 outside; with every
 * tetrahedron positive no cancellation can hide an overlap. So the volume is
 * kept, the mesh stays a tiling, and the faces of the cavity that lie on the
 * domain boundary are kept as they are. (3) catches a vertex whose whole star
 * was in the cavity.
 */
#ifndef odtCavity_h
#define odtCavity_h

#include "odtTypes.h"

#include <array>
#include <string>
#include <vector>

namespace odt
{

/// The oriented boundary faces of a set of tetrahedra (faces outward for
/// positive tetrahedra), each as its vertex triple in a canonical rotation
/// (smallest index first), sorted.
std::vector<std::array<int, 3>> OrientedBoundaryFaces(const std::vector<Tetrahedron>& tets);

/**
 * Whether `newTets` can replace `oldTets` (see the file comment).
 * `removedVertex` (or −1) may be present in the old set and absent from the
 * new one. On failure `why` (if given) says which condition failed.
 */
bool IsValidReplacement(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& oldTets,
  const std::vector<Tetrahedron>& newTets, int removedVertex = -1, std::string* why = nullptr);

/// The tetrahedron `t` with the vertex in slot `slot` replaced by `vertex`:
/// same orientation when the new vertex is on the same side of the opposite
/// face as the old one.
inline Tetrahedron WithVertex(Tetrahedron t, int slot, int vertex)
{
  t[slot] = vertex;
  return t;
}

/// The slot of `vertex` in `t`, or −1.
inline int SlotOf(const Tetrahedron& t, int vertex)
{
  for (int k = 0; k < 4; ++k)
  {
    if (t[k] == vertex)
    {
      return k;
    }
  }
  return -1;
}

/**
 * A few tetrahedra renumbered onto their own vertices, so that a kernel can
 * add a trial vertex or move one without touching (or copying) the mesh's
 * point array. Local index i is global index `global[i]`.
 */
struct LocalCavity
{
  std::vector<int> global;
  std::vector<Vec3> points;
  std::vector<Tetrahedron> tets; ///< in local indices

  LocalCavity(const std::vector<Vec3>& meshPoints, const std::vector<Tetrahedron>& meshTets);
  /// The local index of a global vertex, or −1.
  int Local(int globalIndex) const;
  /// Appends a vertex that is not in the mesh yet; returns its local index.
  int AddPoint(const Vec3& p);
  /// Local tetrahedra back to global indices; `newGlobal` stands for the
  /// vertices added by AddPoint.
  std::vector<Tetrahedron> ToGlobal(const std::vector<Tetrahedron>& local, int newGlobal = -1) const;
};

} // namespace odt

#endif
