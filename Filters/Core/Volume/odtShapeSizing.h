// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtShapeSizing.h
 * @brief One size field for the boundary and the interior: the size the
 *        shape needs (thin parts, a boundary refined beyond the size
 *        asked), graded inward, folded into the density both the remesher
 *        and the volume stages use.
 *
 * Why (issue 34): the size the user asks for (NumberOfInteriorPoints, or
 * TargetEdgeLength) sets h₀, and the density sets h(x) = h₀·(ρ/ρ_max)^(-1/5)
 * (odtSizeControl.h). A part thinner than about two such edges gets no
 * interior layer: its tets span the whole thickness with four boundary
 * vertices (locked slivers no free vertex mends), and where the remesher
 * refines the boundary on its own (a limb thinner than the edge intersects
 * itself and is refined, odtSurfaceRemesher.h) the interior keeps the coarse
 * size, so every tet there touches the boundary. On a toy figure with thin
 * limbs at the default 1000 points: a mean radius ratio of 0.43.
 *
 * What: the shape size μ_s(x) = min over sources y of (μ(y) + g·|x − y|),
 * the sources being
 *  - the samples of the input surface with their local feature size
 *    (odtSizingField.h: distance to the nearest Amenta-Bern pole, the
 *    medial ball filter at MinimumPoleAngle so that the blunt edges of a
 *    box are not sources, thin walls and tubes are), μ(y) = lfs(y): half the
 *    thickness of a wall, so a part thinner than two edge lengths (lfs < h)
 *    gets edges of at most its half-thickness, which puts one layer of free
 *    vertices between its sides;
 *  - after the remeshing, the boundary vertices whose incident edges are
 *    markedly shorter (BoundaryFinerRatio) than the size asked there, with
 *    μ(y) = their mean edge length: the interior follows the boundary's
 *    actual size;
 * and g the gradation (0.4, the sizing field's default). μ_s is computed on
 * a uniform grid by the sizing field's vector propagation (exactly
 * g-Lipschitz between neighbours) and read by trilinear interpolation. The
 * local edge length is then h(x) = max(μ_floor, min(h₀·(ρ/ρ_max)^(-1/5),
 * μ_s(x))), i.e. the density ρ'(x) = max(ρ(x), ρ_max·(h₀/μ(x))⁵), which the
 * remesher (as ρ'^(4/5)) and the optimiser both use, and the interior count
 * follows from ρ' at h₀ (PlanSizes): NumberOfInteriorPoints is a target
 * the shape may exceed. μ_floor = h₀·MinimumSizeFraction bounds the
 * refinement (a limb of a tenth of the edge costs 1000 times the points),
 * raised further when the count would grow beyond MaximumGrowth times the
 * count asked, so that a run stays within the time budget: such a thin part
 * then has no interior layer, and the report says so.
 *
 * Sampling: the interior points are drawn ∝ ρ·(ρ'/ρ)^(3/5) (SamplingDensity):
 * where the shape does not refine it is ρ, the paper's sampling, bit for bit;
 * where it does, the points are as many as ρ'^(3/5) (the count's integrand)
 * puts there. Drawing ∝ ρ' would put (h₀/μ)² times too many in a thin part.
 */
#ifndef odtShapeSizing_h
#define odtShapeSizing_h

#include "odtDensity.h"
#include "odtSizingField.h"
#include "odtTypes.h"

#include <memory>
#include <string>
#include <vector>

namespace odt
{

/// A density whose initial interior points are drawn from another one
/// (GenerateMesh's sampler asks for it).
class SampledDensity : public DensityField
{
public:
  /// The density the interior points are drawn from.
  virtual const DensityField& SamplingDensity() const = 0;
};

struct ShapeSizingParameters
{
  /// Gradation g of μ_s (the sizing field's default). > 0.
  double gradation = 0.4;
  /// μ_s = lfs / thicknessScale at a source sample: 1 refines where the
  /// part is thinner than two edges (lfs = half the thickness < h).
  double thicknessScale = 1.0;
  /// μ never below h₀ × this.
  double minimumSizeFraction = 1.0 / 6.0;
  /// The interior count may grow to at most this × the count asked; above
  /// it μ_floor is raised.
  double maximumGrowth = 12.0;
  /// A remeshed boundary vertex is a source when its mean edge length is
  /// below this × the size asked there (shorter than asked by far: refined
  /// for shape, not the usual scatter of a remeshing around its target).
  double boundaryFinerRatio = 0.7;
  /// The medial ball filter of the local feature size (degrees,
  /// SizingFieldParameters::minimumPoleAngle): 100 ignores box edges.
  double minimumPoleAngle = 100.0;
  /// Surface samples for the local feature size, at most.
  double maximumSamples = 150000.0;
  /// Grid nodes of μ_s, at most.
  double maximumGridPoints = 1.0e6;
};

/// What the shape asked for, for the report and the field data.
struct ShapeSizingReport
{
  /// Empty unless the shape sizing could not be computed (the run then goes
  /// on without it: a warning).
  std::string error;
  /// μ_s is below the size asked somewhere: the density was raised.
  bool applied = false;
  /// Share of the domain's volume (of PlanSizes' samples) where the shape
  /// shrank the size.
  double refinedVolumeFraction = 0.0;
  /// Share where the shape asked for less than μ_floor (parts too thin for an
  /// interior layer within the budget).
  double flooredVolumeFraction = 0.0;
  /// The smallest μ_s over the grid, and the floor used (normalised units).
  double minimumShapeSize = 0.0;
  double floorSize = 0.0;
  /// Sources: surface samples thinner than two edges, remeshed boundary
  /// vertices finer than asked.
  int thinSources = 0;
  /// Sources of the density's gradation bound (domain samples and boundary
  /// vertices; 0 when the bound did not bite).
  int densitySources = 0;
  int boundarySources = 0;
  double seconds = 0.0;
};

/// μ_s on a grid and the density ρ' it gives (see the file comment).
class ShapeSizing
{
public:
  /// h₀ and ρ_max: PlanSizes' edgeLength and densityMaximum, base: the
  /// density (with its cap) the shape refines. Nothing is applied until
  /// AddThinParts or AddBoundary finds a source.
  ShapeSizing(const DensityField& base, double h0, double rhoMax, const ShapeSizingParameters& parameters);

  /// Sources from the local feature size of `surface` (closed, oriented,
  /// normalised coordinates). Returns an error message, empty on success.
  std::string AddThinParts(const SurfaceMesh& surface);
  /**
   * Sources from the base density itself, so that the size it asks grows by
   * at most the gradation g away from small sizes (the density's own
   * gradation bounded, MesherParameters::densityGradation): every point of
   * `points` (the domain's samples and the boundary's vertices) with μ(y)
   * = BaseSize(y), on a grid of spacing at least `spacing`. It must be
   * the first source of this object (an error otherwise): GradeDensity
   * makes one for it, the thin parts and the boundary come after. Applied() is
   * true only when μ_s is below the base size by more than 1% at one of
   * the points at least: a density that varies within the bound (a uniform
   * one) leaves ρ' = ρ, bit for bit. Returns an error message, empty on
   * success.
   */
  std::string AddDensityGrading(const std::vector<Vec3>& points, double spacing);
  /// Sources from the boundary vertices of `boundary` whose mean edge
  /// length is below boundaryFinerRatio × the size ρ' asks there (before
  /// this call). Returns an error message, empty on success.
  std::string AddBoundary(const SurfaceMesh& boundary);

  /// True once μ_s is below the size asked at some source.
  bool Applied() const { return this->Active; }
  /// The density ρ' (valid while this object lives).
  const DensityField& Density() const { return *this->Combined; }
  /// μ_floor; raised by the pipeline when the count would grow too much.
  void SetFloor(double floor) { this->Floor = floor; }
  double GetFloor() const { return this->Floor; }
  double MinimumShapeSize() const { return this->MinimumSize; }
  int ThinSources() const { return this->NumberOfThinSources; }
  int DensitySources() const { return this->NumberOfDensitySources; }
  int BoundarySources() const { return this->NumberOfBoundarySources; }
  /// The local edge length asked at p: max(floor, min(h_base(p), μ_s(p))).
  double Size(const Vec3& p) const;
  /// h_base(p) = h₀·(ρ(p)/ρ_max)^(-1/5).
  double BaseSize(const Vec3& p) const;
  /// μ_s(p) (trilinear on the grid; +∞ without sources).
  double ShapeSize(const Vec3& p) const;

private:
  /// Widens the bounds of the grid (Lo, Hi) to hold p.
  void Include(const Vec3& p);
  /// μ_s on a grid of spacing at least max(floor, minimumSpacing).
  std::string Propagate(double minimumSpacing = 0.0);

  const DensityField& Base;
  double H0, RhoMax;
  ShapeSizingParameters Parameters;
  double Floor;
  bool Active = false;
  SurfaceSamples Sources;
  int NumberOfThinSources = 0, NumberOfBoundarySources = 0, NumberOfDensitySources = 0;
  Vec3 Lo = Vec3::Zero(), Hi = Vec3::Zero(); ///< bounds of the surfaces seen
  bool Seen = false;
  UniformGrid Grid;
  std::vector<double> Mu;
  double MinimumSize = 0.0;
  std::unique_ptr<DensityField> Combined;
};

/**
 * The interior points the domain sampled by `domainPoints` (uniform, of
 * volume `volume`) needs at h₀ with density ρ' (ρ_max the base's maximum)
 * and `boundaryPoints` boundary vertices: odtSizeControl.h's
 * ∫(ρ'/ρ_max)^(3/5) dV / (κ·h₀³) − β·N_b, at least 0.
 */
int ShapedInteriorPoints(const std::vector<Vec3>& domainPoints, double volume, const DensityField& shaped,
  double rhoMax, double h0, int boundaryPoints);

/**
 * Raises the floor of `sizing` (bisection between its floor and h₀) until
 * ShapedInteriorPoints is at most `maximum`; returns the count at the floor
 * kept.
 */
int BoundShapeGrowth(ShapeSizing& sizing, const std::vector<Vec3>& domainPoints, double volume, double rhoMax,
  double h0, int boundaryPoints, int maximum);

/// The refined and floored shares of the domain (ShapeSizingReport).
void MeasureShapeSizing(const ShapeSizing& sizing, const std::vector<Vec3>& domainPoints, ShapeSizingReport& report);

} // namespace odt

#endif
