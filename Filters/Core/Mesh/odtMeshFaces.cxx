// SPDX-License-Identifier: BSD-3-Clause
#include "odtMeshFaces.h"

#include "odtTetrahedralization.h"

#include <algorithm>
#include <array>
#include <utility>

namespace odt
{

namespace
{
using Key = std::array<int, 3>;

/// (sorted vertices, 4 × tet + face) for every face of every tet, sorted.
std::vector<std::pair<Key, int>> SortedFaces(const std::vector<Tetrahedron>& tets)
{
  std::vector<std::pair<Key, int>> all;
  all.reserve(4 * tets.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
  {
    for (int f = 0; f < 4; ++f)
    {
      Key key;
      for (int k = 0; k < 3; ++k)
      {
        key[k] = tets[t][Tetrahedralization::FaceVertex(f, k)];
      }
      std::sort(key.begin(), key.end());
      all.emplace_back(key, static_cast<int>(4 * t) + f);
    }
  }
  std::sort(all.begin(), all.end());
  return all;
}

MeshFace MakeFace(const std::vector<Tetrahedron>& tets, int slot)
{
  MeshFace face;
  face.tet = slot >> 2;
  face.face = slot & 3;
  // FaceVertex lists the face with its normal into the tet: reversed, out.
  constexpr int outward[3] = { 0, 2, 1 };
  for (int k = 0; k < 3; ++k)
  {
    face.vertices[k] = tets[face.tet][Tetrahedralization::FaceVertex(face.face, outward[k])];
  }
  return face;
}
} // namespace

bool CollectFaces(const std::vector<Tetrahedron>& tets, std::vector<MeshFace>& faces, std::string& error)
{
  faces.clear();
  const std::vector<std::pair<Key, int>> all = SortedFaces(tets);
  for (std::size_t i = 0; i < all.size();)
  {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].first == all[i].first)
    {
      ++j;
    }
    if (j - i > 2)
    {
      const Key& k = all[i].first;
      error = "the face (" + std::to_string(k[0]) + ", " + std::to_string(k[1]) + ", " + std::to_string(k[2]) +
        ") is shared by " + std::to_string(j - i) + " tetrahedra (at most 2 in a valid mesh)";
      return false;
    }
    MeshFace face = MakeFace(tets, all[i].second);
    if (j - i == 2)
    {
      face.other = all[i + 1].second >> 2;
    }
    faces.push_back(face);
    i = j;
  }
  return true;
}

} // namespace odt
