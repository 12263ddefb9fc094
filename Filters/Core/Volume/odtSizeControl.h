// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtSizeControl.h
 * @brief Absolute sizes: the edge length, the number of points and the
 *        density, and how one follows from the others.
 *
 * The relation (derived here, measured in vtk.TestODTMesherSizes):
 * - ODT equidistributes ρ·h⁵ (odtConstants.h), so the local edge length is
 *   h(x) = h₀·(ρ(x)/ρ_max)^(-1/5), h₀ being the edge length where the
 *   density is largest (`edgeLength` below; for a uniform density the edge
 *   length everywhere).
 * - A mesh of near-regular tets with mean edge length h̄ has a volume per
 *   vertex V/N = κ·h̄³, κ = (T/N)·(mean tet volume)/h̄³: regular tets of
 *   edge h̄ (volume h̄³/(6√2) = 0.118·h̄³) at the 4.7–5.1 tets per vertex of
 *   our meshes give κ ≈ 0.55–0.60. Measured (VolumePerVertex below), with
 *   N counting boundary vertices at the share β: 0.598–0.616 on the cube,
 *   the sphere and the L-shape, remeshed boundaries, 1000–4000 interior
 *   points; 0.633 on the cube with its kept 2402-vertex boundary.
 * - So a domain needs N = ∫ dV / (κ·h(x)³) = ∫ (ρ/ρ_max)^(3/5) dV / (κ·h₀³)
 *   vertices. Boundary vertices sit on the surface, where only about half
 *   of their cell is inside: the interior points are
 *   N_i = ∫ (ρ/ρ_max)^(3/5) dV / (κ·h₀³) − β·N_b with N_b the boundary
 *   vertices and β = BoundaryVertexShare.
 * - A maximum edge length H caps h(x): h = min(h₀·(ρ/ρ_max)^(-1/5), H), the
 *   same as raising ρ to at least ρ_max·(h₀/H)⁵ (FlooredDensity).
 * Either the interior point count is given (h₀ follows, and with a cap it
 * is found by bisection, since the cap changes the integral; a cap that
 * needs more points than given raises the count, with a warning) or h₀ is
 * (the count follows). The integral is a Monte Carlo estimate over fixed-seed
 * samples of the domain (cavities excluded), ρ_max the largest density seen
 * at them and at the boundary vertices.
 */
#ifndef odtSizeControl_h
#define odtSizeControl_h

#include "odtDensity.h"
#include "odtMesher.h"
#include "odtTypes.h"

#include <string>
#include <vector>

namespace odt
{

/// κ in V/(N_i + β·N_b) = κ·h̄³, h̄ the mean edge length of the tet mesh
/// (all edges): the mean of the default meshes (global ODT, sliver
/// perturbation, remeshed boundary) of the cube at 1000 and 4000, the
/// sphere and the L-shape at 2000 interior points (0.598, 0.616, 0.613,
/// 0.604).
constexpr double VolumePerVertex = 0.61;
/// β: boundary vertices count as this fraction of an interior vertex in
/// the count (half of a boundary vertex's cell is outside the domain).
constexpr double BoundaryVertexShare = 0.5;

/// Monte Carlo samples of a domain, uniform in its volume.
struct DomainSample
{
  std::string error; ///< empty on success
  double volume = 0.0;
  std::vector<Vec3> points;
};

/// `count` fixed-seed uniform samples of the domain bounded by `boundary`
/// (closed, oriented; its cavities excluded), from the constrained Delaunay
/// tetrahedralisation of the boundary alone.
DomainSample SampleDomain(const SurfaceMesh& boundary, int count = 20000);

/// What follows from the size parameters for one domain and density.
struct SizePlan
{
  std::string error; ///< empty on success
  /// Set when the plan departs from what was asked (a cap that needs more
  /// points than the count given).
  std::string warning;
  /// Interior points to sample.
  int numberOfInteriorPoints = 0;
  /// h₀: the edge length expected where the density is largest.
  double edgeLength = 0.0;
  /// ρ_max, the largest density seen in the domain.
  double densityMaximum = 0.0;
  /// With a cap: the density is raised to at least this (absolute); else 0.
  double densityFloor = 0.0;
  /// Volume of the domain.
  double volume = 0.0;
};

/**
 * The interior point count, h₀ and the density floor for the domain of
 * `domain` (SampleDomain of `boundary`, normalised and validated) with
 * density ρ and the sizes of `parameters` (numberOfInteriorPoints,
 * targetEdgeLength, maximumEdgeLength, in the boundary's coordinates, as
 * checked by MesherParameters::check()), when the mesh will have
 * `numberOfBoundaryPoints` boundary vertices. See the file comment.
 */
SizePlan PlanSizes(const DomainSample& domain, const SurfaceMesh& boundary, const DensityField& density,
  const MesherParameters& parameters, int numberOfBoundaryPoints);

/**
 * The remesher's edge length scale (SurfaceRemeshParameters::
 * targetEdgeLength, the edge where ρ_s equals its UpperBound()) that gives
 * boundary edges of h₀ where the volume density is ρ_max, for a surface
 * density ρ_s ≈ ρ^(4/5): h₀·(ρ_max^(4/5) / UB(ρ_s))^(1/4).
 */
double SurfaceEdgeLengthScale(const SizePlan& plan, const DensityField& surfaceDensity);

/**
 * The number of boundary vertices that matches `interiorPoints` free vertices
 * in the domain sampled by `domain`, bounded by `boundary`, with volume
 * density ρ: the boundary edge length then equals the interior one where
 * they meet. With the volume mesh spacing h ∝ ρ^(-1/5) and the boundary's
 * ρ_s = ρ^(4/5), N_s = k·∫ρ^(2/5) dA · (N_i / ∫ρ^(3/5) dV)^(2/3), k = 1.14
 * measured on our cube (2402 boundary and 6607 interior vertices at
 * matching spacing). Returns 0 if the domain has no samples.
 */
int MatchingSurfacePoints(
  const DomainSample& domain, const SurfaceMesh& boundary, const DensityField& density, int interiorPoints);

/// ρ raised to at least a floor: the density of a size cap.
class FlooredDensity : public DensityField
{
public:
  FlooredDensity(const DensityField& base, double floor);
  double Evaluate(const Vec3& p) const override;
  double UpperBound() const override;

private:
  const DensityField& Base;
  double Floor;
};

} // namespace odt

#endif
