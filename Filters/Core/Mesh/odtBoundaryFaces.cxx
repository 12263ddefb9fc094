// SPDX-License-Identifier: BSD-3-Clause
#include "odtBoundaryFaces.h"

#include <algorithm>

namespace odt
{
namespace
{
/// A face's vertices in increasing order: the key that identifies it.
Triangle Sorted(Triangle t)
{
  std::sort(t.begin(), t.end());
  return t;
}
} // namespace

std::vector<BoundaryFace> ExtractBoundaryFaces(const std::vector<Tetrahedron>& tets)
{
  // (key, tet, face) sorted by key: equal keys are adjacent. A sorted vector,
  // not a map: a million tets would make four million nodes.
  struct Entry
  {
    Triangle key;
    int tet;
    int face;
  };
  std::vector<Entry> entries;
  entries.reserve(4 * tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      const auto& local = TetFaces[f];
      const Triangle face = { tets[t][local[0]], tets[t][local[1]], tets[t][local[2]] };
      entries.push_back({ Sorted(face), static_cast<int>(t), f });
    }
  }
  std::sort(entries.begin(), entries.end(),
    [](const Entry& a, const Entry& b) { return a.key < b.key || (a.key == b.key && a.tet < b.tet); });
  std::vector<BoundaryFace> faces;
  for (std::size_t i = 0, j = 0; i < entries.size(); i = j)
  {
    for (j = i + 1; j < entries.size() && entries[j].key == entries[i].key; ++j)
    {
    }
    if (j == i + 1)
    {
      const Entry& e = entries[i];
      const auto& local = TetFaces[e.face];
      faces.push_back({ e.tet, e.face, { tets[e.tet][local[0]], tets[e.tet][local[1]], tets[e.tet][local[2]] } });
    }
  }
  std::sort(faces.begin(), faces.end(),
    [](const BoundaryFace& a, const BoundaryFace& b) { return a.tet < b.tet || (a.tet == b.tet && a.face < b.face); });
  return faces;
}

std::vector<int> MatchTriangles(const std::vector<BoundaryFace>& faces, const std::vector<Triangle>& triangles)
{
  std::vector<std::pair<Triangle, int>> keyed;
  keyed.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    keyed.emplace_back(Sorted(triangles[i]), static_cast<int>(i));
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> match(faces.size(), -1);
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    const Triangle key = Sorted(faces[i].vertices);
    const auto it = std::lower_bound(keyed.begin(), keyed.end(), std::make_pair(key, -1));
    if (it != keyed.end() && it->first == key)
    {
      match[i] = it->second;
    }
  }
  return match;
}

} // namespace odt
