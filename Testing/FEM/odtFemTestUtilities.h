// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtFemTestUtilities.h
 * @brief Check helper, mesh validity and random perturbation for the FEM tests.
 */
#ifndef odtFemTestUtilities_h
#define odtFemTestUtilities_h

#include "odtRandom.h"
#include "odtTypes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

#include "odtTestCheck.h"

namespace odt
{
namespace fem
{
namespace test
{

using odt::test::Check;
using odt::test::Failures;

struct MeshValidity
{
  int nonPositiveTets = 0;
  int boundaryFaces = 0; ///< faces of one tetrahedron
  int overSharedFaces = 0; ///< faces of more than two tetrahedra
  double totalVolume = 0.0;
  double boundaryArea = 0.0;
};

/// Orientation, volume and face sharing; for a conforming mesh of the cube
/// [lo, hi]^3 the volume is (hi − lo)^3 and the boundary area 6 (hi − lo)^2
/// (overlaps or holes would change one of them).
inline MeshValidity CheckMesh(const TetMesh& mesh)
{
  MeshValidity v;
  std::vector<std::array<int, 3>> faces;
  for (const Tetrahedron& t : mesh.tets)
  {
    const Vec3 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]], &d = mesh.points[t[3]];
    const double volume = (b - a).dot((c - a).cross(d - a)) / 6.0;
    v.totalVolume += volume;
    v.nonPositiveTets += !(volume > 0.0);
    const int f[4][3] = { { t[1], t[2], t[3] }, { t[0], t[2], t[3] }, { t[0], t[1], t[3] }, { t[0], t[1], t[2] } };
    for (const auto& face : f)
    {
      std::array<int, 3> key = { face[0], face[1], face[2] };
      std::sort(key.begin(), key.end());
      faces.push_back(key);
    }
  }
  std::sort(faces.begin(), faces.end());
  for (size_t begin = 0; begin < faces.size();)
  {
    size_t end = begin + 1;
    while (end < faces.size() && faces[end] == faces[begin])
    {
      ++end;
    }
    if (end - begin == 1)
    {
      ++v.boundaryFaces;
      const std::array<int, 3>& f = faces[begin];
      v.boundaryArea +=
        0.5 * (mesh.points[f[1]] - mesh.points[f[0]]).cross(mesh.points[f[2]] - mesh.points[f[0]]).norm();
    }
    v.overSharedFaces += end - begin > 2;
    begin = end;
  }
  return v;
}

/// Moves every interior point (index >= numberOfBoundaryPoints) by a random
/// vector of length at most `radius`, uniform in the ball.
inline TetMesh PerturbInterior(TetMesh mesh, double radius, std::uint64_t seed)
{
  Random rng(seed);
  for (size_t v = static_cast<size_t>(mesh.numberOfBoundaryPoints); v < mesh.points.size(); ++v)
  {
    Vec3 d;
    do
    {
      d = Vec3(rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0));
    } while (d.squaredNorm() > 1.0);
    mesh.points[v] += radius * d;
  }
  return mesh;
}

} // namespace test
} // namespace fem
} // namespace odt

#endif
