// SPDX-License-Identifier: BSD-3-Clause
#include "odtIncrementalTriangulator.h"

#include "odtPredicates.h"
#include "odtRelocationTolerance.h"
#include "odtTetGenCall.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace odt
{

namespace
{
using Clock = std::chrono::steady_clock;

double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The clearance to the boundary is measured up to this many safety margins
/// (TetGenTriangulator::SafetyMargin): a vertex that moves less than the
/// clearance found, minus one margin, needs no new distance query.
constexpr double ClearanceProbeMargins = 64.0;

/// Flip budget of one repair, per queued face, before it is declared stuck
/// (a guard against cycling on inconsistent input; never reached in tests).
constexpr long FlipBudgetPerFace = 64;

/// Rounds of (flips, re-triangulation of the stuck faces' regions) before a
/// full rebuild.
constexpr int RepairRounds = 3;

/// A face that no flip makes locally Delaunay is re-triangulated locally when
/// at most this many of its five points (its two tets) are boundary
/// vertices; with more, the boundary itself keeps it non-Delaunay (measured:
/// every such face of TetGen's CDT of the torus and the L-shape has 3 or
/// more), and it is kept.
constexpr int MaxLockedVerticesForRegion = 2;

/// Visibility walk steps before a point location gives up.
constexpr int WalkLimit = 1 << 20;
} // namespace

IncrementalTriangulator::IncrementalTriangulator(const std::vector<Triangle>& boundaryTriangles,
  int numberOfBoundaryPoints, const IncrementalTriangulatorOptions& options)
  : Triangles(boundaryTriangles)
  , NumberOfBoundaryPoints(numberOfBoundaryPoints)
  , Options(options)
{
}

IncrementalTriangulator::~IncrementalTriangulator() = default;

std::uint32_t IncrementalTriangulator::NextStamp()
{
  if (++this->Stamp == 0)
  {
    std::fill(this->VertexMark.begin(), this->VertexMark.end(), 0);
    std::fill(this->TetMark.begin(), this->TetMark.end(), 0);
    this->Stamp = 1;
  }
  this->VertexMark.resize(this->Mesh.GetNumberOfVertices(), 0);
  this->TetMark.resize(this->Mesh.GetTetCapacity(), 0);
  return this->Stamp;
}

std::size_t IncrementalTriangulator::MemoryBytes() const
{
  return this->Mesh.MemoryBytes() +
    (this->Reference.capacity() + this->ClearanceReference.capacity() + this->Previous.capacity()) * sizeof(Vec3) +
    (this->Tolerance.capacity() + this->Clearance.capacity()) * sizeof(double) +
    (this->VertexMark.capacity() + this->TetMark.capacity()) * sizeof(std::uint32_t);
}

TriangulationResult IncrementalTriangulator::Output(TriangulationStatus status, const std::string& message) const
{
  TriangulationResult result;
  result.status = status;
  result.message = message;
  if (status == TriangulationStatus::Ok)
  {
    this->Mesh.GetTets(result.tets);
    const std::vector<Vec3>& p = this->Mesh.GetPoints();
    result.steinerPoints.assign(p.begin() + this->NumberOfInputs, p.end());
  }
  return result;
}

bool IncrementalTriangulator::ClearOfBoundary(int v, const Vec3& p)
{
  const double margin = this->Safety->GetMargin();
  if (this->Clearance[v] >= 0.0 && (p - this->ClearanceReference[v]).norm() <= this->Clearance[v] - margin)
  {
    return true;
  }
  const double d = this->Safety->DistanceToBoundary(p, ClearanceProbeMargins * margin);
  if (d < margin)
  {
    return false;
  }
  this->ClearanceReference[v] = p;
  this->Clearance[v] = d;
  return true;
}

TriangulationResult IncrementalTriangulator::Triangulate(const std::vector<Vec3>& points)
{
  const auto start = Clock::now();
  ++this->Statistics.calls;
  struct Timer
  {
    double& total;
    Clock::time_point start;
    ~Timer() { total += Since(start); }
  } timer{ this->Statistics.seconds, start };

  const int n = static_cast<int>(points.size());
  const int nb = this->NumberOfBoundaryPoints;
  if (n < nb)
  {
    return this->Output(TriangulationStatus::Failed, "fewer points than boundary points");
  }
  for (const Vec3& p : points)
  {
    if (!p.allFinite())
    {
      ++this->Statistics.pointsRejected;
      return this->Output(TriangulationStatus::PointRejected, "non-finite coordinates");
    }
  }
  if (!this->Safety)
  {
    SurfaceMesh boundary;
    boundary.points.assign(points.begin(), points.begin() + nb);
    boundary.triangles = this->Triangles;
    this->Safety = std::make_unique<BoundaryGuard>(boundary, TetGenTriangulator::SafetyMargin);
  }
  if (!this->Built)
  {
    return this->Rebuild(points, &RelocationStatistics::rebuildsInitial);
  }
  for (int i = 0; i < nb; ++i)
  {
    if (points[i] != this->Mesh.GetPoint(i))
    {
      return this->Rebuild(points, &RelocationStatistics::rebuildsPointSet);
    }
  }
  if (n != this->NumberOfInputs)
  {
    // The caller took over Steiner points as its own (same positions, same
    // order): they become ordinary vertices. Anything else: rebuild.
    bool absorbed = n > this->NumberOfInputs && n <= this->Mesh.GetNumberOfVertices();
    for (int i = this->NumberOfInputs; absorbed && i < n; ++i)
    {
      absorbed = points[i] == this->Mesh.GetPoint(i);
    }
    if (!absorbed)
    {
      return this->Rebuild(points, &RelocationStatistics::rebuildsPointSet);
    }
    this->NumberOfInputs = n;
  }
  std::vector<int> moved;
  for (int v = nb; v < n; ++v)
  {
    if (points[v] != this->Mesh.GetPoint(v))
    {
      if (!this->ClearOfBoundary(v, points[v]))
      {
        ++this->Statistics.pointsRejected;
        return this->Output(TriangulationStatus::PointRejected, "a free point is on or too close to the boundary");
      }
      moved.push_back(v);
    }
  }
  TriangulationResult result;
  switch (this->Relocate(points, moved))
  {
    case Outcome::Done:
      result = this->Output(TriangulationStatus::Ok);
      break;
    case Outcome::Rejected:
      ++this->Statistics.pointsRejected;
      return this->Output(TriangulationStatus::PointRejected, this->RejectReason);
    case Outcome::Rebuild:
    case Outcome::NotReached:
      result = this->Rebuild(points, this->RebuildReason);
      break;
  }
  if (this->Options.validate && result.status == TriangulationStatus::Ok)
  {
    std::string why = this->Mesh.Validate(&this->Triangles);
    int flippable = 0;
    CountNonDelaunayFaces(this->Mesh, &flippable);
    if (why.empty() && flippable > 0)
    {
      why = std::to_string(flippable) + " faces are not locally Delaunay and could be flipped";
    }
    if (!why.empty())
    {
      return this->Output(TriangulationStatus::Failed, "incremental triangulation invalid: " + why);
    }
  }
  return result;
}

TriangulationResult IncrementalTriangulator::Rebuild(
  const std::vector<Vec3>& points, long RelocationStatistics::*reason)
{
  const int n = static_cast<int>(points.size());
  const double margin = this->Safety->GetMargin();
  for (int i = this->NumberOfBoundaryPoints; i < n; ++i)
  {
    if (this->Safety->DistanceToBoundary(points[i], margin) < margin)
    {
      ++this->Statistics.pointsRejected;
      return this->Output(TriangulationStatus::PointRejected, "a free point is on or too close to the boundary");
    }
  }
  ++this->Statistics.rebuilds;
  ++(this->Statistics.*reason);
  std::vector<int> neighbours;
  const auto start = Clock::now();
  TriangulationResult cdt =
    detail::TetGenConstrainedDelaunay(points, this->Triangles, this->NumberOfBoundaryPoints, &neighbours);
  this->Statistics.tetgenSeconds += Since(start);
  if (cdt.status != TriangulationStatus::Ok)
  {
    // The mesh (if any) stays as it was: valid for the next call.
    this->Statistics.pointsRejected += cdt.status == TriangulationStatus::PointRejected;
    return cdt;
  }
  std::vector<Vec3> all = points;
  all.insert(all.end(), cdt.steinerPoints.begin(), cdt.steinerPoints.end());
  const std::string why = this->Mesh.BuildFromNeighbours(all, cdt.tets, neighbours, this->Triangles);
  if (!why.empty())
  {
    // TetGen's mesh is a valid answer for this call; the next one rebuilds.
    this->Built = false;
    this->Mesh.Clear();
    return cdt;
  }
  this->Built = true;
  this->NumberOfInputs = n;
  const size_t nv = all.size();
  this->Reference.assign(all.begin(), all.end());
  this->Tolerance.assign(nv, 0.0);
  this->ClearanceReference.assign(nv, Vec3::Zero());
  this->Clearance.assign(nv, -1.0);
  this->Previous.assign(nv, Vec3::Zero());
  this->Checked.clear();
  this->Created.clear();
  // TetGen's -pY output is not always constrained Delaunay where it could
  // be (measured on the torus: 151 of its 404 non-Delaunay faces flip
  // away): make it so, keeping the faces no flip removes.
  // The faces no flip removes get the local repair; if that asks for a
  // rebuild, TetGen's (valid) mesh is kept as it is.
  DelaunayRepair polish(this->Mesh);
  for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
  {
    polish.PushTet(t);
  }
  this->Repair(polish, false);
  this->Accumulate(polish);
  this->Created.clear();
  this->RenewTolerances(true);
  return this->Output(TriangulationStatus::Ok);
}

IncrementalTriangulator::Outcome IncrementalTriangulator::Relocate(
  const std::vector<Vec3>& points, const std::vector<int>& moved)
{
  this->Checked.clear();
  this->Created.clear();
  for (int v : moved)
  {
    ++this->Statistics.movedVertices;
    if (this->Options.certifiedSkip && (points[v] - this->Reference[v]).norm() < this->Tolerance[v])
    {
      this->Mesh.SetPoint(v, points[v]);
      ++this->Statistics.certifiedMoves;
      continue;
    }
    ++this->Statistics.checkedMoves;
    this->Previous[v] = this->Mesh.GetPoint(v);
    this->Mesh.SetPoint(v, points[v]);
    this->Checked.push_back(v);
  }
  if (this->Checked.empty())
  {
    return Outcome::Done;
  }

  // Orientation of the stars of the tested vertices; put back the vertices
  // of inverted tets until none is left (all put back is the previous mesh,
  // valid: every other vertex moved within its certified tolerance).
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  const auto inverted = [&](int t) {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    return !IsRobustlyPositive(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
  };
  const std::uint32_t checkedStamp = this->NextStamp();
  const std::uint32_t backStamp = this->NextStamp();
  const std::uint32_t tetStamp = this->NextStamp();
  for (int v : this->Checked)
  {
    this->VertexMark[v] = checkedStamp;
  }
  std::vector<int> star, bad, back;
  for (int v : this->Checked)
  {
    this->Mesh.GetStar(v, star);
    for (int t : star)
    {
      if (this->TetMark[t] != tetStamp)
      {
        this->TetMark[t] = tetStamp;
        if (inverted(t))
        {
          bad.push_back(t);
        }
      }
    }
  }
  while (!bad.empty())
  {
    std::vector<int> now;
    for (int t : bad)
    {
      for (int w : this->Mesh.GetTet(t))
      {
        if (this->VertexMark[w] == checkedStamp)
        {
          this->VertexMark[w] = backStamp;
          this->Mesh.SetPoint(w, this->Previous[w]);
          now.push_back(w);
        }
      }
    }
    if (now.empty())
    {
      this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
      this->RenewTolerances(false);
      return Outcome::Rebuild; // cannot happen with valid tolerances
    }
    back.insert(back.end(), now.begin(), now.end());
    bad.clear();
    for (int w : now)
    {
      this->Mesh.GetStar(w, star);
      for (int t : star)
      {
        if (inverted(t))
        {
          bad.push_back(t);
        }
      }
    }
    std::sort(bad.begin(), bad.end());
    bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
  }
  this->Statistics.invertedVertices += static_cast<long>(back.size());
  const double free = std::max(1, this->NumberOfInputs - this->NumberOfBoundaryPoints);
  if (static_cast<double>(back.size()) > this->Options.rebuildFraction * free)
  {
    this->RebuildReason = &RelocationStatistics::rebuildsManyInversions;
    this->RenewTolerances(false);
    return Outcome::Rebuild;
  }

  DelaunayRepair repair(this->Mesh);
  for (int v : this->Checked)
  {
    this->Mesh.GetStar(v, star);
    for (int t : star)
    {
      repair.PushTet(t);
    }
  }
  Outcome outcome = this->Repair(repair);
  std::sort(back.begin(), back.end());
  for (size_t i = 0; i < back.size() && outcome == Outcome::Done; ++i)
  {
    outcome = this->MoveInverted(back[i], points[back[i]], repair);
  }
  this->Accumulate(repair);
  this->RenewTolerances(false);
  return outcome;
}

void IncrementalTriangulator::Accumulate(const DelaunayRepair& repair)
{
  const DelaunayRepair::Counts& c = repair.GetCounts();
  this->Statistics.flips23 += c.flips23;
  this->Statistics.flips32 += c.flips32;
  this->Statistics.flips44 += c.flips44;
}

IncrementalTriangulator::Outcome IncrementalTriangulator::Repair(DelaunayRepair& repair, bool budgeted)
{
  const int nb = this->NumberOfBoundaryPoints;
  std::vector<std::array<int, 5>> tried5; ///< the five points of faces re-triangulated by this repair
  for (int round = 0; round < RepairRounds; ++round)
  {
    const long budget = budgeted && this->Options.flipBudget >= 0
      ? this->Options.flipBudget
      : FlipBudgetPerFace * std::max(1000, this->Mesh.GetNumberOfTets() / 8);
    if (repair.Run(&this->Created, budget))
    {
      return Outcome::Done;
    }
    // Faces no flip removes. Next to the boundary that is often the domain's
    // doing: a curved or non-convex boundary can make the constrained
    // Delaunay triangulation not exist without Steiner points (TetGen's own
    // output then has such faces, and re-triangulating the region gives
    // them back). Those are kept. Faces further inside are a dead end of the
    // flips, not of the domain: their region is re-triangulated.
    std::vector<std::array<int, 2>> inside;
    for (const auto& [t, f] : repair.GetStuck())
    {
      ++this->Statistics.stuckFaces;
      const int q = this->Mesh.GetTet(this->Mesh.GetNeighbour(t, f))[this->Mesh.GetNeighbourFace(t, f)];
      const Tetrahedron& T = this->Mesh.GetTet(t);
      std::array<int, 5> key = { T[0], T[1], T[2], T[3], q };
      int locked = 0;
      for (int v : key)
      {
        locked += v < nb;
      }
      std::sort(key.begin(), key.end());
      const bool flippable = IsFlippable(this->Mesh, t, f); // left over by the flip budget
      // Re-triangulated once already this call and still stuck: TetGen's
      // own local answer has it too, so it is the domain's doing as well.
      const bool tried = std::find(tried5.begin(), tried5.end(), key) != tried5.end();
      if (flippable || (locked <= MaxLockedVerticesForRegion && !tried))
      {
        inside.push_back({ t, f });
        tried5.push_back(key);
      }
      else
      {
        ++this->Statistics.keptNonDelaunayFaces;
      }
    }
    if (inside.empty())
    {
      return Outcome::Done;
    }
    if (!this->Options.regionRepair)
    {
      this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
      return Outcome::Rebuild;
    }
    for (const auto& [t, f] : inside)
    {
      if (!this->Mesh.IsAlive(t) || IsLocallyDelaunay(this->Mesh, t, f))
      {
        continue;
      }
      // The tets around the face's three edges, then, if TetGen cannot do
      // that region, the stars of all its vertices.
      std::vector<int> region, ring;
      const Triangle face = this->Mesh.GetFace(t, f);
      for (int k = 0; k < 3; ++k)
      {
        this->Mesh.GetEdgeRing(t, face[k], face[(k + 1) % 3], ring);
        region.insert(region.end(), ring.begin(), ring.end());
      }
      bool done = this->RetriangulateRegion(region, -1, Vec3::Zero());
      if (!done)
      {
        std::vector<int> grown, star;
        for (int u : region)
        {
          for (int w : this->Mesh.GetTet(u))
          {
            this->Mesh.GetStar(w, star);
            grown.insert(grown.end(), star.begin(), star.end());
          }
        }
        done = this->RetriangulateRegion(grown, -1, Vec3::Zero());
      }
      if (!done)
      {
        this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
        return Outcome::Rebuild;
      }
      for (int c : this->TetGenCreated)
      {
        repair.PushTet(c);
      }
    }
  }
  this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
  return Outcome::Rebuild;
}

IncrementalTriangulator::Outcome IncrementalTriangulator::MoveInverted(
  int v, const Vec3& target, DelaunayRepair& repair)
{
  if (this->Options.relocationSteps > 0)
  {
    const Outcome stepwise = this->MoveStepwise(v, target, repair);
    if (stepwise != Outcome::NotReached)
    {
      this->Statistics.stepwiseMoves += stepwise == Outcome::Done;
      return stepwise;
    }
  }
  if (!this->Options.regionRepair)
  {
    this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
    return Outcome::Rebuild;
  }
  // The region: v's star, the tets the walk to the target crosses, and the
  // stars of the vertices of the tet containing the target (so the target
  // is inside the region, not on its boundary).
  std::vector<int> region, star;
  this->Mesh.GetStar(v, region);
  const int found = this->Locate(target, this->Mesh.GetIncidentTet(v));
  if (found == Tetrahedralization::NoTet)
  {
    // The walk left the domain: outside, or around a non-convex corner.
    // The full rebuild tells which.
    this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
    return Outcome::Rebuild;
  }
  for (int w : this->Mesh.GetTet(found))
  {
    if (w != v && this->Mesh.GetPoint(w) == target)
    {
      this->RejectReason = "two points coincide";
      return Outcome::Rejected;
    }
  }
  region.insert(region.end(), this->WalkPath.begin(), this->WalkPath.end());
  for (int w : this->Mesh.GetTet(found))
  {
    this->Mesh.GetStar(w, star);
    region.insert(region.end(), star.begin(), star.end());
  }
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    if (this->RetriangulateRegion(region, v, target))
    {
      for (int c : this->TetGenCreated)
      {
        repair.PushTet(c);
      }
      return this->Repair(repair);
    }
    std::vector<int> grown;
    for (int u : region)
    {
      for (int w : this->Mesh.GetTet(u))
      {
        this->Mesh.GetStar(w, star);
        grown.insert(grown.end(), star.begin(), star.end());
      }
    }
    region.swap(grown);
  }
  this->RebuildReason = &RelocationStatistics::rebuildsFailedRepair;
  return Outcome::Rebuild;
}

IncrementalTriangulator::Outcome IncrementalTriangulator::MoveStepwise(
  int v, const Vec3& target, DelaunayRepair& repair)
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  std::vector<int> star;
  const auto starValid = [&]() {
    for (int t : star)
    {
      const Tetrahedron& T = this->Mesh.GetTet(t);
      if (!IsRobustlyPositive(x[T[0]], x[T[1]], x[T[2]], x[T[3]]))
      {
        return false;
      }
    }
    return true;
  };
  for (int step = 0; step < this->Options.relocationSteps; ++step)
  {
    this->Mesh.GetStar(v, star);
    const Vec3 here = x[v];
    this->Mesh.SetPoint(v, target);
    if (starValid())
    {
      for (int t : star)
      {
        repair.PushTet(t);
      }
      return this->Repair(repair);
    }
    // Half-way to the first tet of the star that would flatten: the volume
    // of (face opposite v, v) is affine along the path.
    double first = 1.0;
    for (int t : star)
    {
      const Triangle f = this->Mesh.GetFace(t, this->Mesh.LocalIndex(t, v));
      const Vec3 n = (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]);
      const double v0 = n.dot(here - x[f[0]]), v1 = n.dot(target - x[f[0]]);
      if (v1 <= 0.0 && v0 > v1)
      {
        first = std::min(first, v0 / (v0 - v1));
      }
    }
    double s = 0.5 * first;
    bool valid = false;
    for (int halving = 0; halving < 10 && !valid; ++halving, s *= 0.5)
    {
      this->Mesh.SetPoint(v, here + s * (target - here));
      valid = x[v] != here && starValid();
    }
    if (!valid)
    {
      this->Mesh.SetPoint(v, here);
      return Outcome::NotReached; // no progress
    }
    for (int t : star)
    {
      repair.PushTet(t);
    }
    const Outcome flips = this->Repair(repair);
    if (flips != Outcome::Done)
    {
      return flips;
    }
  }
  return Outcome::NotReached; // not within the step budget
}

int IncrementalTriangulator::Locate(const Vec3& target, int start)
{
  this->WalkPath.clear();
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  int t = start;
  for (int step = 0; step < WalkLimit && t != Tetrahedralization::NoTet; ++step)
  {
    this->WalkPath.push_back(t);
    int next = -2;
    for (int k = 0; k < 4; ++k)
    {
      // Rotating the first face tried keeps the walk from cycling.
      const int f = (k + step) & 3;
      const Triangle face = this->Mesh.GetFace(t, f);
      if (TetOrientation(x[face[0]], x[face[1]], x[face[2]], target) < 0)
      {
        next = this->Mesh.GetNeighbour(t, f);
        break;
      }
    }
    if (next == -2)
    {
      return t;
    }
    t = next;
  }
  return Tetrahedralization::NoTet;
}

bool IncrementalTriangulator::RetriangulateRegion(std::vector<int> region, int moved, const Vec3& target)
{
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  std::vector<std::array<int, 2>> boundary;
  // A union of stars can enclose a few tets it does not contain; TetGen
  // would fill such a void. Take in every outside tet with three or more
  // faces on the region (that fills voids of one or two tets; a larger one
  // makes the replacement fail below, and the caller falls back).
  for (int pass = 0; pass < 2; ++pass)
  {
    this->Mesh.GetCavityBoundary(region, boundary);
    std::vector<int> outside;
    for (const auto& [t, f] : boundary)
    {
      const int u = this->Mesh.GetNeighbour(t, f);
      if (u != Tetrahedralization::NoTet)
      {
        outside.push_back(u);
      }
    }
    std::sort(outside.begin(), outside.end());
    std::vector<int> enclosed;
    for (size_t i = 0; i < outside.size();)
    {
      size_t j = i;
      while (j < outside.size() && outside[j] == outside[i])
      {
        ++j;
      }
      if (j - i >= 3)
      {
        enclosed.push_back(outside[i]);
      }
      i = j;
    }
    if (enclosed.empty())
    {
      break;
    }
    region.insert(region.end(), enclosed.begin(), enclosed.end());
    std::sort(region.begin(), region.end());
  }
  this->Mesh.GetCavityBoundary(region, boundary);
  // Local numbering: vertices of the region's boundary first (TetGen's
  // "boundary points"), then the vertices inside it.
  std::vector<int> ids;
  std::vector<Triangle> faces;
  const auto local = [&](int w) {
    auto it = std::find(ids.begin(), ids.end(), w);
    if (it == ids.end())
    {
      ids.push_back(w);
      return static_cast<int>(ids.size()) - 1;
    }
    return static_cast<int>(it - ids.begin());
  };
  for (const auto& [t, f] : boundary)
  {
    Triangle face = this->Mesh.GetFace(t, f);
    for (int& w : face)
    {
      w = local(w);
    }
    faces.push_back(face);
  }
  const int onBoundary = static_cast<int>(ids.size());
  if (moved >= 0 && std::find(ids.begin(), ids.end(), moved) != ids.end())
  {
    ++this->Statistics.regionFailures;
    return false; // the moved vertex must be inside the region
  }
  for (int t : region)
  {
    for (int f = 0; f < 4; ++f)
    {
      // Constrained faces inside the region (interfaces) are kept.
      const int u = this->Mesh.GetNeighbour(t, f);
      if (this->Mesh.IsConstrained(t, f) && u != Tetrahedralization::NoTet && t < u &&
        std::binary_search(region.begin(), region.end(), u))
      {
        Triangle face = this->Mesh.GetFace(t, f);
        for (int& w : face)
        {
          w = local(w);
        }
        faces.push_back(face);
      }
    }
    for (int w : this->Mesh.GetTet(t))
    {
      local(w);
    }
  }
  std::vector<Vec3> points;
  points.reserve(ids.size());
  for (int w : ids)
  {
    points.push_back(w == moved ? target : this->Mesh.GetPoint(w));
  }
  const auto start = Clock::now();
  const TriangulationResult cdt = detail::TetGenConstrainedDelaunay(points, faces, onBoundary, nullptr);
  this->Statistics.tetgenSeconds += Since(start);
  if (cdt.status != TriangulationStatus::Ok || !cdt.steinerPoints.empty())
  {
    ++this->Statistics.regionFailures;
    return false;
  }
  std::vector<Tetrahedron> tets = cdt.tets;
  for (Tetrahedron& q : tets)
  {
    for (int& w : q)
    {
      w = ids[w];
    }
  }
  const Vec3 before = moved >= 0 ? this->Mesh.GetPoint(moved) : Vec3::Zero();
  if (moved >= 0)
  {
    this->Mesh.SetPoint(moved, target);
  }
  if (!this->Mesh.ReplaceCavity(region, tets, &this->TetGenCreated, true))
  {
    if (moved >= 0)
    {
      this->Mesh.SetPoint(moved, before);
    }
    ++this->Statistics.regionFailures;
    return false;
  }
  ++this->Statistics.regionRepairs;
  this->Created.insert(this->Created.end(), this->TetGenCreated.begin(), this->TetGenCreated.end());
  return true;
}

void IncrementalTriangulator::RenewTolerances(bool all)
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  const size_t nv = x.size();
  this->Reference.resize(nv, Vec3::Zero());
  this->Tolerance.resize(nv, 0.0);
  const std::uint32_t fresh = this->NextStamp();
  const std::uint32_t seen = this->NextStamp();
  const std::uint32_t touched = seen;
  std::vector<int> tets;
  if (all)
  {
    for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
    {
      if (this->Mesh.IsAlive(t))
      {
        tets.push_back(t);
      }
    }
    for (size_t v = 0; v < nv; ++v)
    {
      this->VertexMark[v] = fresh;
    }
  }
  else
  {
    std::vector<int> star;
    for (int v : this->Checked)
    {
      this->VertexMark[v] = fresh;
      this->Mesh.GetStar(v, star);
      tets.insert(tets.end(), star.begin(), star.end());
    }
    for (int t : this->Created)
    {
      if (this->Mesh.IsAlive(t))
      {
        tets.push_back(t);
      }
    }
  }
  std::vector<int> unique;
  unique.reserve(tets.size());
  for (int t : tets)
  {
    if (this->TetMark[t] != touched)
    {
      this->TetMark[t] = touched;
      unique.push_back(t);
    }
  }
  // Re-reference every vertex of a changed test: a fresh one (tested this
  // call) starts from no bound; another keeps the ball inside its old one
  // (so its untouched tests stay certified) and is then bounded by the new
  // tests below.
  const auto reference = [&](int v) {
    if (this->VertexMark[v] == seen)
    {
      return;
    }
    if (this->VertexMark[v] == fresh)
    {
      this->Tolerance[v] = std::numeric_limits<double>::infinity();
    }
    else
    {
      this->Tolerance[v] = std::max(0.0, this->Tolerance[v] - (x[v] - this->Reference[v]).norm());
    }
    this->Reference[v] = x[v];
    this->VertexMark[v] = seen;
  };
  for (int t : unique)
  {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    for (int v : T)
    {
      reference(v);
    }
    for (int f = 0; f < 4; ++f)
    {
      const int u = this->Mesh.GetNeighbour(t, f);
      if (u != Tetrahedralization::NoTet)
      {
        reference(this->Mesh.GetTet(u)[this->Mesh.GetNeighbourFace(t, f)]);
      }
    }
  }
  for (int t : unique)
  {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    const double orientation = OrientationTolerance(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
    for (int v : T)
    {
      this->Tolerance[v] = std::min(this->Tolerance[v], orientation);
    }
    for (int f = 0; f < 4; ++f)
    {
      const int u = this->Mesh.GetNeighbour(t, f);
      if (u == Tetrahedralization::NoTet || this->Mesh.IsConstrained(t, f) ||
        (u < t && this->TetMark[u] == touched))
      {
        continue; // no test, or done from u
      }
      const int q = this->Mesh.GetTet(u)[this->Mesh.GetNeighbourFace(t, f)];
      const double sphere = InSphereTolerance(x[T[0]], x[T[1]], x[T[2]], x[T[3]], x[q]);
      for (int v : T)
      {
        this->Tolerance[v] = std::min(this->Tolerance[v], sphere);
      }
      this->Tolerance[q] = std::min(this->Tolerance[q], sphere);
    }
  }
}

} // namespace odt
