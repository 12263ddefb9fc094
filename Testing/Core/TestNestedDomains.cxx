// SPDX-License-Identifier: BSD-3-Clause
// Several bodies and cavities (issue 12), in the core:
//  - nesting: the depth, parent and region of every component, and the
//    orientation repair facing each component by its depth whatever the
//    orientation it came with;
//  - the inner points: inside their own component, outside its children,
//    and clear of the surface;
//  - meshing: every body is meshed, every cavity stays empty: the boundary
//    faces are exactly the input triangles, the tets add up to the volume
//    between the surfaces (1e-9 relative), each region's tets to that
//    region's volume, and no free vertex lies in a cavity;
//  - components crossing each other are refused with a message that says so.
#include "odtGeometry.h"
#include "odtMesher.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceComponents.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>
#include <string>

using namespace odt;
using odt::test::Check;

namespace
{

/// Winding number of the triangles of `component` around p (±1 inside, 0
/// outside), computed here independently of the core's nesting code.
int Winding(const SurfaceMesh& s, const std::vector<int>& componentOf, int component, const Vec3& p)
{
  double sum = 0.0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    if (componentOf[t] != component)
    {
      continue;
    }
    const Vec3 a = s.points[s.triangles[t][0]] - p, b = s.points[s.triangles[t][1]] - p,
               c = s.points[s.triangles[t][2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    sum += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return static_cast<int>(std::lround(sum / (4.0 * M_PI)));
}

struct Case
{
  std::string name;
  SurfaceMesh surface;
  std::vector<int> depths;   ///< expected depth of each component, in order
  int regions;               ///< expected solid regions
  double volume;             ///< expected meshed volume (of the polyhedra)
};

void Run(Case c, int points)
{
  std::printf("--- %s\n", c.name.c_str());
  const SurfaceReport report = CheckAndRepairSurface(c.surface);
  Check(report.ok, ("the surface is accepted (" + report.message + ")").c_str());
  for (const std::string& w : report.warnings)
  {
    std::printf("  repair: %s\n", w.c_str());
  }
  const SurfaceNesting nesting = AnalyseNesting(c.surface);
  Check(nesting.error.empty(), "the nesting analysis succeeds");
  const int n = static_cast<int>(nesting.components.size());
  bool depthsOk = n == static_cast<int>(c.depths.size());
  for (int k = 0; depthsOk && k < n; ++k)
  {
    std::printf("  component %d: depth %d, parent %d, region %d, %d triangles, volume %.6f, clearance %.4f\n", k,
      nesting.components[k].depth, nesting.components[k].parent, nesting.components[k].region,
      nesting.components[k].triangles, nesting.components[k].volume, nesting.components[k].clearance);
    depthsOk = nesting.components[k].depth == c.depths[k];
  }
  Check(depthsOk, "every component has its expected depth");
  Check(nesting.regions == c.regions, ("solid regions: " + std::to_string(nesting.regions) + ", expected " +
                                        std::to_string(c.regions)).c_str());

  // Orientation by depth: odd depth faces outward (positive own volume),
  // even depth inward.
  bool oriented = true;
  std::vector<double> own(n, 0.0);
  for (std::size_t t = 0; t < c.surface.triangles.size(); ++t)
  {
    const Triangle& T = c.surface.triangles[t];
    own[nesting.componentOfTriangle[t]] += c.surface.points[T[0]].dot(c.surface.points[T[1]].cross(c.surface.points[T[2]])) / 6.0;
  }
  for (int k = 0; k < n; ++k)
  {
    oriented = oriented && ((own[k] > 0.0) == (nesting.components[k].depth % 2 == 1));
  }
  Check(oriented, "each component faces by its depth: odd outward, even inward (into its cavity)");

  // Inner points: inside the component, outside each child, off the surface.
  bool inside = true;
  for (int k = 0; k < n; ++k)
  {
    const Vec3& p = nesting.components[k].innerPoint;
    inside = inside && std::abs(Winding(c.surface, nesting.componentOfTriangle, k, p)) == 1;
    for (int j = 0; j < n; ++j)
    {
      if (nesting.components[j].parent == k)
      {
        inside = inside && Winding(c.surface, nesting.componentOfTriangle, j, p) == 0;
      }
    }
    inside = inside && nesting.components[k].clearance > 0.0;
  }
  Check(inside, "each inner point is inside its component, outside its children, off the surface");

  // Normalised as the VTK layer does, then meshed.
  const Normalisation frame = Normalisation::FromPoints(c.surface.points);
  SurfaceMesh unit = c.surface;
  for (Vec3& p : unit.points)
  {
    p = frame.ToUnit(p);
  }
  UniformDensity uniform;
  MesherParameters parameters;
  parameters.optimizer = Optimizer::LBFGS;
  // Reduced (the sanitizer tier): 5 of 15 iterations; the same points and
  // checks (a quarter of the points made the nested spheres slower, 509 s
  // under ASan: few interior points behind the kept 800-vertex boundary
  // leave the improvement far more locked slivers to work on).
  parameters.numberOfInteriorPoints = points;
  parameters.maxIterations = test::Reduced() ? 5 : 15;
  parameters.randomSeed = 5;
  MesherResult result;
  GenerateMesh(unit, uniform, parameters, result);
  Check(result.error.empty(), ("a mesh is produced (" + result.error + ")").c_str());
  const test::MeshValidity v = test::CheckMesh(result.mesh, unit);
  const double scale3 = std::pow(frame.scale, 3);
  std::printf("  %zu points, %zu tets, volume %.12f, expected %.12f\n", result.mesh.points.size(),
    result.mesh.tets.size(), v.totalVolume * scale3, c.volume);
  Check(v.nonPositiveTets == 0, "every tet has positive volume");
  Check(v.boundaryMatches, "the boundary faces are exactly the input triangles (cavity walls included)");
  Check(std::abs(v.totalVolume * scale3 - c.volume) <= 1e-9 * c.volume,
    "the tets add up to the volume between the surfaces (1e-9 relative): every body meshed, no cavity filled");
  Check(result.numberOfRegions == c.regions && result.regions.size() == result.mesh.tets.size(),
    "one RegionId per tet and the expected number of regions");
  std::vector<double> regionVolume(std::max(1, result.numberOfRegions), 0.0);
  bool labelled = true;
  for (std::size_t t = 0; t < result.mesh.tets.size(); ++t)
  {
    const int r = result.regions[t];
    if (r < 0 || r >= result.numberOfRegions)
    {
      labelled = false;
      continue;
    }
    const Tetrahedron& T = result.mesh.tets[t];
    regionVolume[r] += SignedVolume(
      result.mesh.points[T[0]], result.mesh.points[T[1]], result.mesh.points[T[2]], result.mesh.points[T[3]]);
  }
  const std::vector<double> expected = nesting.RegionVolumes();
  bool volumes = labelled;
  for (int r = 0; volumes && r < result.numberOfRegions; ++r)
  {
    std::printf("  region %d: %.12f (expected %.12f)\n", r, regionVolume[r] * scale3, expected[r]);
    volumes = std::abs(regionVolume[r] * scale3 - expected[r]) <= 1e-9 * expected[r];
  }
  Check(volumes, "each region's tets add up to its volume: outer component minus its cavities (1e-9 relative)");
  // Free vertices: in no cavity (winding number of each cavity 0).
  bool outsideCavities = true;
  for (std::size_t i = result.mesh.numberOfBoundaryPoints; i < result.mesh.points.size(); ++i)
  {
    const Vec3 p = frame.FromUnit(result.mesh.points[i]);
    for (int k = 0; k < n; ++k)
    {
      if (nesting.components[k].IsCavity())
      {
        // A cavity's inside minus what sits in it (a body at depth + 1).
        bool inCavity = Winding(c.surface, nesting.componentOfTriangle, k, p) != 0;
        for (int j = 0; inCavity && j < n; ++j)
        {
          inCavity = !(nesting.components[j].parent == k && Winding(c.surface, nesting.componentOfTriangle, j, p) != 0);
        }
        outsideCavities = outsideCavities && !inCavity;
      }
    }
  }
  Check(outsideCavities, "no free vertex lies in a cavity");
}

double BoxVolume(double side)
{
  return side * side * side;
}

/// Volume of the icosphere polyhedron (its own signed volume).
double PolyhedronVolume(const SurfaceMesh& s)
{
  return std::abs(SignedVolume(s));
}

} // namespace

int main()
{
  if (test::Reduced())
  {
    std::printf("reduced (ODT_TEST_REDUCED): every case, 5 of 15 iterations\n");
  }
  const SurfaceMesh outer = test::Icosphere(3, 1.0), inner = test::Icosphere(2, 0.4), core = test::Icosphere(2, 0.2);

  Case nested{ "nested spheres (radius 1, cavity 0.4, given facing outward)", {}, { 1, 2 }, 1, 0.0 };
  test::AddComponent(nested.surface, outer);
  test::AddComponent(nested.surface, inner);
  nested.volume = PolyhedronVolume(outer) - PolyhedronVolume(inner);
  Run(nested, 400);

  Case cubes{ "two disjoint cubes (the second inside out)", {}, { 1, 1 }, 2, 2.0 * BoxVolume(1.0) };
  test::AddComponent(cubes.surface, test::GridCube(2, 0.0, 1.0));
  test::AddComponent(cubes.surface, test::GridCube(2, 0.0, 1.0), Vec3(1.6, 0.2, -0.3), true);
  Run(cubes, 300);

  Case cavities{ "a cube with two cavities (one given facing inward)", {}, { 1, 2, 2 }, 1, 0.0 };
  test::AddComponent(cavities.surface, test::GridCube(4, -1.0, 1.0));
  test::AddComponent(cavities.surface, test::GridCube(2, -0.3, 0.3), Vec3(-0.45, 0.1, 0.0));
  test::AddComponent(cavities.surface, test::GridCube(2, -0.25, 0.25), Vec3(0.5, -0.2, 0.3), true);
  cavities.volume = BoxVolume(2.0) - BoxVolume(0.6) - BoxVolume(0.5);
  Run(cavities, 400);

  Case island{ "a sphere inside a cavity inside a sphere", {}, { 1, 2, 3 }, 2, 0.0 };
  test::AddComponent(island.surface, outer);
  test::AddComponent(island.surface, test::Icosphere(2, 0.6), Vec3::Zero(), true);
  test::AddComponent(island.surface, core);
  island.volume = PolyhedronVolume(outer) - PolyhedronVolume(test::Icosphere(2, 0.6)) + PolyhedronVolume(core);
  Run(island, 400);

  std::printf("--- two spheres crossing each other\n");
  SurfaceMesh crossing;
  test::AddComponent(crossing, test::Icosphere(2, 1.0));
  test::AddComponent(crossing, test::Icosphere(2, 1.0), Vec3(1.2, 0.1, 0.05));
  const SurfaceReport report = CheckAndRepairSurface(crossing);
  std::printf("  %s\n", report.message.c_str());
  Check(!report.ok && report.message.find("components 0 and 1") != std::string::npos &&
      report.message.find("intersect each other") != std::string::npos,
    "refused: components 0 and 1 of the surface intersect each other");
  return odt::test::Failures() == 0 ? 0 : 1;
}
