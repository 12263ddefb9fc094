// SPDX-License-Identifier: BSD-3-Clause
#include "odtRepairSurface.h"

#include "odtCGALSurface.h"
#include "odtSurfaceCheck.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace odt
{
namespace
{

/// The wrap's offset as a share of the tolerance: the wrap lies about
/// `offset` outside the input, plus the chord error of its facets (alpha²/8R,
/// 1e-4 of the diagonal at the default alpha on a ball of the box's size),
/// so half the tolerance leaves the other half for that error.
constexpr double WrapOffsetShare = 0.5;
/// Vertices closer than this share of the median edge length (and closer
/// than the tolerance) are welded: a crack between CAD patches is far
/// narrower than their triangles, and a weld this small can only collapse
/// triangles that are needles already.
constexpr double WeldEdgeShare = 0.1;
/// The project's degenerate-area threshold (odtSurfaceCheck.h, check 4):
/// area ≤ 1e-14·diagonal².
constexpr double DegenerateAreaFactor = 1e-14;
/// A wrap whose volume is below this many times the volume of the offset
/// band around the input (area × 2·offset) encloses nothing but the band:
/// the input is a sheet, not the boundary of a solid.
constexpr double SheetBandFactor = 3.0;
/// A wrap that is only the band is tried again at this many times alpha,
/// up to MaximumWrapAlpha of the diagonal (0.01, 0.04, 0.16; then 0.5 is
/// beyond it): the holes it closes grow with alpha, and so do the
/// concavities it bridges, so the smallest alpha that holds a volume wins.
constexpr double WrapAlphaGrowth = 4.0;
constexpr double MaximumWrapAlpha = 0.2;
/// Progress shares of the steps.
constexpr double CleanShare = 0.1, LocalShare = 0.3, WrapShare = 0.5;

using Clock = std::chrono::steady_clock;

/// The soup without invalid, zero-area and duplicate triangles, with points
/// within `weld` of an earlier kept point merged into it (each merged point
/// moves at most `weld`; no chains), unused points dropped.
struct CleanSoup
{
  SurfaceMesh soup;
  int pointsMerged = 0;
  int trianglesDropped = 0;
};

CleanSoup Clean(const SurfaceMesh& input, double diagonal, double toleranceLength)
{
  CleanSoup out;
  const int n = static_cast<int>(input.points.size());
  std::vector<Triangle> valid;
  valid.reserve(input.triangles.size());
  std::vector<char> used(n, 0);
  std::vector<double> lengths;
  for (const Triangle& t : input.triangles)
  {
    bool ok = t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
    for (int v : t)
    {
      ok = ok && v >= 0 && v < n && input.points[v].allFinite();
    }
    if (!ok)
    {
      continue;
    }
    valid.push_back(t);
    for (int k = 0; k < 3; ++k)
    {
      used[t[k]] = 1;
      lengths.push_back((input.points[t[k]] - input.points[t[(k + 1) % 3]]).norm());
    }
  }
  double weld = 0.0;
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    weld = std::min(toleranceLength, WeldEdgeShare * lengths[lengths.size() / 2]);
  }
  // Greedy weld on a grid of cell `weld`: a point joins the first kept
  // point within `weld` in its 27 cells, else is kept.
  const double cell = weld > 0.0 ? weld : 1.0;
  struct CellHash
  {
    std::size_t operator()(const std::array<long long, 3>& c) const
    {
      return static_cast<std::size_t>(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
    }
  };
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
  std::vector<int> newIndex(n, -1);
  for (int i = 0; i < n; ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const Vec3& p = input.points[i];
    const std::array<long long, 3> c = { static_cast<long long>(std::floor(p.x() / cell)),
      static_cast<long long>(std::floor(p.y() / cell)), static_cast<long long>(std::floor(p.z() / cell)) };
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz)
        {
          const auto it = grid.find({ c[0] + dx, c[1] + dy, c[2] + dz });
          if (it == grid.end())
          {
            continue;
          }
          for (int k : it->second)
          {
            if ((out.soup.points[k] - p).norm() <= weld)
            {
              found = k;
              break;
            }
          }
        }
    if (found >= 0)
    {
      newIndex[i] = found;
      ++out.pointsMerged;
    }
    else
    {
      newIndex[i] = static_cast<int>(out.soup.points.size());
      out.soup.points.push_back(p);
      grid[c].push_back(newIndex[i]);
    }
  }
  const double minimumArea = DegenerateAreaFactor * diagonal * diagonal;
  std::unordered_map<std::uint64_t, int> seen; // sorted triple hash -> triangle
  std::vector<std::array<int, 3>> sortedOf;
  for (const Triangle& t : valid)
  {
    const Triangle m = { newIndex[t[0]], newIndex[t[1]], newIndex[t[2]] };
    const std::vector<Vec3>& x = out.soup.points;
    if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2] ||
      0.5 * (x[m[1]] - x[m[0]]).cross(x[m[2]] - x[m[0]]).norm() <= minimumArea)
    {
      continue;
    }
    std::array<int, 3> s = m;
    std::sort(s.begin(), s.end());
    const std::uint64_t key = (static_cast<std::uint64_t>(s[0]) * 1000003ULL + static_cast<std::uint64_t>(s[1])) *
        1000033ULL + static_cast<std::uint64_t>(s[2]);
    auto range = seen.equal_range(key);
    bool duplicate = false;
    for (auto it = range.first; it != range.second && !duplicate; ++it)
    {
      duplicate = sortedOf[it->second] == s;
    }
    if (!duplicate && range.first != range.second)
    {
      // A hash collision of two different triples: keep both, look up by scan.
      for (std::size_t k = 0; k < sortedOf.size() && !duplicate; ++k)
      {
        duplicate = sortedOf[k] == s;
      }
    }
    if (duplicate)
    {
      continue;
    }
    seen.emplace(key, static_cast<int>(sortedOf.size()));
    sortedOf.push_back(s);
    out.soup.triangles.push_back(m);
  }
  out.trianglesDropped = static_cast<int>(input.triangles.size() - out.soup.triangles.size());
  return out;
}

/// Edges used by more than two triangles, and vertices whose triangles form
/// more than one fan (through edges at the vertex), of a soup with valid,
/// distinct indices.
std::pair<int, int> CountNonManifold(const SurfaceMesh& soup)
{
  std::unordered_map<EdgeKey, std::vector<int>> edgeTriangles;
  std::vector<std::vector<int>> vertexTriangles(soup.points.size());
  for (int t = 0; t < static_cast<int>(soup.triangles.size()); ++t)
  {
    const Triangle& tri = soup.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      edgeTriangles[EdgeKeyOf(tri[k], tri[(k + 1) % 3])].push_back(t);
      vertexTriangles[tri[k]].push_back(t);
    }
  }
  int edges = 0;
  for (const auto& e : edgeTriangles)
  {
    edges += e.second.size() > 2 ? 1 : 0;
  }
  int vertices = 0;
  std::vector<int> parent;
  for (int v = 0; v < static_cast<int>(soup.points.size()); ++v)
  {
    const std::vector<int>& around = vertexTriangles[v];
    if (around.size() < 2)
    {
      continue;
    }
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    const auto find = [&](int x) {
      while (parent[x] != x)
      {
        x = parent[x] = parent[parent[x]];
      }
      return x;
    };
    const auto local = [&](int t) {
      return static_cast<int>(std::find(around.begin(), around.end(), t) - around.begin());
    };
    for (int t : around)
    {
      for (int w : soup.triangles[t])
      {
        if (w == v)
        {
          continue;
        }
        for (int u : edgeTriangles[EdgeKeyOf(v, w)])
        {
          parent[find(local(t))] = find(local(u));
        }
      }
    }
    int fans = 0;
    for (int i = 0; i < static_cast<int>(around.size()); ++i)
    {
      fans += find(i) == i ? 1 : 0;
    }
    vertices += fans > 1 ? 1 : 0;
  }
  return { edges, vertices };
}

/// Output triangles that are input triangles (the same three points) with
/// the opposite orientation.
int CountReoriented(const SurfaceMesh& input, const SurfaceMesh& output)
{
  struct Key
  {
    std::array<double, 9> x;
    bool operator==(const Key& o) const { return x == o.x; }
  };
  struct KeyHash
  {
    std::size_t operator()(const Key& k) const
    {
      std::size_t h = 0;
      for (double d : k.x)
      {
        h = h * 1000003u ^ std::hash<double>()(d);
      }
      return h;
    }
  };
  // The triangle's points sorted lexicographically, and the parity of the
  // permutation that sorts them (its orientation).
  const auto keyOf = [](const std::vector<Vec3>& x, const Triangle& t, bool& parity) {
    std::array<int, 3> order = { 0, 1, 2 };
    const auto less = [&](int a, int b) {
      const Vec3& p = x[t[a]];
      const Vec3& q = x[t[b]];
      return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
    };
    parity = false;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j + 1 < 3 - i; ++j)
        if (less(order[j + 1], order[j]))
        {
          std::swap(order[j], order[j + 1]);
          parity = !parity;
        }
    Key k;
    for (int i = 0; i < 3; ++i)
      for (int c = 0; c < 3; ++c)
        k.x[3 * i + c] = x[t[order[i]]][c];
    return k;
  };
  std::unordered_map<Key, bool, KeyHash> parityOf;
  const int n = static_cast<int>(input.points.size());
  for (const Triangle& t : input.triangles)
  {
    if (t[0] < 0 || t[1] < 0 || t[2] < 0 || t[0] >= n || t[1] >= n || t[2] >= n)
    {
      continue;
    }
    bool parity = false;
    const Key k = keyOf(input.points, t, parity);
    parityOf.emplace(k, parity);
  }
  int count = 0;
  for (const Triangle& t : output.triangles)
  {
    bool parity = false;
    const auto it = parityOf.find(keyOf(output.points, t, parity));
    count += it != parityOf.end() && it->second != parity ? 1 : 0;
  }
  return count;
}

double Area(const SurfaceMesh& s)
{
  double a = 0.0;
  for (const Triangle& t : s.triangles)
  {
    a += 0.5 * (s.points[t[1]] - s.points[t[0]]).cross(s.points[t[2]] - s.points[t[0]]).norm();
  }
  return a;
}

std::string Summarize(const SurfaceRepairReport& r, int stitched, int split)
{
  std::ostringstream s;
  std::vector<std::string> parts;
  const auto add = [&](int count, const char* what) {
    if (count > 0)
    {
      parts.push_back(std::to_string(count) + " " + what);
    }
  };
  add(r.pointsMerged, "points merged (duplicates, cracks)");
  add(r.facesDiscarded, r.wrapped ? "faces discarded (invalid, duplicate, zero-area or inside the solid)"
                                   : "faces discarded (invalid, duplicate or zero-area)");
  add(r.nonManifoldEdgesResolved, "non-manifold edges resolved");
  add(r.nonManifoldVerticesResolved, "non-manifold vertices resolved");
  add(split, "vertices split");
  add(stitched, "border edges stitched");
  add(r.facesReoriented, "faces reoriented");
  add(r.holesFilled, "holes filled");
  add(r.intersectionsResolved, "intersecting triangle pairs resolved");
  if (r.wrapped)
  {
    s << "wrapped (alpha wrap, alpha " << std::setprecision(3) << r.wrapAlpha << " of the diagonal)";
  }
  else
  {
    s << "repaired locally";
  }
  if (r.wrapped && !r.wrapReason.empty())
  {
    s << " because " << r.wrapReason;
  }
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    s << (i ? ", " : ": ") << parts[i];
  }
  return s.str();
}
} // namespace

const ParameterTable<SurfaceRepairParameters>& SurfaceRepairParameterTable()
{
  using P = SurfaceRepairParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeChoice(&P::mode, "SurfaceRepair", "--surface-repair", { { "Off", "off" }, { "Auto", "auto" }, { "Wrap", "wrap" } },
      "off: refuse a broken surface; auto: a valid surface untouched, a broken one repaired (local repair, else "
      "alpha wrap); wrap: always rebuild the boundary by alpha wrapping"),
    MakeParameter(&P::tolerance, "SurfaceTolerance", "--surface-tolerance", K::Real, R::AboveUpTo(0, 0.1),
      "largest distance between the input and the repaired boundary, a fraction of the bounding-box diagonal"),
  };
  return table;
}

std::string SurfaceRepairParameters::check() const
{
  if (std::string why = CheckRanges(SurfaceRepairParameterTable(), *this); !why.empty())
  {
    return why;
  }
  if (!(this->wrapAlpha >= 1e-3 && this->wrapAlpha <= 0.5))
  {
    return "the wrap's alpha must be in [0.001, 0.5] of the diagonal";
  }
  return {};
}

RepairedSurface RepairSurface(const SurfaceMesh& soup, const SurfaceRepairParameters& parameters, Visitor* visitor)
{
  const Clock::time_point start = Clock::now();
  RepairedSurface result;
  SurfaceRepairReport& report = result.report;
  const auto finish = [&]() {
    report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
  };
  if (std::string why = parameters.check(); !why.empty())
  {
    report.error = "Invalid parameters: " + why;
    return finish();
  }
  using Mode = SurfaceRepairParameters::Mode;
  if (parameters.mode == Mode::Off)
  {
    result.surface = soup;
    return finish();
  }
  if (parameters.mode == Mode::Auto)
  {
    SurfaceMesh copy = soup;
    if (CheckAndRepairSurface(copy).ok)
    {
      result.surface = soup;
      return finish();
    }
  }
  report.untouched = false;
  Visitor none;
  Visitor& v = visitor ? *visitor : none;
  const cgal::KeepGoing keepGoing = [&v]() { return !v.ShouldAbort(); };
  const double diagonal = UsedDiagonal(soup);
  if (!(diagonal > 0.0))
  {
    report.error = "the surface has no triangle with valid, finite points";
    return finish();
  }
  const double toleranceLength = parameters.tolerance * diagonal;

  v.OnProgress(0.0, "Surface repair: clean-up");
  CleanSoup clean = Clean(soup, diagonal, toleranceLength);
  report.pointsMerged = clean.pointsMerged;
  report.facesDiscarded = clean.trianglesDropped;
  if (clean.soup.triangles.empty())
  {
    report.error = "the surface has no triangle of non-zero area";
    return finish();
  }
  const std::pair<int, int> nonManifold = CountNonManifold(clean.soup);
  const SurfaceDefects defects = FindSurfaceDefects(clean.soup);
  v.OnProgress(CleanShare, "Surface repair: local repair");
  if (v.ShouldAbort())
  {
    report.aborted = true;
    return finish();
  }

  int stitched = 0, split = 0;
  bool done = false;
  if (parameters.mode == Mode::Auto)
  {
    cgal::LocalRepairOutcome local = cgal::RepairLocally(clean.soup, keepGoing);
    if (local.aborted)
    {
      report.aborted = true;
      return finish();
    }
    if (!local.error.empty())
    {
      report.wrapReason = local.error;
    }
    else if (local.holesRefused > 0)
    {
      report.wrapReason = std::to_string(local.holesRefused) +
        " open borders are the edges of sheets, not holes in a solid";
    }
    else
    {
      SurfaceMesh repaired = local.surface;
      const SurfaceReport check = CheckAndRepairSurface(repaired);
      if (check.ok)
      {
        result.surface = std::move(repaired);
        report.holesFilled = local.holesFilled;
        stitched = local.bordersStitched;
        split = local.verticesSplit;
        done = true;
      }
      else
      {
        report.wrapReason = "the local repair left: " + check.message;
      }
    }
  }
  v.OnProgress(CleanShare + LocalShare, "Surface repair: alpha wrap");
  if (!done)
  {
    report.wrapped = true;
    const double offset = WrapOffsetShare * toleranceLength;
    const double band = Area(clean.soup) * 2.0 * offset;
    // A wrap that holds no more than the offset band went in through holes
    // wider than alpha (a scan open at its base): wrapped again with alpha
    // times WrapAlphaGrowth, up to MaximumWrapAlpha, before the surface is
    // called an open sheet. A sheet stays a band at every alpha.
    for (double alpha = parameters.wrapAlpha;; alpha *= WrapAlphaGrowth)
    {
      cgal::WrapOutcome wrap = cgal::Wrap(clean.soup, alpha * diagonal, offset, keepGoing);
      if (wrap.aborted)
      {
        report.aborted = true;
        return finish();
      }
      if (!wrap.error.empty())
      {
        report.error = wrap.error;
        return finish();
      }
      SurfaceMesh wrapped = std::move(wrap.surface);
      const SurfaceReport check = CheckAndRepairSurface(wrapped);
      if (!check.ok)
      {
        report.error = "the alpha wrap did not give a valid surface: " + check.message;
        return finish();
      }
      if (check.enclosedVolume >= SheetBandFactor * band)
      {
        report.wrapAlpha = alpha;
        result.surface = std::move(wrapped);
        break;
      }
      if (alpha * WrapAlphaGrowth > MaximumWrapAlpha * (1.0 + 1e-9))
      {
        std::ostringstream s;
        s << "the surface encloses no volume (an open sheet?): its wrap holds " << check.enclosedVolume
          << ", no more than the offset band around it (" << band << "), at every alpha from "
          << parameters.wrapAlpha << " to " << alpha << " of the diagonal";
        report.error = s.str();
        return finish();
      }
    }
  }
  v.OnProgress(CleanShare + LocalShare + WrapShare, "Surface repair: distance");
  report.nonManifoldEdgesResolved = nonManifold.first;
  report.nonManifoldVerticesResolved = nonManifold.second;
  report.intersectionsResolved = defects.selfIntersections;
  report.facesReoriented = report.wrapped ? 0 : CountReoriented(soup, result.surface);
  const cgal::DistanceOutcome distance =
    cgal::MeasureDistance(soup, result.surface, toleranceLength, DegenerateAreaFactor * diagonal * diagonal);
  if (!distance.error.empty())
  {
    report.error = distance.error;
    result.surface = SurfaceMesh();
    return finish();
  }
  report.surfaceDistance = distance.maximum / diagonal;
  if (report.wrapped)
  {
    report.facesDiscarded += distance.insideTriangles;
  }
  report.summary = Summarize(report, stitched, split);
  v.OnProgress(1.0, "Surface repair: done");
  return finish();
}

double UsedDiagonal(const SurfaceMesh& soup)
{
  Eigen::AlignedBox3d box;
  const int n = static_cast<int>(soup.points.size());
  for (const Triangle& t : soup.triangles)
  {
    for (int v : t)
    {
      if (v >= 0 && v < n && soup.points[v].allFinite())
      {
        box.extend(soup.points[v]);
      }
    }
  }
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

std::string DescribeRepair(const SurfaceRepairReport& r)
{
  if (r.untouched)
  {
    return "surface valid, not repaired";
  }
  std::ostringstream s;
  s.precision(3);
  s << r.summary << " (holes " << r.holesFilled << ", non-manifold edges " << r.nonManifoldEdgesResolved
    << ", intersections " << r.intersectionsResolved << ", reoriented " << r.facesReoriented << ", discarded "
    << r.facesDiscarded << "; distance " << r.surfaceDistance << " of the diagonal; " << r.seconds << " s)";
  return s.str();
}

} // namespace odt
