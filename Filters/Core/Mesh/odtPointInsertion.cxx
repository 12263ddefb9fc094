// SPDX-License-Identifier: BSD-3-Clause
#include "odtPointInsertion.h"

#include "odtPredicates.h"

#include <algorithm>
#include <cstdint>

namespace odt
{

namespace
{
/// Visibility walk steps before a point location gives up.
constexpr int WalkLimit = 1 << 20;

/// Membership of tets in a cavity, per thread, by stamps (no clearing).
class TetMarks
{
public:
  void Begin(int capacity)
  {
    if (static_cast<int>(this->Mark.size()) < capacity)
    {
      this->Mark.resize(capacity, 0);
    }
    if (++this->Stamp == 0)
    {
      std::fill(this->Mark.begin(), this->Mark.end(), 0);
      this->Stamp = 1;
    }
  }
  bool Has(int t) const { return this->Mark[t] == this->Stamp; }
  void Set(int t) { this->Mark[t] = this->Stamp; }
  void Unset(int t) { this->Mark[t] = 0; }

private:
  std::vector<std::uint32_t> Mark;
  std::uint32_t Stamp = 0;
};
thread_local TetMarks Marks;
}

int LocatePoint(const Tetrahedralization& mesh, const Vec3& p, int start, std::vector<int>* path)
{
  if (path)
  {
    path->clear();
  }
  const std::vector<Vec3>& x = mesh.GetPoints();
  int t = start;
  for (int step = 0; step < WalkLimit && t != Tetrahedralization::NoTet; ++step)
  {
    if (path)
    {
      path->push_back(t);
    }
    int next = -2;
    for (int k = 0; k < 4; ++k)
    {
      // Rotating the first face tried keeps the walk from cycling.
      const int f = (k + step) & 3;
      const Triangle face = mesh.GetFace(t, f);
      if (TetOrientation(x[face[0]], x[face[1]], x[face[2]], p) < 0)
      {
        next = mesh.GetNeighbour(t, f);
        break;
      }
    }
    if (next == -2)
    {
      return t;
    }
    t = next;
  }
  return Tetrahedralization::NoTet;
}

int ContainingTet(const Tetrahedralization& mesh, const Vec3& p, int hint)
{
  const std::vector<Vec3>& x = mesh.GetPoints();
  int start = LocatePoint(mesh, p, hint);
  if (start != Tetrahedralization::NoTet)
  {
    return start;
  }
  // Around a non-convex corner (or outside): look at every tet.
  for (int t = 0; t < mesh.GetTetCapacity() && start == Tetrahedralization::NoTet; ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    bool inside = true;
    for (int f = 0; f < 4 && inside; ++f)
    {
      const Triangle face = mesh.GetFace(t, f);
      inside = TetOrientation(x[face[0]], x[face[1]], x[face[2]], p) >= 0;
    }
    if (inside)
    {
      start = t;
    }
  }
  return start;
}

namespace
{

/// The conflicting tets (p inside their circumsphere) reachable from
/// `start` without crossing a constraint, marked in `in`.
std::vector<int> ConflictRegion(const Tetrahedralization& mesh, const Vec3& p, int start, TetMarks& in)
{
  const std::vector<Vec3>& x = mesh.GetPoints();
  std::vector<int> cavity = { start };
  in.Begin(mesh.GetTetCapacity());
  in.Set(start);
  for (size_t i = 0; i < cavity.size(); ++i)
  {
    const int t = cavity[i];
    for (int f = 0; f < 4; ++f)
    {
      const int u = mesh.GetNeighbour(t, f);
      if (u == Tetrahedralization::NoTet || mesh.IsConstrained(t, f) || in.Has(u))
      {
        continue;
      }
      const Tetrahedron& U = mesh.GetTet(u);
      if (InTetCircumsphere(x[U[0]], x[U[1]], x[U[2]], x[U[3]], p) > 0)
      {
        cavity.push_back(u);
        in.Set(u);
      }
    }
  }
  return cavity;
}

/// The tets of `cavity` (marked in `in`) connected to `start` through
/// unconstrained faces, marked in `in` instead of `kept`.
std::vector<int> ConnectedToStart(const Tetrahedralization& mesh, int start, const std::vector<int>& kept, TetMarks& in)
{
  std::vector<int> queue = { start };
  for (size_t i = 0; i < queue.size(); ++i)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int u = mesh.GetNeighbour(queue[i], f);
      if (u != Tetrahedralization::NoTet && in.Has(u) && !mesh.IsConstrained(queue[i], f) &&
        std::find(queue.begin(), queue.end(), u) == queue.end())
      {
        queue.push_back(u);
      }
    }
  }
  for (int t : kept)
  {
    in.Unset(t);
  }
  for (int t : queue)
  {
    in.Set(t);
  }
  return queue;
}

/// Every boundary face of the cavity must see p: drops the tets behind
/// those that do not and keeps what stays connected to the start. False
/// when the start tet itself does not see p (p on, or too near, one of its
/// faces).
bool MakeStarShaped(const Tetrahedralization& mesh, const Vec3& p, int start, std::vector<int>& cavity, TetMarks& in)
{
  const std::vector<Vec3>& x = mesh.GetPoints();
  for (bool changed = true; changed;)
  {
    changed = false;
    std::vector<int> kept;
    for (int t : cavity)
    {
      bool sees = true;
      for (int f = 0; f < 4 && sees; ++f)
      {
        const int u = mesh.GetNeighbour(t, f);
        if (u != Tetrahedralization::NoTet && in.Has(u))
        {
          continue;
        }
        const Triangle face = mesh.GetFace(t, f);
        sees = IsRobustlyPositive(x[face[0]], x[face[1]], x[face[2]], p);
      }
      if (sees)
      {
        kept.push_back(t);
      }
      else if (t == start)
      {
        return false; // p on (or too near) a face of its own tet
      }
      else
      {
        in.Unset(t);
        changed = true;
      }
    }
    cavity = changed ? ConnectedToStart(mesh, start, kept, in) : kept;
  }
  return true;
}

/// The tets joining v to the boundary faces of `cavity` (marked in `in`).
std::vector<Tetrahedron> CavityCone(const Tetrahedralization& mesh, const std::vector<int>& cavity, const TetMarks& in, int v)
{
  std::vector<Tetrahedron> cone;
  for (int t : cavity)
  {
    for (int f = 0; f < 4; ++f)
    {
      const int u = mesh.GetNeighbour(t, f);
      if (u == Tetrahedralization::NoTet || !in.Has(u) || mesh.IsConstrained(t, f))
      {
        const Triangle face = mesh.GetFace(t, f);
        cone.push_back({ face[0], face[1], face[2], v });
      }
    }
  }
  return cone;
}

} // namespace

InsertionStatus InsertVertex(Tetrahedralization& mesh, int v, int& hint, std::vector<int>* created)
{
  const std::vector<Vec3>& x = mesh.GetPoints();
  const Vec3 p = x[v];
  if (hint < 0 || hint >= mesh.GetTetCapacity() || !mesh.IsAlive(hint))
  {
    hint = 0;
    while (hint < mesh.GetTetCapacity() && !mesh.IsAlive(hint))
    {
      ++hint;
    }
    if (hint >= mesh.GetTetCapacity())
    {
      return InsertionStatus::Failed;
    }
  }
  const int start = ContainingTet(mesh, p, hint);
  if (start == Tetrahedralization::NoTet)
  {
    return InsertionStatus::Outside;
  }
  for (int w : mesh.GetTet(start))
  {
    if (x[w] == p)
    {
      return InsertionStatus::Coincident;
    }
  }
  TetMarks& in = Marks;
  std::vector<int> cavity = ConflictRegion(mesh, p, start, in);
  if (!MakeStarShaped(mesh, p, start, cavity, in))
  {
    return InsertionStatus::Failed;
  }
  const std::vector<Tetrahedron> cone = CavityCone(mesh, cavity, in, v);
  std::vector<int> ids;
  if (!mesh.ReplaceCavity(cavity, cone, &ids, false))
  {
    return InsertionStatus::Failed;
  }
  hint = ids.front();
  if (created)
  {
    created->insert(created->end(), ids.begin(), ids.end());
  }
  return InsertionStatus::Inserted;
}

} // namespace odt
