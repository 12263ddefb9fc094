// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtOptimizationState.h
 * @brief What the stages of the volume optimisation share, and the services
 *        they all use: one L-BFGS run, one history row, progress and abort.
 *
 * The stages (odtStages.h) are small policies; this is the state they act
 * on: the free vertices X (packed xyz), the ODT energy on the current
 * triangulation of boundary + X, the boundary guard that keeps trial points
 * inside, the run's random source (one sequence for sampling, perturbation
 * and acceptance, so a seed fixes the whole run), the history, and the
 * result's counters. After the vertex optimisation the driver freezes the
 * energy's triangulation into `mesh`, on which the mesh stages (sliver
 * perturbation, improvement) run.
 */
#ifndef odtOptimizationState_h
#define odtOptimizationState_h

#include "odtBoundaryGuard.h"
#include "odtEnergy.h"
#include "odtLBFGS.h"
#include "odtMesher.h"
#include "odtRandom.h"
#include "odtVisitor.h"

#include <Eigen/Core>

#include <chrono>
#include <cstdint>
#include <vector>

namespace odt
{

class OptimizationState
{
public:
  OptimizationState(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
    MesherResult& result, Visitor* visitor, Triangulator& triangulator);

  const SurfaceMesh& Boundary;
  const DensityField& Density;
  const MesherParameters& Parameters;
  MesherResult& Result;
  Triangulator& Tri;
  const BoundaryGuard Guard; ///< margins capped at the domain's local thickness
  ODTEnergy Energy;
  Random Rng;

  /// The free vertices (packed xyz), the variables of the vertex stages.
  Eigen::VectorXd X;
  /// Mean vertex spacing (V/N)^(1/3) of the initial configuration.
  double Spacing = 0.0;
  /// The first gradient norm of the run: every gradient tolerance is
  /// relative to it.
  double ReferenceGradient = 0.0;
  /// Iterations counted over the whole run (the history's Iteration column).
  int Iteration = 0;

  /// The mesh the mesh stages work on, and ρ at its points (FreezeMesh).
  TetMesh Mesh;
  std::vector<double> PointDensity;

  int NumberOfBoundaryPoints() const { return static_cast<int>(this->Boundary.points.size()); }
  double Elapsed() const;
  bool Aborted();

  /// The stage that runs now: its name (progress text) and the part
  /// [start, start + share] of the whole run's progress it covers, spread
  /// over `plannedIterations` iterations.
  void BeginStage(const char* name, double start, double share, int plannedIterations);
  /// Progress within the current stage, `done` of its planned iterations.
  void Progress(double done);
  /// The overall progress last reported (where the next stage starts, so
  /// that a stage that ends early makes no jump).
  double ProgressReached() const { return this->Reached; }

  /// Appends a history row for the objective's current state (and reports
  /// it to the visitor and the progress bar).
  void Record(double energy, double gradientNorm, int round);

  /// Folds the Steiner points of the last triangulation into X; false if
  /// there were none.
  bool AbsorbSteinerPoints();

  /// L-BFGS for at most `iterations` iterations from X (restarted after
  /// Steiner points are absorbed). The tolerance is relative to the first
  /// gradient norm of the run. Rows get `round`; the start point is recorded
  /// when `recordStart`.
  LBFGSOutcome RunLBFGS(int iterations, int round, bool recordStart);

  /// Freezes the energy's last triangulation, points and density into Mesh
  /// and PointDensity.
  void FreezeMesh();

private:
  Visitor* Visit;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();
  const char* StageName = "";
  double StageStart = 0.0, StageShare = 1.0, Reached = 0.0;
  int StagePlanned = 1;
  int StageFirstIteration = 0;
  std::vector<std::uint64_t> Rings;
};

/**
 * A mesh stage's view of the run's visitor: the stage's own progress
 * fraction [0, 1] drives its share of the progress bar, aborts come from the
 * run.
 */
class StageVisitor : public Visitor
{
public:
  StageVisitor(OptimizationState& state, int plannedIterations)
    : State(state)
    , Planned(plannedIterations)
  {
  }
  void OnProgress(double fraction, const char*) override { this->State.Progress(fraction * this->Planned); }
  bool ShouldAbort() override { return this->State.Aborted(); }

private:
  OptimizationState& State;
  int Planned;
};

} // namespace odt

#endif
