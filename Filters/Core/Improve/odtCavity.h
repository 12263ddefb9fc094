// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtCavity.h
 * @brief What every improvement operation is checked against, and small
 *        helpers for the kernels that build cavities.
 *
 * Each operation of the improvement stage removes a connected set of
 * tetrahedra (the cavity) and puts new ones in its place. The replacement is
 * valid when
 *  1. every new tetrahedron is positively oriented, decided exactly, and
 *  2. the oriented boundary faces of the new set are those of the old set
 *     (faces shared by two tetrahedra of a set cancel, since they appear in
 *     opposite orders), and
 *  3. no vertex is lost, except the one an edge contraction removes.
 * (1) and (2) are what odt::Tetrahedralization::ReplaceCavity checks before
 * it commits, and they are enough for the new set to tile the cavity
 * exactly: at any point not on a face, the number of new tetrahedra covering
 * it equals the winding number of their boundary around it, and that
 * boundary is the old one, whose winding number is 1 inside the cavity and 0
 * outside; with every tetrahedron positive no cancellation can hide an
 * overlap. So the volume is kept, the mesh stays a tiling, and the faces of
 * the cavity on the domain boundary stay as they are. (3) is the stage's own
 * check (LosesVertex): a vertex whose whole star was in the cavity.
 */
#ifndef odtCavity_h
#define odtCavity_h

#include "odtTypes.h"

#include <array>
#include <string>
#include <vector>

namespace odt
{

/// The faces of `tets` that only one of them has (the boundary of the set,
/// or of the mesh), as triangles (ExtractBoundaryFaces, odtBoundaryFaces.h):
/// the constraints of a Tetrahedralization built from them.
std::vector<Triangle> BoundaryTriangles(const std::vector<Tetrahedron>& tets);

/// Whether a vertex of `oldTets` other than `removedVertex` (or −1) is in
/// none of `newTets`.
bool LosesVertex(const std::vector<Tetrahedron>& oldTets, const std::vector<Tetrahedron>& newTets, int removedVertex);

/**
 * Conditions 1-3 on plain arrays (for kernels and tests): builds the old
 * tetrahedra as an odt::Tetrahedralization bounded by their own boundary
 * faces and asks ReplaceCavity. On failure `why` (if given) says which part
 * failed.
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
