// SPDX-License-Identifier: BSD-3-Clause
#include "odtPipeline.h"

#include "odtConstants.h"
#include "odtSizeControl.h"
#include "odtSurfaceCheck.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <string>
#include <unordered_map>

namespace odt
{

namespace
{
/// The boundary remeshing's share of the progress bar.
constexpr double RemeshShare = 0.1;
/// The fewest vertices a closed triangle surface has (a tetrahedron).
constexpr int MinimumSurfacePoints = 4;
/// A remeshed boundary that encloses a volume off the input's by more than
/// this fraction does not represent the part: the size asked for is too
/// coarse for it (the unit sphere at the edge length 2.5 became a
/// tetrahedron of 12% of its volume). Flat faces lose nothing at any size,
/// so a cube stays a cube; curved ones lose the chords' sagitta (h²/8R):
/// the sphere keeps 90% from about 30 vertices.
constexpr double MaximumRemeshVolumeError = 0.1;
/// A boundary too coarse for the part is remeshed again at half the edge
/// length (four times the vertices), at most this many times (4^6 = 4096).
constexpr int MaximumCoarseRemeshRetries = 6;

std::string Percent(double fraction)
{
  return std::to_string(static_cast<int>(std::lround(100.0 * fraction))) + "%";
}

std::string Number(double v)
{
  std::ostringstream s;
  s << std::setprecision(3) << v;
  return s.str();
}

/// Replaces result.boundary by its remeshing at `surfacePoints` vertices,
/// or at the size of `plan` when surfacePoints is 0; false when there is no
/// mesh to make (error, or aborted).
bool RemeshBoundary(PipelineResult& result, const DensityField& density, const DensityField* surfaceDensity,
  const MesherParameters& parameters, const SizePlan& plan, int surfacePoints, Visitor* visitor)
{
  const PowerDensity fromVolume(density, SurfaceDensityExponent);
  // A given surface density gets the cap too, at its own exponent.
  const FlooredDensity givenCapped(
    surfaceDensity ? *surfaceDensity : density, std::pow(plan.densityFloor, SurfaceDensityExponent));
  const DensityField& rhoS = surfaceDensity ? static_cast<const DensityField&>(givenCapped) : fromVolume;
  SurfaceRemeshParameters remesh;
  remesh.featureAngle = parameters.featureAngle;
  remesh.maximumMemory = parameters.maximumMemory;
  remesh.numberOfPoints = std::max(MinimumSurfacePoints, surfacePoints);
  if (surfacePoints == 0)
  {
    remesh.targetEdgeLength = SurfaceEdgeLengthScale(plan, rhoS);
  }
  PartVisitor progress(visitor, 0.0, RemeshShare);
  const double inputVolume = std::abs(SignedVolume(result.boundary));
  double firstError = 0.0;
  for (int retry = 0;; ++retry)
  {
    result.remeshing = RemeshSurface(result.boundary, rhoS, remesh, &progress);
    if (result.remeshing.aborted)
    {
      result.abortedWhileRemeshing = true;
      return false;
    }
    if (!result.remeshing.error.empty())
    {
      result.error = "Boundary remeshing failed: " + result.remeshing.error;
      return false;
    }
    const double volumeError = inputVolume > 0.0
      ? std::abs(std::abs(SignedVolume(result.remeshing.surface)) - inputVolume) / inputVolume
      : 0.0;
    if (retry == 0)
      firstError = volumeError;
    // Finer than the surface it remeshes, a remesh follows it no better: on
    // a noisy scan's wrap the volume error stays and each retry would only
    // quadruple the vertices (minutes).
    const bool asFineAsInput = result.remeshing.surface.points.size() >= result.boundary.points.size();
    if (volumeError <= MaximumRemeshVolumeError || retry == MaximumCoarseRemeshRetries || asFineAsInput)
    {
      if (retry > 0)
      {
        result.sizeTooCoarse = true;
        result.warnings.push_back("The size asked for is too coarse for the part: its boundary remeshed at it "
                                  "enclosed a volume " + Percent(firstError) + " off the input's; remeshed at " +
          std::to_string(result.remeshing.surface.points.size()) + " vertices (edge length " +
          Number(result.remeshing.targetEdgeLength) + ") instead, " + Percent(volumeError) + " off");
      }
      break;
    }
    // The remesher's edge length halved, in either mode.
    remesh.targetEdgeLength = 0.5 * result.remeshing.targetEdgeLength;
  }
  result.boundary = result.remeshing.surface;
  result.boundarySource = result.remeshing.sourceVertex;
  result.remesherCorner = result.remeshing.sourceVertex;
  result.boundaryRemeshed = true;
  return true;
}

/**
 * The sizes (odtSizeControl.h) and the boundary vertex count the remeshing
 * aims at (0: the plan's edge length), before the remeshing. The plan needs
 * the boundary vertex count: the input's when it is kept, the one matched
 * to the interior in count mode. Without a target or a cap the plan is only
 * reported, and a domain that cannot be sampled is left to the mesher to
 * report.
 */
bool PlanBeforeRemeshing(PipelineResult& result, const DomainSample& domain, const DensityField& density,
  const MesherParameters& parameters, int& surfacePoints)
{
  const bool sized = parameters.targetEdgeLength > 0.0 || parameters.maximumEdgeLength > 0.0;
  const int keptPoints = static_cast<int>(result.boundary.points.size());
  SizePlan& plan = result.sizes;
  plan = PlanSizes(domain, result.boundary, density, parameters, parameters.remeshBoundary ? 0 : keptPoints);
  if (!plan.error.empty())
  {
    if (sized)
    {
      result.error = "Cannot size the mesh: " + plan.error;
      return false;
    }
    plan = SizePlan();
    plan.numberOfInteriorPoints = parameters.numberOfInteriorPoints;
  }
  surfacePoints = parameters.numberOfSurfacePoints;
  if (parameters.remeshBoundary && surfacePoints == 0 && !(parameters.targetEdgeLength > 0.0))
  {
    const FlooredDensity capped(density, plan.densityFloor);
    surfacePoints = MatchingSurfacePoints(domain, result.boundary, capped, std::max(1, plan.numberOfInteriorPoints));
    if (surfacePoints <= 0)
    {
      result.error = "Boundary remeshing failed: the input surface could not be tetrahedralised to measure its "
                     "volume; set NumberOfSurfacePoints explicitly.";
      return false;
    }
    if (plan.error.empty() && domain.error.empty())
    {
      plan = PlanSizes(domain, result.boundary, density, parameters, surfacePoints);
    }
  }
  return true;
}
/// The interior count for ρ' at h₀ within the growth bound (the shape's
/// floor raised if needed), and the report's figures.
int ShapedCount(PipelineResult& result, ShapeSizing& shape, const DomainSample& domain, int boundaryPoints)
{
  const ShapeSizingParameters bounds;
  const int maximum = static_cast<int>(
    std::min(bounds.maximumGrowth * std::max(1, result.requestedInteriorPoints), 2.0e9));
  const int n = BoundShapeGrowth(shape, domain.points, domain.volume, result.sizes.densityMaximum,
    result.sizes.edgeLength, boundaryPoints, maximum);
  MeasureShapeSizing(shape, domain.points, result.shape);
  return std::max(n, result.requestedInteriorPoints);
}

/**
 * The density's gradation bounded (MesherParameters::densityGradation,
 * ShapeSizing::AddDensityGrading): null when the bound never bites (a
 * uniform density, or one that varies slowly enough). In count mode h₀ is
 * raised until ρ' at h₀ asks for the count the plan had (a fixed point: ρ'
 * depends on h₀, since the gradation is in lengths), so that the sizes the
 * mesh gets grade at g and NumberOfInteriorPoints is kept; with a target
 * edge length h₀ stays and the count grows. Updates result.sizes (edge
 * length, interior count) and, in count mode with the boundary remeshed,
 * the remesher's vertex count matched to ρ'.
 */
std::unique_ptr<ShapeSizing> GradeDensity(PipelineResult& result, const DensityField& sized,
  const DomainSample& domain, const MesherParameters& parameters, int& surfacePoints)
{
  SizePlan& plan = result.sizes;
  if (!(parameters.densityGradation > 0.0) || !(plan.edgeLength > 0.0) || !(plan.densityMaximum > 0.0) ||
    !domain.error.empty() || domain.points.empty())
  {
    return nullptr;
  }
  std::vector<Vec3> points = domain.points;
  points.insert(points.end(), result.boundary.points.begin(), result.boundary.points.end());
  ShapeSizingParameters grading;
  grading.gradation = parameters.densityGradation;
  const bool byCount = !(parameters.targetEdgeLength > 0.0);
  const int boundaryPoints = parameters.remeshBoundary && surfacePoints > 0 ? surfacePoints
                                                                            : static_cast<int>(result.boundary.points.size());
  // The count the plan has, interior and boundary (β·N_b) together: what
  // the fixed point keeps.
  const double total = plan.numberOfInteriorPoints + BoundaryVertexShare * boundaryPoints;
  double h0 = plan.edgeLength, shapeH0 = h0;
  std::unique_ptr<ShapeSizing> shape;
  for (int step = 0; step < 8; ++step)
  {
    auto next = std::make_unique<ShapeSizing>(sized, h0, plan.densityMaximum, grading);
    // μ_s at half the edge length: it is g-Lipschitz, so the trilinear
    // reading errs by at most g·h₀/2, where the size is h₀ or more.
    if (const std::string why = next->AddDensityGrading(points, 0.5 * h0); !why.empty())
    {
      result.warnings.push_back("the density's gradation could not be bounded (" + why + "): it is used as given");
      return nullptr;
    }
    if (!next->Applied())
    {
      break; // at this h₀ the bound no longer bites: the last one that did
    }
    shape = std::move(next);
    shapeH0 = h0;
    if (!byCount)
    {
      break;
    }
    const double n = ShapedInteriorPoints(domain.points, domain.volume, shape->Density(), plan.densityMaximum, h0, 0);
    const double ratio = n / std::max(1.0, total);
    if (std::abs(ratio - 1.0) < 0.01)
    {
      break;
    }
    h0 *= std::cbrt(ratio);
  }
  if (!shape)
  {
    return nullptr;
  }
  h0 = shapeH0;
  plan.edgeLength = h0;
  if (byCount)
  {
    if (parameters.remeshBoundary && parameters.numberOfSurfacePoints == 0)
    {
      const int matched = MatchingSurfacePoints(domain, result.boundary, shape->Density(),
        std::max(1, plan.numberOfInteriorPoints));
      surfacePoints = matched > 0 ? matched : surfacePoints;
    }
  }
  else
  {
    plan.numberOfInteriorPoints = std::max(plan.numberOfInteriorPoints,
      ShapedInteriorPoints(domain.points, domain.volume, shape->Density(), plan.densityMaximum, h0,
        static_cast<int>(result.boundary.points.size())));
  }
  result.shape.densitySources = shape->DensitySources();
  return shape;
}

/// Per vertex of `repaired`: the vertex of `input` with the same
/// coordinates bit for bit (the local repair keeps the input's points), else -1.
std::vector<int> InputVertexOf(const SurfaceMesh& repaired, const SurfaceMesh& input)
{
  struct Hash
  {
    std::size_t operator()(const Vec3& p) const
    {
      return std::hash<double>()(p.x()) * 73856093u ^ std::hash<double>()(p.y()) * 19349663u ^
        std::hash<double>()(p.z());
    }
  };
  struct Equal
  {
    bool operator()(const Vec3& a, const Vec3& b) const { return a == b; }
  };
  std::unordered_map<Vec3, int, Hash, Equal> index;
  for (int i = static_cast<int>(input.points.size()) - 1; i >= 0; --i)
  {
    index[input.points[i]] = i;
  }
  std::vector<int> source(repaired.points.size(), -1);
  for (std::size_t i = 0; i < repaired.points.size(); ++i)
  {
    const auto it = index.find(repaired.points[i]);
    source[i] = it == index.end() ? -1 : it->second;
  }
  return source;
}
/**
 * A wrap follows the input down to alpha (1e-2 of the diagonal), far below
 * the edge length h of a default run: a remesh at h cannot follow it (on a
 * noisy scan it crosses itself, or refines the crumples for minutes). So
 * the input is wrapped again with alpha = h, the scale the mesh resolves
 * anyway: still within the offset of the input, smooth at h. False (result
 * unchanged) when the boundary is not a wrap, alpha is already at h or
 * above, or the wrap fails.
 */
bool RewrapAtEdgeLength(
  PipelineResult& result, const SurfaceMesh& input, const MesherParameters& parameters, Visitor* visitor)
{
  // The plan's edge length where the density is largest (the remesher's own
  // is relative to its density's scale).
  const double h = result.sizes.edgeLength;
  if (!result.repair.wrapped || !(h > 0.0))
  {
    return false;
  }
  // Alpha is a fraction of the repair's own diagonal.
  const double diagonal = UsedDiagonal(input);
  SurfaceRepairParameters wrap = parameters.surfaceRepair;
  wrap.mode = SurfaceRepairParameters::Mode::Wrap;
  constexpr double LargestAlpha = 0.5; // SurfaceRepairParameterTable's range
  const double alpha = std::min(LargestAlpha, h / diagonal);
  if (!(diagonal > 0.0) || alpha <= std::max(wrap.wrapAlpha, result.repair.wrapAlpha))
  {
    return false;
  }
  wrap.wrapAlpha = alpha;
  PartVisitor repairing(visitor, 0.0, RemeshShare);
  RepairedSurface repaired = RepairSurface(input, wrap, &repairing);
  if (repaired.report.aborted)
  {
    result.abortedWhileRemeshing = true;
    return false;
  }
  if (!repaired.report.error.empty() || !CheckAndRepairSurface(repaired.surface).ok)
  {
    return false;
  }
  result.warnings.push_back("the wrapped surface is wrapped again with alpha at the edge length, " + Number(alpha) +
    " of the diagonal (was " + Number(result.repair.wrapAlpha) + "): its details below the edge length cannot be "
    "remeshed");
  result.repair = repaired.report;
  result.boundary = std::move(repaired.surface);
  result.boundarySource = InputVertexOf(result.boundary, input);
  result.error.clear();
  result.rewrapped = true;
  return true;
}

} // namespace

PipelineResult MeshSurface(const SurfaceMesh& surface, const DensityField& density,
  const DensityField* surfaceDensity, const MesherParameters& requested, Visitor* visitor)
{
  // A copy: a wrapped surface is remeshed even with remeshBoundary off (below).
  MesherParameters parameters = requested;
  PipelineResult result;
  if (const std::string why = parameters.check(); !why.empty())
  {
    result.error = "Invalid parameters: " + why;
    return result;
  }
  result.boundary = surface;
  // Per vertex of the repaired surface: the input vertex with its
  // coordinates, else -1 (empty when the surface was not repaired).
  std::vector<int> repairSource;
  if (parameters.surfaceRepair.mode != SurfaceRepairParameters::Mode::Off)
  {
    PartVisitor repairing(visitor, 0.0, RemeshShare);
    RepairedSurface repaired = RepairSurface(surface, parameters.surfaceRepair, &repairing);
    result.repair = repaired.report;
    if (repaired.report.aborted)
    {
      result.abortedWhileRemeshing = true;
      return result;
    }
    if (!repaired.report.error.empty())
    {
      result.error = "Surface repair failed: " + repaired.report.error;
      return result;
    }
    if (!repaired.report.untouched)
    {
      result.boundary = std::move(repaired.surface);
      result.warnings.push_back("the surface was broken and is " + DescribeRepair(result.repair));
      repairSource = InputVertexOf(result.boundary, surface);
      // The wrap keeps none of the input's triangles, so RemeshBoundary off
      // has nothing to keep; kept as it is, its triangles (about alpha
      // long, thousands of them) would dwarf the interior asked for and
      // every tet would touch the boundary (40 interior points in a wrap of
      // 8,000 vertices: mean radius ratio 0.35 after 100,000 improvement
      // operations and minutes). It is remeshed at the size asked instead.
      if (result.repair.wrapped && !parameters.remeshBoundary)
      {
        parameters.remeshBoundary = true;
        result.warnings.push_back("the wrapped surface has none of the input's triangles to keep: it is remeshed "
                                  "at the size asked although RemeshBoundary is off");
      }
    }
  }
  const SurfaceReport report = CheckAndRepairSurface(result.boundary);
  if (!report.ok)
  {
    result.error = "Invalid boundary surface: " + report.message;
    return result;
  }
  result.warnings.insert(result.warnings.end(), report.warnings.begin(), report.warnings.end());
  result.boundarySource.resize(result.boundary.points.size());
  std::iota(result.boundarySource.begin(), result.boundarySource.end(), 0);
  if (!repairSource.empty())
  {
    result.boundarySource = repairSource;
  }
  const DomainSample domain = SampleDomain(result.boundary);
  int surfacePoints = 0;
  if (!PlanBeforeRemeshing(result, domain, density, parameters, surfacePoints))
  {
    return result;
  }
  // With a cap the density is raised to the cap's (FlooredDensity); a floor
  // of 0 leaves it as it is.
  const FlooredDensity sized(density, result.sizes.densityFloor);
  result.requestedInteriorPoints = result.sizes.numberOfInteriorPoints;
  // One size field (odtShapeSizing.h): where the part is thinner than two
  // edges, the density both the remesher and the interior see is raised,
  // and the remeshing then aims at h₀ under that density (not at a count).
  // Only with the boundary remeshed: a kept boundary cannot follow; and
  // only when asked (MesherParameters::shapeSizing, off while unfinished).
  const auto shapeStart = std::chrono::steady_clock::now();
  std::unique_ptr<ShapeSizing> shape = GradeDensity(result, sized, domain, parameters, surfacePoints);
  if (parameters.shapeSizing && parameters.remeshBoundary && result.sizes.edgeLength > 0.0 &&
    result.sizes.densityMaximum > 0.0 && domain.error.empty())
  {
    if (!shape)
    {
      shape = std::make_unique<ShapeSizing>(
        sized, result.sizes.edgeLength, result.sizes.densityMaximum, ShapeSizingParameters());
    }
    result.shape.error = shape->AddThinParts(result.boundary);
    if (!result.shape.error.empty())
    {
      result.warnings.push_back("the thin parts could not be sized (" + result.shape.error +
        "): the interior keeps the size asked there");
      shape.reset();
    }
    else if (shape->Applied())
    {
      result.sizes.numberOfInteriorPoints =
        ShapedCount(result, *shape, domain, static_cast<int>(result.boundary.points.size()));
      surfacePoints = parameters.numberOfSurfacePoints;
    }
  }
  const auto shapeSeconds = [&]() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - shapeStart).count();
  };
  const DensityField& meshDensity = shape && shape->Applied() ? shape->Density() : sized;
  result.shape.seconds = shapeSeconds();
  // A wrap keeps details down to alpha, far below the edge length at the
  // default count; the remesh cannot follow them (it crosses itself, or
  // refines for minutes on a noisy scan's crumples): wrapped again at the
  // edge length first, the scale the mesh resolves.
  if (parameters.remeshBoundary && RewrapAtEdgeLength(result, surface, parameters, visitor))
  {
    repairSource = result.boundarySource;
  }
  if (result.abortedWhileRemeshing)
  {
    return result;
  }
  const bool remeshed = !parameters.remeshBoundary ||
    RemeshBoundary(result, meshDensity, surfaceDensity, parameters, result.sizes, surfacePoints, visitor);
  if (!remeshed)
  {
    if (result.abortedWhileRemeshing)
    {
      return result;
    }
    // The remesher could not make a valid surface at this size (on scans:
    // details finer than the edge length that three local refinements do
    // not resolve). The input triangles still bound a valid mesh: keep them,
    // as RemeshBoundary off would, and say so, rather than give no mesh.
    result.warnings.push_back(result.error + "; the input triangles are kept as the boundary instead");
    result.error.clear();
  }
  if (result.boundaryRemeshed && !repairSource.empty())
  {
    for (int& source : result.boundarySource)
    {
      source = source >= 0 ? repairSource[source] : -1;
    }
  }
  if (parameters.remeshBoundary && parameters.targetEdgeLength > 0.0)
  {
    // The interior count for the boundary the mesh has.
    result.sizes = PlanSizes(domain, result.boundary, density, parameters, static_cast<int>(result.boundary.points.size()));
    result.requestedInteriorPoints = result.sizes.numberOfInteriorPoints;
    // The bounded gradation raised the density: the count for ρ' (h₀ is
    // the target, as GradeDensity had it).
    if (shape && shape->DensitySources() > 0)
    {
      result.sizes.numberOfInteriorPoints = std::max(result.sizes.numberOfInteriorPoints,
        ShapedInteriorPoints(domain.points, domain.volume, shape->Density(), result.sizes.densityMaximum,
          result.sizes.edgeLength, static_cast<int>(result.boundary.points.size())));
    }
  }
  // The interior follows the boundary the remesher made: where it refined
  // beyond the size asked (for the shape), the size grades inward from
  // the boundary's own; then the count for ρ' and this boundary.
  if (shape && parameters.shapeSizing && result.boundaryRemeshed)
  {
    const auto again = std::chrono::steady_clock::now();
    if (const std::string why = shape->AddBoundary(result.boundary); !why.empty())
    {
      result.warnings.push_back("the interior could not follow the remeshed boundary's size (" + why + ")");
    }
    if (shape->Applied())
    {
      result.sizes.numberOfInteriorPoints =
        ShapedCount(result, *shape, domain, static_cast<int>(result.boundary.points.size()));
    }
    result.shape.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - again).count();
  }
  const DensityField& volumeDensity = shape && shape->Applied() ? shape->Density() : sized;
  if (!result.sizes.warning.empty())
  {
    result.warnings.push_back(result.sizes.warning);
  }
  result.boundaryAngles = SummarizeTriangleAngles(result.boundary);
  const double start = parameters.remeshBoundary ? RemeshShare : 0.0;
  PartVisitor meshing(visitor, start, 1.0 - start);
  // The input triangles are kept exactly unless the boundary was remeshed
  // (not when the remeshing failed and fell back to them): only then may
  // the improvement slide boundary vertices.
  MesherParameters stages = parameters;
  stages.numberOfInteriorPoints = result.sizes.numberOfInteriorPoints;
  stages.improvement.boundaryVertexSliding = result.boundaryRemeshed && parameters.boundaryVertexSliding;
  // Kept input triangles make locked slivers by the hundred that no interior
  // vertex mends (the femur's: 1893), at a cost of seconds each: the
  // locked-sliver insertion is for the remeshed boundary, whose few it does.
  if (!result.boundaryRemeshed)
  {
    stages.improvement.lockedSliverAngle = 0.0;
  }
  // Remesher corners are input vertices, written back bit for bit: they
  // stay put (ImproveParameters::fixedVertices).
  for (std::size_t i = 0; result.boundaryRemeshed && i < result.remesherCorner.size(); ++i)
  {
    if (result.remesherCorner[i] >= 0)
    {
      stages.improvement.fixedVertices.push_back(static_cast<int>(i));
    }
  }
  GenerateMesh(result.boundary, volumeDensity, stages, result.mesher, &meshing);
  if (!result.mesher.error.empty())
  {
    result.error = "Mesh generation failed: " + result.mesher.error;
  }
  return result;
}

} // namespace odt
