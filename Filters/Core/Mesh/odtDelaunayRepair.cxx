// SPDX-License-Identifier: BSD-3-Clause
#include "odtDelaunayRepair.h"

#include "odtPredicates.h"
#include "odtRelocationTolerance.h"

#include <algorithm>

namespace odt
{

bool IsLocallyDelaunay(const Tetrahedralization& mesh, int t, int f)
{
  const int u = mesh.GetNeighbour(t, f);
  if (u == Tetrahedralization::NoTet || mesh.IsConstrained(t, f))
  {
    return true;
  }
  const Tetrahedron& T = mesh.GetTet(t);
  const int q = mesh.GetTet(u)[mesh.GetNeighbourFace(t, f)];
  const std::vector<Vec3>& p = mesh.GetPoints();
  return InTetCircumsphere(p[T[0]], p[T[1]], p[T[2]], p[T[3]], p[q]) <= 0;
}

void FaceTester::Clear()
{
  this->CoCircular.clear();
  this->AllLocked.clear();
}

FaceTester::Result FaceTester::Test(const Tetrahedralization& mesh, int t, int f, bool withRadius)
{
  const Tetrahedron& T = mesh.GetTet(t);
  const int q = mesh.GetTet(mesh.GetNeighbour(t, f))[mesh.GetNeighbourFace(t, f)];
  const std::vector<Vec3>& x = mesh.GetPoints();
  // InTetCircumsphere of the positive (T0, T1, T2, T3) is Shewchuk's
  // InSphere(T1, T0, T2, T3, q).
  const Vec3 &a = x[T[1]], &b = x[T[0]], &c = x[T[2]], &d = x[T[3]], &e = x[q];
  Result result;
  double permanent;
  const double det = detail::InSphereDeterminant(a, b, c, d, e, permanent);
  const double bound = detail::InSphereBound * permanent;
  if (det > bound || -det > bound)
  {
    result.sign = det > 0.0 ? 1 : -1;
    if (withRadius)
    {
      result.radius = InSphereRadius(a, b, c, d, e, det, permanent);
    }
    return result;
  }
  std::array<int, 5> five = { T[1], T[0], T[2], T[3], q };
  int locked = 0;
  for (int v : five)
  {
    locked += v < this->Locked;
  }
  const auto exact = [&]() {
    const double s = detail::InSphereAdaptive(a, b, c, d, e, permanent);
    return s > 0.0 ? 1 : (s < 0.0 ? -1 : 0);
  };
  if (locked == 5)
  {
    std::array<int, 5> key = five;
    std::sort(key.begin(), key.end());
    const auto it = this->AllLocked.find(key);
    result.sign = it != this->AllLocked.end() ? it->second : (this->AllLocked[key] = exact());
    return result;
  }
  if (locked == 4)
  {
    std::array<int, 4> key;
    int k = 0;
    for (int v : five)
    {
      if (v < this->Locked)
      {
        key[k++] = v;
      }
    }
    std::sort(key.begin(), key.end());
    const auto it = this->CoCircular.find(key);
    if (it != this->CoCircular.end() && it->second)
    {
      return result; // 0: on one circle with the boundary square's corners
    }
    result.sign = exact();
    if (result.sign == 0 && it == this->CoCircular.end())
    {
      // Coplanar, and co-spherical with a point off their plane: concyclic,
      // hence co-spherical with any point. (The free point in their plane
      // as well would make any four coplanar points "co-spherical".)
      const int free = five[0] >= this->Locked ? five[0]
        : five[1] >= this->Locked              ? five[1]
        : five[2] >= this->Locked              ? five[2]
        : five[3] >= this->Locked              ? five[3]
                                               : five[4];
      if (Orient3d(x[key[0]], x[key[1]], x[key[2]], x[free]) != 0)
      {
        this->CoCircular[key] = Orient3d(x[key[0]], x[key[1]], x[key[2]], x[key[3]]) == 0;
      }
    }
    return result;
  }
  result.sign = exact();
  return result;
}

int CountNonDelaunayFaces(const Tetrahedralization& mesh, int* flippable, int* inside, int numberOfBoundaryVertices)
{
  int count = 0, canFlip = 0, away = 0;
  for (int t = 0; t < mesh.GetTetCapacity(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    for (int f = 0; f < 4; ++f)
    {
      const int u = mesh.GetNeighbour(t, f);
      if (u <= t || IsLocallyDelaunay(mesh, t, f))
      {
        continue;
      }
      ++count;
      if (flippable && IsFlippable(mesh, t, f))
      {
        ++canFlip;
      }
      int locked = mesh.GetTet(u)[mesh.GetNeighbourFace(t, f)] < numberOfBoundaryVertices;
      for (int v : mesh.GetTet(t))
      {
        locked += v < numberOfBoundaryVertices;
      }
      away += locked <= 2;
    }
  }
  if (flippable)
  {
    *flippable = canFlip;
  }
  if (inside)
  {
    *inside = away;
  }
  return count;
}

namespace
{
/// The candidate flips of the face f of t (apex p) towards the apex q
/// across it, in the order they are tried: where pq meets the plane of the
/// face abc, seen from each edge (> 0 on its inner side, see
/// Tetrahedralization::Flip23's new tets).
struct Candidates
{
  Triangle abc;
  int p, q;
  int side[3];
};

Candidates Classify(const Tetrahedralization& mesh, int t, int f)
{
  Candidates c;
  const int u = mesh.GetNeighbour(t, f);
  c.p = mesh.GetTet(t)[f];
  c.q = mesh.GetTet(u)[mesh.GetNeighbourFace(t, f)];
  c.abc = mesh.GetFace(t, f);
  const std::vector<Vec3>& x = mesh.GetPoints();
  for (int k = 0; k < 3; ++k)
  {
    c.side[k] = TetOrientation(x[c.abc[k]], x[c.abc[(k + 1) % 3]], x[c.q], x[c.p]);
  }
  return c;
}

/// Tries the flips in order with `try23(t, f)`, `try32(t, a, b)` and
/// `try44(t, a, b, p, q)`; returns which succeeded (0: none).
template <typename T23, typename T32, typename T44>
int TryFlips(const Candidates& c, int t, int f, T23&& try23, T32&& try32, T44&& try44)
{
  if (c.side[0] > 0 && c.side[1] > 0 && c.side[2] > 0 && try23(t, f))
  {
    return 23;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (c.side[k] < 0 && try32(t, c.abc[k], c.abc[(k + 1) % 3]))
    {
      return 32;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (c.side[k] == 0 && c.side[(k + 1) % 3] > 0 && c.side[(k + 2) % 3] > 0 &&
      try44(t, c.abc[k], c.abc[(k + 1) % 3], c.p, c.q))
    {
      return 44;
    }
  }
  return 0;
}
} // namespace

bool IsFlippable(const Tetrahedralization& mesh, int t, int f)
{
  if (mesh.GetNeighbour(t, f) == Tetrahedralization::NoTet || mesh.IsConstrained(t, f))
  {
    return false;
  }
  const Candidates c = Classify(mesh, t, f);
  return TryFlips(
           c, t, f, [&](int a, int b) { return mesh.CanFlip23(a, b); },
           [&](int u, int a, int b) { return mesh.CanFlip32(u, a, b); },
           [&](int u, int a, int b, int p, int q) { return mesh.CanFlip44(u, a, b, p, q); }) != 0;
}

bool DelaunayRepair::Flip(int t, int f)
{
  const Candidates c = Classify(this->Mesh, t, f);
  std::vector<int> created;
  const int kind = TryFlips(
    c, t, f, [&](int a, int b) { return this->Mesh.Flip23(a, b, &created); },
    [&](int u, int a, int b) { return this->Mesh.Flip32(u, a, b, &created); },
    [&](int u, int a, int b, int p, int q) { return this->Mesh.Flip44(u, a, b, p, q, &created); });
  this->Count.flips23 += kind == 23;
  this->Count.flips32 += kind == 32;
  this->Count.flips44 += kind == 44;
  const bool flipped = kind != 0;
  if (!flipped)
  {
    return false;
  }
  // Only the faces on the outside of the flipped region can have become
  // non-Delaunay: the new inner faces are Delaunay among the five points.
  for (int c : created)
  {
    for (int g = 0; g < 4; ++g)
    {
      const int n = this->Mesh.GetNeighbour(c, g);
      if (std::find(created.begin(), created.end(), n) == created.end())
      {
        this->Push(c, g);
      }
    }
  }
  this->Created.insert(this->Created.end(), created.begin(), created.end());
  return true;
}

bool DelaunayRepair::Run(std::vector<int>* created, long maxFlips)
{
  this->Stuck.clear();
  this->Created.clear();
  long flips = 0, flipsAtAside = 0;
  const auto live = [&](const Entry& e) {
    return this->Mesh.IsAlive(e.tet) && this->Mesh.GetGeneration(e.tet) == e.generation;
  };
  bool exhausted = false;
  while (true)
  {
    while (!this->Queue.empty())
    {
      const Entry e = this->Queue.back();
      this->Queue.pop_back();
      if (!live(e))
      {
        continue;
      }
      ++this->Count.tests;
      if (this->Delaunay(e.tet, e.face))
      {
        continue;
      }
      if (maxFlips >= 0 && flips >= maxFlips)
      {
        exhausted = true;
        this->Aside.push_back(e);
        continue;
      }
      if (this->Flip(e.tet, e.face))
      {
        ++flips;
      }
      else
      {
        this->Aside.push_back(e);
      }
    }
    if (this->Aside.empty())
    {
      break;
    }
    if (flips == flipsAtAside || exhausted)
    {
      // Nothing changed since these were set aside: they stay stuck.
      for (const Entry& e : this->Aside)
      {
        if (live(e) && !this->Delaunay(e.tet, e.face))
        {
          this->Stuck.push_back({ e.tet, e.face });
        }
      }
      this->Aside.clear();
      break;
    }
    flipsAtAside = flips;
    this->Queue.swap(this->Aside);
    this->Aside.clear();
  }
  std::sort(this->Stuck.begin(), this->Stuck.end());
  this->Stuck.erase(std::unique(this->Stuck.begin(), this->Stuck.end()), this->Stuck.end());
  if (created)
  {
    created->insert(created->end(), this->Created.begin(), this->Created.end());
  }
  return this->Stuck.empty();
}

} // namespace odt
