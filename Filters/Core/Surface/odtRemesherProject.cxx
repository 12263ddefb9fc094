// SPDX-License-Identifier: BSD-3-Clause
// The remesher's projections onto the input, the reference surface
// (odtRemesher.h): a face point goes onto its patch among the input
// triangles facing its own triangles (SheetCosine), a feature point onto its
// curve.
#include "odtRemesher.h"

namespace odt
{
namespace remesher
{

Vec3 Remesher::ProjectFace(int patch, const Vec3& p, const Vec3& normal) const
{
  return this->Reference.ProjectToPatchFacing(p, patch, normal, SheetCosine);
}

Vec3 Remesher::ProjectMidpoint(const Vec3& m, bool feature, int owner, const Vec3& normal) const
{
  return feature ? this->Reference.ProjectToCurve(m, owner) : this->ProjectFace(owner, m, normal);
}

bool Remesher::ProjectRelaxed(const Vec3& target, int patch, const Vec3& normal, Vec3& moved) const
{
  Vec3 landed = normal;
  const Vec3 q = this->Reference.ProjectToPatchFacing(target, patch, normal, SheetCosine, &landed);
  // The patch may face nowhere near `normal` (a fold smaller than the edge
  // length): no move rather than a jump onto a wall.
  if (landed.dot(normal) >= SheetCosine)
  {
    moved = q;
    return true;
  }
  return false;
}

} // namespace remesher
} // namespace odt
