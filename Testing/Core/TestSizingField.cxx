// SPDX-License-Identifier: BSD-3-Clause
// The sizing field from the local feature size (odtSizingField.h):
// - sphere of radius R (5120 triangles, sampled at 0.05 R): the lfs estimate
//   is within 1% of R at every sample (measured 0.18%), at two scales;
// - slab of thickness t (2 x 2 x 0.2 box): lfs within 2% of t/2 (measured
//   0.86%) on the big faces away from the rim (farther than t from it), and
//   the sizing at the slab's centre is less than half of the sizing at the
//   centre of a 2 x 2 x 2 cube;
// - the sizing is Gradation-Lipschitz between all pairs of 26-neighbours of
//   the grid (face, edge and body diagonals), stays within the clamps and
//   reaches them when they are active;
// - the propagation never goes below the brute-force minimum over the
//   samples and stays within 5% of it at Gradation 0.4 (measured 3.4%) and
//   15% at 1.3 (measured 10.2%) on a small grid;
// - the optional medial-ball angle filter (MinimumPoleAngle 100) stops the
//   90-degree edges of a cube from being features (smallest lfs > 0.8 instead
//   of < 0.1; face centre 1 instead of 0.707) and keeps the sphere's lfs;
// - SizingFieldParameters::check() refuses non-positive and inconsistent values.
#include "odtSizingField.h"
#include "odtTestShapes.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

using odt::test::Check;

namespace
{

/// Box [lo, hi] with n[a] squares along axis a on every face, outward.
odt::SurfaceMesh GridBox(const std::array<int, 3>& n, const odt::Vec3& lo, const odt::Vec3& hi)
{
  odt::SurfaceMesh s;
  std::map<std::tuple<int, int, int>, int> ids;
  const auto id = [&](int i, int j, int k) {
    auto key = std::make_tuple(i, j, k);
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    s.points.emplace_back(lo[0] + (hi[0] - lo[0]) * i / n[0], lo[1] + (hi[1] - lo[1]) * j / n[1],
      lo[2] + (hi[2] - lo[2]) * k / n[2]);
    return ids[key] = static_cast<int>(s.points.size()) - 1;
  };
  const auto quad = [&](int a, int b, int c, int d) {
    s.triangles.push_back({ a, b, c });
    s.triangles.push_back({ a, c, d });
  };
  const int X = n[0], Y = n[1], Z = n[2];
  for (int a = 0; a < Y; ++a)
    for (int b = 0; b < Z; ++b)
    {
      quad(id(0, a, b), id(0, a, b + 1), id(0, a + 1, b + 1), id(0, a + 1, b));
      quad(id(X, a, b), id(X, a + 1, b), id(X, a + 1, b + 1), id(X, a, b + 1));
    }
  for (int a = 0; a < X; ++a)
    for (int b = 0; b < Z; ++b)
    {
      quad(id(a, 0, b), id(a + 1, 0, b), id(a + 1, 0, b + 1), id(a, 0, b + 1));
      quad(id(a, Y, b), id(a, Y, b + 1), id(a + 1, Y, b + 1), id(a + 1, Y, b));
    }
  for (int a = 0; a < X; ++a)
    for (int b = 0; b < Y; ++b)
    {
      quad(id(a, b, 0), id(a, b + 1, 0), id(a + 1, b + 1, 0), id(a + 1, b, 0));
      quad(id(a, b, Z), id(a + 1, b, Z), id(a + 1, b + 1, Z), id(a, b + 1, Z));
    }
  return s;
}

/// Icosphere of radius r (vertices on the sphere), outward.
odt::SurfaceMesh Icosphere(int levels, double r)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<odt::Vec3> p = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  for (auto& q : p)
  {
    q.normalize();
  }
  std::vector<odt::Triangle> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    const auto m = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      p.push_back((p[a] + p[b]).normalized());
      return mid[key] = static_cast<int>(p.size()) - 1;
    };
    std::vector<odt::Triangle> g;
    for (const auto& tr : f)
    {
      const int ab = m(tr[0], tr[1]), bc = m(tr[1], tr[2]), ca = m(tr[2], tr[0]);
      g.push_back({ tr[0], ab, ca });
      g.push_back({ tr[1], bc, ab });
      g.push_back({ tr[2], ca, bc });
      g.push_back({ ab, bc, ca });
    }
    f = g;
  }
  odt::SurfaceMesh s;
  for (auto& q : p)
  {
    s.points.push_back(r * q);
  }
  for (auto tr : f)
  {
    const odt::Vec3 n = (s.points[tr[1]] - s.points[tr[0]]).cross(s.points[tr[2]] - s.points[tr[0]]);
    if (n.dot(s.points[tr[0]]) < 0)
    {
      std::swap(tr[1], tr[2]);
    }
    s.triangles.push_back(tr);
  }
  return s;
}

/// A grid over the box [lo, hi] grown by `margin`, with `n` points per axis.
odt::UniformGrid GridOver(const odt::Vec3& lo, const odt::Vec3& hi, const std::array<int, 3>& n, double margin)
{
  odt::UniformGrid g;
  g.dimensions = n;
  g.origin = lo - odt::Vec3::Constant(margin);
  for (int a = 0; a < 3; ++a)
  {
    g.spacing[a] = (hi[a] - lo[a] + 2 * margin) / (n[a] - 1);
  }
  return g;
}

double MaxLipschitzViolation(const odt::UniformGrid& g, const std::vector<double>& mu, double gradation, int& pairs)
{
  const int nx = g.dimensions[0], ny = g.dimensions[1], nz = g.dimensions[2];
  double worst = 0.0; // max of (|Δμ| − G|Δx|) / (G|Δx|)
  pairs = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (int dk = -1; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
            {
              const int ii = i + di, jj = j + dj, kk = k + dk;
              if (ii < 0 || jj < 0 || kk < 0 || ii >= nx || jj >= ny || kk >= nz || (di == 0 && dj == 0 && dk == 0))
                continue;
              const double d = (g.point(i, j, k) - g.point(ii, jj, kk)).norm();
              const double dm = std::abs(mu[i + nx * (j + ny * k)] - mu[ii + nx * (jj + ny * kk)]);
              worst = std::max(worst, (dm - gradation * d) / (gradation * d));
              ++pairs;
            }
  return worst;
}

void TestParameters()
{
  std::printf("--- parameter checks\n");
  odt::SizingFieldParameters p;
  Check(p.check().empty(), "the defaults are valid");
  const auto refused = [](odt::SizingFieldParameters q, const char* word, const char* what) {
    const std::string why = q.check();
    std::printf("      %s -> '%s'\n", what, why.c_str());
    Check(!why.empty() && why.find(word) != std::string::npos, what);
  };
  odt::SizingFieldParameters q;
  q.featureScale = 0;
  refused(q, "FeatureScale", "FeatureScale 0 is refused");
  q = {};
  q.featureScale = -1;
  refused(q, "FeatureScale", "FeatureScale -1 is refused");
  q = {};
  q.gradation = 0;
  refused(q, "Gradation", "Gradation 0 is refused");
  q = {};
  q.gradation = -0.5;
  refused(q, "Gradation", "Gradation -0.5 is refused");
  q = {};
  q.minimumSize = -1e-3;
  refused(q, "MinimumSize", "negative MinimumSize is refused");
  q = {};
  q.maximumSize = -2;
  refused(q, "MaximumSize", "negative MaximumSize is refused");
  q = {};
  q.minimumSize = 0.5;
  q.maximumSize = 0.1;
  refused(q, "larger than MaximumSize", "MinimumSize > MaximumSize is refused");
  q = {};
  q.sampleSpacing = -1;
  refused(q, "SurfaceSampleSpacing", "negative sample spacing is refused");
  q = {};
  q.featureScale = std::nan("");
  refused(q, "FeatureScale", "NaN FeatureScale is refused");

  odt::UniformGrid g = GridOver(odt::Vec3(-1, -1, -1), odt::Vec3(1, 1, 1), { 8, 8, 1 }, 0.1);
  const odt::SizingFieldResult r = odt::ComputeSizingField(odt::test::GridCube(2), g, p);
  Check(!r.error.empty(), "a grid with 1 point along an axis is refused");
  const odt::SizingFieldResult e = odt::ComputeSizingField(odt::SurfaceMesh{}, g, p);
  Check(!e.error.empty(), "an empty surface is refused");
}

void TestSphere(double radius)
{
  std::printf("--- sphere of radius %g (icosphere, 5120 triangles)\n", radius);
  const odt::SurfaceMesh sphere = Icosphere(4, radius);
  odt::SurfaceSamples s = odt::SampleSurface(sphere, 0.05 * radius);
  const std::string error = odt::EstimateLocalFeatureSize(s);
  Check(error.empty(), "lfs estimated");
  if (!error.empty())
  {
    std::printf("      %s\n", error.c_str());
    return;
  }
  double worst = 0.0, sum = 0.0;
  for (double l : s.lfs)
  {
    worst = std::max(worst, std::abs(l - radius) / radius);
    sum += l;
  }
  std::printf("      %zu samples (%d vertices), %zu poles; lfs/R mean %.5f, max |lfs - R|/R = %.4f\n",
    s.points.size(), s.numberOfVertices, s.poles.size(), sum / s.lfs.size() / radius, worst);
  Check(s.points.size() > 3 * static_cast<size_t>(s.numberOfVertices), "the sample is denser than the vertices");
  Check(worst < 0.01, "lfs within 1% of R at every sample");
}

double CentreSizing(const odt::SurfaceMesh& surface, const odt::Vec3& lo, const odt::Vec3& hi,
  const odt::SizingFieldParameters& p)
{
  // Odd point counts: a node at the centre.
  const odt::UniformGrid g = GridOver(lo, hi, { 41, 41, 41 }, 0.1);
  const odt::SizingFieldResult r = odt::ComputeSizingField(surface, g, p);
  if (!r.error.empty())
  {
    std::printf("      error: %s\n", r.error.c_str());
    return -1;
  }
  return r.sizing[20 + 41 * (20 + 41 * 20)];
}

void TestSlab()
{
  const double t = 0.2;
  std::printf("--- slab 2 x 2 x %g (lfs = t/2 = %g on the big faces)\n", t, t / 2);
  const odt::Vec3 lo(-1, -1, -t / 2), hi(1, 1, t / 2);
  const odt::SurfaceMesh slab = GridBox({ 20, 20, 2 }, lo, hi);
  odt::SurfaceSamples s = odt::SampleSurface(slab, 0.025);
  const std::string error = odt::EstimateLocalFeatureSize(s);
  Check(error.empty(), "lfs estimated");
  if (!error.empty())
  {
    return;
  }
  double worst = 0.0, sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < s.points.size(); ++i)
  {
    const odt::Vec3& p = s.points[i];
    if (std::abs(std::abs(p[2]) - t / 2) < 1e-12 && std::abs(p[0]) < 1 - t && std::abs(p[1]) < 1 - t)
    {
      worst = std::max(worst, std::abs(s.lfs[i] - t / 2) / (t / 2));
      sum += s.lfs[i];
      ++count;
    }
  }
  std::printf("      %zu samples, %d on the big faces away from the rim: lfs mean %.5f, max |lfs - t/2|/(t/2) = %.4f\n",
    s.points.size(), count, sum / count, worst);
  Check(count > 1000, "many samples on the big faces");
  Check(worst < 0.02, "lfs within 2% of t/2 on the big faces");

  odt::SizingFieldParameters p;
  p.sampleSpacing = 0.04; // not the slab grid's 0.01 along z
  const double slabCentre = CentreSizing(slab, lo, hi, p);
  const odt::SurfaceMesh cube = GridBox({ 20, 20, 20 }, odt::Vec3(-1, -1, -1), odt::Vec3(1, 1, 1));
  const double cubeCentre = CentreSizing(cube, odt::Vec3(-1, -1, -1), odt::Vec3(1, 1, 1), p);
  std::printf("      sizing at the centre: slab %.4f, cube %.4f (defaults: FeatureScale 1, Gradation 0.4)\n",
    slabCentre, cubeCentre);
  Check(slabCentre > 0 && cubeCentre > 0 && slabCentre < 0.5 * cubeCentre,
    "the sizing inside the slab is less than half of that inside the large cube");
}

void TestPoleAngleFilter()
{
  std::printf("--- medial-ball angle filter (cube 2 x 2 x 2, sphere of radius 1)\n");
  const odt::SurfaceMesh cube = GridBox({ 10, 10, 10 }, odt::Vec3(-1, -1, -1), odt::Vec3(1, 1, 1));
  double lowest[2] = { 0, 0 }, face[2] = { 0, 0 };
  for (int filtered = 0; filtered < 2; ++filtered)
  {
    odt::SurfaceSamples s = odt::SampleSurface(cube, 0.05);
    const std::string error = odt::EstimateLocalFeatureSize(s, nullptr, filtered ? 100.0 : 0.0);
    Check(error.empty(), filtered ? "lfs with the 100 degree filter" : "lfs without the filter");
    if (!error.empty())
      return;
    lowest[filtered] = *std::min_element(s.lfs.begin(), s.lfs.end());
    // the sample nearest to the centre of the face z = 1
    size_t best = 0;
    for (size_t i = 0; i < s.points.size(); ++i)
      if ((s.points[i] - odt::Vec3(0, 0, 1)).norm() < (s.points[best] - odt::Vec3(0, 0, 1)).norm())
        best = i;
    face[filtered] = s.lfs[best];
  }
  std::printf("      lfs: smallest %.4f without the filter, %.4f with it; at a face centre %.4f and %.4f\n", lowest[0],
    lowest[1], face[0], face[1]);
  Check(lowest[0] < 0.1, "without the filter the lfs goes to about the sample spacing at the edges");
  Check(lowest[1] > 0.8, "with MinimumPoleAngle 100 the right-angle edges are not features (lfs > 0.8)");
  Check(std::abs(face[0] - std::sqrt(0.5)) < 0.02 && std::abs(face[1] - 1.0) < 0.02,
    "face centre: lfs 0.707 (the 45-degree medial sheets) without, 1 (the centre) with the filter");
  odt::SurfaceSamples sphere = odt::SampleSurface(Icosphere(4, 1.0), 0.05);
  odt::EstimateLocalFeatureSize(sphere, nullptr, 100.0);
  double worst = 0;
  for (double l : sphere.lfs)
    worst = std::max(worst, std::abs(l - 1.0));
  std::printf("      sphere with the filter: max |lfs - R|/R = %.4f\n", worst);
  Check(worst < 0.01, "the filter keeps the sphere's lfs within 1% of R");
  odt::SizingFieldParameters p;
  p.minimumPoleAngle = 180;
  Check(!p.check().empty(), "MinimumPoleAngle 180 is refused");
  p.minimumPoleAngle = -1;
  Check(!p.check().empty(), "MinimumPoleAngle -1 is refused");
}

void TestLipschitzAndClamps()
{
  std::printf("--- Lipschitz bound and clamps (slab, anisotropic grid)\n");
  const odt::Vec3 lo(-1, -1, -0.1), hi(1, 1, 0.1);
  const odt::SurfaceMesh slab = GridBox({ 10, 10, 2 }, lo, hi);
  // Anisotropic spacing on purpose (different per axis).
  const odt::UniformGrid g = GridOver(lo, hi, { 33, 29, 9 }, 0.15);
  for (const double gradation : { 0.4, 1.3 })
  {
    odt::SizingFieldParameters p;
    p.gradation = gradation;
    p.minimumSize = 1e-9; // clamps inactive
    p.maximumSize = 1e9;
    const odt::SizingFieldResult r = odt::ComputeSizingField(slab, g, p);
    Check(r.error.empty() && r.sizing.size() == g.size(), "sizing computed");
    if (!r.error.empty())
      return;
    int pairs = 0;
    const double v = MaxLipschitzViolation(g, r.sizing, gradation, pairs);
    std::printf("      Gradation %.2f: %d neighbour pairs, max (|dmu| - G|dx|)/(G|dx|) = %.3g\n", gradation, pairs, v);
    Check(v <= 1e-9, "|mu(a) - mu(b)| <= Gradation |a - b| for all 26-neighbour pairs");

    // Brute force on the same grid.
    double below = 0.0, above = 0.0;
    for (int k = 0; k < g.dimensions[2]; ++k)
      for (int j = 0; j < g.dimensions[1]; ++j)
        for (int i = 0; i < g.dimensions[0]; ++i)
        {
          const odt::Vec3 x = g.point(i, j, k);
          double best = std::numeric_limits<double>::infinity();
          for (size_t y = 0; y < r.samples.points.size(); ++y)
          {
            best = std::min(best, r.samples.lfs[y] / p.featureScale + gradation * (x - r.samples.points[y]).norm());
          }
          const double mu = r.sizing[i + g.dimensions[0] * (j + g.dimensions[1] * k)];
          below = std::max(below, (best - mu) / best);
          above = std::max(above, (mu - best) / best);
        }
    std::printf("      against brute force: at most %.3g below, %.3g above (relative)\n", below, above);
    Check(below <= 1e-12, "never below the exact minimum over the samples");
    Check(above <= (gradation < 1.0 ? 0.05 : 0.15), "within 5% (Gradation 0.4) / 15% (1.3) of the exact minimum");
  }
  odt::SizingFieldParameters p;
  p.minimumSize = 0.12;
  p.maximumSize = 0.15;
  const odt::SizingFieldResult r = odt::ComputeSizingField(slab, g, p);
  double lowest = 1e300, highest = 0;
  for (double m : r.sizing)
  {
    lowest = std::min(lowest, m);
    highest = std::max(highest, m);
  }
  std::printf("      clamps [0.12, 0.15]: sizing in [%.6g, %.6g]\n", lowest, highest);
  Check(lowest == 0.12 && highest == 0.15, "the clamps hold and are reached");
  int pairs = 0;
  Check(MaxLipschitzViolation(g, r.sizing, p.gradation, pairs) <= 1e-9, "the clamped sizing is still Lipschitz");
  Check(r.minimumSize == 0.12 && r.maximumSize == 0.15, "the clamps used are reported");

  odt::SizingFieldParameters automatic;
  const odt::SizingFieldResult a = odt::ComputeSizingField(slab, g, automatic);
  const double diagonal = (hi - lo).norm();
  std::printf("      automatic clamps: [%.4g, %.4g], diagonal %.4g\n", a.minimumSize, a.maximumSize, diagonal);
  Check(std::abs(a.minimumSize - 0.01 * diagonal) < 1e-12 && std::abs(a.maximumSize - 0.15 * diagonal) < 1e-12,
    "automatic clamps: 1% and 15% of the bounding-box diagonal");
}

} // namespace

int main()
{
  TestParameters();
  TestSphere(1.0);
  TestSphere(250.0);
  TestSlab();
  TestPoleAngleFilter();
  TestLipschitzAndClamps();
  std::printf("%d failure(s)\n", odt::test::Failures());
  return odt::test::Failures() == 0 ? 0 : 1;
}
