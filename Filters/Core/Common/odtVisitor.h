// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtVisitor.h
 * @brief The one interface through which every long-running part of the core
 *        reports progress, records its history and is asked to stop; and the
 *        one vocabulary for why a stage stopped.
 *
 * This is the shape of CGAL Mesh_3's optimisers: a stage is run by a driver,
 * it reports to a visitor and it returns why it stopped. The volume mesher,
 * the boundary remesher and the sizing field all take an odt::Visitor; the
 * VTK layer has one adaptor for it (progress bar, abort button).
 */
#ifndef odtVisitor_h
#define odtVisitor_h

#include <algorithm>

namespace odt
{

/// Why a stage (or a whole run) stopped.
enum class StopReason
{
  Converged,      ///< its criterion is met (gradient tolerance, no sliver left, ...)
  IterationLimit, ///< its iteration or round budget is spent
  Aborted,        ///< the visitor asked it to stop
  Stalled,        ///< no further progress was possible (e.g. the line search failed after a reset)
  Failed          ///< it could not start (e.g. the objective is not finite at the start point)
};

const char* ToString(StopReason reason);

/// One row of a convergence history.
struct IterationRecord
{
  int iteration = 0; ///< counted over the whole run; 0 is the initial state
  /// 0 for the initial local phase (and AVV); 1..M for the annealing rounds;
  /// M + 1 for the final L-BFGS iterations of GlobalODT.
  int round = 0;
  double energy = 0.0;
  double gradientNorm = 0.0;
  int connectivityChanges = 0; ///< vertices whose incident tets changed since the previous row
  /// Rows of an annealing round: whether the round's result was accepted.
  /// Other rows: true.
  bool accepted = true;
  double seconds = 0.0; ///< since the start of the run
  /// Full rebuilds of the triangulation so far, the first build not counted
  /// (FullRebuilds; 0 without the incremental triangulator).
  long rebuilds = 0;
};

/// Progress, history and abort: every method has a do-nothing default.
class Visitor
{
public:
  virtual ~Visitor() = default;
  /// `fraction` in [0, 1] of the whole run; `stage` names what runs now.
  virtual void OnProgress(double /*fraction*/, const char* /*stage*/) {}
  /// One iteration of an optimiser ended.
  virtual void OnIteration(const IterationRecord& /*record*/) {}
  /// Polled between iterations (and inside long loops); true stops the run
  /// at the next safe point with StopReason::Aborted.
  virtual bool ShouldAbort() { return false; }
};

/**
 * A visitor for one part of a longer run: maps its progress [0, 1] into
 * [start, start + share] of `parent` and forwards everything else. `parent`
 * may be null (then nothing is reported and nothing aborts).
 */
class PartVisitor : public Visitor
{
public:
  PartVisitor(Visitor* parent, double start, double share)
    : Parent(parent)
    , Start(start)
    , Share(share)
  {
  }
  void OnProgress(double fraction, const char* stage) override
  {
    if (this->Parent)
    {
      this->Parent->OnProgress(this->Start + this->Share * std::clamp(fraction, 0.0, 1.0), stage);
    }
  }
  void OnIteration(const IterationRecord& record) override
  {
    if (this->Parent)
    {
      this->Parent->OnIteration(record);
    }
  }
  bool ShouldAbort() override { return this->Parent && this->Parent->ShouldAbort(); }

private:
  Visitor* Parent;
  double Start, Share;
};

} // namespace odt

#endif
