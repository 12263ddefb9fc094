// SPDX-License-Identifier: BSD-3-Clause
#include "odtPoisson.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace odt
{
namespace fem
{

namespace
{

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TetQuadratureRule MakeDegree5TetRule()
{
  // Walkington (2000), 14 points, degree 5, as printed there (and in libMesh's
  // quadrature_gauss_3D.C): the weights are for the reference tetrahedron of
  // volume 1/6, so they are scaled by 6 to sum to 1.
  // Orbit 1 and 2: the 4 points with barycentric coordinates (a, a, a, 1 − 3a).
  const double a1 = 0.31088591926330060980, w1 = 0.018781320953002641800;
  const double a2 = 0.092735250310891226402, w2 = 0.012248840519393658257;
  // Orbit 3: the 6 points (b, b, 1/2 − b, 1/2 − b).
  const double b3 = 0.045503704125649649492, w3 = 0.0070910034628469110730;

  TetQuadratureRule rule;
  rule.degree = 5;
  for (const auto& [a, w] : { std::make_pair(a1, w1), std::make_pair(a2, w2) })
  {
    for (int k = 0; k < 4; ++k)
    {
      std::array<double, 4> l = { a, a, a, a };
      l[k] = 1.0 - 3.0 * a;
      rule.barycentric.push_back(l);
      rule.weights.push_back(6.0 * w);
    }
  }
  const int pairs[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  for (const auto& pair : pairs)
  {
    std::array<double, 4> l;
    l.fill(0.5 - b3);
    l[pair[0]] = b3;
    l[pair[1]] = b3;
    rule.barycentric.push_back(l);
    rule.weights.push_back(6.0 * w3);
  }
  return rule;
}

Vec3 ToPhysical(const std::array<Vec3, 4>& x, const std::array<double, 4>& l)
{
  return l[0] * x[0] + l[1] * x[1] + l[2] * x[2] + l[3] * x[3];
}

double SignedVolumeOf(const std::array<Vec3, 4>& x)
{
  return (x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) / 6.0;
}

/// Gradients of the barycentric (hat) functions of a tetrahedron: the rows
/// of J^{-1} for λ1..λ3 with J = [x1 − x0, x2 − x0, x3 − x0], and
/// ∇λ0 = −(∇λ1 + ∇λ2 + ∇λ3) since the λ_i sum to 1.
std::array<Vec3, 4> HatGradients(const std::array<Vec3, 4>& x)
{
  Eigen::Matrix3d jacobian;
  jacobian.col(0) = x[1] - x[0];
  jacobian.col(1) = x[2] - x[0];
  jacobian.col(2) = x[3] - x[0];
  const Eigen::Matrix3d inverse = jacobian.inverse();
  std::array<Vec3, 4> gradients;
  gradients[1] = inverse.row(0).transpose();
  gradients[2] = inverse.row(1).transpose();
  gradients[3] = inverse.row(2).transpose();
  gradients[0] = -(gradients[1] + gradients[2] + gradients[3]);
  return gradients;
}

struct BoundaryScan
{
  std::vector<char> isBoundaryNode;
  int nonManifoldFaces = 0;
};

/// Counts each face over all tetrahedra (as sorted index triples, sorted in
/// a flat array: cheaper than a map for 4·#tets faces) and marks the vertices
/// of the faces seen once. Assumes indices were range-checked.
BoundaryScan ScanBoundary(const TetMesh& mesh)
{
  std::vector<std::array<int, 3>> faces;
  faces.reserve(4 * mesh.tets.size());
  for (const Tetrahedron& t : mesh.tets)
  {
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<int, 3> face;
      int n = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (k != skip)
        {
          face[n++] = t[k];
        }
      }
      std::sort(face.begin(), face.end());
      faces.push_back(face);
    }
  }
  std::sort(faces.begin(), faces.end());

  BoundaryScan scan;
  scan.isBoundaryNode.assign(mesh.points.size(), 0);
  for (size_t begin = 0; begin < faces.size();)
  {
    size_t end = begin + 1;
    while (end < faces.size() && faces[end] == faces[begin])
    {
      ++end;
    }
    const size_t count = end - begin;
    if (count == 1)
    {
      for (int v : faces[begin])
      {
        scan.isBoundaryNode[v] = 1;
      }
    }
    else if (count > 2)
    {
      ++scan.nonManifoldFaces;
    }
    begin = end;
  }
  return scan;
}

/// Empty if all tetrahedron indices are in range, else a message.
std::string CheckIndices(const TetMesh& mesh)
{
  const int n = static_cast<int>(mesh.points.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    for (int v : mesh.tets[t])
    {
      if (v < 0 || v >= n)
      {
        return "tetrahedron " + std::to_string(t) + " has vertex index " + std::to_string(v) +
          " out of range [0, " + std::to_string(n) + ")";
      }
    }
  }
  return {};
}

std::array<Vec3, 4> Corners(const TetMesh& mesh, const Tetrahedron& t)
{
  return { mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]] };
}

} // namespace

const TetQuadratureRule& Degree5TetRule()
{
  static const TetQuadratureRule rule = MakeDegree5TetRule();
  return rule;
}

double IntegrateOverTet(const std::array<Vec3, 4>& vertices, const std::function<double(const Vec3&)>& h)
{
  const TetQuadratureRule& rule = Degree5TetRule();
  double sum = 0.0;
  for (size_t q = 0; q < rule.weights.size(); ++q)
  {
    sum += rule.weights[q] * h(ToPhysical(vertices, rule.barycentric[q]));
  }
  return std::abs(SignedVolumeOf(vertices)) * sum;
}

std::vector<int> BoundaryNodes(const TetMesh& mesh)
{
  if (!CheckIndices(mesh).empty())
  {
    return {};
  }
  const BoundaryScan scan = ScanBoundary(mesh);
  if (scan.nonManifoldFaces > 0)
  {
    return {};
  }
  std::vector<int> nodes;
  for (size_t v = 0; v < scan.isBoundaryNode.size(); ++v)
  {
    if (scan.isBoundaryNode[v])
    {
      nodes.push_back(static_cast<int>(v));
    }
  }
  return nodes;
}

PoissonResult SolvePoisson(const TetMesh& mesh, const PoissonProblem& p, const PoissonOptions& options)
{
  PoissonResult result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.l2Error = nan;
  result.h1Error = nan;
  const auto fail = [&result](std::string message) {
    result.ok = false;
    result.error = std::move(message);
    return result;
  };

  const Clock::time_point assemblyStart = Clock::now();
  const std::function<double(const Vec3&)>& g = p.g ? p.g : p.u;
  if (!g)
  {
    return fail("no boundary data: neither g nor u is set");
  }
  if (mesh.tets.empty())
  {
    return fail("the mesh has no tetrahedra");
  }
  if (std::string message = CheckIndices(mesh); !message.empty())
  {
    return fail(message);
  }
  int nonPositive = 0;
  for (const Tetrahedron& t : mesh.tets)
  {
    // Not just |volume|: a negatively oriented tetrahedron in a mesh that is
    // supposed to be positively oriented means overlapping elements, which
    // no finite-element space lives on.
    if (!(SignedVolumeOf(Corners(mesh, t)) > 0.0))
    {
      ++nonPositive;
    }
  }
  if (nonPositive > 0)
  {
    return fail(std::to_string(nonPositive) + " tetrahedra have a non-positive volume");
  }
  const BoundaryScan boundary = ScanBoundary(mesh);
  if (boundary.nonManifoldFaces > 0)
  {
    return fail(std::to_string(boundary.nonManifoldFaces) + " faces are shared by more than two tetrahedra");
  }

  // Numbering of the unknowns: the vertices of some tetrahedron that are not
  // on a boundary face. -1 marks the others (Dirichlet or unused).
  const int numberOfPoints = static_cast<int>(mesh.points.size());
  std::vector<char> used(numberOfPoints, 0);
  for (const Tetrahedron& t : mesh.tets)
  {
    for (int v : t)
    {
      used[v] = 1;
    }
  }
  std::vector<int> unknownOf(numberOfPoints, -1);
  result.uh.assign(numberOfPoints, 0.0);
  for (int v = 0; v < numberOfPoints; ++v)
  {
    if (!used[v])
    {
      ++result.unusedNodes;
      result.uh[v] = g(mesh.points[v]);
    }
    else if (boundary.isBoundaryNode[v])
    {
      ++result.dirichletNodes;
      result.uh[v] = g(mesh.points[v]);
    }
    else
    {
      unknownOf[v] = result.unknowns++;
    }
  }

  // Assembly of the reduced system. A coupling between an unknown i and a
  // Dirichlet node j goes to the right-hand side as −K_ij g_j: that is the
  // symmetric elimination, done on the fly instead of on the full matrix.
  const TetQuadratureRule& rule = Degree5TetRule();
  const int m = result.unknowns;
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(16 * mesh.tets.size());
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m);
  for (const Tetrahedron& t : mesh.tets)
  {
    const std::array<Vec3, 4> x = Corners(mesh, t);
    const double volume = SignedVolumeOf(x);
    const std::array<Vec3, 4> gradients = HatGradients(x);
    std::array<double, 4> load = { 0.0, 0.0, 0.0, 0.0 };
    if (p.f)
    {
      for (size_t q = 0; q < rule.weights.size(); ++q)
      {
        const double fq = rule.weights[q] * volume * p.f(ToPhysical(x, rule.barycentric[q]));
        for (int i = 0; i < 4; ++i)
        {
          load[i] += fq * rule.barycentric[q][i]; // λ_i at the point is its barycentric coordinate
        }
      }
    }
    for (int i = 0; i < 4; ++i)
    {
      const int row = unknownOf[t[i]];
      if (row < 0)
      {
        continue;
      }
      rhs[row] += load[i];
      for (int j = 0; j < 4; ++j)
      {
        const double kij = volume * gradients[i].dot(gradients[j]);
        const int col = unknownOf[t[j]];
        if (col >= 0)
        {
          triplets.emplace_back(row, col, kij);
        }
        else
        {
          rhs[row] -= kij * result.uh[t[j]];
        }
      }
    }
  }
  Eigen::SparseMatrix<double> stiffness(m, m);
  stiffness.setFromTriplets(triplets.begin(), triplets.end()); // sums the duplicates
  triplets = {};
  result.assemblySeconds = SecondsSince(assemblyStart);

  const Clock::time_point solveStart = Clock::now();
  Eigen::VectorXd solution = Eigen::VectorXd::Zero(m);
  if (m > 0)
  {
    if (options.solver == LinearSolver::SimplicialLDLT)
    {
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(stiffness);
      if (ldlt.info() != Eigen::Success)
      {
        return fail("SimplicialLDLT factorisation failed");
      }
      solution = ldlt.solve(rhs);
    }
    else
    {
      Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
        Eigen::IncompleteCholesky<double>>
        cg;
      cg.setTolerance(options.tolerance);
      if (options.maxIterations > 0)
      {
        cg.setMaxIterations(options.maxIterations);
      }
      cg.compute(stiffness);
      if (cg.info() != Eigen::Success)
      {
        return fail("incomplete Cholesky preconditioner failed");
      }
      solution = cg.solve(rhs);
      result.iterations = static_cast<int>(cg.iterations());
      if (cg.info() != Eigen::Success)
      {
        return fail("conjugate gradients did not converge in " + std::to_string(result.iterations) +
          " iterations (estimated relative residual " + std::to_string(cg.error()) + ")");
      }
    }
    const double rhsNorm = rhs.norm();
    result.residual = rhsNorm > 0.0 ? (rhs - stiffness * solution).norm() / rhsNorm : 0.0;
  }
  result.solveSeconds = SecondsSince(solveStart);
  result.seconds = result.assemblySeconds + result.solveSeconds;
  if (!solution.allFinite())
  {
    return fail("the solution is not finite");
  }
  for (int v = 0; v < numberOfPoints; ++v)
  {
    if (unknownOf[v] >= 0)
    {
      result.uh[v] = solution[unknownOf[v]];
    }
  }

  // Error norms, tetrahedron by tetrahedron: u_h is linear on T, so at a
  // quadrature point it is Σ λ_i u_i, and ∇u_h is constant on T.
  if (p.u || p.gradU)
  {
    double l2Squared = 0.0;
    double h1Squared = 0.0;
    for (const Tetrahedron& t : mesh.tets)
    {
      const std::array<Vec3, 4> x = Corners(mesh, t);
      const double volume = SignedVolumeOf(x);
      const std::array<Vec3, 4> gradients = HatGradients(x);
      Vec3 gradUh = Vec3::Zero();
      for (int i = 0; i < 4; ++i)
      {
        gradUh += result.uh[t[i]] * gradients[i];
      }
      for (size_t q = 0; q < rule.weights.size(); ++q)
      {
        const std::array<double, 4>& l = rule.barycentric[q];
        const Vec3 xq = ToPhysical(x, l);
        const double wq = rule.weights[q] * volume;
        if (p.u)
        {
          const double uhq =
            l[0] * result.uh[t[0]] + l[1] * result.uh[t[1]] + l[2] * result.uh[t[2]] + l[3] * result.uh[t[3]];
          const double e = p.u(xq) - uhq;
          l2Squared += wq * e * e;
        }
        if (p.gradU)
        {
          h1Squared += wq * (p.gradU(xq) - gradUh).squaredNorm();
        }
      }
    }
    if (p.u)
    {
      result.l2Error = std::sqrt(l2Squared);
    }
    if (p.gradU)
    {
      result.h1Error = std::sqrt(h1Squared);
    }
  }
  result.ok = true;
  return result;
}

PoissonProblem PaperProblem()
{
  PoissonProblem p;
  p.u = [](const Vec3& x) { return x.x() * x.y() * x.z(); };
  p.gradU = [](const Vec3& x) { return Vec3(x.y() * x.z(), x.x() * x.z(), x.x() * x.y()); };
  p.f = [](const Vec3&) { return 0.0; }; // xyz is harmonic
  p.g = p.u;
  return p;
}

} // namespace fem
} // namespace odt
