// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtImprover.h
 * @brief The worker of the mesh-improvement stage (odtImproveMesh.h), shared
 *        by odtImproveMesh.cxx (the passes, the operations, the ODT
 *        relaxation) and odtLockedSliverInsertion.cxx (the locked-sliver
 *        insertion). Internal: not installed, not for use elsewhere.
 */
#ifndef odtImprover_h
#define odtImprover_h

#include "odtBoundarySliding.h"
#include "odtCavity.h"
#include "odtImproveMesh.h"
#include "odtImproveQuality.h"
#include "odtTetrahedralization.h"
#include "odtVertexInsertion.h"
#include "odtVertexSmoothing.h"

#include <string>
#include <vector>

namespace odt
{
namespace improver
{

/// Breadth-first depth of the neighbourhood offered to vertex insertion:
/// two face-rings around the bad tetrahedron (some 20-40 tetrahedra), enough
/// for the cavities Stellar reports as useful.
inline constexpr int InsertionDepth = 2;
/// Bad tetrahedra between two progress reports and abort polls (each costs
/// some tens of microseconds).
inline constexpr size_t PollInterval = 256;
/// The steps of the ODT relaxation towards a vertex's energy minimiser: all
/// the way, then half and a quarter (the minimiser assumes frozen weights
/// and circumcentres; a shorter step is often the better one).
inline constexpr double RelaxationSteps[] = { 1.0, 0.5, 0.25 };
/// The progress a pass must make for the next one to run: the worst
/// quality up by more than this (sine units; about 0.06° at 30°) ...
inline constexpr double PassWorstGain = 1e-3;
/// ... or at most this share of the tetrahedra outside the target left.
inline constexpr double PassOutsideShare = 0.98;
/// Attempts per bad tetrahedron and pass (an operation may leave it bad but
/// better, and another then helps).
inline constexpr int AttemptsPerTet = 3;
/// The locked-sliver insertion (InsertAtLockedSlivers): the operations its
/// repair may spend, and the distances from a boundary edge's midpoint, in
/// edge lengths, at which it starts the vertex on the bisector of the edge's
/// interior angle.
inline constexpr int LockedRepairSteps = 40;
/// Vertices the locked-sliver insertion may chain, and the first vertex's
/// starts it follows further (InsertNear's levels and beam).
inline constexpr int LockedInsertionLevels = 3;
inline constexpr int LockedInsertionBeam = 3;
/// The most locked slivers the insertion takes on per objective, worst
/// first (see InsertAtLockedSlivers).
inline constexpr std::size_t LockedSliverLimit = 32;
inline constexpr double LockedBisectorStarts[] = { 0.25, 0.5, 0.87 };

/// The constraining faces of `mesh`: its boundary faces, and the interior
/// faces `interfaces` (region interfaces) that are kept like them.
std::vector<Triangle> Constraints(const TetMesh& mesh, const std::vector<Triangle>& interfaces);

class Improver
{
public:
  Improver(const TetMesh& mesh, const std::vector<double>& density, const DensityField& field,
    const ImproveParameters& parameters, const std::vector<Triangle>& interfaces, Visitor* visitor,
    ImproveOutcome& outcome)
    : P(parameters)
    , Visit(visitor)
    , Out(outcome)
    , Field(field)
    , Threshold(QualityThreshold(parameters.minimumDihedralTarget))
    , BoundaryPoints(mesh.numberOfBoundaryPoints)
  {
    this->Error = this->Mesh.Build(mesh.points, mesh.tets, Constraints(mesh, interfaces));
    if (this->Error.empty() && parameters.boundaryVertexSliding)
    {
      this->Sliding = ClassifyBoundaryVertices(this->Mesh, this->BoundaryPoints);
      for (int v : parameters.fixedVertices)
      {
        if (v >= 0 && v < this->BoundaryPoints)
        {
          this->Sliding[v].kind = MotionConstraint::Fixed;
        }
      }
    }
    this->Rho = density;
    if (this->Rho.size() != mesh.points.size())
    {
      this->Rho.resize(mesh.points.size());
      for (size_t v = 0; v < mesh.points.size(); ++v)
      {
        this->Rho[v] = field.Evaluate(mesh.points[v]);
      }
    }
  }

  /// Empty when the input could be taken as a mesh, else why not.
  const std::string& GetError() const { return this->Error; }

  /// False when aborted.
  bool Run();

  /**
   * The ODT relaxation after the objectives (see the header): each free
   * vertex is offered the minimiser of the energy of its star for the star's
   * connectivity, x* = Σ w_τ |τ| c_τ / Σ w_τ |τ| with w_τ = S_τ + ρ_v (the
   * zero of the gradient (4.6) with the weights frozen), and the points ½ and
   * ¼ of the way there; the first that lowers the star's energy, keeps every
   * tetrahedron positive, keeps those at or above the threshold there and
   * does not lower the star's worst quality is taken. Returns the moves.
   */
  int Relax();

  /// The improved mesh and ρ at its points: the boundary vertices keep
  /// their indices, the free vertices that still have tetrahedra are
  /// renumbered in order.
  TetMesh Result(std::vector<double>& density) const;

private:
  Tetrahedralization Mesh;
  const ImproveParameters& P;
  Visitor* Visit;
  ImproveOutcome& Out;
  const DensityField& Field;
  std::vector<double> Rho; ///< ρ at every vertex, kept up to date as vertices move
  const double Threshold;
  const int BoundaryPoints;
  std::string Error;
  QualityMeasure Measure;
  std::vector<double> Quality; ///< per tetrahedron slot, in the current objective
  std::vector<MotionConstraint> Sliding; ///< per boundary vertex, when sliding

  /// The last objective stopped because a pass made no progress.
  bool Stalled = false;
  /// A vertex added for an insertion that was not kept (isolated), reused
  /// by the next insertion; −1 when none.
  int SpareVertex = -1;

  bool IsBoundaryVertex(int v) const { return v < this->BoundaryPoints; }

public:
  bool GetStalled() const { return this->Stalled; }

private:

  std::vector<int> Star(int v) const
  {
    std::vector<int> star;
    this->Mesh.GetStar(v, star);
    return star;
  }

  std::vector<Tetrahedron> Tuples(const std::vector<int>& slots) const
  {
    std::vector<Tetrahedron> out;
    out.reserve(slots.size());
    for (int t : slots)
    {
      out.push_back(this->Mesh.GetTet(t));
    }
    return out;
  }

  void RecordPass(int objective, int kept);
  /// The mesh's worst quality (this->Measure) and its tetrahedra outside
  /// the dihedral targets, as a pass record.
  ImprovePassRecord Snapshot() const;

  MotionConstraint MotionOf(int v) const
  {
    if (!this->IsBoundaryVertex(v))
    {
      return MotionConstraint{};
    }
    if (!this->Sliding.empty())
    {
      return this->Sliding[v];
    }
    MotionConstraint fixed;
    fixed.kind = MotionConstraint::Fixed;
    fixed.origin = this->Mesh.GetPoint(v);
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


  /// Replaces the tetrahedra `slots` by `tets` if better and valid
  /// (odtCavity.h: ReplaceCavity checks orientations and boundary, and no
  /// vertex but `removedVertex` may be lost).
  bool TryReplace(const std::vector<int>& slots, const std::vector<Tetrahedron>& tets, int removedVertex = -1)
  {
    const QualityProfile after = QualityProfile::Of(this->Mesh.GetPoints(), tets, this->Measure);
    const QualityProfile before = this->ProfileOf(slots);
    return after.Improves(before) && this->Replace(slots, tets, removedVertex);
  }

  /// Replaces the tetrahedra `slots` by `tets` whatever their quality, if
  /// valid (as TryReplace).
  bool Replace(const std::vector<int>& slots, const std::vector<Tetrahedron>& tets, int removedVertex = -1)
  {
    std::vector<int> created;
    const std::vector<Tetrahedron> old = this->Tuples(slots);
    if (LosesVertex(old, tets, removedVertex) || !this->Mesh.ReplaceCavity(slots, tets, &created))
    {
      return false;
    }
    if (this->Journaling)
    {
      JournalEntry e;
      e.removed = old;
      for (int s : slots)
      {
        e.quality.push_back(this->Quality[s]);
      }
      e.created = tets;
      this->Journal.push_back(std::move(e));
    }
    if (this->Quality.size() < static_cast<size_t>(this->Mesh.GetTetCapacity()))
    {
      this->Quality.resize(this->Mesh.GetTetCapacity(), 1.0);
    }
    for (size_t i = 0; i < created.size(); ++i)
    {
      this->Quality[created[i]] = this->Measure(this->Mesh.GetPoints(), tets[i]);
    }
    return true;
  }

  /// Puts vertex v (the spare one, or a new one appended) at p.
  void PlaceVertex(int v, const Vec3& p)
  {
    if (v == this->SpareVertex)
    {
      this->Mesh.SetPoint(v, p);
    }
    else
    {
      this->Mesh.AddVertex(p);
      this->Rho.push_back(0.0);
    }
    this->Rho[v] = this->Field.Evaluate(p);
    this->SpareVertex = -1;
  }

  /// The slots among `candidates` holding the tuples `tets`.
  std::vector<int> SlotsOf(const std::vector<Tetrahedron>& tets, const std::vector<int>& candidates) const
  {
    std::vector<int> slots;
    for (const Tetrahedron& T : tets)
    {
      for (int s : candidates)
      {
        if (this->Mesh.GetTet(s) == T)
        {
          slots.push_back(s);
          break;
        }
      }
    }
    return slots;
  }

  bool ImproveTet(int t);

  bool TryTopological(int t);

  /// Moves v to p if its star gets better (and stays positive).
  bool TryMove(int v, const Vec3& p);

  /// Smooths the free vertices of t, or its sliding boundary vertices.
  bool TrySmoothing(int t, bool boundary);

  bool TryContraction(int t);

  /// The tetrahedra within `depth` face steps of t, breadth first (t first).
  std::vector<int> Neighbourhood(int t, int depth) const
  {
    std::vector<int> slots = { t };
    std::vector<int> steps = { 0 };
    for (size_t i = 0; i < slots.size(); ++i)
    {
      if (steps[i] >= depth)
      {
        continue;
      }
      for (int k = 0; k < 4; ++k)
      {
        const int n = this->Mesh.GetNeighbour(slots[i], k);
        if (n != Tetrahedralization::NoTet && std::find(slots.begin(), slots.end(), n) == slots.end())
        {
          slots.push_back(n);
          steps.push_back(steps[i] + 1);
        }
      }
    }
    return slots;
  }

  bool IsLockedSliver(int t) const;

  /// Whether p is strictly inside the tetrahedron T (exact orientations).
  bool Contains(const Tetrahedron& T, const Vec3& p) const;

  /**
   * Where the locked-sliver insertion starts its vertex besides t's
   * centroid: for each edge of t on the boundary, points on the bisector of
   * the edge's interior angle (between its two boundary faces), at
   * LockedBisectorStarts edge lengths from its midpoint. A vertex there
   * splits the edge's fan in two even halves, where the boundary vertices
   * of the fan split it unevenly (the femur's 77.8° edge: 14°, 12° and 51°).
   */
  std::vector<Vec3> BisectorStarts(int t) const;

  /**
   * One change the locked-sliver insertion may have to undo (Journal, while
   * Journaling): a replacement (the tetrahedra it removed, their qualities,
   * the tetrahedra it made), or a vertex move (`vertex`, its position and
   * density before; `removed` its star then, `quality` the star's qualities
   * before). Tetrahedra are named by their vertices, not their slots: an
   * undone replacement puts tetrahedra back into slots of its own choosing.
   */
  struct JournalEntry
  {
    std::vector<Tetrahedron> removed;
    std::vector<double> quality;
    std::vector<Tetrahedron> created;
    int vertex = -1;
    Vec3 from = Vec3::Zero();
    double densityFrom = 0.0;
  };
  std::vector<JournalEntry> Journal;
  bool Journaling = false;

  /// Where an attempt of the locked-sliver insertion starts (Restore goes
  /// back there): the journal's length and what the journal does not hold.
  struct Mark
  {
    std::size_t journal = 0;
    int spareVertex = -1;
    int vertices = 0;
    ImproveOutcome outcome;
  };

  Mark Save() const
  {
    return { this->Journal.size(), this->SpareVertex, this->Mesh.GetNumberOfVertices(), this->Out };
  }

  /// Undoes the journal back to `mark`, newest first (the vertices an
  /// attempt added stay, isolated: Result drops them).
  void Restore(const Mark& mark);

  /// Records the move of v from `from` (density `densityFrom`), before its
  /// star's qualities `star`/`quality` changed.
  void JournalMove(int v, const Vec3& from, double densityFrom, const std::vector<int>& star)
  {
    JournalEntry e;
    e.vertex = v;
    e.from = from;
    e.densityFrom = densityFrom;
    e.removed = this->Tuples(star);
    for (int s : star)
    {
      e.quality.push_back(this->Quality[s]);
    }
    this->Journal.push_back(std::move(e));
  }

  /// What an attempt changed since `mark`: the worst quality of the
  /// tetrahedra it replaced or reshaped (as they were) and of those in their
  /// place now, the worst of these, and whether the tetrahedron t was among
  /// the former.
  struct Change
  {
    double oldWorst = 2.0, newWorst = 2.0;
    int worstTet = -1;
    bool touches = false;
    std::vector<int> changed; ///< the slots of the new or reshaped tetrahedra
  };

  Change ChangeSince(const Mark& mark, const Tetrahedron& t) const;

  /**
   * Inserts a vertex near t starting at `start` (null: t's centroid), kept
   * whatever its cavity's quality, then improves what changed since
   * `mark` and is below the threshold, worst first, by the usual
   * operations (at most LockedRepairSteps attempts). Returns the change;
   * `touches` false when the insertion could not be made.
   */
  Change InsertAndRepair(int t, const Vec3* start, const Mark& mark);

  /**
   * The locked-sliver insertion: for each tetrahedron whose four vertices
   * are on the boundary, whose smallest dihedral angle is below
   * P.lockedSliverAngle and whose quality is below the threshold (the
   * LockedSliverLimit worst), InsertNear. No single operation can do it: the
   * operations keep only what
   * improves at once, and the fan of a sliver's boundary edge needs a vertex
   * that first makes its cavity worse. False when aborted.
   */
  bool InsertAtLockedSlivers();

  /// The slot of the tetrahedron with the vertices of `tet` (in any order),
  /// or −1.
  int FindTet(const Tetrahedron& tet) const;

  /**
   * InsertAndRepair at t from each start (its centroid, its BisectorStarts),
   * each from the mesh as it was. Where no start brings what changed to the
   * threshold and `levels` > 1, the `beam` best starts are taken again, each
   * followed by InsertNear at the worst tetrahedron it left, with `levels` − 1
   * and a beam of one (more vertices, for a fan the first could not even
   * alone). The best outcome is kept if it replaced t and the worst of what
   * it made beats the worst of what it replaced (so the mesh's worst quality
   * never falls); otherwise the mesh is left as it was. Whether it changed.
   */
  bool InsertNear(int t, int levels, int beam);

  bool TryInsertion(int t);
};

} // namespace improver
} // namespace odt

#endif
