// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMutableTetMesh.h
 * @brief The minimal adjacency the improvement stage needs, built from an
 *        odt::TetMesh for one run and turned back into one at the end.
 *
 * Stand-in for the persistent mesh of the incremental-connectivity work
 * (issue 11): vertex stars only (the tetrahedra around each vertex), from
 * which edge rings, face neighbours and link faces are found by scanning a
 * star (some 20-30 tetrahedra). Tetrahedra live in slots; a replaced
 * tetrahedron's slot is reused last-in first-out, so a run is deterministic.
 * The stage talks to it only through this interface (Star, Ring,
 * NeighbourAcross, Replace, AddVertex, RemoveVertex, Move), so that the
 * persistent class can take its place.
 */
#ifndef odtMutableTetMesh_h
#define odtMutableTetMesh_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

class MutableTetMesh
{
public:
  explicit MutableTetMesh(const TetMesh& mesh);

  const std::vector<Vec3>& Points() const { return this->Positions; }
  const Vec3& Point(int v) const { return this->Positions[v]; }
  int NumberOfBoundaryPoints() const { return this->BoundaryPoints; }
  bool IsBoundaryVertex(int v) const { return v < this->BoundaryPoints; }
  int NumberOfVertexSlots() const { return static_cast<int>(this->Positions.size()); }
  bool VertexAlive(int v) const { return this->VertexIsAlive[v] != 0; }

  int NumberOfTetSlots() const { return static_cast<int>(this->Tets.size()); }
  bool TetAlive(int t) const { return this->TetIsAlive[t] != 0; }
  const Tetrahedron& Tet(int t) const { return this->Tets[t]; }

  /// The live tetrahedra containing v (slots).
  const std::vector<int>& Star(int v) const { return this->Stars[v]; }
  /// The tetrahedra (as vertex tuples) of a set of slots.
  std::vector<Tetrahedron> Tuples(const std::vector<int>& slots) const;

  /// The tetrahedra around the edge (a, b), and the ring of vertices around
  /// it in order, so that (a, b, ring[i], ring[i + 1]) is positive. False
  /// when the ring is open (the edge is on the boundary) or not a cycle.
  bool Ring(int a, int b, std::vector<int>& ring, std::vector<int>& tets) const;

  /// The live tetrahedron sharing the face opposite slot k of t, or −1.
  int NeighbourAcross(int t, int k) const;

  /// Whether the face opposite slot k of t is a boundary face (no neighbour).
  bool IsBoundaryFace(int t, int k) const { return this->NeighbourAcross(t, k) < 0; }

  /// Replaces the tetrahedra in `slots` by `tets` (already checked valid);
  /// returns the slots of the new ones.
  std::vector<int> Replace(const std::vector<int>& slots, const std::vector<Tetrahedron>& tets);

  /// A new free vertex (index at the end, never below the boundary ones).
  int AddVertex(const Vec3& p);
  /// Marks a vertex with an empty star as gone (its index is compacted away
  /// by ToTetMesh).
  void RemoveVertex(int v);
  /// Takes back the last AddVertex while its star is still empty (a trial
  /// insertion that was not kept).
  void RemoveLastVertex();
  void Move(int v, const Vec3& p) { this->Positions[v] = p; }

  /// The live tetrahedra and vertices; boundary vertices keep their indices,
  /// the free ones are renumbered in order. `newIndex` (if given) maps old
  /// vertex indices to new ones (−1 for removed vertices).
  TetMesh ToTetMesh(std::vector<int>* newIndex = nullptr) const;

  int NumberOfLiveTets() const { return this->LiveTets; }

private:
  std::vector<Vec3> Positions;
  std::vector<char> VertexIsAlive;
  int BoundaryPoints = 0;
  std::vector<Tetrahedron> Tets;
  std::vector<char> TetIsAlive;
  std::vector<int> FreeSlots;
  std::vector<std::vector<int>> Stars;
  int LiveTets = 0;
};

} // namespace odt

#endif
