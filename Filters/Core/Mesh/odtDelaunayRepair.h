// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtDelaunayRepair.h
 * @brief Restores the constrained Delaunay property of a valid
 *        odt::Tetrahedralization by 2-3, 3-2 and 4-4 flips.
 *
 * A face is locally Delaunay when the apex of the tet across it is not
 * strictly inside the circumsphere of the tet on this side (exact insphere,
 * odtPredicates.h); constrained faces and faces on the domain boundary are
 * never tested nor flipped. A valid triangulation in which every
 * unconstrained interior face is locally Delaunay is the constrained
 * Delaunay triangulation of its vertices (Shewchuk's CDT lemma), which is
 * unique up to co-spherical ties; ties (insphere = 0) are left as they are.
 *
 * The queue holds the faces to test (seeded by the caller with the faces
 * whose neighbourhood changed). For a face that is not locally Delaunay,
 * with apexes p (this side) and q (across), the segment pq meets the plane
 * of the face abc:
 *  - inside abc: 2-3 flip (the three new tets around pq are all positive);
 *  - beyond an edge, say ab (reflex): 3-2 flip of ab when exactly three
 *    tets surround it, the third being abpq;
 *  - through an edge ab (p, q, a, b coplanar): 4-4 flip when four tets
 *    surround ab, replacing it by pq.
 * Otherwise the face is not flippable for now; it is kept aside and tested
 * again once the queue is empty, since later flips may have changed its
 * surroundings. Every flip replaces the upper of two triangulations of its
 * five points on the lifted paraboloid by the lower, so the process ends.
 * In 3D it may end with non-Delaunay faces that no flip can remove ("stuck"):
 * the caller then re-triangulates around them (odtIncrementalTriangulator).
 */
#ifndef odtDelaunayRepair_h
#define odtDelaunayRepair_h

#include "odtTetrahedralization.h"

#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace odt
{

/// Whether face f of t is locally Delaunay (true also when it is
/// constrained or on the boundary). Exact.
bool IsLocallyDelaunay(const Tetrahedralization& mesh, int t, int f);

/// Whether a 2-3, 3-2 or 4-4 flip of the kind DelaunayRepair makes is valid
/// for the (unconstrained, interior) face f of t. Changes nothing.
bool IsFlippable(const Tetrahedralization& mesh, int t, int f);

/// Number of unconstrained interior faces that are not locally Delaunay
/// (each counted once); with `flippable`, also how many of them a flip could
/// remove (0 in a flip-stable mesh); with `inside`, how many have at most 2
/// boundary vertices (ids below numberOfBoundaryVertices) among the five
/// points of their two tets. For tests.
int CountNonDelaunayFaces(const Tetrahedralization& mesh, int* flippable = nullptr, int* inside = nullptr,
  int numberOfBoundaryVertices = 0);

/**
 * The in-sphere test of faces, exact, with a memory of the ties that come
 * from the boundary: four boundary vertices on one circle (the corners of a
 * planar boundary square of a lattice surface) are co-spherical with any
 * fifth point, so their test is 0 whatever the free points do, and the
 * filter sends it to the slow exact stage every time (measured: 15% of a
 * cube run). Such quadruples, and the signs of tests whose five points are
 * all boundary vertices, are remembered. Boundary vertices are the ids
 * below numberOfLockedVertices; they never move.
 */
class FaceTester
{
public:
  explicit FaceTester(int numberOfLockedVertices = 0)
    : Locked(numberOfLockedVertices)
  {
  }

  struct Result
  {
    int sign = 0;        ///< +1: the apex across is strictly inside (not locally Delaunay)
    double radius = 0.0; ///< certified radius (odtRelocationTolerance.h), 0 when not computed
  };
  /// Face f of t must have a neighbour. `withRadius`: also the radius.
  Result Test(const Tetrahedralization& mesh, int t, int f, bool withRadius);
  /// Whether face f of t is locally Delaunay (constrained and boundary faces are).
  bool IsDelaunay(const Tetrahedralization& mesh, int t, int f)
  {
    return mesh.GetNeighbour(t, f) == Tetrahedralization::NoTet || mesh.IsConstrained(t, f) ||
      this->Test(mesh, t, f, false).sign <= 0;
  }
  /// Forgets the ties (the boundary changed).
  void Clear();

private:
  int Locked;
  std::map<std::array<int, 4>, bool> CoCircular; ///< four boundary vertices: on one circle?
  std::map<std::array<int, 5>, int> AllLocked;   ///< five boundary vertices: the sign
};

class DelaunayRepair
{
public:
  /// `tester`: the face test to use (its tie memory); none: IsLocallyDelaunay.
  explicit DelaunayRepair(Tetrahedralization& mesh, FaceTester* tester = nullptr)
    : Mesh(mesh)
    , Tester(tester)
  {
  }

  /// Queues face f of tet t.
  void Push(int t, int f) { this->Queue.push_back({ t, f, this->Mesh.GetGeneration(t) }); }
  /// Queues the four faces of t.
  void PushTet(int t)
  {
    for (int f = 0; f < 4; ++f)
    {
      this->Push(t, f);
    }
  }

  /**
   * Flips until every queued face, and every face the flips create, is
   * locally Delaunay or not flippable. Returns true when none is left
   * non-Delaunay; otherwise GetStuck() lists them. The ids of the tets the
   * flips created are appended to `created` (some may be dead again).
   * `maxFlips` bounds the work (then false, the unprocessed faces stuck).
   */
  bool Run(std::vector<int>* created = nullptr, long maxFlips = -1);

  /// Non-Delaunay faces left by the last Run(), as (tet, face), all live.
  const std::vector<std::array<int, 2>>& GetStuck() const { return this->Stuck; }

  struct Counts
  {
    long tests = 0;
    long flips23 = 0;
    long flips32 = 0;
    long flips44 = 0;
  };
  const Counts& GetCounts() const { return this->Count; }

private:
  struct Entry
  {
    int tet;
    int face;
    std::uint32_t generation;
  };
  Tetrahedralization& Mesh;
  FaceTester* Tester;
  std::vector<Entry> Queue;
  std::vector<Entry> Aside;
  std::vector<std::array<int, 2>> Stuck;
  std::vector<int> Created;
  Counts Count;

  /// Tries the flips for the non-Delaunay face f of t; true when one was made.
  bool Flip(int t, int f);
  bool Delaunay(int t, int f)
  {
    return this->Tester ? this->Tester->IsDelaunay(this->Mesh, t, f) : IsLocallyDelaunay(this->Mesh, t, f);
  }
};

} // namespace odt

#endif
