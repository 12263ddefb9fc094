// SPDX-License-Identifier: BSD-3-Clause
// IncrementalTriangulator: the repairs after the flips (odtIncrementalTriangulator.h,
// steps 3 and 4): faces no flip removes, vertices whose move inverts a tet
// (stepwise relocation, local TetGen re-triangulation), point location.
#include "odtIncrementalTriangulator.h"

#include "odtIncrementalTriangulatorConstants.h"
#include "odtPredicates.h"
#include "odtTetGenCall.h"
#include "odtPointInsertion.h"

#include <algorithm>
#include <chrono>
#include <set>

namespace odt
{

using namespace incremental;

namespace
{
/// The union of the stars of the vertices of `region`'s tets, each vertex's
/// star taken once (a vertex is shared by many of the region's tets; a pole
/// of a UV sphere has hundreds of tets in its star).
std::vector<int> GrowRegion(const Tetrahedralization& mesh, const std::vector<int>& region)
{
  std::vector<int> vertices;
  vertices.reserve(4 * region.size());
  for (int u : region)
  {
    for (int w : mesh.GetTet(u))
    {
      vertices.push_back(w);
    }
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  std::vector<int> grown, star;
  for (int w : vertices)
  {
    mesh.GetStar(w, star);
    grown.insert(grown.end(), star.begin(), star.end());
  }
  std::sort(grown.begin(), grown.end());
  grown.erase(std::unique(grown.begin(), grown.end()), grown.end());
  return grown;
}
} // namespace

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
  std::set<std::array<int, 5>> tried5; ///< the five points of faces re-triangulated by this repair
  const auto keep = [&](int t, int f) {
    ++this->Statistics.keptNonDelaunayFaces;
    this->KeptFaces.push_back({ t, f, this->Mesh.GetGeneration(t) });
  };
  for (int round = 0; round <= RepairRounds; ++round)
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
    // flips, not of the domain: their region is re-triangulated, up to
    // RepairRounds times; what is left after that is kept too. Only a face
    // that a flip could still remove (left over by the flip budget) makes
    // the call rebuild: the mesh is never left with one (Validate's check).
    std::vector<std::array<int, 2>> inside;
    bool flippableLeft = false;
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
      // Remembered (DomainStuck) for the calls after: the vertices move a
      // little per call, and on a scan's kept boundary the same five points
      // came back stuck call after call, each time through a forked TetGen
      // (7 in 8 of the run's time on the elephant at 8000 points).
      if (tried5.count(key) > 0)
      {
        this->DomainStuck.insert(key);
      }
      const bool known = this->DomainStuck.count(key) > 0;
      if (round == RepairRounds)
      {
        flippableLeft = flippableLeft || flippable;
        if (!flippable)
        {
          keep(t, f);
        }
      }
      else if (flippable || (locked <= MaxLockedVerticesForRegion && !known))
      {
        inside.push_back({ t, f });
        tried5.insert(key);
      }
      else
      {
        keep(t, f);
      }
    }
    if (flippableLeft)
    {
      return this->FailedRepair();
    }
    if (inside.empty())
    {
      return Outcome::Done;
    }
    if (!this->Options.regionRepair)
    {
      return this->FailedRepair();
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
        done = this->RetriangulateRegion(GrowRegion(this->Mesh, region), -1, Vec3::Zero());
      }
      if (done)
      {
        for (int c : this->TetGenCreated)
        {
          repair.PushTet(c);
        }
      }
      else if (IsFlippable(this->Mesh, t, f))
      {
        return this->FailedRepair();
      }
      else
      {
        // Neither region has a constrained Delaunay triangulation without
        // Steiner points (or TetGen failed on it): the mesh is as before,
        // valid, and the face is kept as the domain's doing.
        keep(t, f);
      }
    }
  }
  return this->FailedRepair(); // not reached: the last round keeps or rebuilds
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
    return this->FailedRepair();
  }
  // The region: v's star, the tets the walk to the target crosses, and the
  // stars of the vertices of the tet containing the target (so the target
  // is inside the region, not on its boundary).
  std::vector<int> region, star;
  this->Mesh.GetStar(v, region);
  int found = LocatePoint(this->Mesh, target, this->Mesh.GetIncidentTet(v), &this->WalkPath);
  if (found == Tetrahedralization::NoTet)
  {
    // The walk left the domain: around a non-convex corner (a scan's kept
    // boundary has them everywhere), or outside. A look at every tet finds
    // the target's tet for less than a rebuild; the region is then v's star
    // and the target's tets, which need not touch (TetGen fills each part).
    // In no tet: the full rebuild tells what is wrong.
    found = ContainingTet(this->Mesh, target, this->Mesh.GetIncidentTet(v));
    if (found == Tetrahedralization::NoTet)
    {
      return this->FailedRepair();
    }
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
    region = GrowRegion(this->Mesh, region);
  }
  return this->FailedRepair();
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

bool IncrementalTriangulator::RequeueKeptFaces(DelaunayRepair& repair)
{
  // A face stuck again in a later call is kept again: once each.
  std::sort(this->KeptFaces.begin(), this->KeptFaces.end());
  this->KeptFaces.erase(std::unique(this->KeptFaces.begin(), this->KeptFaces.end()), this->KeptFaces.end());
  bool any = false;
  size_t n = 0;
  for (const KeptFace& k : this->KeptFaces)
  {
    const int t = k.tet, f = k.face;
    if (!this->Mesh.IsAlive(t) || this->Mesh.GetGeneration(t) != k.generation)
    {
      continue; // gone
    }
    // Flippable first: most kept faces are not, and the exact in-sphere test
    // of a co-spherical face (the torus's planar boundary quads) costs the
    // most; a kept face that has become Delaunay stays listed until its tet
    // goes.
    if (IsFlippable(this->Mesh, t, f))
    {
      if (!IsLocallyDelaunay(this->Mesh, t, f))
      {
        repair.PushTet(t); // kept again by Repair if it is stuck again
        any = true;
      }
      continue;
    }
    this->KeptFaces[n++] = k;
  }
  this->KeptFaces.resize(n);
  return any;
}

bool IncrementalTriangulator::RetriangulateRegion(std::vector<int> region, int moved, const Vec3& target)
{
  if (this->Statistics.regionTimeouts >= MaximumRegionTimeouts)
  {
    ++this->Statistics.regionFailures;
    return false;
  }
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
  TetGenCallLimits limits;
  limits.seconds = RegionTetGenSeconds + RegionTetGenSecondsPerPoint * static_cast<double>(points.size());
  if (!this->RegionWorker)
  {
    this->RegionWorker = std::make_unique<detail::TetGenWorker>();
  }
  limits.worker = this->RegionWorker.get();
  const TriangulationResult cdt = detail::TetGenConstrainedDelaunay(points, faces, onBoundary, nullptr, {}, limits);
  const double seconds = Since(start);
  this->Statistics.tetgenSeconds += seconds;
  this->Statistics.regionWorkerStarts = this->RegionWorker->GetStarts();
  if (cdt.status != TriangulationStatus::Ok || !cdt.steinerPoints.empty())
  {
    ++this->Statistics.regionFailures;
    this->Statistics.regionTimeouts += cdt.status == TriangulationStatus::Failed && seconds >= limits.seconds;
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

} // namespace odt
