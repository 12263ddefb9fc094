// SPDX-License-Identifier: BSD-3-Clause
#include "odtIncrementalTriangulator.h"

#include "odtIncrementalTriangulatorConstants.h"
#include "odtPredicates.h"
#include "odtRelocationTolerance.h"
#include "odtTetGenCall.h"
#include "odtSpatialOrder.h"
#include "odtThreads.h"
#include "odtPointInsertion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace odt
{

using namespace incremental;


IncrementalTriangulator::IncrementalTriangulator(const std::vector<Triangle>& boundaryTriangles,
  int numberOfBoundaryPoints, const IncrementalTriangulatorOptions& options, const std::vector<Vec3>& holes)
  : Triangles(boundaryTriangles)
  , Holes(holes)
  , NumberOfBoundaryPoints(numberOfBoundaryPoints)
  , Options(options)
  , Tester(numberOfBoundaryPoints)
  , ProbeInterval(ToleranceProbeInterval)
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
    (this->VertexMark.capacity() + this->TetMark.capacity()) * sizeof(std::uint32_t) +
    this->TetRadius.capacity() * sizeof(float) + this->FaceRadius.capacity() * sizeof(std::array<float, 4>);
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
  // Refused below TetGenTriangulator::MinimumClearance, as TetGenTriangulator
  // does; probed up to ClearanceProbeMargins of the probe scale.
  const double margin = TetGenTriangulator::MinimumClearance;
  if (this->Clearance[v] >= 0.0 && (p - this->ClearanceReference[v]).norm() <= this->Clearance[v] - margin)
  {
    return true;
  }
  const double d = this->Safety->DistanceToBoundary(p, ClearanceProbeMargins * this->Safety->GetMargin());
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
    this->Safety = std::make_unique<BoundaryGuard>(boundary, TetGenTriangulator::ClearanceProbeScale);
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
  if (this->FromScratch)
  {
    return this->Rebuild(points, &RelocationStatistics::rebuildsFromScratch);
  }
  std::vector<int> moved;
  std::vector<Vec3> targets;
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
      targets.push_back(points[v]);
    }
  }
  TriangulationResult result;
  switch (this->Relocate(moved, targets))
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

bool IncrementalTriangulator::MoveVertex(int v, const Vec3& p)
{
  const auto start = Clock::now();
  struct Timer
  {
    double& total;
    Clock::time_point start;
    ~Timer() { total += Since(start); }
  } timer{ this->Statistics.seconds, start };
  this->Changed.clear();
  if (!this->Built || v < this->NumberOfBoundaryPoints || v >= this->NumberOfInputs || !p.allFinite())
  {
    return false;
  }
  const Vec3 from = this->Mesh.GetPoint(v);
  if (p == from)
  {
    return true;
  }
  if (this->FromScratch)
  {
    return false; // no local moves once relocation was given up
  }
  if (!this->ClearOfBoundary(v, p))
  {
    return false;
  }
  ++this->Statistics.singleMoves;
  const Outcome outcome = this->Relocate({ v }, { p });
  this->Changed = this->Created;
  if (outcome == Outcome::Done)
  {
    return true;
  }
  // Rejected, or a rebuild would be needed: back to where it was (always
  // possible: that mesh was valid), and no change reported.
  this->Relocate({ v }, { from });
  this->Changed.clear();
  return false;
}

TriangulationResult IncrementalTriangulator::Rebuild(
  const std::vector<Vec3>& points, long RelocationStatistics::*reason)
{
  const int n = static_cast<int>(points.size());
  if (!this->Safety->AllClear(points, this->NumberOfBoundaryPoints, TetGenTriangulator::MinimumClearance))
  {
    ++this->Statistics.pointsRejected;
    return this->Output(TriangulationStatus::PointRejected, "a free point is on or too close to the boundary");
  }
  ++this->Statistics.rebuilds;
  ++(this->Statistics.*reason);
  std::string rejected;
  switch (this->BuildByInsertion(points, rejected))
  {
    case Insertion::Built:
      this->FinishBuild(n);
      return this->Output(TriangulationStatus::Ok);
    case Insertion::Rejected:
      ++this->Statistics.pointsRejected;
      return this->Output(TriangulationStatus::PointRejected, rejected);
    case Insertion::Unavailable:
      break;
  }
  std::vector<int> neighbours;
  const auto start = Clock::now();
  TriangulationResult cdt =
    detail::TetGenConstrainedDelaunay(points, this->Triangles, this->NumberOfBoundaryPoints, &neighbours, this->Holes,
      { 0.0, n == this->NumberOfBoundaryPoints ? this->KeepGoing : std::function<bool()>() });
  this->Statistics.tetgenSeconds += Since(start);
  ++this->Statistics.tetgenBuilds;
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
  this->FinishBuild(n);
  return this->Output(TriangulationStatus::Ok);
}

IncrementalTriangulator::Insertion IncrementalTriangulator::BuildByInsertion(
  const std::vector<Vec3>& points, std::string& rejected)
{
  const int nb = this->NumberOfBoundaryPoints;
  if (!this->BoundaryKnown)
  {
    // TetGen's CDT of the boundary alone, once: usable when it needs no
    // Steiner points (else the Steiner points it adds would differ from
    // those of TetGen's CDT of all the points: TetGen builds that one).
    const std::vector<Vec3> boundary(points.begin(), points.begin() + nb);
    const auto start = Clock::now();
    const TriangulationResult cdt = detail::TetGenConstrainedDelaunay(
      boundary, this->Triangles, nb, nullptr, this->Holes, { 0.0, this->KeepGoing });
    this->Statistics.tetgenSeconds += Since(start);
    this->BoundaryKnown = true;
    if (cdt.status == TriangulationStatus::Ok && cdt.steinerPoints.empty())
    {
      this->BoundaryTets = cdt.tets;
    }
  }
  if (this->BoundaryTets.empty() || !this->Options.ownInsertion)
  {
    return Insertion::Unavailable;
  }
  // Built in place (one mesh in memory at a time); the previous points are
  // kept to build it again should a point be refused.
  std::vector<Vec3> previous;
  if (this->Built)
  {
    previous = this->Mesh.GetPoints();
  }
  const auto insertAll = [&](const std::vector<Vec3>& p, std::string& why) {
    const std::string built = this->Mesh.Build(p, this->BoundaryTets, this->Triangles);
    if (!built.empty())
    {
      return Insertion::Unavailable;
    }
    int hint = 0;
    for (int v : SpatialOrder(p, nb, static_cast<int>(p.size())))
    {
      switch (InsertVertex(this->Mesh, v, hint))
      {
        case InsertionStatus::Inserted:
          break;
        case InsertionStatus::Outside:
          why = "a free point is outside the domain";
          return Insertion::Rejected;
        case InsertionStatus::Coincident:
          why = "two points coincide";
          return Insertion::Rejected;
        case InsertionStatus::Failed:
          return Insertion::Unavailable;
      }
    }
    return Insertion::Built;
  };
  const Insertion result = insertAll(points, rejected);
  if (result != Insertion::Built)
  {
    std::string ignored;
    if (previous.empty() || insertAll(previous, ignored) != Insertion::Built)
    {
      this->Built = false; // the next call builds from scratch
      this->Mesh.Clear();
    }
    return result;
  }
  ++this->Statistics.insertionBuilds;
  return Insertion::Built;
}

void IncrementalTriangulator::FinishBuild(int numberOfInputs)
{
  this->Built = true;
  this->NumberOfInputs = numberOfInputs;
  this->DomainStuck.clear();
  this->KeptFaces.clear();
  const std::vector<Vec3>& all = this->Mesh.GetPoints();
  const size_t nv = all.size();
  this->Reference.assign(all.begin(), all.end());
  this->Tolerance.assign(nv, 0.0);
  this->ClearanceReference.assign(nv, Vec3::Zero());
  this->Clearance.assign(nv, -1.0);
  this->Previous.assign(nv, Vec3::Zero());
  this->Checked.clear();
  this->Created.clear();
  // Make the mesh constrained Delaunay where flips can (TetGen's -pY output
  // is not always: on the torus 151 of its 404 non-Delaunay faces flip
  // away; an insertion may have shrunk a cavity), keeping the faces no flip
  // removes. If the local repair of those asks for a rebuild, the (valid)
  // mesh is kept as it is.
  this->FromScratch = this->FromScratch || this->Statistics.rebuildsFailedRepair >= MaximumFailedRepairRebuilds;
  if (this->FromScratch)
  {
    return; // TetGen's mesh as it is
  }
  // Tets near in space near in memory: the insertion's cavities scattered
  // them over the arrays (at 900,000 tets the run then took 23% more CPU).
  this->Mesh.SortTets();
  this->Tester.Clear();
  DelaunayRepair polish(this->Mesh, &this->Tester);
  for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
  {
    polish.PushTet(t);
  }
  Outcome polished = this->Repair(polish, false);
  for (int round = 0; polished == Outcome::Done && round < RepairRounds && this->RequeueKeptFaces(polish); ++round)
  {
    polished = this->Repair(polish, false);
  }
  this->Accumulate(polish);
  this->Created.clear();
  this->RenewAllTolerances();
}

std::vector<int> IncrementalTriangulator::TetsOf(const std::vector<int>& vertices, std::uint32_t vertexStamp)
{
  std::vector<int> tets;
  // Many vertices (every L-BFGS step moves all of them): one pass over the
  // tets beats the stars; few: the stars.
  if (vertices.size() * StarsVersusScan > static_cast<size_t>(this->Mesh.GetNumberOfVertices()))
  {
    // The tets marked on the threads (each writes its own), then listed in
    // tet order on this one.
    const std::uint32_t found = this->NextStamp();
    const int capacity = this->Mesh.GetTetCapacity();
    ParallelFor(this->Pool, capacity, ScanGrain, [&](int begin, int end) {
      for (int t = begin; t < end; ++t)
      {
        if (!this->Mesh.IsAlive(t))
        {
          continue;
        }
        const Tetrahedron& T = this->Mesh.GetTet(t);
        if (this->VertexMark[T[0]] == vertexStamp || this->VertexMark[T[1]] == vertexStamp ||
          this->VertexMark[T[2]] == vertexStamp || this->VertexMark[T[3]] == vertexStamp)
        {
          this->TetMark[t] = found;
        }
      }
    });
    tets.reserve(static_cast<size_t>(std::count(this->TetMark.begin(), this->TetMark.end(), found)));
    for (int t = 0; t < capacity; ++t)
    {
      if (this->TetMark[t] == found)
      {
        tets.push_back(t);
      }
    }
    return tets;
  }
  const std::uint32_t stamp = this->NextStamp();
  std::vector<int> star;
  for (int v : vertices)
  {
    this->Mesh.GetStar(v, star);
    for (int t : star)
    {
      if (this->TetMark[t] != stamp)
      {
        this->TetMark[t] = stamp;
        tets.push_back(t);
      }
    }
  }
  return tets;
}

IncrementalTriangulator::Outcome IncrementalTriangulator::Relocate(
  const std::vector<int>& moved, const std::vector<Vec3>& targets)
{
  this->MoveVertices(moved, targets);
  if (this->Checked.empty())
  {
    return Outcome::Done;
  }
  this->ChooseToleranceComputation(moved.size());

  // Orientation of the tets of the tested vertices (with their radii); put
  // back the vertices of inverted tets until none is left (all put back is
  // the previous mesh, valid: every other vertex moved within its certified
  // tolerance).
  const std::uint32_t checkedStamp = this->NextStamp();
  const std::uint32_t backStamp = this->NextStamp();
  for (int v : this->Checked)
  {
    this->VertexMark[v] = checkedStamp;
  }
  const std::vector<int> affected = this->TetsOf(this->Checked, checkedStamp);
  std::vector<int> back;
  if (this->PutBackInverted(affected, checkedStamp, backStamp, back) == Outcome::Rebuild)
  {
    return Outcome::Rebuild;
  }

  // In-sphere test of every face of those tets, once, with its radius; the
  // non-Delaunay ones seed the flips.
  DelaunayRepair repair(this->Mesh, &this->Tester);
  this->SeedFlips(affected, repair);
  Outcome outcome = this->Repair(repair);
  std::sort(back.begin(), back.end());
  for (size_t i = 0; i < back.size() && outcome == Outcome::Done; ++i)
  {
    outcome = this->MoveInverted(back[i], this->Target[back[i]], repair);
  }
  for (int round = 0; outcome == Outcome::Done && this->RequeueKeptFaces(repair); ++round)
  {
    outcome = round < RepairRounds ? this->Repair(repair) : this->FailedRepair();
  }
  this->Accumulate(repair);
  this->RenewAfterRelocation(affected, back, backStamp);
  return outcome;
}

void IncrementalTriangulator::MoveVertices(const std::vector<int>& moved, const std::vector<Vec3>& targets)
{
  this->Checked.clear();
  this->Created.clear();
  this->Target.resize(this->Mesh.GetNumberOfVertices(), Vec3::Zero());
  for (size_t i = 0; i < moved.size(); ++i)
  {
    const int v = moved[i];
    this->Target[v] = targets[i];
    ++this->Statistics.movedVertices;
    if (this->Options.certifiedSkip && (targets[i] - this->Reference[v]).norm() < this->Tolerance[v])
    {
      this->Mesh.SetPoint(v, targets[i]);
      ++this->Statistics.certifiedMoves;
      continue;
    }
    ++this->Statistics.checkedMoves;
    this->Previous[v] = this->Mesh.GetPoint(v);
    this->Mesh.SetPoint(v, targets[i]);
    this->Checked.push_back(v);
  }
}

void IncrementalTriangulator::ChooseToleranceComputation(size_t moved)
{
  // Tolerances pay only when most vertices of a region stay within theirs (a
  // test is skipped only when all its 4 or 5 points are): compute them in
  // this call when they paid in the last one, and on a probe every few
  // calls. Otherwise the tolerances of the touched vertices become 0 (every
  // move of theirs is tested), which is always safe. Each probe that does
  // not pay doubles the interval to the next one (up to
  // MaximumToleranceProbeInterval): on the cube, where 1% of the moves are
  // certified, the probes' radii were 6% of a run.
  const double certifiedShare = static_cast<double>(moved - this->Checked.size()) / static_cast<double>(moved);
  const bool paid = certifiedShare >= CertifiedShareWorthTolerances;
  if (this->ComputeTolerances)
  {
    this->ProbeInterval = paid ? ToleranceProbeInterval : std::min(2 * this->ProbeInterval, MaximumToleranceProbeInterval);
  }
  this->ComputeTolerances = !this->Options.certifiedSkip ? false : this->ToleranceProbe ? true : paid;
  this->ToleranceProbe = ++this->CallsSinceProbe >= this->ProbeInterval;
  if (this->ToleranceProbe)
  {
    this->CallsSinceProbe = 0;
  }
}

IncrementalTriangulator::Outcome IncrementalTriangulator::PutBackInverted(const std::vector<int>& affected,
  std::uint32_t checkedStamp, std::uint32_t backStamp, std::vector<int>& back)
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  std::vector<int> star, bad;
  const bool radii = this->ComputeTolerances;
  ParallelFor(this->Pool, static_cast<int>(affected.size()), TestGrain, [&](int begin, int end) {
    for (int i = begin; i < end; ++i)
    {
      const Tetrahedron& T = this->Mesh.GetTet(affected[i]);
      const double radius = radii ? RobustOrientationRadius(x[T[0]], x[T[1]], x[T[2]], x[T[3]])
                                  : (IsRobustlyPositive(x[T[0]], x[T[1]], x[T[2]], x[T[3]]) ? 0.0 : -1.0);
      this->TetRadius[affected[i]] = static_cast<float>(radius);
    }
  });
  for (int t : affected)
  {
    if (this->TetRadius[t] < 0.0f)
    {
      bad.push_back(t);
    }
  }
  const auto inverted = [&](int t) {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    return !IsRobustlyPositive(x[T[0]], x[T[1]], x[T[2]], x[T[3]]);
  };
  const double free = std::max(1, this->NumberOfInputs - this->NumberOfBoundaryPoints);
  const double manyInversions = this->Options.rebuildFraction * free;
  while (!bad.empty() && static_cast<double>(back.size()) <= manyInversions)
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
      this->RenewTolerances(affected, affected);
      return this->FailedRepair(); // cannot happen with valid tolerances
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
  if (static_cast<double>(back.size()) > manyInversions)
  {
    // A rebuild costs less. Until it succeeds the mesh must stay valid: all
    // tested vertices back (the previous mesh), every tolerance 0.
    for (int v : this->Checked)
    {
      this->Mesh.SetPoint(v, this->Previous[v]);
    }
    std::fill(this->Tolerance.begin(), this->Tolerance.end(), 0.0);
    this->RebuildReason = &RelocationStatistics::rebuildsManyInversions;
    return Outcome::Rebuild;
  }
  return Outcome::Done;
}

void IncrementalTriangulator::SeedFlips(const std::vector<int>& affected, DelaunayRepair& repair)
{
  const bool radii = this->ComputeTolerances;
  const std::uint32_t affectedStamp = this->NextStamp();
  for (int t : affected)
  {
    this->TetMark[t] = affectedStamp;
  }
  // The filter on the threads (each face written by its one owner); each
  // chunk lists its faces that are not Delaunay or undecided, which are
  // then decided and queued on this thread in chunk order (the same queue
  // for any number of threads).
  const int chunks = (static_cast<int>(affected.size()) + TestGrain - 1) / TestGrain;
  if (static_cast<int>(this->FacesToQueue.size()) < chunks)
  {
    this->FacesToQueue.resize(chunks);
  }
  ParallelFor(this->Pool, static_cast<int>(affected.size()), TestGrain, [&](int begin, int end) {
    std::vector<FaceToQueue>& found = this->FacesToQueue[begin / TestGrain];
    found.clear();
    for (int i = begin; i < end; ++i)
    {
      const int t = affected[i];
      for (int f = 0; f < 4; ++f)
      {
        const int u = this->Mesh.GetNeighbour(t, f);
        if (u == Tetrahedralization::NoTet || this->Mesh.IsConstrained(t, f) ||
          (this->TetMark[u] == affectedStamp && u < t))
        {
          continue; // no test, or done from u
        }
        const FaceTester::Result r = FaceTester::TestFiltered(this->Mesh, t, f, radii);
        this->FaceRadius[t][f] = this->FaceRadius[u][this->Mesh.GetNeighbourFace(t, f)] =
          static_cast<float>(r.radius);
        if (r.sign > 0) // +1 or Uncertain
        {
          found.push_back({ t, f, r.sign == FaceTester::Uncertain });
        }
      }
    }
  });
  for (int c = 0; c < chunks; ++c)
  {
    for (const FaceToQueue& face : this->FacesToQueue[c])
    {
      // Undecided by the filter: the exact test (radius 0: not certified).
      if (!face.undecided || this->Tester.Test(this->Mesh, face.tet, face.face, false).sign > 0)
      {
        repair.Push(face.tet, face.face);
      }
    }
  }
}

void IncrementalTriangulator::RenewAfterRelocation(
  const std::vector<int>& affected, const std::vector<int>& back, std::uint32_t backStamp)
{
  // Radii of what changed after the tests above: the new tets, and the tets
  // of the vertices put back (tested where they were not left).
  std::vector<int> stale = this->TetsOf(back, backStamp);
  for (int t : this->Created)
  {
    if (this->Mesh.IsAlive(t))
    {
      stale.push_back(t);
    }
  }
  std::vector<int> touched;
  touched.reserve(affected.size() + stale.size());
  for (int t : affected)
  {
    if (this->Mesh.IsAlive(t))
    {
      touched.push_back(t);
    }
  }
  touched.insert(touched.end(), stale.begin(), stale.end());
  this->RenewTolerances(stale, touched);
}

void IncrementalTriangulator::ComputeRadii(int t)
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  const Tetrahedron& T = this->Mesh.GetTet(t);
  this->TetRadius[t] = static_cast<float>(OrientationTolerance(x[T[0]], x[T[1]], x[T[2]], x[T[3]]));
  for (int f = 0; f < 4; ++f)
  {
    const int u = this->Mesh.GetNeighbour(t, f);
    if (u == Tetrahedralization::NoTet || this->Mesh.IsConstrained(t, f))
    {
      this->FaceRadius[t][f] = std::numeric_limits<float>::infinity(); // no test
      continue;
    }
    this->FaceRadius[t][f] = this->FaceRadius[u][this->Mesh.GetNeighbourFace(t, f)] =
      static_cast<float>(this->Tester.Test(this->Mesh, t, f, true).radius);
  }
}

void IncrementalTriangulator::RenewTolerances(const std::vector<int>& stale, const std::vector<int>& touched)
{
  const std::vector<Vec3>& x = this->Mesh.GetPoints();
  const size_t nv = x.size();
  this->Reference.resize(nv, Vec3::Zero());
  this->Tolerance.resize(nv, 0.0);
  this->TetRadius.resize(this->Mesh.GetTetCapacity(), 0.0f);
  this->FaceRadius.resize(this->Mesh.GetTetCapacity(), { 0.0f, 0.0f, 0.0f, 0.0f });
  if (!this->ComputeTolerances)
  {
    // No radii this call: every vertex of a changed test gets tolerance 0
    // (for many of them, simply every vertex).
    if (touched.size() * StarsVersusScan > static_cast<size_t>(this->Mesh.GetNumberOfTets()))
    {
      std::fill(this->Tolerance.begin(), this->Tolerance.end(), 0.0);
      return;
    }
    for (int t : touched)
    {
      for (int v : this->Mesh.GetTet(t))
      {
        this->Tolerance[v] = 0.0;
      }
      for (int f = 0; f < 4; ++f)
      {
        const int u = this->Mesh.GetNeighbour(t, f);
        if (u != Tetrahedralization::NoTet)
        {
          this->Tolerance[this->Mesh.GetTet(u)[this->Mesh.GetNeighbourFace(t, f)]] = 0.0;
        }
      }
    }
    return;
  }
  for (int t : stale)
  {
    this->ComputeRadii(t);
  }
  const std::uint32_t fresh = this->NextStamp();
  const std::uint32_t seen = this->NextStamp();
  for (int v : this->Checked)
  {
    this->VertexMark[v] = fresh;
  }
  // Re-reference every vertex of a changed test: a fresh one (tested this
  // call) starts from no bound; another keeps the ball inside its old one
  // (so its untouched tests stay certified) and is then bounded by the new
  // tests below. Radii are stored as floats: one part in 10⁶ off them
  // covers their rounding.
  constexpr double FloatMargin = 1.0 - 1e-6;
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
  for (int t : touched)
  {
    for (int v : this->Mesh.GetTet(t))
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
  for (int t : touched)
  {
    const Tetrahedron& T = this->Mesh.GetTet(t);
    double bound = FloatMargin * this->TetRadius[t];
    for (int f = 0; f < 4; ++f)
    {
      bound = std::min(bound, FloatMargin * this->FaceRadius[t][f]);
    }
    for (int v : T)
    {
      this->Tolerance[v] = std::min(this->Tolerance[v], bound);
    }
    for (int f = 0; f < 4; ++f)
    {
      const int u = this->Mesh.GetNeighbour(t, f);
      if (u != Tetrahedralization::NoTet && !this->Mesh.IsConstrained(t, f))
      {
        const int q = this->Mesh.GetTet(u)[this->Mesh.GetNeighbourFace(t, f)];
        this->Tolerance[q] = std::min(this->Tolerance[q], FloatMargin * this->FaceRadius[t][f]);
      }
    }
  }
}

void IncrementalTriangulator::RenewAllTolerances()
{
  this->ComputeTolerances = this->Options.certifiedSkip;
  std::vector<int> all;
  for (int t = 0; t < this->Mesh.GetTetCapacity(); ++t)
  {
    if (this->Mesh.IsAlive(t))
    {
      all.push_back(t);
    }
  }
  this->Checked.clear();
  for (int v = 0; v < this->Mesh.GetNumberOfVertices(); ++v)
  {
    this->Checked.push_back(v); // every vertex starts fresh
  }
  this->RenewTolerances(all, all);
  this->Checked.clear();
}

} // namespace odt
