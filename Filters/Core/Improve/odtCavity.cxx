// SPDX-License-Identifier: BSD-3-Clause
#include "odtCavity.h"

#include "odtImproveQuality.h"
#include "odtPredicates.h"

#include <algorithm>

namespace odt
{
namespace
{

/// The face as (sorted triple, orientation sign): +1 if the triple in its
/// given order is an even permutation of the sorted one.
std::pair<std::array<int, 3>, int> Canonical(int a, int b, int c)
{
  std::array<int, 3> s = { a, b, c };
  int sign = 1;
  // Three compare-swaps sort three items; each swap flips the parity.
  if (s[0] > s[1])
  {
    std::swap(s[0], s[1]);
    sign = -sign;
  }
  if (s[1] > s[2])
  {
    std::swap(s[1], s[2]);
    sign = -sign;
  }
  if (s[0] > s[1])
  {
    std::swap(s[0], s[1]);
    sign = -sign;
  }
  return { s, sign };
}

} // namespace

std::vector<std::array<int, 3>> OrientedBoundaryFaces(const std::vector<Tetrahedron>& tets)
{
  std::vector<std::pair<std::array<int, 3>, int>> faces;
  faces.reserve(4 * tets.size());
  for (const Tetrahedron& t : tets)
  {
    for (const auto& f : TetFaces)
    {
      faces.push_back(Canonical(t[f[0]], t[f[1]], t[f[2]]));
    }
  }
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<int, 3>> boundary;
  for (size_t i = 0; i < faces.size();)
  {
    size_t j = i;
    int sum = 0;
    while (j < faces.size() && faces[j].first == faces[i].first)
    {
      sum += faces[j].second;
      ++j;
    }
    // A face of one tetrahedron, or a shared face met twice in the same
    // order (an overlap): report it with its net multiplicity.
    for (int k = 0; k < std::abs(sum); ++k)
    {
      std::array<int, 3> f = faces[i].first;
      if (sum < 0)
      {
        std::swap(f[1], f[2]);
      }
      // Canonical rotation: smallest index first (the sorted triple's
      // rotation for +1, its odd permutation for −1 starts with it too).
      boundary.push_back(f);
    }
    i = j;
  }
  std::sort(boundary.begin(), boundary.end());
  return boundary;
}

bool IsValidReplacement(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& oldTets,
  const std::vector<Tetrahedron>& newTets, int removedVertex, std::string* why)
{
  const auto fail = [&](const char* reason) {
    if (why)
    {
      *why = reason;
    }
    return false;
  };
  for (const Tetrahedron& t : newTets)
  {
    if (TetOrientation(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) <= 0)
    {
      return fail("a new tetrahedron is flat or inverted");
    }
  }
  if (OrientedBoundaryFaces(oldTets) != OrientedBoundaryFaces(newTets))
  {
    return fail("the new tetrahedra do not have the boundary of the cavity");
  }
  std::vector<int> before, after;
  for (const Tetrahedron& t : oldTets)
  {
    before.insert(before.end(), t.begin(), t.end());
  }
  for (const Tetrahedron& t : newTets)
  {
    after.insert(after.end(), t.begin(), t.end());
  }
  std::sort(before.begin(), before.end());
  before.erase(std::unique(before.begin(), before.end()), before.end());
  std::sort(after.begin(), after.end());
  after.erase(std::unique(after.begin(), after.end()), after.end());
  before.erase(std::remove(before.begin(), before.end(), removedVertex), before.end());
  if (!std::includes(after.begin(), after.end(), before.begin(), before.end()))
  {
    return fail("a vertex of the cavity would be lost");
  }
  return true;
}

LocalCavity::LocalCavity(const std::vector<Vec3>& meshPoints, const std::vector<Tetrahedron>& meshTets)
{
  for (const Tetrahedron& t : meshTets)
  {
    this->global.insert(this->global.end(), t.begin(), t.end());
  }
  std::sort(this->global.begin(), this->global.end());
  this->global.erase(std::unique(this->global.begin(), this->global.end()), this->global.end());
  this->points.reserve(this->global.size() + 1);
  for (int g : this->global)
  {
    this->points.push_back(meshPoints[g]);
  }
  this->tets.reserve(meshTets.size());
  for (const Tetrahedron& t : meshTets)
  {
    this->tets.push_back({ this->Local(t[0]), this->Local(t[1]), this->Local(t[2]), this->Local(t[3]) });
  }
}

int LocalCavity::Local(int globalIndex) const
{
  const auto it = std::lower_bound(this->global.begin(), this->global.end(), globalIndex);
  return it != this->global.end() && *it == globalIndex ? static_cast<int>(it - this->global.begin()) : -1;
}

int LocalCavity::AddPoint(const Vec3& p)
{
  this->points.push_back(p);
  return static_cast<int>(this->points.size()) - 1;
}

std::vector<Tetrahedron> LocalCavity::ToGlobal(const std::vector<Tetrahedron>& local, int newGlobal) const
{
  std::vector<Tetrahedron> out;
  out.reserve(local.size());
  const int known = static_cast<int>(this->global.size());
  for (const Tetrahedron& t : local)
  {
    Tetrahedron g;
    for (int k = 0; k < 4; ++k)
    {
      g[k] = t[k] < known ? this->global[t[k]] : newGlobal;
    }
    out.push_back(g);
  }
  return out;
}

} // namespace odt
