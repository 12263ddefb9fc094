// SPDX-License-Identifier: BSD-3-Clause
#include "odtQualityFloor.h"

#include <algorithm>
#include <sstream>

namespace odt
{

QualityFloorReport CheckQualityFloor(const TetMesh& mesh, const MeshQuality& quality)
{
  QualityFloorReport report;
  report.meanRadiusRatio = quality.summary.meanRadiusRatio;
  const std::size_t n = std::min(mesh.tets.size(), quality.tets.size());
  for (std::size_t c = 0; c < n; ++c)
  {
    const Tetrahedron& t = mesh.tets[c];
    const bool free = std::any_of(t.begin(), t.end(), [&](int v) { return v >= mesh.numberOfBoundaryPoints; });
    if (!free)
    {
      continue;
    }
    report.minimumFreeDihedral = std::min(report.minimumFreeDihedral, quality.tets[c].minDihedral);
    report.freeTetsBelow += quality.tets[c].minDihedral < QualityFloorMinimumDihedral ? 1 : 0;
  }
  const bool angles = report.freeTetsBelow == 0;
  const bool ratio = !mesh.tets.empty() && report.meanRadiusRatio >= QualityFloorMeanRadiusRatio;
  report.met = angles && ratio;
  if (!report.met)
  {
    std::ostringstream why;
    why << "Quality floor not met: ";
    if (!angles)
    {
      why << report.freeTetsBelow << " tetrahedra with a free vertex have a dihedral angle below "
          << QualityFloorMinimumDihedral << "° (smallest " << report.minimumFreeDihedral << "°)";
    }
    if (!angles && !ratio)
    {
      why << " and ";
    }
    if (!ratio)
    {
      why << "the mean radius ratio is " << report.meanRadiusRatio << ", below " << QualityFloorMeanRadiusRatio;
    }
    report.reason = why.str();
  }
  return report;
}

} // namespace odt
