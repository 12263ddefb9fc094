// SPDX-License-Identifier: BSD-3-Clause
#include "odtCavity.h"

#include "odtBoundaryFaces.h"
#include "odtImproveQuality.h"
#include "odtTetrahedralization.h"

#include <algorithm>

namespace odt
{

std::vector<Triangle> BoundaryTriangles(const std::vector<Tetrahedron>& tets)
{
  std::vector<Triangle> triangles;
  for (const BoundaryFace& f : ExtractBoundaryFaces(tets))
  {
    triangles.push_back(f.vertices);
  }
  return triangles;
}

bool LosesVertex(const std::vector<Tetrahedron>& oldTets, const std::vector<Tetrahedron>& newTets, int removedVertex)
{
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
  return !std::includes(after.begin(), after.end(), before.begin(), before.end());
}

bool IsValidReplacement(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& oldTets,
  const std::vector<Tetrahedron>& newTets, int removedVertex, std::string* why)
{
  const auto fail = [&](const std::string& reason) {
    if (why)
    {
      *why = reason;
    }
    return false;
  };
  const std::vector<Triangle> boundary = BoundaryTriangles(oldTets);
  Tetrahedralization cavity;
  const std::string built = cavity.Build(points, oldTets, boundary);
  if (!built.empty())
  {
    return fail("the old tetrahedra are not a valid mesh: " + built);
  }
  std::vector<int> all(oldTets.size());
  for (size_t i = 0; i < all.size(); ++i)
  {
    all[i] = static_cast<int>(i);
  }
  if (!cavity.ReplaceCavity(all, newTets))
  {
    return fail("the new tetrahedra are not all positive or do not have the boundary of the cavity");
  }
  if (LosesVertex(oldTets, newTets, removedVertex))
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
