// SPDX-License-Identifier: BSD-3-Clause
// The remesher's iterations, its local refinement and its output
// (odtRemesher.h).
#include "odtRemesher.h"

#include "odtGeometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace odt
{
namespace remesher
{

Remesher::Remesher(const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters,
  NoiseTreatment noise)
  : Parameters(parameters)
  , Reference(input, parameters.featureAngle, InitialEdgeLength(input, density, parameters), noise)
  , Size{ density, std::max(density.UpperBound(), 1e-300), 1.0, {} }
{
  WorkMesh& w = this->Mesh;
  // The reference's points and triangles: the input's, with the crowded
  // spots filled (the fans' centres are no input vertex).
  w.X = this->Reference.Points;
  w.Kind = this->Reference.Kind;
  w.Owner = this->Reference.Owner;
  w.Source.resize(w.X.size());
  std::iota(w.Source.begin(), w.Source.end(), 0);
  std::fill(w.Source.begin() + static_cast<std::ptrdiff_t>(input.points.size()), w.Source.end(), -1);
  w.Alive.assign(w.X.size(), 0);
  w.Tris = this->Reference.Triangles;
  w.TriPatch = this->Reference.Patch;
  for (const Triangle& t : w.Tris)
  {
    for (int v : t)
    {
      w.Alive[v] = 1;
    }
  }
  w.Feature = this->Reference.FeatureCurve;

  this->Size.C = WithFeatureVertices(InitialEdgeLength(input, density, parameters), density, parameters);
}

/**
 * c from the area alone (InitialEdgeLength) ignores the vertices the
 * feature curves need, one per c of their length. Where the curves are
 * long for the area (a box 1e6 × 1 × 1: 4e6 of feature length on 4e6 of
 * area) they alone took 26 times the count asked for: the first splits
 * filled the mesh up to VertexLimit, and the collapses that the count's
 * correction of c then asked for took 100 s on a 12-triangle box. Where
 * the curves alone would take more than the count, c solves
 * N = A/c² + F/c instead (A/c², InitialEdgeLength's area term; F, the
 * feature length weighted by (ρ/ρ_ref)^(1/4), the size's law); elsewhere
 * (any part whose features take fewer vertices than the count asked for)
 * c is unchanged.
 */
double Remesher::WithFeatureVertices(
  double c, const DensityField& density, const SurfaceRemeshParameters& parameters) const
{
  if (parameters.targetEdgeLength > 0.0 || !(c > 0.0))
  {
    return c;
  }
  const double reference = std::max(density.UpperBound(), 1e-300);
  double featureLength = 0.0;
  for (const auto& [key, curve] : this->Mesh.Feature)
  {
    const Vec3& a = this->Mesh.X[EdgeKeyFirst(key)];
    const Vec3& b = this->Mesh.X[EdgeKeySecond(key)];
    featureLength += (a - b).norm() * std::pow(std::max(density.Evaluate(0.5 * (a + b)), 0.0) / reference, 0.25);
  }
  const double n = parameters.numberOfPoints;
  if (featureLength / c <= n)
  {
    return c;
  }
  const double area = n * c * c; // A: the area term gave n = A / c²
  // A x² + F x − n = 0 for x = 1/c, its positive root.
  const double x = (-featureLength + std::sqrt(featureLength * featureLength + 4.0 * area * n)) / (2.0 * area);
  return 1.0 / x;
}

double Remesher::InitialEdgeLength(
  const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters)
{
  if (parameters.targetEdgeLength > 0.0)
  {
    return parameters.targetEdgeLength;
  }
  // An equilateral mesh of edge L has √3/2·L² of area per vertex:
  // N = ∫ 2/(√3 L²) dA = 2/(√3 c²) ∫ (ρ/ρ_ref)^(1/2) dA.
  const double reference = std::max(density.UpperBound(), 1e-300);
  double integral = 0.0;
  for (const Triangle& t : input.triangles)
  {
    const Vec3& a = input.points[t[0]];
    const Vec3& b = input.points[t[1]];
    const Vec3& c = input.points[t[2]];
    const double area = 0.5 * AreaVector(a, b, c).norm();
    integral += area * std::sqrt(std::max(density.Evaluate((a + b + c) / 3.0), 0.0) / reference);
  }
  return std::sqrt(2.0 / std::sqrt(3.0) * integral / parameters.numberOfPoints);
}

SurfaceRemeshResult Remesher::Run(Visitor* visitor)
{
  SurfaceRemeshResult result;
  result.featureEdges = static_cast<int>(this->Reference.FeatureCurve.size());
  result.featureCurves = static_cast<int>(this->Reference.CurveSegments.size());
  const int iterations = this->Parameters.iterations;
  for (int it = 0; it < iterations; ++it)
  {
    if (visitor && visitor->ShouldAbort())
    {
      result.aborted = true;
      result.error = "aborted";
      return result;
    }
    this->Iterate();
    if (it == 0)
    {
      this->Jitter(); // after the first splits have made face vertices
    }
    // The count follows c⁻²: correct c while there are iterations left to
    // settle the mesh at the corrected size.
    if (!(this->Parameters.targetEdgeLength > 0.0) && it >= 1 && it + 3 < iterations)
    {
      const double ratio = static_cast<double>(this->Mesh.AliveVertices()) / this->Parameters.numberOfPoints;
      this->Size.C *= std::sqrt(std::clamp(ratio, 0.25, 4.0));
    }
    result.iterations = it + 1;
    if (visitor)
    {
      visitor->OnProgress(static_cast<double>(it + 1) / (iterations + 1), "remeshing the surface");
    }
  }
  this->CleanUp();
  result.targetEdgeLength = this->Size.C;
  this->Compact(result);
  return result;
}

void Remesher::RefineAround(const std::vector<std::array<int, 2>>& pairs, SurfaceRemeshResult& result)
{
  std::vector<Sizing::Spot> round;
  for (const auto& pair : pairs)
  {
    for (int t : pair)
    {
      const Triangle& tri = result.surface.triangles[t];
      const Vec3 centre =
        (result.surface.points[tri[0]] + result.surface.points[tri[1]] + result.surface.points[tri[2]]) / 3.0;
      round.push_back({ centre, 4.0 * this->Size(centre), 0.5 });
    }
  }
  this->Size.Spots.push_back(std::move(round));
  for (int it = 0; it < 4; ++it)
  {
    this->Iterate();
  }
  this->CleanUp();
  SurfaceRemeshResult refined;
  refined.featureEdges = result.featureEdges;
  refined.featureCurves = result.featureCurves;
  refined.iterations = result.iterations + 4;
  refined.targetEdgeLength = result.targetEdgeLength;
  refined.repairCollapses = result.repairCollapses;
  refined.tidyOperations = result.tidyOperations;
  this->Compact(refined);
  result = std::move(refined);
}

void Remesher::Iterate()
{
  for (int pass = 0; pass < 10 && this->Mesh.AliveVertices() < this->VertexLimit && this->SplitLongEdges() > 0;
       ++pass)
  {
  }
  // Collapses are done on an independent set of edges per pass.
  for (int pass = 0; pass < 20 && this->CollapseEdges() > 0; ++pass)
  {
  }
  this->FlipToDelaunay();
  for (int s = 0; s < this->Parameters.relaxationSteps; ++s)
  {
    this->Relax();
  }
  this->FlipToDelaunay();
}

void Remesher::CleanUp()
{
  for (int round = 0; round < 5; ++round)
  {
    const int removed = this->CollapseEdges(true);
    for (int s = 0; s < this->Parameters.relaxationSteps; ++s)
    {
      this->Relax();
      this->FlipToDelaunay();
    }
    if (removed == 0)
    {
      break;
    }
  }
}

void Remesher::Compact(SurfaceRemeshResult& result)
{
  const WorkMesh& w = this->Mesh;
  std::vector<int> index(w.X.size(), -1);
  for (const Triangle& t : w.Tris)
  {
    for (int v : t)
    {
      if (index[v] < 0)
      {
        index[v] = static_cast<int>(result.surface.points.size());
        result.surface.points.push_back(w.X[v]);
        result.kinds.push_back(w.Kind[v]);
        result.sourceVertex.push_back(w.Kind[v] == SurfaceVertexKind::Corner ? w.Source[v] : -1);
        result.corners += w.Kind[v] == SurfaceVertexKind::Corner;
      }
    }
  }
  for (std::size_t i = 0; i < w.Tris.size(); ++i)
  {
    const Triangle& t = w.Tris[i];
    result.surface.triangles.push_back({ index[t[0]], index[t[1]], index[t[2]] });
    result.trianglePatch.push_back(w.TriPatch[i]);
  }
}

} // namespace remesher
} // namespace odt
