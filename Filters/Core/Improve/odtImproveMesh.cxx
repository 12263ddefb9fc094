// SPDX-License-Identifier: BSD-3-Clause
#include "odtImproveMesh.h"
#include "odtImprover.h"

#include "odtBoundarySliding.h"
#include "odtCavity.h"
#include "odtDelaunayRepair.h"
#include "odtGeometry.h"
#include "odtImproveQuality.h"
#include "odtMeshEnergy.h"
#include "odtTetrahedralization.h"
#include "odtPredicates.h"
#include "odtQuality.h"
#include "odtTopologicalMoves.h"
#include "odtVertexInsertion.h"
#include "odtVertexSmoothing.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>

namespace odt
{

const ParameterTable<ImproveParameters>& ImproveParameterTable()
{
  using P = ImproveParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeParameter(&P::minimumDihedralTarget, "MinimumDihedralTarget", "", K::Real, R::AboveUpTo(0, 70),
      "improvement: smallest dihedral angle aimed at, degrees"),
    MakeParameter(&P::maximumDihedralTarget, "MaximumDihedralTarget", "", K::Real, R{ 90, 180, true, true },
      "improvement: largest dihedral angle aimed at, degrees"),
    MakeParameter(&P::passes, "ImprovementPasses", "--improvement-passes", K::Integer, R::AtLeast(0),
      "improvement: passes per objective (minimum sine, then the max-angle-aware one)"),
  };
  return table;
}

ImproveParameters WithTargetsAtSliverBound(const ImproveParameters& parameters, double bound)
{
  ImproveParameters widened = parameters;
  widened.minimumDihedralTarget = std::min(parameters.minimumDihedralTarget, bound);
  widened.maximumDihedralTarget = std::max(parameters.maximumDihedralTarget, 180.0 - bound);
  return widened;
}

std::string ImproveParameters::check() const
{
  if (std::string why = CheckRanges(ImproveParameterTable(), *this); !why.empty())
  {
    return why;
  }
  if (this->relaxationSweeps < 0)
  {
    return "the ODT relaxation sweeps must be non-negative";
  }
  if (!(this->lockedSliverAngle >= 0.0 && this->lockedSliverAngle <= 70.0))
  {
    return "the locked-sliver angle must be in [0, 70] degrees";
  }
  if (!(this->meanRadiusRatioFloor >= 0.0 && this->meanRadiusRatioFloor <= 1.0))
  {
    return "the mean radius ratio floor must be in [0, 1]";
  }
  return {};
}

namespace improver
{

std::vector<Triangle> Constraints(const TetMesh& mesh, const std::vector<Triangle>& interfaces)
{
  std::vector<Triangle> constrained = BoundaryTriangles(mesh.tets);
  constrained.insert(constrained.end(), interfaces.begin(), interfaces.end());
  return constrained;
}

bool Improver::Run()
{
  const QualityMeasure objectives[2] = { QualityMeasure::MinimumSine(),
    QualityMeasure::ForTargets(this->P.minimumDihedralTarget, this->P.maximumDihedralTarget) };
  const int totalPasses = 2 * std::max(1, this->P.passes);
  for (int objective = 0; objective < 2; ++objective)
  {
    this->Measure = objectives[objective];
    this->Quality.assign(this->Mesh.GetTetCapacity(), 1.0);
    for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
    {
      if (this->Mesh.IsAlive(t))
      {
        this->Quality[t] = this->Measure(this->Mesh.GetPoints(), this->Mesh.GetTet(t));
      }
    }
    // Each pass is judged against the mesh before it, the first too: on a
    // boundary of needles (a 1e6 × 1 × 1 box remeshed at 40 points) every
    // pass that can only insert into needles doubled the tets outside the
    // target, and the first passes of both objectives ran unjudged (17 s).
    const ImprovePassRecord start = this->Snapshot();
    double worstBefore = start.worstQuality;
    double outsideBefore = start.outside;
    for (int pass = 0; pass < this->P.passes; ++pass)
    {
      std::vector<std::pair<double, int>> bad;
      for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
      {
        if (this->Mesh.IsAlive(t) && this->Quality[t] < this->Threshold)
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
        if (i % PollInterval == 0 && this->Visit)
        {
          this->Visit->OnProgress(
            (objective * this->P.passes + pass + double(i) / bad.size()) / totalPasses, "mesh improvement");
          if (this->Visit->ShouldAbort())
          {
            return false;
          }
        }
        const int t = bad[i].second;
        for (int attempt = 0; attempt < AttemptsPerTet; ++attempt)
        {
          if (!this->Mesh.IsAlive(t) || !(this->Quality[t] < this->Threshold) || !this->ImproveTet(t))
          {
            break;
          }
          ++kept;
        }
      }
      ++this->Out.passes;
      this->RecordPass(objective, kept);
      if (this->Out.history.back().meanRadiusRatio < this->P.meanRadiusRatioFloor)
      {
        this->Out.belowMeanFloor = true;
        return true; // (what follows would be undone with it)
      }
      // A pass that neither raised the worst quality noticeably nor left
      // noticeably fewer tetrahedra outside the target only shuffled them
      // (where the boundary forbids the target, passes go on trading
      // tetrahedra without end): stop.
      const ImprovePassRecord& last = this->Out.history.back();
      const bool progress = last.worstQuality > worstBefore + PassWorstGain ||
        last.outside <= PassOutsideShare * outsideBefore;
      worstBefore = last.worstQuality;
      outsideBefore = last.outside;
      this->Stalled = kept == 0 || !progress;
      if (this->Stalled)
      {
        break;
      }
    }
    if (this->P.lockedSliverAngle > 0.0 && !this->InsertAtLockedSlivers())
    {
      return false;
    }
  }
  if (this->P.relaxationSweeps > 0)
  {
    if (this->Visit)
    {
      this->Visit->OnProgress(1.0, "mesh improvement (ODT relaxation)");
      if (this->Visit->ShouldAbort())
      {
        return false;
      }
    }
    this->Out.relaxationMoves = this->Relax();
    ++this->Out.passes;
    this->RecordPass(2, this->Out.relaxationMoves);
  }
  return true;
}

int Improver::Relax()
{
  const QualityMeasure measure =
    QualityMeasure::ForTargets(this->P.minimumDihedralTarget, this->P.maximumDihedralTarget);
  int moves = 0;
  std::vector<int> star;
  std::vector<Tetrahedron> tets;
  std::vector<double> before;
  for (int sweep = 0; sweep < this->P.relaxationSweeps; ++sweep)
  {
    for (int v = this->BoundaryPoints; v < this->Mesh.GetNumberOfVertices(); ++v)
    {
      if (this->Mesh.GetIncidentTet(v) == Tetrahedralization::NoTet)
      {
        continue;
      }
      this->Mesh.GetStar(v, star);
      tets = this->Tuples(star);
      const std::vector<Vec3>& x = this->Mesh.GetPoints();
      Vec3 weightedCentres = Vec3::Zero();
      double weights = 0.0, worst = 2.0;
      before.clear();
      for (const Tetrahedron& T : tets)
      {
        const double w = this->Rho[T[0]] + this->Rho[T[1]] + this->Rho[T[2]] + this->Rho[T[3]] + this->Rho[v];
        const double volume = SignedVolume(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
        // |τ|·c_τ from determinants: no division by a small volume.
        weightedCentres +=
          w * (volume * x[T[0]] + WeightedCircumcentreOffset(x[T[0]], x[T[1]], x[T[2]], x[T[3]]));
        weights += w * volume;
        before.push_back(measure(x, T));
        worst = std::min(worst, before.back());
      }
      if (!(weights > 0.0))
      {
        continue;
      }
      const Vec3 target = weightedCentres / weights, old = x[v];
      const double oldDensity = this->Rho[v];
      const double energy = MeshEnergy(x, tets, this->Rho);
      bool moved = false;
      for (const double fraction : RelaxationSteps)
      {
        const Vec3 p = old + fraction * (target - old);
        this->Mesh.SetPoint(v, p);
        this->Rho[v] = this->Field.Evaluate(p);
        bool keeps = true;
        double newWorst = 2.0;
        for (size_t i = 0; i < tets.size() && keeps; ++i)
        {
          const Tetrahedron& T = tets[i];
          const double q = measure(x, T);
          newWorst = std::min(newWorst, q);
          keeps = TetOrientation(x[T[0]], x[T[1]], x[T[2]], x[T[3]]) > 0 &&
            !(before[i] >= this->Threshold && q < this->Threshold);
        }
        if (keeps && newWorst >= worst && MeshEnergy(x, tets, this->Rho) < energy)
        {
          moved = true;
          break;
        }
      }
      if (!moved)
      {
        this->Mesh.SetPoint(v, old);
        this->Rho[v] = oldDensity;
        continue;
      }
      for (int s : star)
      {
        this->Quality[s] = measure(x, this->Mesh.GetTet(s));
      }
      ++moves;
    }
  }
  return moves;
}

TetMesh Improver::Result(std::vector<double>& density) const
{
  TetMesh out;
  out.numberOfBoundaryPoints = this->BoundaryPoints;
  std::vector<int> newIndex(this->Mesh.GetNumberOfVertices(), -1);
  density.clear();
  for (int v = 0; v < this->Mesh.GetNumberOfVertices(); ++v)
  {
    if (v < this->BoundaryPoints || this->Mesh.GetIncidentTet(v) != Tetrahedralization::NoTet)
    {
      newIndex[v] = static_cast<int>(out.points.size());
      out.points.push_back(this->Mesh.GetPoint(v));
      density.push_back(this->Rho[v]);
    }
  }
  std::vector<Tetrahedron> tets;
  this->Mesh.GetTets(tets);
  out.tets.reserve(tets.size());
  for (const Tetrahedron& T : tets)
  {
    out.tets.push_back({ newIndex[T[0]], newIndex[T[1]], newIndex[T[2]], newIndex[T[3]] });
  }
  return out;
}

void Improver::RecordPass(int objective, int kept)
{
  ImprovePassRecord r = this->Snapshot();
  r.pass = this->Out.passes;
  r.objective = objective;
  r.operations = kept;
  this->Out.history.push_back(r);
}

ImprovePassRecord Improver::Snapshot() const
{
  ImprovePassRecord r;
  r.worstQuality = 1.0;
  r.minDihedral = 180.0;
  r.maxDihedral = 0.0;
  int tets = 0;
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
  {
    if (this->Mesh.IsAlive(t))
    {
      const Tetrahedron& T = this->Mesh.GetTet(t);
      r.worstQuality = std::min(r.worstQuality, this->Quality[t]);
      const TetQuality q = ComputeTetQuality(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
      r.minDihedral = std::min(r.minDihedral, q.minDihedral);
      r.maxDihedral = std::max(r.maxDihedral, q.maxDihedral);
      r.outside +=
        q.minDihedral < this->P.minimumDihedralTarget || q.maxDihedral > this->P.maximumDihedralTarget;
      r.meanRadiusRatio += q.radiusRatio;
      ++tets;
    }
  }
  r.meanRadiusRatio = tets > 0 ? r.meanRadiusRatio / tets : 0.0;
  return r;
}

bool Improver::ImproveTet(int t)
{
  if (this->P.topological && this->TryTopological(t))
  {
    return true;
  }
  if (this->P.smoothing && this->TrySmoothing(t, false))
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
  // Sliding changes the boundary triangles (and, measured on the graded
  // cube, raises the FEM error more than moving free vertices does): the
  // last resort.
  return this->P.smoothing && !this->Sliding.empty() && this->TrySmoothing(t, true);
}

bool Improver::TryTopological(int t)
{
  const Tetrahedron T = this->Mesh.GetTet(t);
  const double current = this->Quality[t];
  std::vector<int> around, ring, order;
  for (const auto& e : TetEdges)
  {
    const int a = T[e[0]], b = T[e[1]];
    if (!this->Mesh.GetEdgeRing(t, a, b, around) || static_cast<int>(around.size()) > MaxEdgeRemovalRing ||
      !OrderRing(this->Tuples(around), a, b, ring, order))
    {
      continue;
    }
    const CavityReplacement r = BestEdgeRemoval(this->Mesh.GetPoints(), a, b, ring, this->Measure);
    if (r.found && r.worst > current && this->TryReplace(around, r.added))
    {
      ++this->Out.edgeRemovals;
      return true;
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    const int n = this->Mesh.GetNeighbour(t, k);
    if (n == Tetrahedralization::NoTet)
    {
      continue;
    }
    const int a = T[k];
    const int b = this->Mesh.GetTet(n)[this->Mesh.GetNeighbourFace(t, k)];
    const std::array<int, 3> face = { T[OppositeFaces[k][0]], T[OppositeFaces[k][1]], T[OppositeFaces[k][2]] };
    const std::vector<int> starA = this->Star(a), starB = this->Star(b);
    const CavityReplacement r = BestMultiFaceRemoval(
      this->Mesh.GetPoints(), a, b, face, this->Tuples(starA), this->Tuples(starB), this->Measure);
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

bool Improver::TryMove(int v, const Vec3& p)
{
  const std::vector<int> star = this->Star(v);
  const QualityProfile before = this->ProfileOf(star);
  const Vec3 old = this->Mesh.GetPoint(v);
  this->Mesh.SetPoint(v, p);
  std::vector<double> q;
  bool positive = true;
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  for (int s : star)
  {
    const Tetrahedron& S = this->Mesh.GetTet(s);
    q.push_back(this->Measure(x, S));
    positive = positive && TetOrientation(x[S[0]], x[S[1]], x[S[2]], x[S[3]]) > 0;
  }
  if (!positive || !QualityProfile(q).Improves(before))
  {
    this->Mesh.SetPoint(v, old);
    return false;
  }
  if (this->Journaling)
  {
    this->JournalMove(v, old, this->Rho[v], star);
  }
  for (size_t i = 0; i < star.size(); ++i)
  {
    this->Quality[star[i]] = q[i];
  }
  this->Rho[v] = this->Field.Evaluate(p);
  return true;
}

bool Improver::TrySmoothing(int t, bool boundary)
{
  const Tetrahedron T = this->Mesh.GetTet(t);
  for (int v : T)
  {
    const MotionConstraint motion = this->MotionOf(v);
    if (this->IsBoundaryVertex(v) != boundary || motion.kind == MotionConstraint::Fixed)
    {
      continue;
    }
    const SmoothingResult r =
      SmoothVertex(this->Mesh.GetPoints(), v, this->Tuples(this->Star(v)), this->Measure, motion);
    if (r.improved && this->TryMove(v, r.position))
    {
      ++(this->IsBoundaryVertex(v) ? this->Out.boundarySmoothings : this->Out.smoothings);
      return true;
    }
  }
  return false;
}

bool Improver::TryContraction(int t)
{
  const Tetrahedron T = this->Mesh.GetTet(t);
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  std::vector<std::pair<double, int>> edges;
  for (int e = 0; e < 6; ++e)
  {
    edges.emplace_back((x[T[TetEdges[e][0]]] - x[T[TetEdges[e][1]]]).squaredNorm(), e);
  }
  std::sort(edges.begin(), edges.end());
  for (const auto& edge : edges)
  {
    int u = T[TetEdges[edge.second][0]], v = T[TetEdges[edge.second][1]];
    if (this->IsBoundaryVertex(v))
    {
      std::swap(u, v);
    }
    if (this->IsBoundaryVertex(v))
    {
      continue; // both on the boundary: contracting would change it
    }
    std::vector<int> cavity = this->Star(u);
    for (int s : this->Star(v))
    {
      if (std::find(cavity.begin(), cavity.end(), s) == cavity.end())
      {
        cavity.push_back(s);
      }
    }
    const VertexChange r = BestContraction(x, u, v, this->Tuples(cavity), this->MotionOf(u), this->Measure);
    if (!r.found || !(r.worst > this->Quality[t]))
    {
      continue;
    }
    const Vec3 old = this->Mesh.GetPoint(u);
    this->Mesh.SetPoint(u, r.position);
    if (this->TryReplace(cavity, r.added, v))
    {
      if (this->Journaling)
      {
        // The move comes first: undone last, after the tetrahedra it shaped.
        JournalEntry replacement = std::move(this->Journal.back());
        this->Journal.pop_back();
        this->JournalMove(u, old, this->Rho[u], {});
        this->Journal.push_back(std::move(replacement));
      }
      this->Rho[u] = this->Field.Evaluate(r.position);
      return true;
    }
    this->Mesh.SetPoint(u, old);
  }
  return false;
}

bool Improver::TryInsertion(int t)
{
  const std::vector<int> slots = this->Neighbourhood(t, InsertionDepth);
  const int newVertex = this->SpareVertex >= 0 ? this->SpareVertex : this->Mesh.GetNumberOfVertices();
  const VertexChange r = BestInsertion(this->Mesh.GetPoints(), this->Tuples(slots), 0, newVertex, this->Measure);
  if (!r.found || !(r.worst > this->Quality[t]))
  {
    return false;
  }
  const std::vector<int> removed = this->SlotsOf(r.removed, slots);
  if (removed.size() != r.removed.size())
  {
    return false;
  }
  this->PlaceVertex(newVertex, r.position);
  if (this->TryReplace(removed, r.added))
  {
    return true;
  }
  this->SpareVertex = newVertex; // isolated: kept for the next insertion
  return false;
}

} // namespace improver

using improver::Constraints;
using improver::Improver;


ImproveOutcome ImproveMesh(TetMesh& mesh, std::vector<double>& density, const DensityField& rho,
  const ImproveParameters& parameters, Visitor* visitor, const std::vector<Triangle>& interfaces)
{
  const auto start = std::chrono::steady_clock::now();
  ImproveOutcome outcome;
  if (const std::string why = parameters.check(); !why.empty())
  {
    outcome.error = why;
    outcome.reason = StopReason::Failed;
    return outcome;
  }
  const QualitySummary before = SummarizeQuality(mesh);
  outcome.minDihedralBefore = before.minDihedral;
  outcome.maxDihedralBefore = before.maxDihedral;
  outcome.outsideBefore =
    CountOutsideDihedralRange(mesh, parameters.minimumDihedralTarget, parameters.maximumDihedralTarget);
  Improver improver(mesh, density, rho, parameters, interfaces, visitor, outcome);
  if (!improver.GetError().empty())
  {
    outcome.error = "the mesh to improve is not valid: " + improver.GetError();
    outcome.reason = StopReason::Failed;
    return outcome;
  }
  const bool finished = improver.Run();
  mesh = improver.Result(density);
  const QualitySummary after = SummarizeQuality(mesh);
  outcome.minDihedralAfter = after.minDihedral;
  outcome.maxDihedralAfter = after.maxDihedral;
  outcome.outsideAfter =
    CountOutsideDihedralRange(mesh, parameters.minimumDihedralTarget, parameters.maximumDihedralTarget);
  outcome.reason = !finished ? StopReason::Aborted
    : outcome.outsideAfter == 0 ? StopReason::Converged
    : improver.GetStalled()     ? StopReason::Stalled
                                : StopReason::IterationLimit;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

bool IsConstrainedDelaunay(const TetMesh& mesh, const std::vector<Triangle>& interfaces)
{
  Tetrahedralization t;
  return t.Build(mesh.points, mesh.tets, Constraints(mesh, interfaces)).empty() && CountNonDelaunayFaces(t) == 0;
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
