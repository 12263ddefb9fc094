// SPDX-License-Identifier: BSD-3-Clause
#include "odtImproveMesh.h"

#include "odtBoundarySliding.h"
#include "odtCavity.h"
#include "odtImproveQuality.h"
#include "odtMutableTetMesh.h"
#include "odtPredicates.h"
#include "odtQuality.h"
#include "odtTopologicalMoves.h"
#include "odtVertexInsertion.h"
#include "odtVertexSmoothing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

namespace odt
{

std::string ImproveParameters::check() const
{
  if (!(this->minimumDihedralTarget > 0.0 && this->minimumDihedralTarget <= 70.0))
  {
    return "the minimum dihedral target must be in (0, 70] degrees";
  }
  if (!(this->maximumDihedralTarget > 90.0 && this->maximumDihedralTarget < 180.0))
  {
    return "the maximum dihedral target must be in (90, 180) degrees";
  }
  if (this->passes < 0)
  {
    return "the number of improvement passes must be non-negative";
  }
  return {};
}

namespace
{

/// Breadth-first depth of the neighbourhood offered to vertex insertion:
/// two face-rings around the bad tetrahedron (some 20-40 tetrahedra), enough
/// for the cavities Stellar reports as useful.
constexpr int InsertionDepth = 2;
/// Attempts per bad tetrahedron and pass (an operation may leave it bad but
/// better, and another then helps).
constexpr int AttemptsPerTet = 3;

class Improver
{
public:
  Improver(const TetMesh& mesh, const ImproveParameters& parameters, const ImproveCallback& callback,
    ImproveOutcome& outcome)
    : Mesh(mesh)
    , P(parameters)
    , Callback(callback)
    , Out(outcome)
    , Threshold(QualityThreshold(parameters.minimumDihedralTarget))
  {
    if (parameters.boundaryVertexSliding)
    {
      this->Sliding = ClassifyBoundaryVertices(this->Mesh);
    }
    this->Moved.assign(mesh.points.size(), 0);
  }

  /// False when aborted.
  bool Run()
  {
    const QualityMeasure objectives[2] = { QualityMeasure::MinimumSine(),
      QualityMeasure::ForTargets(this->P.minimumDihedralTarget, this->P.maximumDihedralTarget) };
    const int totalPasses = 2 * std::max(1, this->P.passes);
    for (int objective = 0; objective < 2; ++objective)
    {
      this->Measure = objectives[objective];
      this->Quality.assign(this->Mesh.NumberOfTetSlots(), 1.0);
      for (int t = 0; t < this->Mesh.NumberOfTetSlots(); ++t)
      {
        if (this->Mesh.TetAlive(t))
        {
          this->Quality[t] = this->Measure(this->Mesh.Points(), this->Mesh.Tet(t));
        }
      }
      for (int pass = 0; pass < this->P.passes; ++pass)
      {
        std::vector<std::pair<double, int>> bad;
        for (int t = 0; t < this->Mesh.NumberOfTetSlots(); ++t)
        {
          if (this->Mesh.TetAlive(t) && this->Quality[t] < this->Threshold)
          {
            bad.emplace_back(this->Quality[t], t);
          }
        }
        if (bad.empty())
        {
          break;
        }
        std::sort(bad.begin(), bad.end());
        int kept = 0;
        for (size_t i = 0; i < bad.size(); ++i)
        {
          if (i % 256 == 0 && this->Callback &&
            !this->Callback((objective * this->P.passes + pass + double(i) / bad.size()) / totalPasses))
          {
            return false;
          }
          const int t = bad[i].second;
          for (int attempt = 0; attempt < AttemptsPerTet; ++attempt)
          {
            if (!this->Mesh.TetAlive(t) || !(this->Quality[t] < this->Threshold) || !this->ImproveTet(t))
            {
              break;
            }
            ++kept;
          }
        }
        ++this->Out.passes;
        this->RecordPass(objective, kept);
        if (kept == 0)
        {
          break;
        }
      }
    }
    return true;
  }

  TetMesh Result(std::vector<int>& newIndex) const { return this->Mesh.ToTetMesh(&newIndex); }
  bool WasMoved(int v) const { return v >= static_cast<int>(this->Moved.size()) || this->Moved[v]; }

private:
  MutableTetMesh Mesh;
  const ImproveParameters& P;
  const ImproveCallback& Callback;
  ImproveOutcome& Out;
  const double Threshold;
  QualityMeasure Measure;
  std::vector<double> Quality; ///< per tetrahedron slot, in the current objective
  std::vector<MotionConstraint> Sliding; ///< per boundary vertex, when sliding
  std::vector<char> Moved; ///< per original vertex: its position changed

  void RecordPass(int objective, int kept)
  {
    ImprovePassRecord r;
    r.pass = this->Out.passes;
    r.objective = objective;
    r.operations = kept;
    r.worstQuality = 1.0;
    r.minDihedral = 180.0;
    r.maxDihedral = 0.0;
    const std::vector<Vec3>& x = this->Mesh.Points();
    for (int t = 0; t < this->Mesh.NumberOfTetSlots(); ++t)
    {
      if (this->Mesh.TetAlive(t))
      {
        const Tetrahedron& T = this->Mesh.Tet(t);
        r.worstQuality = std::min(r.worstQuality, this->Quality[t]);
        const TetQuality q = ComputeTetQuality(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
        r.minDihedral = std::min(r.minDihedral, q.minDihedral);
        r.maxDihedral = std::max(r.maxDihedral, q.maxDihedral);
        r.outside +=
          q.minDihedral < this->P.minimumDihedralTarget || q.maxDihedral > this->P.maximumDihedralTarget;
      }
    }
    this->Out.history.push_back(r);
  }

  MotionConstraint MotionOf(int v) const
  {
    if (!this->Mesh.IsBoundaryVertex(v))
    {
      return MotionConstraint{};
    }
    if (!this->Sliding.empty())
    {
      return this->Sliding[v];
    }
    MotionConstraint fixed;
    fixed.kind = MotionConstraint::Fixed;
    fixed.origin = this->Mesh.Point(v);
    return fixed;
  }

  QualityProfile ProfileOf(const std::vector<int>& slots) const
  {
    std::vector<double> q;
    q.reserve(slots.size());
    for (int t : slots)
    {
      q.push_back(this->Quality[t]);
    }
    return QualityProfile(std::move(q));
  }

  void MarkMoved(int v)
  {
    if (v < static_cast<int>(this->Moved.size()))
    {
      this->Moved[v] = 1;
    }
  }

  /// Replaces the tetrahedra `slots` by `tets` if valid and better.
  bool TryReplace(const std::vector<int>& slots, const std::vector<Tetrahedron>& tets, int removedVertex = -1)
  {
    const QualityProfile after = QualityProfile::Of(this->Mesh.Points(), tets, this->Measure);
    if (!after.Improves(this->ProfileOf(slots)) ||
      !IsValidReplacement(this->Mesh.Points(), this->Mesh.Tuples(slots), tets, removedVertex))
    {
      return false;
    }
    const std::vector<int> added = this->Mesh.Replace(slots, tets);
    if (this->Quality.size() < static_cast<size_t>(this->Mesh.NumberOfTetSlots()))
    {
      this->Quality.resize(this->Mesh.NumberOfTetSlots(), 1.0);
    }
    for (size_t i = 0; i < added.size(); ++i)
    {
      this->Quality[added[i]] = after.Values().empty() ? 1.0 : this->Measure(this->Mesh.Points(), tets[i]);
    }
    return true;
  }

  /// The slots among `candidates` holding the tuples `tets`.
  std::vector<int> SlotsOf(const std::vector<Tetrahedron>& tets, const std::vector<int>& candidates) const
  {
    std::vector<int> slots;
    for (const Tetrahedron& T : tets)
    {
      for (int s : candidates)
      {
        if (this->Mesh.Tet(s) == T)
        {
          slots.push_back(s);
          break;
        }
      }
    }
    return slots;
  }

  bool ImproveTet(int t)
  {
    if (this->P.topological && this->TryTopological(t))
    {
      return true;
    }
    if (this->P.smoothing && this->TrySmoothing(t))
    {
      return true;
    }
    if (this->P.contraction && this->TryContraction(t))
    {
      ++this->Out.contractions;
      return true;
    }
    if (this->P.insertion && this->TryInsertion(t))
    {
      ++this->Out.insertions;
      return true;
    }
    return false;
  }

  bool TryTopological(int t)
  {
    const Tetrahedron T = this->Mesh.Tet(t);
    const double current = this->Quality[t];
    std::vector<int> ring, tets;
    for (const auto& e : TetEdges)
    {
      const int a = T[e[0]], b = T[e[1]];
      if (!this->Mesh.Ring(a, b, ring, tets))
      {
        continue;
      }
      const CavityReplacement r = BestEdgeRemoval(this->Mesh.Points(), a, b, ring, this->Measure);
      if (r.found && r.worst > current && this->TryReplace(tets, r.added))
      {
        ++this->Out.edgeRemovals;
        return true;
      }
    }
    for (int k = 0; k < 4; ++k)
    {
      const int n = this->Mesh.NeighbourAcross(t, k);
      if (n < 0)
      {
        continue;
      }
      const int a = T[k];
      const Tetrahedron& N = this->Mesh.Tet(n);
      int b = -1;
      for (int v : N)
      {
        if (SlotOf(T, v) < 0)
        {
          b = v;
        }
      }
      const std::array<int, 3> face = { T[TetFaces[k][0]], T[TetFaces[k][1]], T[TetFaces[k][2]] };
      const std::vector<int>& starA = this->Mesh.Star(a);
      const std::vector<int>& starB = this->Mesh.Star(b);
      const CavityReplacement r = BestMultiFaceRemoval(
        this->Mesh.Points(), a, b, face, this->Mesh.Tuples(starA), this->Mesh.Tuples(starB), this->Measure);
      if (!r.found || !(r.worst > current))
      {
        continue;
      }
      std::vector<int> candidates = starA;
      candidates.insert(candidates.end(), starB.begin(), starB.end());
      const std::vector<int> slots = this->SlotsOf(r.removed, candidates);
      if (slots.size() == r.removed.size() && this->TryReplace(slots, r.added))
      {
        ++this->Out.faceRemovals;
        return true;
      }
    }
    return false;
  }

  /// Moves v to p if its star gets better (and stays positive).
  bool TryMove(int v, const Vec3& p)
  {
    const std::vector<int> star = this->Mesh.Star(v);
    const QualityProfile before = this->ProfileOf(star);
    const Vec3 old = this->Mesh.Point(v);
    this->Mesh.Move(v, p);
    std::vector<double> q;
    bool positive = true;
    const std::vector<Vec3>& x = this->Mesh.Points();
    for (int s : star)
    {
      const Tetrahedron& S = this->Mesh.Tet(s);
      q.push_back(this->Measure(x, S));
      positive = positive && TetOrientation(x[S[0]], x[S[1]], x[S[2]], x[S[3]]) > 0;
    }
    if (!positive || !QualityProfile(q).Improves(before))
    {
      this->Mesh.Move(v, old);
      return false;
    }
    for (int s : star)
    {
      this->Quality[s] = this->Measure(x, this->Mesh.Tet(s));
    }
    this->MarkMoved(v);
    return true;
  }

  bool TrySmoothing(int t)
  {
    const Tetrahedron T = this->Mesh.Tet(t);
    for (int v : T)
    {
      const MotionConstraint motion = this->MotionOf(v);
      if (motion.kind == MotionConstraint::Fixed)
      {
        continue;
      }
      const SmoothingResult r =
        SmoothVertex(this->Mesh.Points(), v, this->Mesh.Tuples(this->Mesh.Star(v)), this->Measure, motion);
      if (r.improved && this->TryMove(v, r.position))
      {
        ++(this->Mesh.IsBoundaryVertex(v) ? this->Out.boundarySmoothings : this->Out.smoothings);
        return true;
      }
    }
    return false;
  }

  bool TryContraction(int t)
  {
    const Tetrahedron T = this->Mesh.Tet(t);
    const std::vector<Vec3>& x = this->Mesh.Points();
    std::vector<std::pair<double, int>> edges;
    for (int e = 0; e < 6; ++e)
    {
      edges.emplace_back((x[T[TetEdges[e][0]]] - x[T[TetEdges[e][1]]]).squaredNorm(), e);
    }
    std::sort(edges.begin(), edges.end());
    for (const auto& edge : edges)
    {
      int u = T[TetEdges[edge.second][0]], v = T[TetEdges[edge.second][1]];
      if (this->Mesh.IsBoundaryVertex(v))
      {
        std::swap(u, v);
      }
      if (this->Mesh.IsBoundaryVertex(v))
      {
        continue; // both on the boundary: contracting would change it
      }
      std::vector<int> cavity = this->Mesh.Star(u);
      for (int s : this->Mesh.Star(v))
      {
        if (std::find(cavity.begin(), cavity.end(), s) == cavity.end())
        {
          cavity.push_back(s);
        }
      }
      const VertexChange r =
        BestContraction(x, u, v, this->Mesh.Tuples(cavity), this->MotionOf(u), this->Measure);
      if (!r.found || !(r.worst > this->Quality[t]))
      {
        continue;
      }
      const Vec3 old = this->Mesh.Point(u);
      this->Mesh.Move(u, r.position);
      if (this->TryReplace(cavity, r.added, v))
      {
        this->Mesh.RemoveVertex(v);
        if (r.position != old)
        {
          this->MarkMoved(u);
        }
        return true;
      }
      this->Mesh.Move(u, old);
    }
    return false;
  }

  bool TryInsertion(int t)
  {
    // The neighbourhood, breadth first from t.
    std::vector<int> slots = { t };
    std::vector<int> depth = { 0 };
    for (size_t i = 0; i < slots.size(); ++i)
    {
      if (depth[i] >= InsertionDepth)
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        const int n = this->Mesh.NeighbourAcross(slots[i], k);
        if (n >= 0 && std::find(slots.begin(), slots.end(), n) == slots.end())
        {
          slots.push_back(n);
          depth.push_back(depth[i] + 1);
        }
      }
    }
    const int newVertex = this->Mesh.NumberOfVertexSlots();
    const VertexChange r =
      BestInsertion(this->Mesh.Points(), this->Mesh.Tuples(slots), 0, newVertex, this->Measure);
    if (!r.found || !(r.worst > this->Quality[t]))
    {
      return false;
    }
    const std::vector<int> removed = this->SlotsOf(r.removed, slots);
    if (removed.size() != r.removed.size())
    {
      return false;
    }
    this->Mesh.AddVertex(r.position);
    if (this->TryReplace(removed, r.added))
    {
      return true;
    }
    this->Mesh.RemoveLastVertex();
    return false;
  }
};

} // namespace

ImproveOutcome ImproveMesh(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  const ImproveParameters& parameters, const ImproveCallback& callback)
{
  const auto start = std::chrono::steady_clock::now();
  ImproveOutcome outcome;
  const QualitySummary before = SummarizeQuality(mesh);
  outcome.minDihedralBefore = before.minDihedral;
  outcome.maxDihedralBefore = before.maxDihedral;
  outcome.outsideBefore =
    CountOutsideDihedralRange(mesh, parameters.minimumDihedralTarget, parameters.maximumDihedralTarget);
  Improver improver(mesh, parameters, callback, outcome);
  const bool finished = improver.Run();
  std::vector<int> newIndex;
  TetMesh improved = improver.Result(newIndex);
  std::vector<double> rebuilt(improved.points.size(), 0.0);
  std::vector<char> set(improved.points.size(), 0);
  for (size_t v = 0; v < newIndex.size(); ++v)
  {
    const int w = newIndex[v];
    if (w >= 0 && v < density.size() && !improver.WasMoved(static_cast<int>(v)))
    {
      rebuilt[w] = density[v];
      set[w] = 1;
    }
  }
  for (size_t w = 0; w < improved.points.size(); ++w)
  {
    if (!set[w])
    {
      rebuilt[w] = rho.Evaluate(improved.points[w]);
    }
  }
  mesh = std::move(improved);
  density = std::move(rebuilt);
  const QualitySummary after = SummarizeQuality(mesh);
  outcome.minDihedralAfter = after.minDihedral;
  outcome.maxDihedralAfter = after.maxDihedral;
  outcome.outsideAfter =
    CountOutsideDihedralRange(mesh, parameters.minimumDihedralTarget, parameters.maximumDihedralTarget);
  outcome.reason = !finished ? StopReason::Aborted
    : outcome.outsideAfter == 0 ? StopReason::Converged
                                : StopReason::IterationLimit;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

bool IsConstrainedDelaunay(const TetMesh& mesh)
{
  std::map<std::array<int, 3>, std::pair<int, int>> open; // face → (tet, slot)
  const std::vector<Vec3>& x = mesh.points;
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const Tetrahedron& T = mesh.tets[t];
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f = { T[TetFaces[k][0]], T[TetFaces[k][1]], T[TetFaces[k][2]] };
      std::sort(f.begin(), f.end());
      const auto it = open.find(f);
      if (it == open.end())
      {
        open.emplace(f, std::make_pair(static_cast<int>(t), k));
        continue;
      }
      const Tetrahedron& S = mesh.tets[it->second.first];
      const Vec3& opposite = x[S[it->second.second]];
      if (InTetCircumsphere(x[T[0]], x[T[1]], x[T[2]], x[T[3]], opposite) > 0)
      {
        return false;
      }
      open.erase(it);
    }
  }
  return true;
}

int CountOutsideDihedralRange(const TetMesh& mesh, double minDegrees, double maxDegrees)
{
  int outside = 0;
  for (const Tetrahedron& t : mesh.tets)
  {
    const TetQuality q = ComputeTetQuality(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
    outside += q.minDihedral < minDegrees || q.maxDihedral > maxDegrees;
  }
  return outside;
}

} // namespace odt
