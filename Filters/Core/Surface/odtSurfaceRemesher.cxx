// SPDX-License-Identifier: BSD-3-Clause
#include "odtSurfaceRemesher.h"

#include "odtConstants.h"
#include "odtGeometry.h"
#include "odtMemory.h"
#include "odtQuality.h"
#include "odtRandom.h"
#include "odtReferenceSurface.h"
#include "odtSurfaceCheck.h"
#include "odtSurfaceRepair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace odt
{

namespace
{

/// The remesher's vertex limit: this many times the vertices asked for (or
/// the input's, if more), plus RemeshVertexLimitSlack.
constexpr double RemeshVertexLimitFactor = 8.0;
constexpr double RemeshVertexLimitSlack = 1000.0;
constexpr double Degree = Pi / 180.0;
/// A vertex is projected onto the input triangles that face within 60° of
/// the normal of its own triangles (cos 60°): where the input folds back
/// closer than the edge length (scan crevices, slits, thin plates), the
/// plain closest point lies on a wall or on the opposite sheet, and
/// triangles across such a fold intersect each other.
constexpr double SheetCosine = 0.5;

/// The surface being remeshed (a triangle soup with vertex classes).
struct WorkMesh
{
  std::vector<Vec3> X;
  std::vector<SurfaceVertexKind> Kind;
  std::vector<int> Owner;  ///< patch (Face) or curve (Feature); -1 for corners
  std::vector<int> Source; ///< input vertex or -1
  std::vector<char> Alive;
  std::vector<Triangle> Tris;
  std::vector<int> TriPatch;
  std::unordered_map<EdgeKey, int> Feature; ///< feature edge → curve

  int AddVertex(const Vec3& x, SurfaceVertexKind kind, int owner)
  {
    this->X.push_back(x);
    this->Kind.push_back(kind);
    this->Owner.push_back(owner);
    this->Source.push_back(-1);
    this->Alive.push_back(1);
    return static_cast<int>(this->X.size()) - 1;
  }

  int AliveVertices() const { return static_cast<int>(std::count(this->Alive.begin(), this->Alive.end(), 1)); }

  /// Triangles around each vertex.
  std::vector<std::vector<int>> VertexTriangles() const
  {
    std::vector<std::vector<int>> vt(this->X.size());
    for (int t = 0; t < static_cast<int>(this->Tris.size()); ++t)
    {
      for (int v : this->Tris[t])
      {
        vt[v].push_back(t);
      }
    }
    return vt;
  }
};

/// L(x) = c·(ρ_s(x)/ρ_ref)^(-1/4), times the refinement of the spots where
/// a first result intersected itself.
struct Sizing
{
  struct Spot
  {
    Vec3 centre;
    double radius;
    double factor; ///< at the centre; 1 at the radius, linear in between
  };
  const DensityField& Density;
  double Reference;
  double C;
  /// One list per refinement round; rounds compound, spots of a round do not.
  std::vector<std::vector<Spot>> Spots;
  double operator()(const Vec3& x) const
  {
    const double rho = std::max(this->Density.Evaluate(x), 1e-300);
    double scale = 1.0;
    for (const std::vector<Spot>& round : this->Spots)
    {
      double local = 1.0;
      for (const Spot& s : round)
      {
        const double d = (x - s.centre).norm();
        if (d < s.radius)
        {
          local = std::min(local, s.factor + (1.0 - s.factor) * d / s.radius);
        }
      }
      scale *= local;
    }
    return scale * this->C * std::pow(rho / this->Reference, -0.25);
  }
};

class Remesher
{
public:
  Remesher(const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters,
    NoiseTreatment noise)
    : Parameters(parameters)
    , Reference(input, parameters.featureAngle, InitialEdgeLength(input, density, parameters), noise)
    , Size{ density, std::max(density.UpperBound(), 1e-300), 1.0, {} }
  {
    WorkMesh& w = this->Mesh;
    // The reference's points and triangles: the input's, with the crowded
    // spots filled (the fans' centres are no input vertex).
    w.X = this->Reference.Points;
    w.Kind = this->Reference.Kind;
    w.Owner = this->Reference.Owner;
    w.Source.resize(w.X.size());
    std::iota(w.Source.begin(), w.Source.end(), 0);
    std::fill(w.Source.begin() + static_cast<std::ptrdiff_t>(input.points.size()), w.Source.end(), -1);
    w.Alive.assign(w.X.size(), 0);
    w.Tris = this->Reference.Triangles;
    w.TriPatch = this->Reference.Patch;
    for (const Triangle& t : w.Tris)
    {
      for (int v : t)
      {
        w.Alive[v] = 1;
      }
    }
    w.Feature = this->Reference.FeatureCurve;

    this->Size.C = InitialEdgeLength(input, density, parameters);
  }

  /// c: the target length, or the one that gives numberOfPoints vertices.
  static double InitialEdgeLength(
    const SurfaceMesh& input, const DensityField& density, const SurfaceRemeshParameters& parameters)
  {
    if (parameters.targetEdgeLength > 0.0)
    {
      return parameters.targetEdgeLength;
    }
    // An equilateral mesh of edge L has √3/2·L² of area per vertex:
    // N = ∫ 2/(√3 L²) dA = 2/(√3 c²) ∫ (ρ/ρ_ref)^(1/2) dA.
    const double reference = std::max(density.UpperBound(), 1e-300);
    double integral = 0.0;
    for (const Triangle& t : input.triangles)
    {
      const Vec3& a = input.points[t[0]];
      const Vec3& b = input.points[t[1]];
      const Vec3& c = input.points[t[2]];
      const double area = 0.5 * AreaVector(a, b, c).norm();
      integral += area * std::sqrt(std::max(density.Evaluate((a + b + c) / 3.0), 0.0) / reference);
    }
    return std::sqrt(2.0 / std::sqrt(3.0) * integral / parameters.numberOfPoints);
  }

  SurfaceRemeshResult Run(Visitor* visitor)
  {
    SurfaceRemeshResult result;
    result.featureEdges = static_cast<int>(this->Reference.FeatureCurve.size());
    result.featureCurves = static_cast<int>(this->Reference.CurveSegments.size());
    const int iterations = this->Parameters.iterations;
    for (int it = 0; it < iterations; ++it)
    {
      if (visitor && visitor->ShouldAbort())
      {
        result.aborted = true;
        result.error = "aborted";
        return result;
      }
      this->Iterate();
      if (it == 0)
      {
        this->Jitter(); // after the first splits have made face vertices
      }
      // The count follows c⁻²: correct c while there are iterations left to
      // settle the mesh at the corrected size.
      if (!(this->Parameters.targetEdgeLength > 0.0) && it >= 1 && it + 3 < iterations)
      {
        const double ratio = static_cast<double>(this->Mesh.AliveVertices()) / this->Parameters.numberOfPoints;
        this->Size.C *= std::sqrt(std::clamp(ratio, 0.25, 4.0));
      }
      result.iterations = it + 1;
      if (visitor)
      {
        visitor->OnProgress(static_cast<double>(it + 1) / (iterations + 1), "remeshing the surface");
      }
    }
    this->CleanUp();
    result.targetEdgeLength = this->Size.C;
    this->Compact(result);
    return result;
  }

  /**
   * Where the result intersects itself (the input has details, such as a
   * thin tunnel, smaller than the target edge length), halves the edge
   * length around the intersecting triangles of `result` and remeshes a few
   * more iterations. `result` is replaced by the new output.
   */
  void RefineAround(const std::vector<std::array<int, 2>>& pairs, SurfaceRemeshResult& result)
  {
    std::vector<Sizing::Spot> round;
    for (const auto& pair : pairs)
    {
      for (int t : pair)
      {
        const Triangle& tri = result.surface.triangles[t];
        const Vec3 centre =
          (result.surface.points[tri[0]] + result.surface.points[tri[1]] + result.surface.points[tri[2]]) / 3.0;
        round.push_back({ centre, 4.0 * this->Size(centre), 0.5 });
      }
    }
    this->Size.Spots.push_back(std::move(round));
    for (int it = 0; it < 4; ++it)
    {
      this->Iterate();
    }
    this->CleanUp();
    SurfaceRemeshResult refined;
    refined.featureEdges = result.featureEdges;
    refined.featureCurves = result.featureCurves;
    refined.iterations = result.iterations + 4;
    refined.targetEdgeLength = result.targetEdgeLength;
    refined.repairCollapses = result.repairCollapses;
    refined.tidyOperations = result.tidyOperations;
    this->Compact(refined);
    result = std::move(refined);
  }

  /// The sheet-consistent projection of a face point onto its patch, as the
  /// relaxation does it (the repair's tidy-up moves vertices with it).
  Vec3 ProjectFace(int patch, const Vec3& p, const Vec3& normal) const
  {
    return this->Reference.ProjectToPatchFacing(p, patch, normal, SheetCosine);
  }

  /// The target edge length L(x).
  double TargetLength(const Vec3& x) const { return this->Size(x); }

  /// Feature edges of the input dropped as the rings of small patches.
  int MergedPatchEdges() const { return this->Reference.MergedPatchEdges; }
  int FilledSpots() const { return this->Reference.FilledSpots; }

  /// Splitting stops at this many vertices (RemeshSurface sets it from the
  /// count asked for): a size far below what the surface's shape allows (a
  /// box 1e6 long and 1 wide, sized by its volume) made each pass double the
  /// mesh, for minutes.
  double VertexLimit = std::numeric_limits<double>::infinity();

private:
  SurfaceRemeshParameters Parameters;
  ReferenceSurface Reference;
  Sizing Size;
  WorkMesh Mesh;

  /// One remeshing iteration: split, collapse, flip, relax, flip.
  void Iterate()
  {
    for (int pass = 0; pass < 10 && this->Mesh.AliveVertices() < this->VertexLimit && this->SplitLongEdges() > 0;
         ++pass)
    {
    }
    // Collapses are done on an independent set of edges per pass.
    for (int pass = 0; pass < 20 && this->CollapseEdges() > 0; ++pass)
    {
    }
    this->FlipToDelaunay();
    for (int s = 0; s < this->Parameters.relaxationSteps; ++s)
    {
      this->Relax();
    }
    this->FlipToDelaunay();
  }

  /// Removes what is left of the worst triangles, then settles.
  void CleanUp()
  {
    for (int round = 0; round < 5; ++round)
    {
      const int removed = this->CollapseEdges(true);
      for (int s = 0; s < this->Parameters.relaxationSteps; ++s)
      {
        this->Relax();
        this->FlipToDelaunay();
      }
      if (removed == 0)
      {
        break;
      }
    }
  }

  int SplitLongEdges()
  {
    WorkMesh& w = this->Mesh;
    // The normal of an edge: the sum of its two triangles' area vectors.
    std::unordered_map<EdgeKey, Vec3> normals;
    for (const Triangle& t : w.Tris)
    {
      const Vec3 n = AreaVector(w.X[t[0]], w.X[t[1]], w.X[t[2]]);
      for (int i = 0; i < 3; ++i)
      {
        auto [it, inserted] = normals.try_emplace(EdgeKeyOf(t[i], t[(i + 1) % 3]), n);
        if (!inserted)
        {
          it->second += n;
        }
      }
    }
    auto edgeNormal = [&](EdgeKey k) { return normals[k]; };
    std::unordered_map<EdgeKey, int> midpoint;
    for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        const int a = w.Tris[t][i], b = w.Tris[t][(i + 1) % 3];
        const EdgeKey k = EdgeKeyOf(a, b);
        if (midpoint.count(k))
        {
          continue;
        }
        const Vec3 m = 0.5 * (w.X[a] + w.X[b]);
        if ((w.X[a] - w.X[b]).norm() <= 4.0 / 3.0 * this->Size(m))
        {
          midpoint[k] = -1;
          continue;
        }
        auto f = w.Feature.find(k);
        const bool feature = f != w.Feature.end();
        const int owner = feature ? f->second : w.TriPatch[t];
        const Vec3 q = feature ? this->Reference.ProjectToCurve(m, owner)
                               : this->Reference.ProjectToPatchFacing(m, owner, edgeNormal(k), SheetCosine);
        // A midpoint whose closest input point is far from it (the input
        // folds back there) would make longer edges, not shorter: keep the edge.
        if ((q - m).norm() > 0.25 * (w.X[a] - w.X[b]).norm())
        {
          midpoint[k] = -1;
          continue;
        }
        midpoint[k] = w.AddVertex(q, feature ? SurfaceVertexKind::Feature : SurfaceVertexKind::Face, owner);
      }
    }
    int splits = 0;
    std::vector<Triangle> tris;
    std::vector<int> patches;
    tris.reserve(w.Tris.size() * 2);
    for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
    {
      const Triangle& v = w.Tris[t];
      int m[3];
      int count = 0;
      for (int i = 0; i < 3; ++i)
      {
        m[i] = midpoint[EdgeKeyOf(v[i], v[(i + 1) % 3])];
        count += m[i] >= 0;
      }
      auto emit = [&](int a, int b, int c) {
        tris.push_back({ a, b, c });
        patches.push_back(w.TriPatch[t]);
      };
      if (count == 0)
      {
        emit(v[0], v[1], v[2]);
      }
      else if (count == 1)
      {
        const int i = m[0] >= 0 ? 0 : m[1] >= 0 ? 1 : 2;
        const int a = v[i], b = v[(i + 1) % 3], c = v[(i + 2) % 3], mid = m[i];
        emit(a, mid, c);
        emit(mid, b, c);
      }
      else if (count == 2)
      {
        const int j = m[0] < 0 ? 0 : m[1] < 0 ? 1 : 2; // the edge not split is (c, a)
        const int c = v[j], a = v[(j + 1) % 3], b = v[(j + 2) % 3];
        const int m0 = m[(j + 1) % 3], m1 = m[(j + 2) % 3]; // on (a, b) and (b, c)
        emit(m0, b, m1);
        if ((w.X[a] - w.X[m1]).squaredNorm() < (w.X[m0] - w.X[c]).squaredNorm())
        {
          emit(a, m0, m1);
          emit(a, m1, c);
        }
        else
        {
          emit(a, m0, c);
          emit(m0, m1, c);
        }
      }
      else
      {
        emit(v[0], m[0], m[2]);
        emit(m[0], v[1], m[1]);
        emit(m[2], m[1], v[2]);
        emit(m[0], m[1], m[2]);
      }
    }
    for (const auto& [k, mid] : midpoint)
    {
      if (mid < 0)
      {
        continue;
      }
      ++splits;
      auto f = w.Feature.find(k);
      if (f != w.Feature.end())
      {
        const int curve = f->second;
        const int a = EdgeKeyFirst(k), b = EdgeKeySecond(k);
        w.Feature.erase(f);
        w.Feature[EdgeKeyOf(a, mid)] = curve;
        w.Feature[EdgeKeyOf(mid, b)] = curve;
      }
    }
    w.Tris.swap(tris);
    w.TriPatch.swap(patches);
    return splits;
  }

  /// Collapses short edges (below 4/5·L) or, with `improveAngles`, the
  /// shortest edge of each triangle with an angle below 30° when that
  /// raises the smallest angle around it.
  int CollapseEdges(bool improveAngles = false)
  {
    WorkMesh& w = this->Mesh;
    CollapseState state{ w.VertexTriangles(), std::vector<char>(w.X.size(), 0), std::vector<char>(w.Tris.size(), 0) };
    int collapses = 0;
    for (const CollapseCandidate& cand : this->CollapseCandidates(improveAngles))
    {
      if (state.touched[cand.a] || state.touched[cand.b])
      {
        continue;
      }
      const EdgeKey k = EdgeKeyOf(cand.a, cand.b);
      const bool featureEdge = w.Feature.count(k) > 0;
      int u = -1, v = -1;
      if (!this->ChooseCollapse(cand, k, featureEdge, u, v))
      {
        continue;
      }
      const std::vector<int> nu = state.Neighbours(w, u), nv = state.Neighbours(w, v);
      if (!this->CollapseAllowed(state, u, v, nu, nv, improveAngles))
      {
        continue;
      }
      this->ApplyCollapse(state, u, v, k, featureEdge, nu, nv);
      ++collapses;
    }
    this->RemoveDeadTriangles(state.dead);
    return collapses;
  }

  struct CollapseCandidate
  {
    double length;
    int a, b;
  };

  /// The edges CollapseEdges tries, shortest first.
  std::vector<CollapseCandidate> CollapseCandidates(bool improveAngles) const
  {
    const WorkMesh& w = this->Mesh;
    std::vector<CollapseCandidate> candidates;
    std::unordered_map<EdgeKey, char> seen;
    for (const Triangle& t : w.Tris)
    {
      for (int i = 0; i < 3; ++i)
      {
        const int a = t[i], b = t[(i + 1) % 3];
        if (!seen.emplace(EdgeKeyOf(a, b), 1).second)
        {
          continue;
        }
        const double l = (w.X[a] - w.X[b]).norm();
        if (!improveAngles && l < 0.8 * this->Size(0.5 * (w.X[a] + w.X[b])))
        {
          candidates.push_back({ l, std::min(a, b), std::max(a, b) });
        }
      }
      if (improveAngles && MinAngle(w.X[t[0]], w.X[t[1]], w.X[t[2]]) < 34.0 * Degree)
      {
        int shortest = 0;
        for (int i = 1; i < 3; ++i)
        {
          if ((w.X[t[i]] - w.X[t[(i + 1) % 3]]).squaredNorm() <
            (w.X[t[shortest]] - w.X[t[(shortest + 1) % 3]]).squaredNorm())
          {
            shortest = i;
          }
        }
        const int a = t[shortest], b = t[(shortest + 1) % 3];
        candidates.push_back({ (w.X[a] - w.X[b]).norm(), std::min(a, b), std::max(a, b) });
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const CollapseCandidate& x, const CollapseCandidate& y) {
      return x.length < y.length || (x.length == y.length && (x.a < y.a || (x.a == y.a && x.b < y.b)));
    });
    return candidates;
  }

  /// What one CollapseEdges pass knows: the triangles around each vertex
  /// (as at the start of the pass), the vertices next to a collapse (not
  /// collapsed again in the pass) and the triangles collapsed away.
  struct CollapseState
  {
    std::vector<std::vector<int>> vt;
    std::vector<char> touched;
    std::vector<char> dead;

    /// The vertices sharing a live triangle with v, sorted.
    std::vector<int> Neighbours(const WorkMesh& w, int v) const
    {
      std::vector<int> n;
      for (int t : this->vt[v])
      {
        if (!this->dead[t])
        {
          for (int u : w.Tris[t])
          {
            if (u != v)
            {
              n.push_back(u);
            }
          }
        }
      }
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
      return n;
    }
  };

  /// The end u of the candidate edge k to remove (merged into v): a face
  /// vertex rather than a feature one, a feature vertex only along its own
  /// curve, never a corner. False when neither end may go.
  bool ChooseCollapse(const CollapseCandidate& cand, EdgeKey k, bool featureEdge, int& u, int& v) const
  {
    const WorkMesh& w = this->Mesh;
    auto removable = [&](int x) {
      return w.Kind[x] == SurfaceVertexKind::Face || (w.Kind[x] == SurfaceVertexKind::Feature && featureEdge);
    };
    const bool ra = removable(cand.a), rb = removable(cand.b);
    if (ra && (!rb || w.Kind[cand.a] == SurfaceVertexKind::Face || w.Kind[cand.b] != SurfaceVertexKind::Face))
    {
      u = cand.a;
      v = cand.b;
    }
    else if (rb)
    {
      u = cand.b;
      v = cand.a;
    }
    if (u < 0)
    {
      return false;
    }
    // A face vertex never merges into one of a feature edge other than the
    // collapsed one's ends; a feature vertex only slides along its curve.
    return !(w.Kind[u] == SurfaceVertexKind::Feature && w.Feature.at(k) != w.Owner[u]);
  }

  /// Whether merging u into v keeps the surface valid (link condition, the
  /// two common neighbours left with three triangles or more, no edge longer
  /// than 4/3·L, or 1.6·L with `improveAngles`, no triangle turned by more
  /// than 30°) and, with
  /// `improveAngles`, raises the smallest angle around it.
  bool CollapseAllowed(const CollapseState& state, int u, int v, const std::vector<int>& nu,
    const std::vector<int>& nv, bool improveAngles) const
  {
    const WorkMesh& w = this->Mesh;
    std::vector<int> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    if (common.size() != 2)
    {
      return false; // link condition: the collapse would pinch the surface
    }
    bool ok = true;
    for (int c : common)
    {
      int valence = 0;
      for (int t : state.vt[c])
      {
        valence += !state.dead[t];
      }
      ok = ok && valence > 3;
    }
    const double longest = improveAngles ? 1.6 : 4.0 / 3.0;
    for (int x : nu)
    {
      if (x != v && (w.X[x] - w.X[v]).norm() > longest * this->Size(0.5 * (w.X[x] + w.X[v])))
      {
        ok = false;
      }
    }
    double oldAngle = Pi, newAngle = Pi;
    // The normal of the two stars together: the surface at the scale of the
    // edge length, smoother than single triangles where the input is
    // crumpled below that scale.
    Vec3 star = Vec3::Zero();
    for (int x : { u, v })
    {
      for (int t : state.vt[x])
      {
        if (!state.dead[t])
        {
          star += AreaVector(w.X[w.Tris[t][0]], w.X[w.Tris[t][1]], w.X[w.Tris[t][2]]);
        }
      }
    }
    for (int t : state.vt[u])
    {
      if (!ok || state.dead[t])
      {
        continue;
      }
      const Triangle& tri = w.Tris[t];
      if (std::find(tri.begin(), tri.end(), v) != tri.end())
      {
        continue;
      }
      Vec3 p[3];
      for (int i = 0; i < 3; ++i)
      {
        p[i] = tri[i] == u ? w.X[v] : w.X[tri[i]];
      }
      const Vec3 before = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
      const Vec3 after = AreaVector(p[0], p[1], p[2]);
      // A triangle may turn by up to 30°, or by more when it ends up facing
      // the stars' normal more closely than before (and within 60° of
      // it): that straightens a crease or crevice finer than the edge
      // length instead of keeping its walls, and still never folds.
      const double towards = CosAngle(after, star);
      ok = CosAngle(before, after) > std::cos(30.0 * Degree) ||
        (towards >= SheetCosine && towards > CosAngle(before, star));
      newAngle = std::min(newAngle, MinAngle(p[0], p[1], p[2]));
    }
    if (ok && improveAngles)
    {
      for (int x : { u, v })
      {
        for (int t : state.vt[x])
        {
          if (!state.dead[t])
          {
            oldAngle = std::min(oldAngle, MinAngle(w.X[w.Tris[t][0]], w.X[w.Tris[t][1]], w.X[w.Tris[t][2]]));
          }
        }
      }
      ok = newAngle > oldAngle;
    }
    return ok;
  }

  /// Merges u into v: the two triangles of the edge k die, u's others take
  /// v, a feature edge's curve moves to v's edges, the neighbourhood is
  /// touched.
  void ApplyCollapse(CollapseState& state, int u, int v, EdgeKey k, bool featureEdge, const std::vector<int>& nu,
    const std::vector<int>& nv)
  {
    WorkMesh& w = this->Mesh;
    for (int t : state.vt[u])
    {
      if (state.dead[t])
      {
        continue;
      }
      Triangle& tri = w.Tris[t];
      if (std::find(tri.begin(), tri.end(), v) != tri.end())
      {
        state.dead[t] = 1;
        continue;
      }
      for (int& x : tri)
      {
        x = x == u ? v : x;
      }
    }
    if (featureEdge)
    {
      const int curve = w.Feature.at(k);
      w.Feature.erase(k);
      for (int x : nu)
      {
        auto f = w.Feature.find(EdgeKeyOf(u, x));
        if (f != w.Feature.end())
        {
          w.Feature.erase(f);
          w.Feature[EdgeKeyOf(v, x)] = curve;
        }
      }
    }
    w.Alive[u] = 0;
    state.touched[u] = state.touched[v] = 1;
    for (int x : nu)
    {
      state.touched[x] = 1;
    }
    for (int x : nv)
    {
      state.touched[x] = 1;
    }
  }

  /// Drops the triangles marked in `dead`.
  void RemoveDeadTriangles(const std::vector<char>& dead)
  {
    WorkMesh& w = this->Mesh;
    std::vector<Triangle> tris;
    std::vector<int> patches;
    for (std::size_t t = 0; t < w.Tris.size(); ++t)
    {
      if (!dead[t])
      {
        tris.push_back(w.Tris[t]);
        patches.push_back(w.TriPatch[t]);
      }
    }
    w.Tris.swap(tris);
    w.TriPatch.swap(patches);
  }

  int FlipToDelaunay()
  {
    WorkMesh& w = this->Mesh;
    std::unordered_map<EdgeKey, std::array<int, 2>> edges;
    std::vector<int> valence(w.X.size(), 0);
    for (int t = 0; t < static_cast<int>(w.Tris.size()); ++t)
    {
      for (int i = 0; i < 3; ++i)
      {
        ++valence[w.Tris[t][i]];
        auto [it, inserted] = edges.try_emplace(EdgeKeyOf(w.Tris[t][i], w.Tris[t][(i + 1) % 3]), std::array<int, 2>{ t, -1 });
        if (!inserted)
        {
          it->second[1] = t;
        }
      }
    }
    std::vector<EdgeKey> keys;
    keys.reserve(edges.size());
    for (const auto& e : edges)
    {
      keys.push_back(e.first);
    }
    std::sort(keys.begin(), keys.end());
    const double flat = std::cos(45.0 * Degree);
    const double flatGap = 0.05;
    int flips = 0;
    for (int pass = 0; pass < 10; ++pass)
    {
      int passFlips = 0;
      for (std::size_t e = 0; e < keys.size(); ++e)
      {
        const EdgeKey k = keys[e];
        auto it = edges.find(k);
        if (it == edges.end() || w.Feature.count(k) || it->second[1] < 0)
        {
          continue;
        }
        const int t0 = it->second[0], t1 = it->second[1];
        // Orient: t0 = (a, b, c), t1 = (b, a, d).
        int a = -1, b = -1, c = -1, d = -1;
        for (int i = 0; i < 3; ++i)
        {
          const int x = w.Tris[t0][i], y = w.Tris[t0][(i + 1) % 3];
          if (EdgeKeyOf(x, y) == k)
          {
            a = x;
            b = y;
            c = w.Tris[t0][(i + 2) % 3];
          }
        }
        for (int x : w.Tris[t1])
        {
          if (x != a && x != b)
          {
            d = x;
          }
        }
        if (a < 0 || d < 0 || c == d)
        {
          continue;
        }
        const Vec3 &xa = w.X[a], &xb = w.X[b], &xc = w.X[c], &xd = w.X[d];
        if (Angle(xa - xc, xb - xc) + Angle(xa - xd, xb - xd) <= Pi + 1e-9)
        {
          continue; // already locally Delaunay
        }
        if (valence[a] <= 3 || valence[b] <= 3 || edges.count(EdgeKeyOf(c, d)))
        {
          continue;
        }
        // The flip replaces the surface over the quad by the other pair of
        // triangles: allowed when both pairs are close, i.e. when the two
        // diagonals nearly meet (distance between their lines, relative to
        // the new diagonal; 0 for a planar quad), and when the new triangles
        // face the same way as the old pair. This does not depend on the
        // normals of thin triangles, so caps can be flipped away.
        const Vec3 n0 = AreaVector(xa, xb, xc), n1 = AreaVector(xb, xa, xd);
        const Vec3 m0 = AreaVector(xc, xa, xd), m1 = AreaVector(xd, xb, xc);
        const Vec3 across = (xb - xa).cross(xd - xc);
        const double gap = across.norm() > 0.0 ? std::abs((xc - xa).dot(across)) / across.norm() : 0.0;
        if (gap > flatGap * std::min((xb - xa).norm(), (xd - xc).norm()) || CosAngle(m0, n0 + n1) < flat ||
          CosAngle(m1, n0 + n1) < flat || CosAngle(m0, m1) < flat)
        {
          continue; // the flip would change the shape
        }
        w.Tris[t0] = { c, a, d };
        w.Tris[t1] = { d, b, c };
        edges.erase(it);
        edges[EdgeKeyOf(c, d)] = { t0, t1 };
        keys.push_back(EdgeKeyOf(c, d));
        for (int& t : edges[EdgeKeyOf(a, d)])
        {
          t = t == t1 ? t0 : t;
        }
        for (int& t : edges[EdgeKeyOf(b, c)])
        {
          t = t == t0 ? t1 : t;
        }
        --valence[a];
        --valence[b];
        ++valence[c];
        ++valence[d];
        ++passFlips;
      }
      flips += passFlips;
      if (passFlips == 0)
      {
        break;
      }
    }
    return flips;
  }

  /// One Jacobi sweep of the density-weighted Lloyd step, in the tangent
  /// plane (faces) or along the curve (features), then back onto the input.
  void Relax()
  {
    WorkMesh& w = this->Mesh;
    const auto vt = w.VertexTriangles();
    const int nv = static_cast<int>(w.X.size());
    std::vector<Vec3> triArea(w.Tris.size()), triCentroid(w.Tris.size());
    for (std::size_t t = 0; t < w.Tris.size(); ++t)
    {
      const Triangle& tri = w.Tris[t];
      triArea[t] = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
      triCentroid[t] = (w.X[tri[0]] + w.X[tri[1]] + w.X[tri[2]]) / 3.0;
    }
    std::vector<Vec3> next = w.X;
    for (int v = 0; v < nv; ++v)
    {
      if (!w.Alive[v] || vt[v].empty() || w.Kind[v] == SurfaceVertexKind::Corner)
      {
        continue;
      }
      if (w.Kind[v] == SurfaceVertexKind::Face)
      {
        Vec3 g = Vec3::Zero(), n = Vec3::Zero();
        double mass = 0.0;
        for (int t : vt[v])
        {
          // The part of t in v's barycentric dual cell (v, the two edge
          // midpoints, the centroid): area |t|/3, centroid (22v + 7a + 7b)/36.
          const Vec3 part = (15.0 * w.X[v] + 21.0 * triCentroid[t]) / 36.0;
          const double m = triArea[t].norm() * this->Size.Density.Evaluate(part);
          g += m * part;
          mass += m;
          n += triArea[t];
        }
        if (!(mass > 0.0) || !(n.norm() > 0.0))
        {
          continue;
        }
        n.normalize();
        Vec3 d = g / mass - w.X[v];
        d -= n.dot(d) * n;
        Vec3 landed = n;
        const Vec3 q = this->Reference.ProjectToPatchFacing(w.X[v] + d, w.Owner[v], n, SheetCosine, &landed);
        // The patch may face nowhere near n (a fold smaller than the edge
        // length): no move rather than a jump onto a wall.
        if (landed.dot(n) >= SheetCosine)
        {
          next[v] = q;
        }
      }
      else
      {
        int ends[2] = { -1, -1 }, found = 0;
        for (int t : vt[v])
        {
          for (int x : w.Tris[t])
          {
            if (x != v && x != ends[0] && found < 2 && w.Feature.count(EdgeKeyOf(v, x)))
            {
              ends[found++] = x;
            }
          }
        }
        if (found != 2)
        {
          continue;
        }
        Vec3 g = Vec3::Zero();
        double mass = 0.0;
        for (int e : ends)
        {
          const Vec3 half = 0.5 * (w.X[v] + w.X[e]);   // the dual cell ends halfway
          const Vec3 centre = 0.5 * (w.X[v] + half);   // centroid of that half-edge
          const double m = (half - w.X[v]).norm() * this->Size.Density.Evaluate(centre);
          g += m * centre;
          mass += m;
        }
        if (mass > 0.0)
        {
          next[v] = this->Reference.ProjectToCurve(g / mass, w.Owner[v]);
        }
      }
    }
    this->ApplyMoves(next);
  }

  /// Moves the vertices to `next`, except those whose move would fold a
  /// triangle (simultaneous moves of neighbours can); repeated a few times
  /// since undoing one move can fold another triangle.
  void ApplyMoves(std::vector<Vec3>& next)
  {
    WorkMesh& w = this->Mesh;
    for (int round = 0; round < 4; ++round)
    {
      bool undone = false;
      for (const Triangle& tri : w.Tris)
      {
        const Vec3 before = AreaVector(w.X[tri[0]], w.X[tri[1]], w.X[tri[2]]);
        const Vec3 after = AreaVector(next[tri[0]], next[tri[1]], next[tri[2]]);
        if (CosAngle(before, after) < 0.5)
        {
          for (int x : tri)
          {
            undone = undone || next[x] != w.X[x];
            next[x] = w.X[x];
          }
        }
      }
      if (!undone)
      {
        break;
      }
    }
    w.X.swap(next);
  }

  /// Random moves of the face vertices by up to a fifth of the local edge
  /// length (fixed seed: the output is reproducible). Splitting a regular
  /// input gives a regular right-triangle grid, which is a stationary point
  /// of the Lloyd iteration; this lets the relaxation leave it for the
  /// near-equilateral arrangement.
  void Jitter()
  {
    WorkMesh& w = this->Mesh;
    Random random(20090101);
    std::vector<Vec3> next = w.X;
    const std::vector<Vec3> normals = this->VertexNormals();
    for (std::size_t v = 0; v < w.X.size(); ++v)
    {
      const Vec3 offset(random.Uniform(-1.0, 1.0), random.Uniform(-1.0, 1.0), random.Uniform(-1.0, 1.0));
      if (w.Alive[v] && w.Kind[v] == SurfaceVertexKind::Face)
      {
        next[v] = this->Reference.ProjectToPatchFacing(
          w.X[v] + 0.2 * this->Size(w.X[v]) * offset, w.Owner[v], normals[v], SheetCosine);
      }
    }
    this->ApplyMoves(next);
  }

  /// Per vertex: the sum of its triangles' area vectors (zero if none).
  std::vector<Vec3> VertexNormals() const
  {
    const WorkMesh& w = this->Mesh;
    std::vector<Vec3> normals(w.X.size(), Vec3::Zero());
    for (const Triangle& t : w.Tris)
    {
      const Vec3 n = AreaVector(w.X[t[0]], w.X[t[1]], w.X[t[2]]);
      for (int v : t)
      {
        normals[v] += n;
      }
    }
    return normals;
  }

  void Compact(SurfaceRemeshResult& result)
  {
    const WorkMesh& w = this->Mesh;
    std::vector<int> index(w.X.size(), -1);
    for (const Triangle& t : w.Tris)
    {
      for (int v : t)
      {
        if (index[v] < 0)
        {
          index[v] = static_cast<int>(result.surface.points.size());
          result.surface.points.push_back(w.X[v]);
          result.kinds.push_back(w.Kind[v]);
          result.sourceVertex.push_back(w.Kind[v] == SurfaceVertexKind::Corner ? w.Source[v] : -1);
          result.corners += w.Kind[v] == SurfaceVertexKind::Corner;
        }
      }
    }
    for (std::size_t i = 0; i < w.Tris.size(); ++i)
    {
      const Triangle& t = w.Tris[i];
      result.surface.triangles.push_back({ index[t[0]], index[t[1]], index[t[2]] });
      result.trianglePatch.push_back(w.TriPatch[i]);
    }
  }
};

/// The output vertices asked for: numberOfPoints, or with a target edge
/// length L the vertices of equilateral triangles of edge L over the whole
/// area, area / (√3/2 · L²) (an upper bound: L is the edge where the density
/// is largest).
double EstimateRemeshedPoints(const SurfaceMesh& surface, const SurfaceRemeshParameters& parameters)
{
  if (!(parameters.targetEdgeLength > 0.0))
  {
    return parameters.numberOfPoints;
  }
  double area = 0.0;
  for (const Triangle& t : surface.triangles)
  {
    area += 0.5 * AreaVector(surface.points[t[0]], surface.points[t[1]], surface.points[t[2]]).norm();
  }
  const double l = parameters.targetEdgeLength;
  return area / (0.5 * std::sqrt(3.0) * l * l);
}

/// Marks MergeablePin (odtSurfaceRepair.h) the fixed vertices of `freedom`
/// joined to another fixed vertex by an edge shorter than PinLinkFraction
/// of the target length there: a feature vertex next to any, a corner only
/// next to another corner (so that a CAD part's corner is never merged
/// into the feature vertex next to it); how many.
int MarkMergeablePins(const SurfaceMesh& surface, const std::vector<SurfaceVertexKind>& kinds,
  const Remesher& remesher, std::vector<char>& freedom)
{
  int pins = 0;
  for (const Triangle& t : surface.triangles)
  {
    for (int i = 0; i < 3; ++i)
    {
      const int a = t[i], b = t[(i + 1) % 3];
      if (freedom[a] == RemovableVertex || freedom[b] == RemovableVertex)
      {
        continue;
      }
      const Vec3& p = surface.points[a];
      const Vec3& q = surface.points[b];
      if ((p - q).norm() < PinLinkFraction * remesher.TargetLength(0.5 * (p + q)))
      {
        const bool corners = kinds[a] == SurfaceVertexKind::Corner && kinds[b] == SurfaceVertexKind::Corner;
        for (int x : { a, b })
        {
          if (freedom[x] == FixedVertex && (corners || kinds[x] != SurfaceVertexKind::Corner))
          {
            freedom[x] = MergeablePin;
            ++pins;
          }
        }
      }
    }
  }
  return pins;
}

/// Merges away the face vertices of the triangles that intersect others or
/// are degenerate (odtSurfaceRepair.h); the corners and features stay. Then,
/// if the repair changed anything or corners and features lie far closer
/// together than the size, raises the smallest angles of the surface by
/// checked operations (TidyRepairedSurface, which may merge such pins), with the
/// remesher's projection and size.
void RepairDefects(SurfaceRemeshResult& result, const Remesher& remesher)
{
  std::vector<char> removable(result.kinds.size());
  for (std::size_t v = 0; v < removable.size(); ++v)
  {
    removable[v] = result.kinds[v] == SurfaceVertexKind::Face ? RemovableVertex : FixedVertex;
  }
  const SurfaceRepairResult repair = RepairSurfaceDefects(result.surface, result.trianglePatch, removable);
  std::vector<SurfaceVertexKind> kinds;
  std::vector<int> sources;
  std::vector<char> kept;
  for (int v : repair.keptVertices)
  {
    kinds.push_back(result.kinds[v]);
    sources.push_back(result.sourceVertex[v]);
    kept.push_back(removable[v]);
  }
  result.kinds.swap(kinds);
  result.sourceVertex.swap(sources);
  result.repairCollapses += repair.collapses;
  const int pins = MarkMergeablePins(result.surface, result.kinds, remesher, kept);
  if (!repair.clean || (repair.collapses == 0 && pins == 0))
  {
    return;
  }
  // The whole surface: the remesher's own last pass (CleanUp) is not
  // checked against crossings, so it cannot run after the repair; the tidy
  // is its checked replacement (on the femur scan most thin triangles are
  // pinned by corners, not where the repair worked).
  const std::vector<char> everywhere(kept.size(), 1);
  const SurfaceTidyResult tidy = TidyRepairedSurface(result.surface, result.trianglePatch, kept, everywhere,
    [&](int patch, const Vec3& p, const Vec3& normal) { return remesher.ProjectFace(patch, p, normal); },
    [&](const Vec3& x) { return remesher.TargetLength(x); });
  kinds.clear();
  sources.clear();
  for (int v : tidy.keptVertices)
  {
    kinds.push_back(result.kinds[v]);
    sources.push_back(result.sourceVertex[v]);
  }
  result.kinds.swap(kinds);
  result.sourceVertex.swap(sources);
  result.tidyOperations += tidy.flips + tidy.collapses + tidy.moves;
}

/// What the reference surface's noise treatment changed.
struct NoiseEdits
{
  int mergedPatchEdges = 0; ///< feature edges dropped around small patches
  int filledSpots = 0;      ///< crowded spots replaced by fans
};

/// One remeshing of `input` (RemeshSurface's work after its checks), with
/// the input's noise treated up to `noise` (ReferenceSurface); `edits` gets
/// what the treatment changed.
SurfaceRemeshResult RemeshOnce(const SurfaceMesh& input, const DensityField& density,
  const SurfaceRemeshParameters& parameters, NoiseTreatment noise, NoiseEdits& edits, Visitor* visitor)
{
  Remesher remesher(input, density, parameters, noise);
  remesher.VertexLimit = RemeshVertexLimitFactor * std::max(EstimateRemeshedPoints(input, parameters),
                                                   static_cast<double>(input.points.size())) + RemeshVertexLimitSlack;
  SurfaceRemeshResult result = remesher.Run(visitor);
  edits = { remesher.MergedPatchEdges(), remesher.FilledSpots() };
  result.filledNoiseSpots = edits.filledSpots;
  result.before = SummarizeTriangleAngles(input);
  if (!result.error.empty())
  {
    result.surface = {};
    return result;
  }
  // Never pass a broken surface on: the same checks as the mesher's input.
  // Self-intersections (input details below the target size) are refined
  // away locally, up to three times.
  for (int attempt = 0;; ++attempt)
  {
    RepairDefects(result, remesher);
    SurfaceMesh checked = result.surface;
    const SurfaceReport report = CheckAndRepairSurface(checked);
    if (report.ok && report.reorientedTriangles == 0 && !report.flipped)
    {
      break;
    }
    if (report.ok || report.selfIntersections == 0 || attempt == 3)
    {
      result.error = "the remeshed surface failed its check (" +
        (report.ok ? std::string("its orientation was inconsistent") : report.message) + ")";
      result.surface = {};
      return result;
    }
    const TriangleAngleSummary before = result.before;
    remesher.RefineAround(report.intersectingPairs, result);
    result.before = before;
    ++result.refinements;
  }
  result.after = SummarizeTriangleAngles(result.surface);
  return result;
}

} // namespace

const ParameterTable<SurfaceRemeshParameters>& SurfaceRemeshParameterTable()
{
  using P = SurfaceRemeshParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeParameter(&P::numberOfPoints, "NumberOfSurfacePoints", "", K::Integer, R::AtLeast(4),
      "target number of output vertices (when TargetEdgeLength is 0)"),
    MakeParameter(&P::targetEdgeLength, "TargetEdgeLength", "", K::Real, R::AtLeast(0),
      "target edge length where the density is largest (0: from NumberOfSurfacePoints)"),
    MakeParameter(&P::featureAngle, "FeatureAngle", "", K::Real, R::Closed(0, 180), "sharp-edge angle, degrees"),
    MakeParameter(&P::iterations, "NumberOfIterations", "", K::Integer, R::AtLeast(1),
      "split / collapse / flip / relax iterations"),
    MakeParameter(&P::relaxationSteps, "RelaxationSteps", "", K::Integer, R::AtLeast(1),
      "Lloyd relaxation sweeps per iteration"),
    MakeParameter(&P::densityFloor, "DensityFloor", "", K::Real, R::Closed(MinimumDensityFloor, 1),
      "lower bound of the density, relative to its maximum"),
    MakeParameter(&P::maximumMemory, "MaximumMemory", "", K::Real, R::AtLeast(0), "memory limit in MB: a run whose estimated peak is larger is refused (0: the memory available now)"),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[0]),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[1]),
  };
  return table;
}

std::string SurfaceRemeshParameters::check() const
{
  if (std::string why = CheckRanges(SurfaceRemeshParameterTable(), *this); !why.empty())
  {
    return why;
  }
  return this->surfaceRepair.check();
}

SurfaceRemeshResult RemeshSurface(const SurfaceMesh& input, const DensityField& density,
  const SurfaceRemeshParameters& parameters, Visitor* visitor)
{
  SurfaceRemeshResult result;
  result.error = parameters.check();
  if (!result.error.empty())
  {
    return result;
  }
  if (input.triangles.empty())
  {
    result.error = "the surface has no triangles";
    return result;
  }
  result.error = CheckMemory(EstimateRemesherMemory(EstimateRemeshedPoints(input, parameters)),
    parameters.maximumMemory, "the remeshed surface");
  if (!result.error.empty())
  {
    return result;
  }
  // The merge of small patches and the fill of crowded spots are bets on a
  // scan's noise (odtReferenceSurface.h, SmallestPatchFraction,
  // CrowdedFeatureLength): when their remesh fails the check, the next
  // weaker treatment is tried, down to the input and its features as they
  // are.
  NoiseTreatment noise = NoiseTreatment::FillCrowdedSpots;
  for (;;)
  {
    NoiseEdits edits;
    result = RemeshOnce(input, density, parameters, noise, edits, visitor);
    if (result.error.empty() || result.aborted)
    {
      break;
    }
    // Down to the next weaker level that changes the remesh.
    if (noise == NoiseTreatment::FillCrowdedSpots && edits.filledSpots > 0)
    {
      noise = NoiseTreatment::MergeSmallPatches;
    }
    else if (noise != NoiseTreatment::None && edits.mergedPatchEdges > 0)
    {
      noise = NoiseTreatment::None;
    }
    else
    {
      break;
    }
  }
  return result;
}

} // namespace odt
