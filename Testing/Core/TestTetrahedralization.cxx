// SPDX-License-Identifier: BSD-3-Clause
// The persistent mesh (odtTetrahedralization.h) and its local operations:
//  - built from TetGen's neighbour list or by sorting faces, the same mesh,
//    and Validate() finds it valid (exact orientation, symmetric adjacency,
//    the constrained faces are exactly the boundary triangles);
//  - stars and edge rings: every tet is in the star of its 4 vertices, an
//    interior edge's ring closes, a boundary edge's ring ends on boundary
//    faces;
//  - a 2-3 flip and the 3-2 flip back give the original tets, the mesh valid
//    after each;
//  - ReplaceCavity refuses a replacement with another boundary, an inverted
//    tet, or one that removes a constrained interior face, and changes
//    nothing then;
//  - a vertex removed (its star replaced by tets without it) becomes
//    isolated; SortTets then renumbers the tets (same tets, valid, no dead
//    slot); Validate() notices a corrupted mesh.
#include "odtPredicates.h"
#include "odtRandom.h"
#include "odtTestShapes.h"
#include "odtTetGenCall.h"
#include "odtTetrahedralization.h"

#include <algorithm>
#include <cstdio>
#include <set>

using namespace odt;
using odt::test::Check;

namespace
{

std::set<std::array<int, 4>> SortedTets(const Tetrahedralization& mesh)
{
  std::vector<Tetrahedron> tets;
  mesh.GetTets(tets);
  std::set<std::array<int, 4>> s;
  for (Tetrahedron t : tets)
  {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

void CheckValid(const Tetrahedralization& mesh, const std::vector<Triangle>& boundary, const char* what)
{
  const std::string why = mesh.Validate(&boundary);
  if (!why.empty())
  {
    std::printf("  Validate(): %s\n", why.c_str());
  }
  Check(why.empty(), what);
}

} // namespace

int main()
{
  const SurfaceMesh cube = test::GridCube(3, -0.5, 0.5);
  const int nb = static_cast<int>(cube.points.size());
  std::vector<Vec3> points = cube.points;
  Random random(7);
  for (int i = 0; i < 200; ++i)
  {
    points.emplace_back(random.Uniform(-0.45, 0.45), random.Uniform(-0.45, 0.45), random.Uniform(-0.45, 0.45));
  }
  std::vector<int> neighbours;
  const TriangulationResult cdt = detail::TetGenConstrainedDelaunay(points, cube.triangles, nb, &neighbours);
  Check(cdt.status == TriangulationStatus::Ok && cdt.steinerPoints.empty(), "TetGen's CDT of the cube and 200 points");

  Tetrahedralization mesh, sorted;
  const std::string built = mesh.BuildFromNeighbours(points, cdt.tets, neighbours, cube.triangles);
  std::printf("built from neighbours: %s; %d tets\n", built.empty() ? "ok" : built.c_str(), mesh.GetNumberOfTets());
  Check(built.empty(), "BuildFromNeighbours accepts TetGen's neighbour list");
  CheckValid(mesh, cube.triangles, "the mesh built from TetGen's neighbours is valid");
  Check(sorted.Build(points, cdt.tets, cube.triangles).empty(), "Build (sorting faces) accepts the same tets");
  CheckValid(sorted, cube.triangles, "the mesh built by sorting faces is valid");
  bool sameAdjacency = mesh.GetTetCapacity() == sorted.GetTetCapacity();
  for (int t = 0; sameAdjacency && t < mesh.GetTetCapacity(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      sameAdjacency = sameAdjacency && mesh.GetNeighbour(t, f) == sorted.GetNeighbour(t, f);
    }
  }
  Check(sameAdjacency, "both builds give the same adjacency");

  // Stars and rings.
  std::vector<int> star, ring;
  size_t starTotal = 0;
  for (int v = 0; v < mesh.GetNumberOfVertices(); ++v)
  {
    mesh.GetStar(v, star);
    starTotal += star.size();
  }
  Check(starTotal == 4 * static_cast<size_t>(mesh.GetNumberOfTets()), "the stars hold every tet 4 times");
  int closedRings = 0, openRings = 0, badRings = 0;
  for (int t = 0; t < mesh.GetTetCapacity(); ++t)
  {
    const Tetrahedron& T = mesh.GetTet(t);
    const bool boundaryEdge = T[0] < nb && T[1] < nb;
    const bool closed = mesh.GetEdgeRing(t, T[0], T[1], ring);
    for (size_t i = 0; i + 1 < ring.size(); ++i)
    {
      badRings += mesh.LocalIndex(ring[i], T[0]) < 0 || mesh.LocalIndex(ring[i], T[1]) < 0;
    }
    (closed ? closedRings : openRings) += 1;
    // An open ring's ends each have a boundary face through the edge.
    if (!closed)
    {
      for (int end : { ring.front(), ring.back() })
      {
        bool found = false;
        for (int f = 0; f < 4; ++f)
        {
          const Tetrahedron& E = mesh.GetTet(end);
          found = found || (mesh.GetNeighbour(end, f) == Tetrahedralization::NoTet && E[f] != T[0] && E[f] != T[1]);
        }
        badRings += !found;
      }
    }
    badRings += !closed && !boundaryEdge;
  }
  std::printf("edge rings: %d closed, %d open, %d bad\n", closedRings, openRings, badRings);
  Check(badRings == 0 && closedRings > 0 && openRings > 0,
    "edge rings: consecutive tets share the edge; open rings only on boundary edges, ending on boundary faces");

  // A 2-3 flip and the 3-2 flip back.
  const auto before = SortedTets(mesh);
  int flipped = -1, flippedFace = -1;
  std::vector<int> created;
  for (int t = 0; t < mesh.GetTetCapacity() && flipped < 0; ++t)
  {
    for (int f = 0; f < 4 && flipped < 0; ++f)
    {
      if (mesh.Flip23(t, f, &created))
      {
        flipped = t;
        flippedFace = f;
      }
    }
  }
  Check(flipped >= 0 && created.size() == 3 && mesh.GetNumberOfTets() == static_cast<int>(before.size()) + 1,
    "a 2-3 flip makes three tets of two");
  CheckValid(mesh, cube.triangles, "the mesh is valid after the 2-3 flip");
  // The new edge joins the two apexes: the vertices common to the 3 new tets
  // that were not in the old shared face.
  std::vector<int> common(mesh.GetTet(created[0]).begin(), mesh.GetTet(created[0]).end());
  for (int k = 1; k < 3; ++k)
  {
    std::vector<int> next;
    for (int v : common)
    {
      if (mesh.LocalIndex(created[k], v) >= 0)
      {
        next.push_back(v);
      }
    }
    common = next;
  }
  Check(common.size() == 2 && mesh.Flip32(created[0], common[0], common[1]), "the 3-2 flip removes the new edge");
  CheckValid(mesh, cube.triangles, "the mesh is valid after the 3-2 flip");
  Check(SortedTets(mesh) == before, "2-3 then 3-2 gives back the original tets");
  (void)flippedFace;

  // Refusals change nothing.
  int interior = -1, interiorFace = -1;
  for (int t = 0; t < mesh.GetTetCapacity() && interior < 0; ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      if (mesh.IsAlive(t) && mesh.GetNeighbour(t, f) != Tetrahedralization::NoTet)
      {
        interior = t;
        interiorFace = f;
        break;
      }
    }
  }
  const int other = mesh.GetNeighbour(interior, interiorFace);
  const Tetrahedron lone = mesh.GetTet(interior);
  Check(!mesh.ReplaceCavity({ interior, other }, { lone }), "a replacement with another boundary is refused");
  Tetrahedron inverted = mesh.GetTet(interior);
  std::swap(inverted[0], inverted[1]);
  Check(!mesh.ReplaceCavity({ interior }, { inverted }), "an inverted replacement tet is refused");
  Check(mesh.ReplaceCavity({ interior }, { mesh.GetTet(interior) }), "a tet replaced by itself is accepted");
  Check(SortedTets(mesh) == before, "refused replacements changed nothing");
  CheckValid(mesh, cube.triangles, "the mesh is valid after the refusals");

  // A constrained interior face is never flipped away.
  int constrainedTet = -1, constrainedFace = -1;
  for (int t = 0; t < mesh.GetTetCapacity() && constrainedTet < 0; ++t)
  {
    for (int f = 0; f < 4 && constrainedTet < 0; ++f)
    {
      const int u = mesh.GetNeighbour(t, f);
      if (u == Tetrahedralization::NoTet)
      {
        continue;
      }
      // Only a face a 2-3 flip could remove is a meaningful test.
      Tetrahedralization copy = mesh;
      if (copy.Flip23(t, f))
      {
        constrainedTet = t;
        constrainedFace = f;
      }
    }
  }
  mesh.SetConstrained(constrainedTet, constrainedFace, true);
  Check(!mesh.Flip23(constrainedTet, constrainedFace), "a constrained interior face is not flipped");
  std::vector<Triangle> withInterface = cube.triangles;
  withInterface.push_back(mesh.GetFace(constrainedTet, constrainedFace));
  CheckValid(mesh, withInterface, "an interior constrained face is flagged on both sides");
  Check(!mesh.ReplaceCavity({ constrainedTet, mesh.GetNeighbour(constrainedTet, constrainedFace) },
          { mesh.GetTet(constrainedTet) }),
    "a cavity replacement that would drop a constrained face is refused");
  mesh.SetConstrained(constrainedTet, constrainedFace, false);
  CheckValid(mesh, cube.triangles, "unflagged again");

  // Removing a free vertex: its star replaced by TetGen's CDT of the star's
  // boundary (as the incremental triangulator does), the vertex isolated.
  const int v = nb + 17;
  mesh.GetStar(v, star);
  std::vector<std::array<int, 2>> link;
  mesh.GetCavityBoundary(star, link);
  std::vector<int> ids;
  std::vector<Triangle> faces;
  for (const auto& [t, f] : link)
  {
    Triangle face = mesh.GetFace(t, f);
    for (int& w : face)
    {
      auto it = std::find(ids.begin(), ids.end(), w);
      if (it == ids.end())
      {
        ids.push_back(w);
        it = ids.end() - 1;
      }
      w = static_cast<int>(it - ids.begin());
    }
    faces.push_back(face);
  }
  std::vector<Vec3> local;
  for (int w : ids)
  {
    local.push_back(mesh.GetPoint(w));
  }
  const TriangulationResult filled =
    detail::TetGenConstrainedDelaunay(local, faces, static_cast<int>(local.size()), nullptr);
  std::vector<Tetrahedron> fill;
  for (Tetrahedron t : filled.tets)
  {
    for (int& w : t)
    {
      w = ids[w];
    }
    fill.push_back(t);
  }
  const bool removed = filled.status == TriangulationStatus::Ok && filled.steinerPoints.empty() &&
    mesh.ReplaceCavity(star, fill);
  std::printf("vertex %d: star of %zu tets, link of %zu faces, refilled with %zu tets\n", v, star.size(),
    link.size(), fill.size());
  Check(removed && mesh.GetIncidentTet(v) == Tetrahedralization::NoTet, "a removed vertex is isolated");
  CheckValid(mesh, cube.triangles, "the mesh is valid after the removal");

  // SortTets renumbers (the removal left dead slots): the same tets, valid
  // (adjacency and incident tets renamed with them), no dead slot, ordered
  // by their largest vertex id.
  const std::set<std::array<int, 4>> beforeSort = SortedTets(mesh);
  const int deadBefore = mesh.GetTetCapacity() - mesh.GetNumberOfTets();
  mesh.SortTets();
  Check(SortedTets(mesh) == beforeSort, "SortTets keeps the same tets");
  CheckValid(mesh, cube.triangles, "the mesh is valid after SortTets");
  Check(deadBefore > 0 && mesh.GetTetCapacity() == mesh.GetNumberOfTets(), "SortTets drops the dead slots");
  bool ordered = true, incident = true;
  for (int t = 0; t + 1 < mesh.GetTetCapacity(); ++t)
  {
    const Tetrahedron &a = mesh.GetTet(t), &b = mesh.GetTet(t + 1);
    ordered = ordered && *std::max_element(a.begin(), a.end()) <= *std::max_element(b.begin(), b.end());
  }
  for (int w = 0; w < mesh.GetNumberOfVertices(); ++w)
  {
    const int t = mesh.GetIncidentTet(w);
    incident = incident && (t == Tetrahedralization::NoTet || mesh.LocalIndex(t, w) >= 0);
  }
  Check(ordered, "SortTets orders the tets by their largest vertex id");
  Check(incident, "every vertex's incident tet holds it after SortTets");

  // Validate() sees corruption.
  Tetrahedralization broken;
  broken.Build(points, cdt.tets, cube.triangles);
  broken.SetPoint(nb + 3, Vec3(5.0, 5.0, 5.0));
  Check(!broken.Validate().empty(), "Validate() reports an inverted tet");
  std::printf("memory: %.1f bytes per tet\n", static_cast<double>(mesh.MemoryBytes()) / mesh.GetNumberOfTets());
  return odt::test::Failures() == 0 ? 0 : 1;
}
