// SPDX-License-Identifier: BSD-3-Clause
#include "odtDelaunayCheck.h"

#include "odtDelaunayRepair.h"
#include "odtGeometry.h"
#include "odtTetrahedralization.h"
#include "odtTriangulator.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace odt
{

const char* ToString(CDTAgreement agreement)
{
  switch (agreement)
  {
    case CDTAgreement::Identical:
      return "identical";
    case CDTAgreement::Ties:
      return "equal up to co-spherical ties";
    case CDTAgreement::NoLessDelaunay:
      return "TetGen's is not constrained Delaunay; ours is no less";
    case CDTAgreement::Different:
      return "different";
  }
  return "unknown";
}

namespace
{
std::set<std::array<int, 4>> Sorted(const std::vector<Tetrahedron>& tets)
{
  std::set<std::array<int, 4>> s;
  for (Tetrahedron t : tets)
  {
    std::sort(t.begin(), t.end());
    s.insert(t);
  }
  return s;
}

double Volume(const std::vector<Vec3>& p, const std::vector<Tetrahedron>& tets)
{
  double v = 0.0;
  for (const Tetrahedron& t : tets)
  {
    v += SignedVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
  }
  return v;
}
} // namespace

CDTAgreement CompareWithTetGen(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<Triangle>& boundary, int numberOfBoundaryPoints, std::string* why)
{
  TetGenTriangulator tetgen(boundary, numberOfBoundaryPoints);
  const TriangulationResult theirs = tetgen.Triangulate(points);
  if (theirs.status != TriangulationStatus::Ok || !theirs.steinerPoints.empty())
  {
    if (why)
    {
      *why = theirs.status != TriangulationStatus::Ok
        ? "TetGen failed on these points: " + theirs.message
        : "TetGen adds " + std::to_string(theirs.steinerPoints.size()) + " Steiner points";
    }
    return CDTAgreement::Different;
  }
  return CompareTriangulations(points, tets, theirs.tets, boundary, numberOfBoundaryPoints, why);
}

CDTAgreement CompareTriangulations(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<Tetrahedron>& tetgenTets, const std::vector<Triangle>& boundary, int numberOfBoundaryPoints,
  std::string* why)
{
  const auto different = [&](const std::string& reason) {
    if (why)
    {
      *why = reason;
    }
    return CDTAgreement::Different;
  };
  if (Sorted(tets) == Sorted(tetgenTets))
  {
    return CDTAgreement::Identical;
  }
  Tetrahedralization ours, reference;
  std::string problem = ours.Build(points, tets, boundary);
  if (problem.empty())
  {
    problem = ours.Validate(&boundary);
  }
  if (!problem.empty())
  {
    return different("not a valid mesh of the domain: " + problem);
  }
  const double volume = Volume(points, tets), expected = Volume(points, tetgenTets);
  if (!(std::abs(volume - expected) <= 1e-12 * std::abs(expected)))
  {
    return different("the volume is " + std::to_string(volume) + ", TetGen's " + std::to_string(expected));
  }
  problem = reference.Build(points, tetgenTets, boundary);
  if (!problem.empty())
  {
    return different("TetGen's mesh does not build: " + problem);
  }
  int flippable = 0, inside = 0, theirInside = 0;
  const int nonDelaunay = CountNonDelaunayFaces(ours, &flippable, &inside, numberOfBoundaryPoints);
  const int theirNonDelaunay = CountNonDelaunayFaces(reference, nullptr, &theirInside, numberOfBoundaryPoints);
  const std::string counts = std::to_string(nonDelaunay) + " non-Delaunay faces (" + std::to_string(flippable) +
    " flippable, " + std::to_string(inside) + " away from the boundary), TetGen's " +
    std::to_string(theirNonDelaunay) + " (" + std::to_string(theirInside) + " away)";
  if (why)
  {
    *why = counts;
  }
  if (flippable > 0)
  {
    return different(counts);
  }
  if (theirNonDelaunay == 0)
  {
    return nonDelaunay == 0 ? CDTAgreement::Ties : different(counts);
  }
  return inside <= theirInside ? CDTAgreement::NoLessDelaunay : different(counts);
}

} // namespace odt
