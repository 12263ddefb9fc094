// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceRemesher.h"

#include "odtGeometry.h"
#include "odtMemory.h"
#include "odtQuality.h"
#include "odtRemesher.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRepair.h"

#include <algorithm>
#include <string>
#include <vector>

namespace odt
{

namespace
{

/// The remesher's vertex limit: this many times the vertices asked for (or
/// the input's, if more), plus RemeshVertexLimitSlack.
constexpr double RemeshVertexLimitFactor = 8.0;
constexpr double RemeshVertexLimitSlack = 1000.0;

using remesher::Remesher;

/// The output vertices asked for: numberOfPoints, or with a target edge
/// length L the vertices of equilateral triangles of edge L over the whole
/// area, area / (√3/2 · L²) (an upper bound: L is the edge where the density
/// is largest).
double EstimateRemeshedPoints(const SurfaceMesh& surface, const SurfaceRemeshParameters& parameters)
{
  if (!(parameters.targetEdgeLength > 0.0))
  {
    return parameters.numberOfPoints;
  }
  double area = 0.0;
  for (const Triangle& t : surface.triangles)
  {
    area += 0.5 * AreaVector(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]).norm();
  }
  const double l = parameters.targetEdgeLength;
  return area / (0.5 * std::sqrt(3.0) * l * l);
}

/// Marks MergeablePin (odtSurfaceRepair.h) the fixed vertices of `freedom`
/// joined to another fixed vertex by an edge shorter than PinLinkFraction
/// of the target length there: a feature vertex next to any, a corner only
/// next to another corner (so that a CAD part's corner is never merged
/// into the feature vertex next to it); how many.
int MarkMergeablePins(const SurfaceMesh& surface, const std::vector<SurfaceVertexKind>& kinds,
  const Remesher& remesher, std::vector<char>& freedom)
{
  int pins = 0;
  for (const Triangle& t : surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = t[i], b = t[(i + 1) % 3];
      if (freedom[a] == RemovableVertex || freedom[b] == RemovableVertex)
      {
        continue;
      }
      const Vec3& p = surface.points[a];
      const Vec3& q = surface.points[b];
      if ((p - q).norm() < PinLinkFraction * remesher.TargetLength(0.5 * (p + q)))
      {
        const bool corners = kinds[a] == SurfaceVertexKind::Corner && kinds[b] == SurfaceVertexKind::Corner;
        for (int x : { a, b })
        {
          if (freedom[x] == FixedVertex && (corners || kinds[x] != SurfaceVertexKind::Corner))
          {
            freedom[x] = MergeablePin;
            ++pins;
          }
        }
      }
    }
  }
  return pins;
}

/// Merges away the face vertices of the triangles that intersect others or
/// are degenerate (odtSurfaceRepair.h); the corners and features stay. Then,
/// if the repair changed anything or corners and features lie far closer
/// together than the size, raises the smallest angles of the surface by
/// checked operations (TidyRepairedSurface, which may merge such pins), with the
/// remesher's projection and size.
void RepairDefects(SurfaceRemeshResult& result, const Remesher& remesher)
{
  std::vector<char> removable(result.kinds.size());
  for (std::size_t v = 0; v < removable.size(); ++v)
  {
    removable[v] = result.kinds[v] == SurfaceVertexKind::Face ? RemovableVertex : FixedVertex;
  }
  const SurfaceRepairResult repair = RepairSurfaceDefects(result.surface, result.trianglePatch, removable);
  std::vector<SurfaceVertexKind> kinds;
  std::vector<int> sources;
  std::vector<char> kept;
  for (int v : repair.keptVertices)
  {
    kinds.push_back(result.kinds[v]);
    sources.push_back(result.sourceVertex[v]);
    kept.push_back(removable[v]);
  }
  result.kinds.swap(kinds);
  result.sourceVertex.swap(sources);
  result.repairCollapses += repair.collapses;
  const int pins = MarkMergeablePins(result.surface, result.kinds, remesher, kept);
  if (!repair.clean || (repair.collapses == 0 && pins == 0))
  {
    return;
  }
  // The whole surface: the remesher's own last pass (CleanUp) is not
  // checked against crossings, so it cannot run after the repair; the tidy
  // is its checked replacement (on the femur scan most thin triangles are
  // pinned by corners, not where the repair worked).
  const std::vector<char> everywhere(kept.size(), 1);
  const SurfaceTidyResult tidy = TidyRepairedSurface(result.surface, result.trianglePatch, kept, everywhere,
    [&](int patch, const Vec3& p, const Vec3& normal) { return remesher.ProjectFace(patch, p, normal); },
    [&](const Vec3& x) { return remesher.TargetLength(x); });
  kinds.clear();
  sources.clear();
  for (int v : tidy.keptVertices)
  {
    kinds.push_back(result.kinds[v]);
    sources.push_back(result.sourceVertex[v]);
  }
  result.kinds.swap(kinds);
  result.sourceVertex.swap(sources);
  result.tidyOperations += tidy.flips + tidy.collapses + tidy.moves;
}

/// What the reference surface's noise treatment changed.
struct NoiseEdits
{
  int mergedPatchEdges = 0; ///< feature edges dropped around small patches
  int filledSpots = 0;      ///< crowded spots replaced by fans
};

/// One remeshing of `input` (RemeshSurface's work after its checks), with
/// the input's noise treated up to `noise` (ReferenceSurface); `edits` gets
/// what the treatment changed.
SurfaceRemeshResult RemeshOnce(const SurfaceMesh& input, const DensityField& density,
  const SurfaceRemeshParameters& parameters, NoiseTreatment noise, NoiseEdits& edits, Visitor* visitor)
{
  Remesher remesher(input, density, parameters, noise);
  remesher.VertexLimit = RemeshVertexLimitFactor * std::max(EstimateRemeshedPoints(input, parameters),
                                                   static_cast<double>(input.points.size())) + RemeshVertexLimitSlack;
  SurfaceRemeshResult result = remesher.Run(visitor);
  edits = { remesher.MergedPatchEdges(), remesher.FilledSpots() };
  result.filledNoiseSpots = edits.filledSpots;
  result.before = SummarizeTriangleAngles(input);
  if (!result.error.empty())
  {
    result.surface = {};
    return result;
  }
  // Never pass a broken surface on: the same checks as the mesher's input.
  // Self-intersections (input details below the target size) are refined
  // away locally, up to three times.
  for (int attempt = 0;; ++attempt)
  {
    RepairDefects(result, remesher);
    SurfaceMesh checked = result.surface;
    const SurfaceReport report = CheckAndRepairSurface(checked);
    if (report.ok && report.reorientedTriangles == 0 && !report.flipped)
    {
      break;
    }
    if (report.ok || report.selfIntersections == 0 || attempt == 3)
    {
      result.error = "the remeshed surface failed its check (" +
        (report.ok ? std::string("its orientation was inconsistent") : report.message) + ")";
      result.surface = {};
      return result;
    }
    const TriangleAngleSummary before = result.before;
    remesher.RefineAround(report.intersectingPairs, result);
    result.before = before;
    ++result.refinements;
  }
  result.after = SummarizeTriangleAngles(result.surface);
  return result;
}

} // namespace

const ParameterTable<SurfaceRemeshParameters>& SurfaceRemeshParameterTable()
{
  using P = SurfaceRemeshParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeParameter(&P::numberOfPoints, "NumberOfSurfacePoints", "", K::Integer, R::AtLeast(4),
      "target number of output vertices (when TargetEdgeLength is 0)"),
    MakeParameter(&P::targetEdgeLength, "TargetEdgeLength", "", K::Real, R::AtLeast(0),
      "target edge length where the density is largest (0: from NumberOfSurfacePoints)"),
    MakeParameter(&P::featureAngle, "FeatureAngle", "", K::Real, R::Closed(0, 180), "sharp-edge angle, degrees"),
    MakeParameter(&P::iterations, "NumberOfIterations", "", K::Integer, R::AtLeast(1),
      "split / collapse / flip / relax iterations"),
    MakeParameter(&P::relaxationSteps, "RelaxationSteps", "", K::Integer, R::AtLeast(1),
      "Lloyd relaxation sweeps per iteration"),
    MakeParameter(&P::densityFloor, "DensityFloor", "", K::Real, R::Closed(MinimumDensityFloor, 1),
      "lower bound of the density, relative to its maximum"),
    MakeParameter(&P::maximumMemory, "MaximumMemory", "", K::Real, R::AtLeast(0), "memory limit in MB: a run whose estimated peak is larger is refused (0: the memory available now)"),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[0]),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[1]),
  };
  return table;
}

std::string SurfaceRemeshParameters::check() const
{
  if (std::string why = CheckRanges(SurfaceRemeshParameterTable(), *this); !why.empty())
  {
    return why;
  }
  return this->surfaceRepair.check();
}

SurfaceRemeshResult RemeshSurface(const SurfaceMesh& input, const DensityField& density,
  const SurfaceRemeshParameters& parameters, Visitor* visitor)
{
  SurfaceRemeshResult result;
  result.error = parameters.check();
  if (!result.error.empty())
  {
    return result;
  }
  if (input.triangles.empty())
  {
    result.error = "the surface has no triangles";
    return result;
  }
  result.error = CheckMemory(EstimateRemesherMemory(EstimateRemeshedPoints(input, parameters)),
    parameters.maximumMemory, "the remeshed surface");
  if (!result.error.empty())
  {
    return result;
  }
  // The merge of small patches and the fill of crowded spots are bets on a
  // scan's noise (odtReferenceSurface.h, SmallestPatchFraction,
  // CrowdedFeatureLength): when their remesh fails the check, the next
  // weaker treatment is tried, down to the input and its features as they
  // are.
  NoiseTreatment noise = NoiseTreatment::FillCrowdedSpots;
  for (;;)
  {
    NoiseEdits edits;
    result = RemeshOnce(input, density, parameters, noise, edits, visitor);
    if (result.error.empty() || result.aborted)
    {
      break;
    }
    // Down to the next weaker level that changes the remesh.
    if (noise == NoiseTreatment::FillCrowdedSpots && edits.filledSpots > 0)
    {
      noise = NoiseTreatment::MergeSmallPatches;
    }
    else if (noise != NoiseTreatment::None && edits.mergedPatchEdges > 0)
    {
      noise = NoiseTreatment::None;
    }
    else
    {
      break;
    }
  }
  return result;
}

} // namespace odt
