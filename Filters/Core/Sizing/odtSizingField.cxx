// SPDX-License-Identifier: BSD-3-Clause
#include "odtSizingField.h"
#include "odtMemory.h"
#include "odtTetGenCall.h"

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <queue>
#include <unordered_map>

namespace odt
{

namespace
{

using Clock = std::chrono::steady_clock;

/// Poles come only from tets with circumradius <= this × longest edge.
constexpr double MaximumRadiusEdgeRatio = 2.0;

double Seconds(Clock::time_point since)
{
  return std::chrono::duration<double>(Clock::now() - since).count();
}

/// Static kd-tree for nearest-point queries (median split on the widest axis).
class KdTree
{
public:
  explicit KdTree(const std::vector<Vec3>& points)
    : Points(points)
    , Index(points.size())
    , Axis(points.size(), 0)
  {
    for (size_t i = 0; i < this->Index.size(); ++i)
    {
      this->Index[i] = static_cast<int>(i);
    }
    this->Build(0, static_cast<int>(this->Index.size()));
  }

  /// Distance from q to the nearest point, or sqrt(bound2) when no point is
  /// nearer than that (a known candidate's squared distance prunes the search).
  double NearestDistance(const Vec3& q, double bound2 = std::numeric_limits<double>::infinity()) const
  {
    double best = bound2;
    this->Search(q, 0, static_cast<int>(this->Index.size()), best);
    return std::sqrt(best);
  }

private:
  static constexpr int Leaf = 8;

  void Build(int lo, int hi)
  {
    if (hi - lo <= Leaf)
    {
      return;
    }
    Vec3 a = this->Points[this->Index[lo]], b = a;
    for (int i = lo; i < hi; ++i)
    {
      a = a.cwiseMin(this->Points[this->Index[i]]);
      b = b.cwiseMax(this->Points[this->Index[i]]);
    }
    int axis = 0;
    (b - a).maxCoeff(&axis);
    const int mid = (lo + hi) / 2;
    std::nth_element(this->Index.begin() + lo, this->Index.begin() + mid, this->Index.begin() + hi,
      [&](int p, int q) { return this->Points[p][axis] < this->Points[q][axis]; });
    this->Axis[mid] = static_cast<unsigned char>(axis);
    this->Build(lo, mid);
    this->Build(mid + 1, hi);
  }

  void Search(const Vec3& q, int lo, int hi, double& best) const
  {
    if (hi - lo <= Leaf)
    {
      for (int i = lo; i < hi; ++i)
      {
        best = std::min(best, (this->Points[this->Index[i]] - q).squaredNorm());
      }
      return;
    }
    const int mid = (lo + hi) / 2;
    const Vec3& p = this->Points[this->Index[mid]];
    best = std::min(best, (p - q).squaredNorm());
    const double diff = q[this->Axis[mid]] - p[this->Axis[mid]];
    if (diff < 0)
    {
      this->Search(q, lo, mid, best);
      if (diff * diff < best)
      {
        this->Search(q, mid + 1, hi, best);
      }
    }
    else
    {
      this->Search(q, mid + 1, hi, best);
      if (diff * diff < best)
      {
        this->Search(q, lo, mid, best);
      }
    }
  }

  const std::vector<Vec3>& Points;
  std::vector<int> Index;
  std::vector<unsigned char> Axis;
};

int Subdivisions(double length, double spacing)
{
  return std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

/// Upper bound of the number of samples SampleSurface() makes.
double EstimateSampleCount(const SurfaceMesh& s, double h)
{
  double count = static_cast<double>(s.points.size());
  for (const Triangle& t : s.triangles)
  {
    int n = 1;
    for (int k = 0; k < 3; ++k)
    {
      n = std::max(n, Subdivisions((s.points[t[(k + 1) % 3]] - s.points[t[k]]).norm(), h));
    }
    count += 0.5 * (n + 1.0) * (n + 2.0);
  }
  return count;
}

} // namespace

const ParameterTable<SizingFieldParameters>& SizingFieldParameterTable()
{
  using P = SizingFieldParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeParameter(&P::featureScale, "FeatureScale", "--feature-scale", K::Real, R::Above(0),
      "--auto-density: size = lfs / F near the surface"),
    MakeParameter(&P::gradation, "Gradation", "--gradation", K::Real, R::Above(0),
      "--auto-density: growth rate of the size with distance"),
    MakeParameter(&P::minimumSize, "MinimumSize", "--min-size", K::Real, R::AtLeast(0),
      "--auto-density: smallest size (0: 1% of the bounding-box diagonal)"),
    MakeParameter(&P::maximumSize, "MaximumSize", "--max-size", K::Real, R::AtLeast(0),
      "--auto-density: largest size (0: 15% of the diagonal)"),
    MakeParameter(&P::sampleSpacing, "SurfaceSampleSpacing", "", K::Real, R::AtLeast(0),
      "spacing of the surface sample (0: the smallest grid spacing)"),
    MakeParameter(&P::minimumPoleAngle, "MinimumPoleAngle", "--min-pole-angle", K::Real, R::Closed(0, 179),
      "--auto-density: ignore medial-axis branches whose ball spans less than this angle (degrees; 0: off)"),
    MakeParameter(&P::dimensions, "Dimensions", "--sizing-dimensions", K::Integer, R::Closed(2, 1024),
      "--auto-density: grid points per axis"),
    MakeParameter(&P::gridSpacing, "SampleSpacing", "", K::Real, R::AtLeast(0),
      "grid spacing along every axis (0: use Dimensions)"),
    MakeParameter(&P::margin, "Margin", "", K::Real, R::Closed(0, 1),
      "margin around the bounding box, a fraction of its largest extent"),
    MakeParameter(&P::maximumMemory, "MaximumMemory", "", K::Real, R::AtLeast(0), "memory limit in MB: a run whose estimated peak is larger is refused (0: the memory available now)"),
  };
  return table;
}

std::string SizingFieldParameters::check() const
{
  if (std::string why = CheckRanges(SizingFieldParameterTable(), *this); !why.empty())
  {
    return why;
  }
  if (this->minimumSize > 0.0 && this->maximumSize > 0.0 && this->minimumSize > this->maximumSize)
  {
    return "MinimumSize (" + std::to_string(this->minimumSize) + ") is larger than MaximumSize (" +
      std::to_string(this->maximumSize) + ")";
  }
  if (!(this->creaseAngle >= 0.0 && this->creaseAngle <= 180.0))
  {
    return "the crease angle must be in [0, 180] degrees (got " + std::to_string(this->creaseAngle) + ")";
  }
  if (this->maximumSamples < 4)
  {
    return "the maximum number of surface samples must be at least 4";
  }
  return {};
}

UniformGrid SizingGrid(const double bounds[6], const SizingFieldParameters& parameters, const int dimensions[3])
{
  double largest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    largest = std::max(largest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  const double margin = parameters.margin * largest;
  const double spacing = parameters.gridSpacing;
  UniformGrid grid;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a] - margin, hi = bounds[2 * a + 1] + margin;
    // A flat bounding box still gets a non-degenerate axis.
    const double length = std::max(hi - lo, 1e-12 * largest);
    if (spacing > 0.0)
    {
      const double n = std::ceil(length / spacing - 1e-9) + 1.0;
      grid.dimensions[a] = n > MaximumSizingGridPoints ? static_cast<int>(MaximumSizingGridPoints)
                                                       : std::max(2, static_cast<int>(n));
      grid.spacing[a] = spacing;
      grid.origin[a] = 0.5 * (lo + hi) - 0.5 * (grid.dimensions[a] - 1) * spacing;
    }
    else
    {
      grid.dimensions[a] = std::max(dimensions[a], 2);
      grid.spacing[a] = length / (grid.dimensions[a] - 1);
      grid.origin[a] = lo;
    }
  }
  return grid;
}

SurfaceSamples SampleSurface(const SurfaceMesh& surface, double h, double creaseAngle)
{
  SurfaceSamples out;
  const int nv = static_cast<int>(surface.points.size());
  const int nt = static_cast<int>(surface.triangles.size());
  const auto& P = surface.points;
  const auto unit = [](const Vec3& v) {
    const double n = v.norm();
    return n > 0.0 ? Vec3(v / n) : Vec3(0.0, 0.0, 1.0);
  };
  // Area-weighted normals: the cross product has twice the area as norm.
  std::vector<Vec3> vertexNormal(nv, Vec3::Zero());
  std::vector<Vec3> faceNormal(nt);
  struct EdgeInfo
  {
    Vec3 sum;
    int faces[2];
  };
  std::unordered_map<std::uint64_t, EdgeInfo> edgeNormal;
  edgeNormal.reserve(3 * surface.triangles.size() / 2 + 1);
  std::vector<int> fanStart(nv + 1, 0);
  for (int f = 0; f < nt; ++f)
  {
    const Triangle& t = surface.triangles[f];
    const Vec3 cr = (P[t[1]] - P[t[0]]).cross(P[t[2]] - P[t[0]]);
    faceNormal[f] = cr;
    for (int k = 0; k < 3; ++k)
    {
      vertexNormal[t[k]] += cr;
      ++fanStart[t[k] + 1];
      auto [it, inserted] = edgeNormal.try_emplace(EdgeKeyOf(t[k], t[(k + 1) % 3]), EdgeInfo{ cr, { f, f } });
      if (!inserted)
      {
        it->second.sum += cr;
        it->second.faces[1] = f;
      }
    }
  }
  // Corner normals for the curved (Phong) sample positions: at each corner,
  // the area-weighted normal of the triangles around the vertex within
  // creaseAngle of this triangle (so that sharp edges stay sharp).
  for (int v = 0; v < nv; ++v)
  {
    fanStart[v + 1] += fanStart[v];
  }
  std::vector<int> fan(fanStart[nv]);
  {
    std::vector<int> fill(fanStart.begin(), fanStart.end() - 1);
    for (int f = 0; f < nt; ++f)
    {
      for (int v : surface.triangles[f])
      {
        fan[fill[v]++] = f;
      }
    }
  }
  const double cosCrease = std::cos(creaseAngle);
  std::vector<std::array<Vec3, 3>> cornerNormal(nt);
  for (int f = 0; f < nt; ++f)
  {
    const Vec3 nf = unit(faceNormal[f]);
    for (int k = 0; k < 3; ++k)
    {
      const int v = surface.triangles[f][k];
      Vec3 sum = Vec3::Zero();
      for (int q = fanStart[v]; q < fanStart[v + 1]; ++q)
      {
        if (unit(faceNormal[fan[q]]).dot(nf) >= cosCrease)
        {
          sum += faceNormal[fan[q]];
        }
      }
      cornerNormal[f][k] = unit(sum);
    }
  }
  // Phong tessellation with shape factor 1/2: p* = p - 1/2 sum_i w_i ((p - p_i).n_i) n_i,
  // which puts the edge midpoints of a sphere's inscribed polyhedron back on
  // the sphere to leading order.
  const auto phong = [&](int f, const double w[3]) {
    const Triangle& t = surface.triangles[f];
    const Vec3 p = w[0] * P[t[0]] + w[1] * P[t[1]] + w[2] * P[t[2]];
    Vec3 d = Vec3::Zero();
    for (int k = 0; k < 3; ++k)
    {
      d += w[k] * (p - P[t[k]]).dot(cornerNormal[f][k]) * cornerNormal[f][k];
    }
    return Vec3(p - 0.5 * d);
  };
  // 1. The vertices used by triangles, in their order.
  for (int v = 0; v < nv; ++v)
  {
    if (vertexNormal[v].squaredNorm() > 0.0)
    {
      out.points.push_back(P[v]);
      out.normals.push_back(unit(vertexNormal[v]));
    }
  }
  out.numberOfVertices = static_cast<int>(out.points.size());
  // 2. Edge points, made at the first triangle meeting the edge (straight
  // along a crease); 3. the interior lattice points of each triangle.
  std::unordered_map<std::uint64_t, char> edgeDone;
  edgeDone.reserve(edgeNormal.size());
  for (int f = 0; f < nt; ++f)
  {
    const Triangle& t = surface.triangles[f];
    int n = 1;
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      const int m = Subdivisions((P[b] - P[a]).norm(), h);
      n = std::max(n, m);
      if (!edgeDone.emplace(EdgeKeyOf(a, b), 1).second)
      {
        continue;
      }
      const EdgeInfo& edge = edgeNormal[EdgeKeyOf(a, b)];
      const Vec3 normal = unit(edge.sum);
      const bool crease = unit(faceNormal[edge.faces[0]]).dot(unit(faceNormal[edge.faces[1]])) < cosCrease;
      for (int q = 1; q < m; ++q)
      {
        const double s = static_cast<double>(q) / m;
        // Along the edge from a to b, in the order of the lower index.
        const double along = a < b ? s : 1.0 - s;
        double w[3] = { 0, 0, 0 };
        w[k] = 1.0 - along;
        w[(k + 1) % 3] = along;
        out.points.push_back(crease ? Vec3((1.0 - along) * P[a] + along * P[b]) : phong(f, w));
        out.normals.push_back(normal);
      }
    }
    const Vec3 normal = unit(faceNormal[f]);
    for (int i = 1; i < n; ++i)
    {
      for (int j = 1; i + j < n; ++j)
      {
        const double w[3] = { static_cast<double>(i) / n, static_cast<double>(j) / n,
          static_cast<double>(n - i - j) / n };
        out.points.push_back(phong(f, w));
        out.normals.push_back(normal);
      }
    }
  }
  return out;
}

long DelaunayTetrahedraCount(const std::vector<Vec3>& points)
{
  const Normalisation norm = Normalisation::FromPoints(points);
  std::vector<Vec3> unitPoints(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    unitPoints[i] = norm.ToUnit(points[i]);
  }
  tetgenio in, out;
  detail::SetTetGenPoints(in, unitPoints);
  if (!detail::CallTetGen("QJ", in, out).empty())
  {
    return -1;
  }
  return out.numberoftetrahedra;
}

namespace
{

/**
 * The Delaunay tetrahedralisation `out` of the samples in the unit box of
 * `norm` (`unitPoints`), then 8 far-away dummy points (the corners of
 * [-2, 2]^3) that bound the Voronoi cells of the samples on the convex hull:
 * their outer poles are then far (about a unit) instead of at infinity, and
 * samples that rounding puts just inside a flat hull face get a far outer
 * pole too instead of the circumcentre of a flat tet next to them. Empty on
 * success, else why it failed.
 */
std::string SampleDelaunay(const SurfaceSamples& samples, const Normalisation& norm, std::vector<Vec3>& unitPoints,
  tetgenio& out, const std::function<bool()>& keepGoing)
{
  const int n = static_cast<int>(samples.points.size());
  const int dummies = 8;
  const int total = n + dummies;
  unitPoints.resize(total);
  for (int i = 0; i < n; ++i)
  {
    unitPoints[i] = norm.ToUnit(samples.points[i]);
  }
  for (int d = 0; d < dummies; ++d)
  {
    unitPoints[n + d] = Vec3(d & 1 ? 2.0 : -2.0, d & 2 ? 2.0 : -2.0, d & 4 ? 2.0 : -2.0);
  }
  tetgenio in;
  detail::SetTetGenPoints(in, unitPoints);
  // Q: quiet; J: keep every input point (no renumbering).
  TetGenCallLimits limits;
  limits.keepGoing = keepGoing;
  const std::string failure = detail::CallTetGen("QJ", in, out, limits);
  if (!failure.empty())
  {
    return "Delaunay tetrahedralisation of the surface sample failed: " + failure;
  }
  if (out.numberofpoints != total || out.numberoftetrahedra <= 0)
  {
    return "Delaunay tetrahedralisation of the surface sample failed (the samples are coplanar, or "
           "TetGen dropped points)";
  }
  return {};
}

/**
 * The circumcentre c of the Delaunay tet v (indices into unitPoints) when it
 * is a usable pole: not flat, not at infinity, not a sliver whose
 * circumcentre is unreliable, and (cosAngle <= 1) with touching samples
 * whose normals span at least the pole angle. The first n points are the
 * samples.
 */
bool UsablePole(const std::vector<Vec3>& unitPoints, const int* v, const SurfaceSamples& samples, int n,
  double cosAngle, Vec3& c)
{
  const Vec3& a = unitPoints[v[0]];
  const Vec3 u = unitPoints[v[1]] - a, w1 = unitPoints[v[2]] - a, w2 = unitPoints[v[3]] - a;
  const Vec3 uxv = u.cross(w1), vxw = w1.cross(w2), wxu = w2.cross(u);
  const double det = u.dot(vxw);
  // Flat tets (four samples coplanar up to rounding, e.g. on a planar face
  // with the dummies outside it) have a meaningless circumcentre: skip
  // them. Genuine slivers of a curved surface's sample are far above this
  // relative volume.
  if (!(std::abs(det) > 1e-9 * u.norm() * w1.norm() * w2.norm()))
  {
    return false;
  }
  c = a + (u.squaredNorm() * vxw + w1.squaredNorm() * wxu + w2.squaredNorm() * uxv) / (2.0 * det);
  if (!c.allFinite() || c.norm() > 1e3)
  {
    return false; // (numerically) at infinity: not a usable pole
  }
  // Reliable circumcentres only: a tet whose circumradius is large against
  // its edges (a sliver of nearby samples, as on a curved surface) moves
  // its circumcentre by about δ·(R/ℓ)² when a sample moves by δ, so the
  // tiny offsets of the samples from the ideal surface scatter such poles
  // far from the medial axis (on a sphere, by 9% of R). The medial axis is
  // still reached through the tets that span the domain.
  const double e2 = std::max({ u.squaredNorm(), w1.squaredNorm(), w2.squaredNorm(), (w1 - u).squaredNorm(),
    (w2 - u).squaredNorm(), (w2 - w1).squaredNorm() });
  if ((c - a).squaredNorm() > MaximumRadiusEdgeRatio * MaximumRadiusEdgeRatio * e2)
  {
    return false;
  }
  if (cosAngle <= 1.0)
  {
    // The angle the ball's touching samples subtend at its centre, measured
    // by their normals: for a medial ball the normal at a touching point is
    // along the radius, so both agree, but the normals stay right for small
    // balls (radius ~ sample spacing, next to a sharp edge) whose four
    // discrete touching samples are spread all around them.
    double smallestCos = 1.0;
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        if (v[i] < n && v[j] < n)
        {
          smallestCos = std::min(smallestCos, samples.normals[v[i]].dot(samples.normals[v[j]]));
        }
      }
    }
    if (smallestCos > cosAngle)
    {
      return false; // the ball's touching samples subtend less than the angle
    }
  }
  return true;
}

/// Per sample: the farthest usable pole inside (against its normal) and
/// outside, in unit coordinates, with their squared distances (-1: none).
struct SamplePoles
{
  std::vector<double> innerRadius2, outerRadius2;
  std::vector<Vec3> innerPole, outerPole;

  explicit SamplePoles(int n)
    : innerRadius2(n, -1.0)
    , outerRadius2(n, -1.0)
    , innerPole(n)
    , outerPole(n)
  {
  }

  /// Offers c as a pole of the (sample) corners of the tet v.
  void Offer(const std::vector<Vec3>& unitPoints, const int* v, const SurfaceSamples& samples, int n, const Vec3& c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int s = v[k];
      if (s >= n)
      {
        continue; // a dummy point
      }
      const Vec3 d = c - unitPoints[s];
      const double r2 = d.squaredNorm();
      if (d.dot(samples.normals[s]) < 0.0)
      {
        if (r2 > this->innerRadius2[s])
        {
          this->innerRadius2[s] = r2;
          this->innerPole[s] = c;
        }
      }
      else if (r2 > this->outerRadius2[s])
      {
        this->outerRadius2[s] = r2;
        this->outerPole[s] = c;
      }
    }
  }
};

/// samples.lfs: the distance of each sample to the nearest of samples.poles,
/// the sample's own poles (`poles`, unit coordinates of `norm`) bounding
/// the search.
void NearestPoleDistances(SurfaceSamples& samples, const SamplePoles& poles, const Normalisation& norm)
{
  const int n = static_cast<int>(samples.points.size());
  KdTree tree(samples.poles);
  samples.lfs.resize(n);
  const double scale2 = norm.scale * norm.scale;
  for (int s = 0; s < n; ++s)
  {
    // The sample's own poles are candidates: their distance bounds the search.
    double own = std::numeric_limits<double>::infinity();
    if (poles.innerRadius2[s] >= 0.0)
    {
      own = std::min(own, poles.innerRadius2[s] * scale2 * (1.0 + 1e-12));
    }
    if (poles.outerRadius2[s] >= 0.0)
    {
      own = std::min(own, poles.outerRadius2[s] * scale2 * (1.0 + 1e-12));
    }
    samples.lfs[s] = tree.NearestDistance(samples.points[s], own);
  }
}

} // namespace

std::string EstimateLocalFeatureSize(
  SurfaceSamples& samples, SizingTimings* timings, double minimumPoleAngle, const std::function<bool()>& keepGoing)
{
  // cos of the smallest accepted angle (> 1: every tet accepted).
  const double cosAngle = minimumPoleAngle > 0.0 ? std::cos(minimumPoleAngle * M_PI / 180.0) : 2.0;
  const int n = static_cast<int>(samples.points.size());
  if (n < 4)
  {
    return "fewer than 4 surface samples";
  }
  // --- Delaunay tetrahedralisation, in the unit box ------------------------
  auto start = Clock::now();
  const Normalisation norm = Normalisation::FromPoints(samples.points);
  std::vector<Vec3> unitPoints;
  tetgenio out;
  const std::string failure = SampleDelaunay(samples, norm, unitPoints, out, keepGoing);
  if (!failure.empty())
  {
    return failure;
  }
  samples.tetrahedra = out.numberoftetrahedra;
  if (timings)
  {
    timings->delaunay = Seconds(start);
  }

  // --- Poles ---------------------------------------------------------------
  start = Clock::now();
  SamplePoles poles(n);
  const int corners = out.numberofcorners;
  for (int t = 0; t < out.numberoftetrahedra; ++t)
  {
    const int* v = out.tetrahedronlist + static_cast<size_t>(corners) * t;
    Vec3 c;
    if (UsablePole(unitPoints, v, samples, n, cosAngle, c))
    {
      poles.Offer(unitPoints, v, samples, n, c);
    }
  }
  samples.poles.clear();
  for (int s = 0; s < n; ++s)
  {
    if (poles.innerRadius2[s] >= 0.0)
    {
      samples.poles.push_back(norm.FromUnit(poles.innerPole[s]));
    }
    if (poles.outerRadius2[s] >= 0.0)
    {
      samples.poles.push_back(norm.FromUnit(poles.outerPole[s]));
    }
  }
  if (timings)
  {
    timings->poles = Seconds(start);
  }
  if (samples.poles.empty())
  {
    return "no Voronoi pole found for the surface sample";
  }

  // --- lfs: distance to the nearest pole -----------------------------------
  start = Clock::now();
  NearestPoleDistances(samples, poles, norm);
  if (timings)
  {
    timings->lfsSearch = Seconds(start);
  }
  return {};
}

/*
 * Vector propagation. Each node x keeps a source sample src(x) and its value
 * μ(x) = f_src(x)(x), with f_y(x) = base(y) + G·|x − y|. Nodes are seeded
 * with the samples in their cell's corners and then processed in increasing
 * order of value (Dijkstra, lazy deletion); processing a node a tries its
 * source on each of its 26 neighbours b and takes it when f_src(a)(b) < μ(b).
 *
 * Lipschitz bound. Values only decrease. When μ(a) reaches its final value,
 * a is pushed with it and later popped, so every neighbour b has tried
 * src(a) at some point and, afterwards, μ(b) <= f_src(a)(b). By the triangle
 * inequality f_y(b) <= f_y(a) + G·|a − b| for any y, hence
 *   μ(b) <= f_src(a)(a) + G·|a − b| = μ(a) + G·|a − b|,
 * and by symmetry |μ(a) − μ(b)| <= G·|a − b| for every pair of 26-neighbours
 * (face, edge and body diagonals), up to the rounding of the evaluation.
 * Clamping to [min, max] is 1-Lipschitz, so the clamped field keeps the bound.
 */
bool ComputeSizingGrid(const SurfaceSamples& samples, const UniformGrid& grid, double featureScale,
  double gradation, double minimumSize, double maximumSize, std::vector<double>& sizing,
  std::vector<double>& nodeLfs, Visitor* visitor)
{
  const int nx = grid.dimensions[0], ny = grid.dimensions[1], nz = grid.dimensions[2];
  const size_t N = grid.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> value(N, inf);
  std::vector<int> source(N, -1);
  const size_t ns = samples.points.size();
  std::vector<double> base(ns);
  for (size_t y = 0; y < ns; ++y)
  {
    base[y] = samples.lfs[y] / featureScale;
  }
  const auto f = [&](int y, const Vec3& x) { return base[y] + gradation * (x - samples.points[y]).norm(); };

  struct Entry
  {
    float key;
    std::uint32_t id;
    bool operator>(const Entry& o) const { return key > o.key || (key == o.key && id > o.id); }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const auto offer = [&](size_t id, int y, const Vec3& x) {
    const double v = f(y, x);
    if (v < value[id])
    {
      value[id] = v;
      source[id] = y;
      queue.push({ static_cast<float>(v), static_cast<std::uint32_t>(id) });
    }
  };
  // Seeds: the 8 corners of the cell holding each sample.
  for (size_t y = 0; y < ns; ++y)
  {
    int c[3];
    for (int a = 0; a < 3; ++a)
    {
      const int dim = grid.dimensions[a];
      const double t = (samples.points[y][a] - grid.origin[a]) / grid.spacing[a];
      c[a] = std::clamp(static_cast<int>(std::floor(t)), 0, dim - 2);
    }
    for (int dk = 0; dk < 2; ++dk)
      for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
        {
          const int i = c[0] + di, j = c[1] + dj, k = c[2] + dk;
          offer(i + static_cast<size_t>(nx) * (j + static_cast<size_t>(ny) * k), static_cast<int>(y),
            grid.point(i, j, k));
        }
  }
  // Propagation.
  size_t pops = 0;
  while (!queue.empty())
  {
    const Entry e = queue.top();
    queue.pop();
    const size_t id = e.id;
    if (static_cast<float>(value[id]) != e.key)
    {
      continue; // stale (a smaller value was found since)
    }
    if ((++pops & 0x3ffff) == 0 && visitor)
    {
      visitor->OnProgress(std::min(0.99, static_cast<double>(pops) / (1.5 * N)), "Propagating the sizing field");
      if (visitor->ShouldAbort())
      {
        return false;
      }
    }
    const int i = static_cast<int>(id % nx);
    const int j = static_cast<int>((id / nx) % ny);
    const int k = static_cast<int>(id / (static_cast<size_t>(nx) * ny));
    const int y = source[id];
    for (int dk = -1; dk <= 1; ++dk)
    {
      const int kk = k + dk;
      if (kk < 0 || kk >= nz)
        continue;
      for (int dj = -1; dj <= 1; ++dj)
      {
        const int jj = j + dj;
        if (jj < 0 || jj >= ny)
          continue;
        for (int di = -1; di <= 1; ++di)
        {
          const int ii = i + di;
          if (ii < 0 || ii >= nx || (di == 0 && dj == 0 && dk == 0))
            continue;
          const size_t nb = ii + static_cast<size_t>(nx) * (jj + static_cast<size_t>(ny) * kk);
          offer(nb, y, grid.point(ii, jj, kk));
        }
      }
    }
  }
  sizing.resize(N);
  nodeLfs.resize(N);
  for (size_t id = 0; id < N; ++id)
  {
    sizing[id] = std::clamp(value[id], minimumSize, maximumSize);
    nodeLfs[id] = source[id] >= 0 ? samples.lfs[source[id]] : 0.0;
  }
  return true;
}

SizingFieldResult ComputeSizingField(const SurfaceMesh& surface, const UniformGrid& grid,
  const SizingFieldParameters& parameters, Visitor* visitor)
{
  SizingFieldResult result;
  result.error = parameters.check();
  if (!result.error.empty())
  {
    return result;
  }
  if (surface.points.empty() || surface.triangles.empty())
  {
    result.error = "empty surface";
    return result;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (grid.dimensions[a] < 2 || !(grid.spacing[a] > 0.0))
    {
      result.error = "the grid needs at least 2 points and a positive spacing along each axis";
      return result;
    }
  }
  if (grid.size() >= static_cast<size_t>(std::numeric_limits<std::uint32_t>::max()))
  {
    result.error = "the grid has too many points";
    return result;
  }
  Vec3 lo = surface.points.front(), hi = lo;
  for (const Triangle& t : surface.triangles)
  {
    for (int v : t)
    {
      lo = lo.cwiseMin(surface.points[v]);
      hi = hi.cwiseMax(surface.points[v]);
    }
  }
  const double diagonal = (hi - lo).norm();
  result.minimumSize = parameters.minimumSize;
  result.maximumSize = parameters.maximumSize;
  if (result.maximumSize == 0.0)
  {
    result.maximumSize = std::max(0.15 * diagonal, result.minimumSize);
  }
  if (result.minimumSize == 0.0)
  {
    result.minimumSize = std::min(0.01 * diagonal, result.maximumSize);
  }
  result.sampleSpacing = parameters.sampleSpacing;
  if (!(result.sampleSpacing > 0.0))
  {
    // The smallest grid spacing, widened by steps of WideningFactor until
    // the sample fits (or the steps run out: a surface with that many
    // vertices already).
    constexpr double WideningFactor = 1.25;
    constexpr int MaximumWidenings = 40;
    const double limit = std::max(SizingFieldParameters::MinimumAutomaticSamples,
      SizingFieldParameters::AutomaticSamplesPerNode * static_cast<double>(grid.size()));
    result.sampleSpacing = grid.spacing.minCoeff();
    for (int k = 0; k < MaximumWidenings && EstimateSampleCount(surface, result.sampleSpacing) > limit; ++k)
    {
      result.sampleSpacing *= WideningFactor;
    }
  }
  const auto report = [&](double fraction, const char* stage) {
    if (visitor)
    {
      visitor->OnProgress(fraction, stage);
    }
    if (visitor && visitor->ShouldAbort())
    {
      result.aborted = true;
      return false;
    }
    return true;
  };
  const double estimate = EstimateSampleCount(surface, result.sampleSpacing);
  if (estimate > static_cast<double>(parameters.maximumSamples))
  {
    result.error = "the surface sample would have about " + std::to_string(static_cast<long long>(estimate)) +
      " points (more than " + std::to_string(parameters.maximumSamples) +
      "): use a larger sample spacing or fewer grid points";
    return result;
  }
  result.error = CheckMemory(EstimateSizingFieldMemory(estimate, static_cast<double>(grid.size())),
    parameters.maximumMemory,
    "the sizing field (" + std::to_string(static_cast<long long>(estimate)) + " surface samples, " +
      std::to_string(grid.size()) + " grid points)");
  if (!result.error.empty())
  {
    return result;
  }
  if (!report(0.0, "Sampling the surface"))
  {
    return result;
  }
  auto start = Clock::now();
  result.samples = SampleSurface(surface, result.sampleSpacing, parameters.creaseAngle * M_PI / 180.0);
  result.timings.sampling = Seconds(start);
  if (!report(0.05, "Delaunay tetrahedralisation of the samples"))
  {
    return result;
  }
  const auto keepGoing = [visitor]() { return !(visitor && visitor->ShouldAbort()); };
  result.error = EstimateLocalFeatureSize(result.samples, &result.timings, parameters.minimumPoleAngle, keepGoing);
  if (!keepGoing())
  {
    result.error.clear(); // TetGen was stopped: an abort, not a failure
    result.aborted = true;
    return result;
  }
  if (!result.error.empty())
  {
    return result;
  }
  if (!report(0.5, "Propagating the sizing field"))
  {
    return result;
  }
  start = Clock::now();
  PartVisitor propagation(visitor, 0.5, 0.5);
  const bool done = ComputeSizingGrid(result.samples, grid, parameters.featureScale, parameters.gradation,
    result.minimumSize, result.maximumSize, result.sizing, result.lfs, &propagation);
  result.timings.propagation = Seconds(start);
  if (!done)
  {
    result.aborted = true;
    result.sizing.clear();
    result.lfs.clear();
  }
  return result;
}

} // namespace odt
