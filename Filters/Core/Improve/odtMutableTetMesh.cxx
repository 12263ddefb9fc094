// SPDX-License-Identifier: BSD-3-Clause
#include "odtMutableTetMesh.h"

#include "odtCavity.h"
#include "odtImproveQuality.h"

#include <algorithm>

namespace odt
{

MutableTetMesh::MutableTetMesh(const TetMesh& mesh)
  : Positions(mesh.points)
  , VertexIsAlive(mesh.points.size(), 1)
  , BoundaryPoints(mesh.numberOfBoundaryPoints)
  , Tets(mesh.tets)
  , TetIsAlive(mesh.tets.size(), 1)
  , Stars(mesh.points.size())
  , LiveTets(static_cast<int>(mesh.tets.size()))
{
  for (size_t t = 0; t < this->Tets.size(); ++t)
  {
    for (int v : this->Tets[t])
    {
      this->Stars[v].push_back(static_cast<int>(t));
    }
  }
}

std::vector<Tetrahedron> MutableTetMesh::Tuples(const std::vector<int>& slots) const
{
  std::vector<Tetrahedron> out;
  out.reserve(slots.size());
  for (int t : slots)
  {
    out.push_back(this->Tets[t]);
  }
  return out;
}

bool MutableTetMesh::Ring(int a, int b, std::vector<int>& ring, std::vector<int>& tets) const
{
  ring.clear();
  tets.clear();
  // Each tetrahedron (a, b, p, q) in positive order gives the ring step p → q.
  std::vector<std::pair<int, int>> steps;
  for (int t : this->Stars[a])
  {
    const Tetrahedron& T = this->Tets[t];
    const int sa = SlotOf(T, a), sb = SlotOf(T, b);
    if (sb < 0)
    {
      continue;
    }
    int others[2], n = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != sa && k != sb)
      {
        others[n++] = T[k];
      }
    }
    // (a, b, p, q) has the orientation of T iff moving a, b to the front is
    // an even permutation of T's slots.
    Tetrahedron probe = { a, b, others[0], others[1] };
    // Parity of the permutation that maps T to probe.
    int perm[4];
    for (int k = 0; k < 4; ++k)
    {
      perm[k] = SlotOf(T, probe[k]);
    }
    int inversions = 0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        inversions += perm[i] > perm[j];
      }
    }
    if (inversions % 2 == 0)
    {
      steps.emplace_back(others[0], others[1]);
    }
    else
    {
      steps.emplace_back(others[1], others[0]);
    }
    tets.push_back(t);
  }
  const size_t m = steps.size();
  if (m < 3)
  {
    return false;
  }
  // Follow the steps from the first; a closed ring visits each once.
  std::vector<char> used(m, 0);
  ring.push_back(steps[0].first);
  std::vector<int> orderedTets = { tets[0] };
  used[0] = 1;
  int current = steps[0].second;
  while (ring.size() < m)
  {
    size_t next = m;
    for (size_t i = 0; i < m; ++i)
    {
      if (!used[i] && steps[i].first == current)
      {
        next = i;
        break;
      }
    }
    if (next == m)
    {
      return false; // open: a boundary edge
    }
    used[next] = 1;
    ring.push_back(current);
    orderedTets.push_back(tets[next]);
    current = steps[next].second;
  }
  if (current != ring.front())
  {
    return false;
  }
  tets = orderedTets;
  return true;
}

int MutableTetMesh::NeighbourAcross(int t, int k) const
{
  const Tetrahedron& T = this->Tets[t];
  const int a = T[TetFaces[k][0]], b = T[TetFaces[k][1]], c = T[TetFaces[k][2]];
  for (int s : this->Stars[a])
  {
    if (s != t)
    {
      const Tetrahedron& S = this->Tets[s];
      if (SlotOf(S, b) >= 0 && SlotOf(S, c) >= 0)
      {
        return s;
      }
    }
  }
  return -1;
}

std::vector<int> MutableTetMesh::Replace(const std::vector<int>& slots, const std::vector<Tetrahedron>& tets)
{
  for (int t : slots)
  {
    for (int v : this->Tets[t])
    {
      std::vector<int>& star = this->Stars[v];
      const auto it = std::find(star.begin(), star.end(), t);
      if (it != star.end())
      {
        *it = star.back();
        star.pop_back();
      }
    }
    this->TetIsAlive[t] = 0;
    this->FreeSlots.push_back(t);
    --this->LiveTets;
  }
  std::vector<int> added;
  added.reserve(tets.size());
  for (const Tetrahedron& T : tets)
  {
    int t;
    if (!this->FreeSlots.empty())
    {
      t = this->FreeSlots.back();
      this->FreeSlots.pop_back();
      this->Tets[t] = T;
      this->TetIsAlive[t] = 1;
    }
    else
    {
      t = static_cast<int>(this->Tets.size());
      this->Tets.push_back(T);
      this->TetIsAlive.push_back(1);
    }
    for (int v : T)
    {
      this->Stars[v].push_back(t);
    }
    ++this->LiveTets;
    added.push_back(t);
  }
  return added;
}

int MutableTetMesh::AddVertex(const Vec3& p)
{
  this->Positions.push_back(p);
  this->VertexIsAlive.push_back(1);
  this->Stars.emplace_back();
  return static_cast<int>(this->Positions.size()) - 1;
}

void MutableTetMesh::RemoveLastVertex()
{
  this->Positions.pop_back();
  this->VertexIsAlive.pop_back();
  this->Stars.pop_back();
}

void MutableTetMesh::RemoveVertex(int v)
{
  this->VertexIsAlive[v] = 0;
  this->Stars[v].clear();
}

TetMesh MutableTetMesh::ToTetMesh(std::vector<int>* newIndex) const
{
  TetMesh out;
  out.numberOfBoundaryPoints = this->BoundaryPoints;
  std::vector<int> map(this->Positions.size(), -1);
  for (size_t v = 0; v < this->Positions.size(); ++v)
  {
    if (this->VertexIsAlive[v] || static_cast<int>(v) < this->BoundaryPoints)
    {
      map[v] = static_cast<int>(out.points.size());
      out.points.push_back(this->Positions[v]);
    }
  }
  out.tets.reserve(this->LiveTets);
  for (size_t t = 0; t < this->Tets.size(); ++t)
  {
    if (this->TetIsAlive[t])
    {
      const Tetrahedron& T = this->Tets[t];
      out.tets.push_back({ map[T[0]], map[T[1]], map[T[2]], map[T[3]] });
    }
  }
  if (newIndex)
  {
    *newIndex = std::move(map);
  }
  return out;
}

} // namespace odt
