// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTetrahedralization.h
 * @brief A persistent tetrahedral mesh with face adjacency and constrained
 *        faces, and the local operations everything incremental is built on.
 *
 * odt::TetMesh (odtTypes.h) stays the plain exchange type (points + tets).
 * odt::Tetrahedralization is the working mesh of the incremental stages:
 * relocation of vertices (odtIncrementalTriangulator.h), flips, and the mesh
 * improvement operations of later stages (edge removal, multi-face removal,
 * smoothing, insertion, contraction). It is built once (from TetGen's
 * constrained Delaunay tetrahedralisation, or from any valid TetMesh) and
 * then changed only locally, by replacing a cavity (a connected set of
 * tets) with other tets over the same boundary.
 *
 * What it stores, and the invariants Validate() checks:
 *  - points: one Vec3 per vertex id (ids are stable; a vertex may have no
 *    tet for a while, e.g. between its removal and its re-insertion);
 *  - tets: 4 vertex ids each, positively oriented in the VTK sense
 *    (det(p1 − p0, p2 − p0, p3 − p0) > 0, checked with exact predicates);
 *    every tet the local operations create is moreover robustly positive
 *    (IsRobustlyPositive, odtPredicates.h: not flat up to rounding), so
 *    that floating-point volumes and qualities downstream keep their sign;
 *    tet ids are slots, stable while the tet lives; deleted slots go to a
 *    free list and are reused, with a generation counter so that a stored
 *    (tet, generation) pair can tell a reused slot from the tet it meant;
 *  - face adjacency: face f of tet t is the face opposite its vertex f; its
 *    neighbour is the tet across it and the index of the same face in that
 *    tet, or none on the domain boundary. Adjacency is symmetric;
 *  - constrained faces: one flag per (tet, face). Every face without a
 *    neighbour (the domain boundary) is constrained; interior faces may be
 *    constrained too (region interfaces), flagged on both sides. The local
 *    operations never remove a constrained face: ReplaceCavity refuses a
 *    replacement that would;
 *  - one incident tet per vertex (or NoTet), kept up to date by every
 *    operation, so a vertex star is found in time proportional to its size.
 *
 * What it does not do: decide what the mesh should be. Delaunay repair by
 * flips, certified relocation and the fallbacks live in
 * odtIncrementalTriangulator.{h,cxx} and odtDelaunayRepair.{h,cxx}; the
 * operations here are purely combinatorial plus the exact orientation tests
 * that keep every replacement valid.
 *
 * Orientation tables. For a tet (v0, v1, v2, v3), FaceVertex(f, k), k =
 * 0..2, lists face f (opposite v_f) so that (face, v_f) is positively
 * oriented: the right-hand normal of the face points into the tet. The same
 * face listed from the neighbour across it has the opposite cyclic order.
 *
 * Not thread safe for modification; const queries may run concurrently.
 */
#ifndef odtTetrahedralization_h
#define odtTetrahedralization_h

#include "odtTypes.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace odt
{

class Tetrahedralization
{
public:
  /// "No tet": a boundary face's neighbour, an isolated vertex's incident tet.
  static constexpr int NoTet = -1;

  /// Local index (0..3) in tet order of the k-th vertex (k = 0..2) of face f.
  static int FaceVertex(int f, int k) { return FaceTable[f][k]; }

  // ---------------------------------------------------------------- build

  /**
   * Builds the mesh from points and tets (each positively oriented, as in
   * odt::TetMesh) and the constraining triangles: every boundary face of the
   * tets must be one of them; those among the interior faces are flagged
   * constrained on both sides (interfaces). Adjacency is found by sorting
   * the faces, O(T log T). Empty string on success, else what is wrong (a
   * face shared by more than two tets, a boundary face that is not
   * constrained, a tet with a repeated or out-of-range vertex).
   */
  std::string Build(
    const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets, const std::vector<Triangle>& constrained);

  /**
   * The same from a neighbour list as TetGen's `n` switch gives it:
   * neighbours[4t + f] is the tet across the face opposite vertex f of tet
   * t, or −1. The face index in the neighbour is found by matching vertices.
   * Orientation is fixed per tet if needed (vertices 2 and 3 swapped with
   * their neighbours).
   */
  std::string BuildFromNeighbours(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
    const std::vector<int>& neighbours, const std::vector<Triangle>& constrained);

  /// Drops everything.
  void Clear();

  // --------------------------------------------------------------- access

  int GetNumberOfVertices() const { return static_cast<int>(this->Points.size()); }
  /// Live tets.
  int GetNumberOfTets() const { return static_cast<int>(this->Tets.size() - this->FreeTets.size()); }
  /// Tet ids are in [0, GetTetCapacity()); IsAlive() tells which are used.
  int GetTetCapacity() const { return static_cast<int>(this->Tets.size()); }
  bool IsAlive(int t) const { return this->Tets[t][0] >= 0; }
  /// Incremented every time slot t is freed, so (t, generation) names one tet.
  std::uint32_t GetGeneration(int t) const { return this->Generation[t]; }

  const Tetrahedron& GetTet(int t) const { return this->Tets[t]; }
  const Vec3& GetPoint(int v) const { return this->Points[v]; }
  const std::vector<Vec3>& GetPoints() const { return this->Points; }
  /// Moves vertex v without any check: the caller restores validity.
  void SetPoint(int v, const Vec3& p) { this->Points[v] = p; }
  /// Appends a vertex with no tet yet (for insertion); returns its id.
  int AddVertex(const Vec3& p);

  /// The tet across face f of tet t, or NoTet.
  int GetNeighbour(int t, int f) const { return this->Adjacent[t][f] < 0 ? NoTet : this->Adjacent[t][f] >> 2; }
  /// The index of the same face in GetNeighbour(t, f) (undefined without one).
  int GetNeighbourFace(int t, int f) const { return this->Adjacent[t][f] & 3; }
  bool IsConstrained(int t, int f) const { return (this->Constrained[t] >> f) & 1; }
  /// Flags or unflags face f of t as constrained, on both of its sides.
  /// Unflagging a face without a neighbour is refused (returns false).
  bool SetConstrained(int t, int f, bool constrained);

  /// One tet incident to v, or NoTet.
  int GetIncidentTet(int v) const { return this->Incident[v]; }
  /// Local index (0..3) of vertex v in tet t, or −1.
  int LocalIndex(int t, int v) const;
  /// Vertex ids of face f of t in FaceVertex order.
  Triangle GetFace(int t, int f) const;

  /// Live tets in slot order, as a plain list (e.g. for odt::TetMesh).
  void GetTets(std::vector<Tetrahedron>& tets) const;

  // -------------------------------------------------------------- queries

  /// Tets incident to v (its star), in breadth-first order from its
  /// incident tet. Empty for an isolated vertex.
  void GetStar(int v, std::vector<int>& tets) const;
  /// Vertices sharing an edge with v, ascending.
  void GetVertexNeighbours(int v, std::vector<int>& vertices) const;

  /**
   * The tets around edge (a, b), starting at tet t (which must contain both),
   * in cyclic order: consecutive tets share a face containing the edge.
   * Returns true when the ring closes (an interior edge); false when it
   * meets the domain boundary (then the ring starts at one boundary face and
   * ends at the other). Faces crossed are not checked for constraints.
   */
  bool GetEdgeRing(int t, int a, int b, std::vector<int>& ring) const;

  /// A tet containing edge (a, b), found around a's star, or NoTet.
  int FindEdge(int a, int b) const;

  // --------------------------------------------------------- modification

  /**
   * Replaces the tets `cavity` (live, distinct) by `replacement` (vertex
   * quadruples) if and only if the replacement is a valid triangulation of
   * the same region: every new tet robustly positive (IsRobustlyPositive;
   * skipped with checkOrientation = false when the caller has just tested
   * it), the
   * boundary faces of the replacement are those of the cavity seen from the
   * same side, every interior face is shared by exactly two new tets with
   * opposite orientations, and every constrained face inside the cavity is
   * among the new interior faces. Then adjacency, constrained flags and
   * incident tets are updated; `created` (if given) receives the new tet
   * ids in the order of `replacement`. Returns false and changes nothing
   * otherwise. Vertices of the cavity that are in no new tet become
   * isolated (incident tet NoTet).
   */
  bool ReplaceCavity(const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement,
    std::vector<int>* created = nullptr, bool checkOrientation = true);

  /// Whether ReplaceCavity(cavity, replacement) would succeed; changes nothing.
  bool CanReplaceCavity(const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement,
    bool checkOrientation = true) const;

  /// Boundary faces of a set of live tets: (tet, face) pairs whose neighbour
  /// is not in the set (or none), in the order of the set and face index.
  void GetCavityBoundary(const std::vector<int>& cavity, std::vector<std::array<int, 2>>& faces) const;

  // ------------------------------------------------------------------ flips
  // Each returns false and changes nothing when the flip is not valid (a new
  // tet would not be robustly positive, the configuration is not the one
  // named, or a constrained face would be removed). `created` receives the
  // new tet ids.

  /// 2-3: the face f of t and its neighbour become three tets around the
  /// edge joining their apexes.
  bool Flip23(int t, int f, std::vector<int>* created = nullptr);
  /// 3-2: the interior edge (a, b) of t, with exactly three tets around it,
  /// is removed; two tets share the triangle of the ring vertices.
  bool Flip32(int t, int a, int b, std::vector<int>* created = nullptr);
  /// 4-4: the interior edge (a, b) of t with exactly four tets around it is
  /// replaced by the edge joining ring vertices p and q (opposite in the
  /// ring); p, q, a, b coplanar.
  bool Flip44(int t, int a, int b, int p, int q, std::vector<int>* created = nullptr);

  /// Whether the flip would succeed; changes nothing.
  bool CanFlip23(int t, int f) const;
  bool CanFlip32(int t, int a, int b) const;
  bool CanFlip44(int t, int a, int b, int p, int q) const;

  // ----------------------------------------------------------------- checks

  /**
   * Full check, for tests and debugging (O(T)): live tets have distinct
   * valid vertices and positive orientation (exact); adjacency is symmetric
   * and names the same face; constrained flags agree on both sides; faces
   * without a neighbour are constrained; incident tets are live and contain
   * their vertex; every vertex in a tet has one; the free list holds exactly
   * the dead slots. With `constrained` given, each of those triangles is a
   * constrained face of the mesh and there are no other constrained faces.
   * Empty string when valid, else the first problem found.
   */
  std::string Validate(const std::vector<Triangle>* constrained = nullptr) const;

  /// Bytes held by the mesh's arrays (capacity, not size), for benchmarks.
  std::size_t MemoryBytes() const;

  /// Renumbers the tets (dead slots dropped) so that tets near in space are
  /// near in memory: after a build by point insertion, whose cavities
  /// reuse freed slots, neighbours are scattered over the arrays. Every tet
  /// id held elsewhere is invalid afterwards.
  void SortTets();

private:
  static const int FaceTable[4][3];

  std::vector<Vec3> Points;
  std::vector<int> Incident;
  std::vector<Tetrahedron> Tets;             ///< [0] < 0 for a dead slot
  std::vector<std::array<int, 4>> Adjacent;  ///< 4 × neighbour + face, or −1
  std::vector<std::uint8_t> Constrained;     ///< bit f: face f is constrained
  std::vector<std::uint32_t> Generation;
  std::vector<int> FreeTets;

  /// A checked replacement: the matching of faces ReplaceCavity commits.
  struct Plan;
  bool MakePlan(const std::vector<int>& cavity, const std::vector<Tetrahedron>& replacement, bool checkOrientation,
    Plan& plan) const;
  bool PlanFlip23(int t, int f, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const;
  bool PlanFlip32(int t, int a, int b, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const;
  bool PlanFlip44(
    int t, int a, int b, int p, int q, std::vector<int>& cavity, std::vector<Tetrahedron>& replacement) const;

  int NewTet(const Tetrahedron& t);
  void DeleteTet(int t);
  void Link(int t, int f, int u, int g)
  {
    this->Adjacent[t][f] = 4 * u + g;
    this->Adjacent[u][g] = 4 * t + f;
  }
  std::string FinishBuild(const std::vector<Triangle>& constrained);
};

} // namespace odt

#endif
