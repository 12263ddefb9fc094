// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtRelocationTolerance.h
 * @brief Certified tolerances of the geometric tests a triangulation rests
 *        on: how far its points may move without changing a test's sign.
 *
 * A tetrahedralisation stays valid and (constrained) Delaunay as long as
 * every tet keeps its orientation and every unconstrained interior face its
 * in-sphere sign. If each test T is given a radius ρ_T such that its sign is
 * the same for any positions within ρ_T of the current ones, and each vertex
 * v the tolerance ε_v = min of ρ_T over the tests that involve it, then
 * moves with |x_v − x_v⁰| < ε_v for every moved vertex change nothing: they
 * need no test at all. This is the idea of de Castro, Tournois, Alliez and
 * Devillers, "Filtering relocations on a Delaunay triangulation" (SGP 2009);
 * the bound below is ours.
 *
 * The bound. A test's sign is that of a determinant D whose rows r_i each
 * move by at most δ_i when the points move by at most ρ. By multilinearity
 * and Hadamard's inequality, |D' − D| ≤ Π(|r_i| + δ_i) − Π|r_i|, so the
 * sign is kept when that is below |D|. With g = |D| / Π|r_i| ∈ (0, 1] (how
 * far the configuration is from degenerate) this holds for
 *  - orientation, rows x_i − x_3 (δ = 2ρ):      ρ = g·min|r_i| / 8, with
 *    g reduced by 2 × RobustVolumeFactor so that the tet also stays robustly
 *    positive (IsRobustlyPositive);
 *  - in-sphere, rows (x_i − x_4, |x_i − x_4|²/L), L = max|x_i − x_4|
 *    (δ ≤ 6.5ρ for ρ ≤ L/8): ρ = min(0.2g, 0.05)·min|r_i| / 6.5.
 * Both keep a margin over the exact threshold ((1 + x)^n − 1 ≤ 0.96 g at
 * these choices) for the rounding of g itself; |D| is first reduced by
 * twice Shewchuk's error bound of its floating-point evaluation, so the
 * radius is a certificate, not an estimate. Degenerate configurations (g ≤
 * 0 after that reduction: flat tets, co-spherical points) get ρ = 0: their
 * vertices are always tested.
 */
#ifndef odtRelocationTolerance_h
#define odtRelocationTolerance_h

#include "odtTypes.h"

namespace odt
{

/// ρ for the orientation of (a, b, c, d) (and its robust positivity); 0
/// when it cannot be certified.
double OrientationTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// The same from one evaluation with the check: −1 when (a, b, c, d) is not
/// robustly positive (IsRobustlyPositive), else ρ ≥ 0.
double RobustOrientationRadius(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// ρ for the in-sphere test of e against the sphere through a, b, c, d; 0
/// when it cannot be certified (e.g. five co-spherical points).
double InSphereTolerance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e);

/// The same from the determinant and permanent of detail::InSphereDeterminant
/// for these points (when the caller has them already).
double InSphereRadius(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double det,
  double permanent);

} // namespace odt

#endif
