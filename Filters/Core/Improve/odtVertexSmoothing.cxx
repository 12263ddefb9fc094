// SPDX-License-Identifier: BSD-3-Clause
#include "odtVertexSmoothing.h"

#include "odtCavity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace odt
{

Vec3 MotionConstraint::Project(const Vec3& p) const
{
  switch (this->kind)
  {
    case InPlane:
      return p - (p - this->origin).dot(this->axis) * this->axis;
    case OnLine:
      return this->origin + (p - this->origin).dot(this->axis) * this->axis;
    case Fixed:
      return this->origin;
    case Free:
      break;
  }
  return p;
}

Vec3 MotionConstraint::ProjectDirection(const Vec3& d) const
{
  switch (this->kind)
  {
    case InPlane:
      return d - d.dot(this->axis) * this->axis;
    case OnLine:
      return d.dot(this->axis) * this->axis;
    case Fixed:
      return Vec3::Zero();
    case Free:
      break;
  }
  return d;
}

Vec3 MinimumNormPoint(const std::vector<Vec3>& vectors)
{
  const size_t n = std::min<size_t>(vectors.size(), 16);
  if (n == 0)
  {
    return Vec3::Zero();
  }
  double scale = 0.0;
  for (size_t i = 0; i < n; ++i)
  {
    scale = std::max(scale, vectors[i].squaredNorm());
  }
  const double tolerance = 1e-12 * scale;
  // The minimum-norm point p of the hull is characterised by g·p ≥ |p|² for
  // every vector g; it lies in the relative interior of a face spanned by at
  // most three of them (in 3D, unless it is the origin).
  const auto optimal = [&](const Vec3& p) {
    const double p2 = p.squaredNorm();
    for (size_t j = 0; j < n; ++j)
    {
      if (vectors[j].dot(p) < p2 - tolerance)
      {
        return false;
      }
    }
    return true;
  };
  Vec3 best = Vec3::Zero();
  double bestNorm = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Vec3& p) {
    if (p.squaredNorm() < bestNorm && optimal(p))
    {
      best = p;
      bestNorm = p.squaredNorm();
    }
  };
  for (size_t i = 0; i < n; ++i)
  {
    consider(vectors[i]);
    for (size_t j = i + 1; j < n; ++j)
    {
      const Vec3 e = vectors[j] - vectors[i];
      const double e2 = e.squaredNorm();
      if (e2 > 0.0)
      {
        const double t = -vectors[i].dot(e) / e2;
        if (t > 0.0 && t < 1.0)
        {
          consider(vectors[i] + t * e);
        }
      }
      for (size_t k = j + 1; k < n; ++k)
      {
        // p = g_i + s e + t f, orthogonal to e and f.
        const Vec3 f = vectors[k] - vectors[i];
        const double ee = e.dot(e), ef = e.dot(f), ff = f.dot(f);
        const double det = ee * ff - ef * ef;
        if (!(det > 1e-14 * ee * ff))
        {
          continue;
        }
        const double ge = -vectors[i].dot(e), gf = -vectors[i].dot(f);
        const double s = (ge * ff - gf * ef) / det, t = (gf * ee - ge * ef) / det;
        if (s > 0.0 && t > 0.0 && s + t < 1.0)
        {
          consider(vectors[i] + s * e + t * f);
        }
      }
    }
  }
  return bestNorm < std::numeric_limits<double>::infinity() ? best : Vec3::Zero();
}

namespace
{

/// The star with the moving vertex's slot in each tetrahedron.
class StarFunctions
{
public:
  StarFunctions(const std::vector<Vec3>& points, int v, const std::vector<Tetrahedron>& star,
    const QualityMeasure& measure)
    : Measure(measure)
  {
    for (const Tetrahedron& t : star)
    {
      Corners c;
      for (int k = 0; k < 4; ++k)
      {
        c.x[k] = points[t[k]];
      }
      c.slot = SlotOf(t, v);
      this->Tets.push_back(c);
    }
  }

  size_t Size() const { return this->Tets.size(); }

  /// The 6 weighted sines of every tetrahedron with the vertex at p.
  void Evaluate(const Vec3& p, std::vector<double>& sines)
  {
    sines.resize(6 * this->Tets.size());
    for (size_t i = 0; i < this->Tets.size(); ++i)
    {
      this->EvaluateOne(i, p, &sines[6 * i]);
    }
  }

  double Minimum(const Vec3& p)
  {
    double worst = std::numeric_limits<double>::infinity();
    double s[6];
    for (size_t i = 0; i < this->Tets.size(); ++i)
    {
      this->EvaluateOne(i, p, s);
      worst = std::min(worst, *std::min_element(s, s + 6));
    }
    return worst;
  }

  void EvaluateOne(size_t i, const Vec3& p, double sines[6])
  {
    Corners& c = this->Tets[i];
    const Vec3 saved = c.x[c.slot];
    c.x[c.slot] = p;
    this->Measure.WeightedSines(c.x[0], c.x[1], c.x[2], c.x[3], sines);
    c.x[c.slot] = saved;
  }

private:
  struct Corners
  {
    Vec3 x[4];
    int slot = 0;
  };
  std::vector<Corners> Tets;
  const QualityMeasure& Measure;
};

} // namespace

SmoothingResult SmoothVertex(const std::vector<Vec3>& points, int v, const std::vector<Tetrahedron>& star,
  const QualityMeasure& measure, const MotionConstraint& constraint, int maxIterations)
{
  SmoothingResult result;
  result.position = points[v];
  StarFunctions functions(points, v, star, measure);
  result.before = result.worst = functions.Minimum(result.position);
  if (constraint.kind == MotionConstraint::Fixed || star.empty())
  {
    return result;
  }
  double meanEdge = 0.0;
  int edges = 0;
  for (const Tetrahedron& t : star)
  {
    for (int w : t)
    {
      if (w != v)
      {
        meanEdge += (points[w] - points[v]).norm();
        ++edges;
      }
    }
  }
  meanEdge /= std::max(1, edges);
  if (!(meanEdge > 0.0))
  {
    return result;
  }
  const double h = 1e-6 * meanEdge;
  Vec3 x = result.position;
  double worst = result.worst;
  std::vector<double> sines, plus, minus;
  std::vector<Vec3> gradient;
  for (int iteration = 0; iteration < maxIterations; ++iteration)
  {
    functions.Evaluate(x, sines);
    const size_t count = sines.size();
    gradient.assign(count, Vec3::Zero());
    for (int k = 0; k < 3; ++k)
    {
      Vec3 xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      functions.Evaluate(xp, plus);
      functions.Evaluate(xm, minus);
      for (size_t i = 0; i < count; ++i)
      {
        gradient[i][k] = (plus[i] - minus[i]) / (2.0 * h);
      }
    }
    for (Vec3& g : gradient)
    {
      g = constraint.ProjectDirection(g);
    }
    const double activeBound = worst + SmoothingActiveFraction * std::abs(worst) + 1e-12;
    std::vector<std::pair<double, size_t>> active;
    for (size_t i = 0; i < count; ++i)
    {
      if (sines[i] <= activeBound)
      {
        active.emplace_back(sines[i], i);
      }
    }
    std::sort(active.begin(), active.end());
    std::vector<Vec3> activeGradients;
    for (const auto& a : active)
    {
      activeGradients.push_back(gradient[a.second]);
    }
    const Vec3 d = MinimumNormPoint(activeGradients);
    const double rate = d.squaredNorm();
    if (!(rate > 0.0) || !d.allFinite())
    {
      break; // stationary: no direction raises every active function
    }
    // The step where an inactive function's linear model meets the rising
    // minimum, and no longer than the largest step.
    double step = SmoothingMaxStepFraction * meanEdge / std::sqrt(rate);
    for (size_t i = 0; i < count; ++i)
    {
      const double slope = gradient[i].dot(d);
      if (sines[i] > activeBound && slope < rate)
      {
        step = std::min(step, (sines[i] - worst) / (rate - slope));
      }
    }
    bool moved = false;
    for (int halving = 0; halving < 12; ++halving, step *= 0.5)
    {
      const Vec3 trial = constraint.Project(x + step * d);
      const double value = functions.Minimum(trial);
      if (value > worst + QualityProfile::RelativeTolerance * std::abs(worst))
      {
        x = trial;
        worst = value;
        moved = true;
        break;
      }
    }
    ++result.iterations;
    if (!moved)
    {
      break;
    }
  }
  if (worst > result.before)
  {
    result.improved = true;
    result.position = x;
    result.worst = worst;
  }
  return result;
}

} // namespace odt
