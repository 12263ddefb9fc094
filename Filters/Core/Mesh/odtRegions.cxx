// SPDX-License-Identifier: BSD-3-Clause
#include "odtRegions.h"

#include <algorithm>
#include <array>
#include <numeric>

namespace odt
{
namespace
{

int FindRoot(std::vector<int>& parent, int x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// A face as its sorted vertex ids and who owns it: a tet (>= 0) or
/// boundary triangle t (encoded as -1 - t).
struct Face
{
  std::array<int, 3> key;
  int owner;
  bool operator<(const Face& other) const { return key != other.key ? key < other.key : owner < other.owner; }
};

Face MakeFace(int a, int b, int c, int owner)
{
  Face f{ { a, b, c }, owner };
  std::sort(f.key.begin(), f.key.end());
  return f;
}

} // namespace

std::vector<int> LabelRegions(const std::vector<Tetrahedron>& tets, const std::vector<Triangle>& boundaryTriangles,
  const std::vector<int>& regionOfTriangle)
{
  const int numberOfTets = static_cast<int>(tets.size());
  std::vector<Face> faces;
  faces.reserve(4 * tets.size() + boundaryTriangles.size());
  for (int t = 0; t < numberOfTets; ++t)
  {
    const Tetrahedron& T = tets[t];
    faces.push_back(MakeFace(T[1], T[2], T[3], t));
    faces.push_back(MakeFace(T[0], T[2], T[3], t));
    faces.push_back(MakeFace(T[0], T[1], T[3], t));
    faces.push_back(MakeFace(T[0], T[1], T[2], t));
  }
  for (std::size_t b = 0; b < boundaryTriangles.size(); ++b)
  {
    const Triangle& B = boundaryTriangles[b];
    faces.push_back(MakeFace(B[0], B[1], B[2], -1 - static_cast<int>(b)));
  }
  // Boundary triangles (negative owners) sort first within a key.
  std::sort(faces.begin(), faces.end());
  std::vector<int> parent(tets.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::pair<int, int>> seeds; // (tet, region)
  for (std::size_t begin = 0; begin < faces.size();)
  {
    std::size_t end = begin + 1;
    while (end < faces.size() && faces[end].key == faces[begin].key)
    {
      ++end;
    }
    if (faces[begin].owner < 0)
    {
      const int triangle = -1 - faces[begin].owner;
      for (std::size_t f = begin + 1; f < end; ++f)
      {
        seeds.emplace_back(faces[f].owner, regionOfTriangle[triangle]);
      }
    }
    else
    {
      for (std::size_t f = begin + 1; f < end; ++f)
      {
        parent[FindRoot(parent, faces[f].owner)] = FindRoot(parent, faces[begin].owner);
      }
    }
    begin = end;
  }
  std::vector<int> regionOfRoot(tets.size(), -1);
  for (const auto& [tet, region] : seeds)
  {
    int& r = regionOfRoot[FindRoot(parent, tet)];
    r = r < 0 ? region : r;
  }
  std::vector<int> region(tets.size());
  for (int t = 0; t < numberOfTets; ++t)
  {
    region[t] = regionOfRoot[FindRoot(parent, t)];
  }
  return region;
}

} // namespace odt
