// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtEnergy.h
 * @brief The weighted ODT energy (paper eq. 2.5) with the linear-density
 *        quadrature (4.1) and its gradient (4.6).
 *
 * On a tetrahedron τ with vertices x_i and vertex densities ρ_i, with ρ
 * replaced by its linear interpolant (paper section 4.2), the energy is
 *
 *   E_τ = ∫_τ ρ (f_I − |x|²) dx = |τ|/120 · Σ_{i<j} |x_i − x_j|² (S_τ + ρ_i + ρ_j),
 *
 * with S_τ = Σ_k ρ_k, using f_I − |x|² = Σ_{i<j} λ_i λ_j |x_i − x_j|² on the
 * lifted paraboloid. This is the paper's (4.1) minus the term ∫_τ ρ|x|² that
 * the paper drops as a constant, taken under the same linear quadrature. We
 * keep it because it makes E_τ positive, translation invariant and free of
 * the cancellation between |x_i|² terms that (4.1) suffers away from the
 * origin; for a density that is linear in space it is the exact energy.
 *
 * The gradient with respect to a vertex x_i of τ is (4.6) in vector form:
 *
 *   ∂E/∂x_i = Σ_{τ ∋ i} |τ|/10 · (x_i − c_τ) · (S_τ + ρ_i),
 *
 * c_τ the circumcentre. |τ|·c_τ is computed from determinants (see
 * WeightedCircumcentreOffset), never as a division by |τ|, so that slivers
 * do not blow it up. For uniform ρ this is the closed form (3.2). It is the
 * exact gradient of the energy for linear ρ; for other densities it is the
 * paper's approximation (the density is linearised per tetrahedron).
 */
#ifndef odtEnergy_h
#define odtEnergy_h

#include "odtDensity.h"
#include "odtGeometry.h"
#include "odtMeshEnergy.h"
#include "odtThreads.h"
#include "odtTriangulator.h"
#include "odtTypes.h"

#include <Eigen/Core>

#include <vector>

namespace odt
{

/**
 * The ODT energy as a function of the free vertices only, for L-BFGS:
 * `double operator()(const VectorXd& x, VectorXd& grad)` with x the
 * coordinates (x, y, z interleaved) of the free points. Each evaluation
 * re-triangulates boundary + free points with the Triangulator, so the energy
 * is always taken on the constrained Delaunay triangulation (where it is
 * Delaunay consistent). The boundary vertices are not variables: they are
 * locked, which is the paper's "zeroing the gradient components" without
 * carrying the zeros.
 *
 * A configuration that cannot be triangulated with all its points (a free
 * point pushed outside the domain or onto another one) has energy +∞, so the
 * line search backs off from it.
 */
class ODTEnergy
{
public:
  ODTEnergy(const std::vector<Vec3>& boundaryPoints, Triangulator& triangulator, const DensityField& density);

  double operator()(const Eigen::VectorXd& x, Eigen::VectorXd& grad);

  /// Threads for the energy and gradient (none: this thread only).
  void SetThreadPool(ThreadPool* pool) { this->Pool = pool; }
  ThreadPool* GetThreadPool() const { return this->Pool; }

  /// Evaluations done so far (each one is a triangulation).
  int GetNumberOfEvaluations() const { return this->Evaluations; }

  /// State of the most recent evaluation.
  const std::vector<Vec3>& GetPoints() const { return this->Points; }
  const std::vector<Tetrahedron>& GetTets() const { return this->Tets; }
  const std::vector<double>& GetDensity() const { return this->Density; }
  const TriangulationResult& GetLastTriangulation() const { return this->Last; }

  static Eigen::VectorXd Pack(const std::vector<Vec3>& freePoints);
  static std::vector<Vec3> Unpack(const Eigen::VectorXd& x);

private:
  std::vector<Vec3> BoundaryPoints;
  std::vector<double> BoundaryDensity;
  Triangulator& Tri;
  const DensityField& Rho;
  ThreadPool* Pool = nullptr;
  int Evaluations = 0;

  std::vector<Vec3> Points;
  std::vector<Tetrahedron> Tets;
  std::vector<double> Density;
  std::vector<Vec3> Gradient;
  TriangulationResult Last;
};

} // namespace odt

#endif
