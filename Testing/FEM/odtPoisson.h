// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPoisson.h
 * @brief A linear (P1) finite-element solver for the Poisson problem on a
 *        tetrahedral mesh, with error norms against an exact solution: the
 *        evaluation of the paper's section 5.4 (Table 1).
 *
 * Problem: −Δu = f in Ω, u = g on ∂Ω, Ω the union of the tetrahedra of an
 * odt::TetMesh.
 *
 * Discretisation:
 * - continuous piecewise-linear u_h, one unknown per vertex;
 * - Dirichlet nodes are the vertices of the boundary faces (faces that belong
 *   to exactly one tetrahedron), found from the connectivity:
 *   TetMesh::numberOfBoundaryPoints is not used, since a mesh may hold
 *   boundary vertices beyond that prefix (e.g. inserted on the surface);
 * - stiffness K_ij = Σ_T |T| ∇λ_i·∇λ_j (exact: the gradients are constant);
 * - load F_i = Σ_T ∫_T f λ_i with the 14-point degree-5 rule below, so it is
 *   exact for f of degree ≤ 4;
 * - Dirichlet values are eliminated symmetrically (rows *and* columns of the
 *   boundary nodes leave the system, their contribution moves to the
 *   right-hand side), so the reduced matrix stays symmetric positive
 *   definite;
 * - the reduced system is solved by conjugate gradients preconditioned by
 *   incomplete Cholesky by default, or by Eigen::SimplicialLDLT (see
 *   LinearSolver for the choice).
 *
 * Error norms (the paper's): ‖u − u_h‖_L2 = (∫_Ω (u − u_h)²)^½ and the H1
 * seminorm |u − u_h|_H1 = (∫_Ω |∇u − ∇u_h|²)^½, both integrated tetrahedron
 * by tetrahedron with the same degree-5 rule. Both are exact when u is a
 * polynomial of degree ≤ 2. For the paper's u = xyz the H1 integrand has
 * degree 4 (exact) and the L2 one degree 6: the quadrature error in ∫(u−u_h)²
 * is O(h^6) against a value of O(h^4), so the L2 error is off by O(h²)
 * relative: 1.2e-5 at h = 0.1 (measured against the rule applied on
 * 64 sub-tetrahedra), below the 4 digits the paper's table gives.
 *
 * Quadrature: N. Walkington, "Quadrature on simplices of arbitrary
 * dimension", Technical report, Carnegie Mellon University, 2000 — the
 * 14-point rule of degree 5 with positive weights and all points inside the
 * tetrahedron (also libMesh's QGauss FIFTH on TET4). Its exactness is checked
 * by TestPoissonLinear.
 */
#ifndef odtPoisson_h
#define odtPoisson_h

#include "odtTypes.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace odt
{
namespace fem
{

/// A quadrature rule on a tetrahedron in barycentric coordinates; the
/// weights sum to 1 (multiply by the volume to integrate).
struct TetQuadratureRule
{
  std::vector<std::array<double, 4>> barycentric;
  std::vector<double> weights;
  int degree = 0; ///< polynomials up to this degree are integrated exactly
};

/// Walkington's 14-point degree-5 rule (see the file comment).
const TetQuadratureRule& Degree5TetRule();

/// ∫_T h dx over the tetrahedron with the given vertices (any orientation:
/// the absolute volume is used), by Degree5TetRule().
double IntegrateOverTet(const std::array<Vec3, 4>& vertices, const std::function<double(const Vec3&)>& h);

/**
 * Vertices of the boundary faces (faces that belong to exactly one
 * tetrahedron), sorted. Empty if a face is shared by more than two
 * tetrahedra or an index is out of range (not a valid mesh of a domain).
 */
std::vector<int> BoundaryNodes(const TetMesh& mesh);

struct PoissonProblem
{
  std::function<double(const Vec3&)> f; ///< source term; empty means f = 0
  std::function<double(const Vec3&)> g; ///< Dirichlet data; empty means g = u
  std::function<double(const Vec3&)> u; ///< exact solution, for the errors; may be empty
  std::function<Vec3(const Vec3&)> gradU; ///< its gradient, for the H1 error; may be empty
};

/**
 * How the reduced SPD system is solved.
 *
 * ConjugateGradient (the default): CG preconditioned by incomplete Cholesky
 * (Eigen::ConjugateGradient<..., Lower|Upper, IncompleteCholesky>), stopped
 * at relative residual PoissonOptions::tolerance = 1e-12. Measured at the
 * paper's size (~9000 vertices, 7000-8600 unknowns): 34-40 iterations and
 * ~0.02 s on structured cubes, 52-59 iterations and ~0.04 s on TetGen
 * Delaunay meshes of random points (dihedral angles down to 0.24°, thousands
 * of slivers), against 0.09-0.40 s for SimplicialLDLT, whose 3D fill-in
 * also grows faster than the matrix (memory ~ N^{4/3}) on the larger meshes
 * the mesher makes. At 1e-12 the algebraic error is negligible next to the
 * discretisation error being compared between meshes: the L2 and H1 errors
 * agree with the direct solver's to ~1e-13 relative on all those meshes
 * (TestPoissonConvergence checks 1e-8). A solve that stops at the iteration
 * limit is reported as a failure, never as a result.
 *
 * SimplicialLDLT: sparse direct factorisation (AMD ordering): rounding-level
 * solution whatever the conditioning; the cross-check, and the choice for a
 * mesh so bad that CG stalls.
 */
enum class LinearSolver
{
  ConjugateGradient,
  SimplicialLDLT
};

struct PoissonOptions
{
  LinearSolver solver = LinearSolver::ConjugateGradient;
  double tolerance = 1e-12; ///< CG only: relative residual ‖b − Ax‖/‖b‖
  int maxIterations = 0; ///< CG only: 0 means Eigen's default (2 × unknowns)
};

struct PoissonResult
{
  std::vector<double> uh; ///< nodal values; g at Dirichlet nodes (and at vertices of no tet)
  double l2Error = 0.0; ///< ‖u − u_h‖_L2 (NaN without PoissonProblem::u)
  double h1Error = 0.0; ///< |u − u_h|_H1 (NaN without PoissonProblem::gradU)
  int dirichletNodes = 0;
  int unknowns = 0;
  int unusedNodes = 0; ///< vertices of no tetrahedron: not unknowns, set to g
  int iterations = 0; ///< CG iterations; 0 for the direct solver
  double residual = 0.0; ///< ‖b − A x‖ / ‖b‖ of the reduced system (0 if b = 0)
  double assemblySeconds = 0.0;
  double solveSeconds = 0.0; ///< factorisation (or CG) and solve
  double seconds = 0.0; ///< assembly + solve (error norms not included)
  bool ok = false;
  std::string error; ///< why, when !ok
};

/**
 * Solve −Δu = f, u = g on ∂Ω on `mesh` with P1 elements, and measure the
 * errors against p.u / p.gradU when given. Fails (ok = false) on an index
 * out of range, a non-positive tetrahedron volume, a face shared by more than
 * two tetrahedra, missing boundary data, or a solver failure.
 */
PoissonResult SolvePoisson(const TetMesh& mesh, const PoissonProblem& p, const PoissonOptions& options = {});

/// The paper's problem (section 5.4): u = xyz on (−1, 1)^3, so f = −Δu = 0
/// and g = xyz.
PoissonProblem PaperProblem();

} // namespace fem
} // namespace odt

#endif
