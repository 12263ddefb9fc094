// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtConstants.h
 * @brief The numbers of the theory that several parts of the code use, each
 *        with where it comes from.
 *
 * Optimal Delaunay triangulations in 3D equidistribute ρ·h⁵ (the energy of
 * a tetrahedron of size h is ∝ ρ·h⁵: ∫ρ|x − x_τ|² over a volume h³), so the
 * mesh size follows h ∝ ρ^(-1/5) (paper section 2.2, our
 * vtk.TestODTMesherGradation). A 2D centroidal Voronoi tessellation
 * equidistributes ρ_s·h⁴, so the surface density whose triangles match a
 * volume density ρ at the boundary is ρ_s = ρ^(4/5).
 */
#ifndef odtConstants_h
#define odtConstants_h

namespace odt
{

constexpr double Pi = 3.14159265358979323846;

/// h ∝ ρ^VolumeSizeExponent for an ODT volume mesh.
constexpr double VolumeSizeExponent = -1.0 / 5.0;
/// ρ_s = ρ^SurfaceDensityExponent: the surface density that matches the
/// volume density ρ (ρ_s·h⁴ = ρ·h⁵ / h with h ∝ ρ^(-1/5)).
constexpr double SurfaceDensityExponent = 4.0 / 5.0;
/// The number of vertices in a volume V is ∝ ∫ρ^VolumeCountExponent dV
/// (one vertex per h³ with h ∝ ρ^(-1/5)).
constexpr double VolumeCountExponent = 3.0 / 5.0;
/// The number of boundary vertices is ∝ ∫ρ^SurfaceCountExponent dA (one per
/// h² at the boundary).
constexpr double SurfaceCountExponent = 2.0 / 5.0;

/// The ODT energy scales as length⁵ (∫ over a volume of a squared
/// distance) and its gradient as length⁴: how the core's normalised
/// values are reported in the input's units.
constexpr int EnergyLengthPower = 5;
constexpr int GradientLengthPower = 4;

} // namespace odt

#endif
