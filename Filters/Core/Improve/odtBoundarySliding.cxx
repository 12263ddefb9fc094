// SPDX-License-Identifier: BSD-3-Clause
#include "odtBoundarySliding.h"

#include "odtImproveQuality.h"

#include <algorithm>

namespace odt
{

std::vector<MotionConstraint> ClassifyBoundaryVertices(const Tetrahedralization& mesh, int numberOfBoundaryPoints)
{
  const int nb = numberOfBoundaryPoints;
  std::vector<MotionConstraint> motion(nb);
  // The boundary faces around each boundary vertex.
  std::vector<std::vector<std::array<int, 3>>> faces(nb);
  for (int t = 0; t < mesh.GetTetCapacity(); ++t)
  {
    if (!mesh.IsAlive(t))
    {
      continue;
    }
    const Tetrahedron& T = mesh.GetTet(t);
    for (int k = 0; k < 4; ++k)
    {
      if (mesh.GetNeighbour(t, k) == Tetrahedralization::NoTet)
      {
        const std::array<int, 3> f = { T[OppositeFaces[k][0]], T[OppositeFaces[k][1]], T[OppositeFaces[k][2]] };
        for (int v : f)
        {
          if (v < nb)
          {
            faces[v].push_back(f);
          }
        }
      }
    }
  }
  const std::vector<Vec3>& x = mesh.GetPoints();
  for (int v = 0; v < nb; ++v)
  {
    MotionConstraint& m = motion[v];
    m.kind = MotionConstraint::Fixed;
    m.origin = x[v];
    std::vector<Vec3> planes;        // unit normals
    std::vector<int> planeOf;        // per face
    for (const auto& f : faces[v])
    {
      Vec3 n = (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
      if (!(n.norm() > 0.0))
      {
        planes.clear();
        break;
      }
      n.normalize();
      int found = -1;
      for (size_t p = 0; p < planes.size(); ++p)
      {
        if (planes[p].dot(n) > 0.0 && planes[p].cross(n).norm() < SlidingPlaneTolerance)
        {
          found = static_cast<int>(p);
        }
      }
      if (found < 0)
      {
        found = static_cast<int>(planes.size());
        planes.push_back(n);
      }
      planeOf.push_back(found);
    }
    if (faces[v].empty() || planes.empty())
    {
      continue;
    }
    if (planes.size() == 1)
    {
      m.kind = MotionConstraint::InPlane;
      m.axis = planes[0];
      continue;
    }
    if (planes.size() != 2)
    {
      continue;
    }
    // The boundary edges of v between faces of different planes.
    std::vector<int> creaseEnds;
    for (size_t i = 0; i < faces[v].size(); ++i)
    {
      for (size_t j = i + 1; j < faces[v].size(); ++j)
      {
        if (planeOf[i] == planeOf[j])
        {
          continue;
        }
        for (int w : faces[v][i])
        {
          if (w != v && std::count(faces[v][j].begin(), faces[v][j].end(), w))
          {
            creaseEnds.push_back(w);
          }
        }
      }
    }
    Vec3 line = planes[0].cross(planes[1]);
    if (creaseEnds.size() != 2 || !(line.norm() > 0.0))
    {
      continue;
    }
    line.normalize();
    const Vec3 d0 = x[creaseEnds[0]] - x[v], d1 = x[creaseEnds[1]] - x[v];
    const bool straight = d0.cross(line).norm() < SlidingPlaneTolerance * d0.norm() &&
      d1.cross(line).norm() < SlidingPlaneTolerance * d1.norm() && d0.dot(d1) < 0.0;
    if (straight)
    {
      m.kind = MotionConstraint::OnLine;
      m.axis = line;
    }
  }
  return motion;
}

} // namespace odt
