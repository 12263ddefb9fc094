// SPDX-License-Identifier: BSD-3-Clause
#include "odtMesher.h"

#include "odtIncrementalTriangulator.h"
#include "odtMemory.h"
#include "odtOptimizationState.h"
#include "odtRegions.h"
#include "odtSampler.h"
#include "odtShapeSizing.h"
#include "odtSliverPerturbation.h"
#include "odtStages.h"
#include "odtSurfaceComponents.h"
#include "odtThreads.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>

namespace odt
{

const char* ToString(Optimizer optimizer)
{
  switch (optimizer)
  {
    case Optimizer::AVV:
      return "AVV";
    case Optimizer::LBFGS:
      return "LBFGS";
    case Optimizer::GlobalODT:
      return "GlobalODT";
  }
  return "unknown";
}

const ParameterTable<MesherParameters>& MesherParameterTable()
{
  using P = MesherParameters;
  using K = ParameterKind;
  using R = ParameterRange;
  static const ParameterTable<P> table = {
    MakeChoice(&P::optimizer, "Optimizer", "--optimizer",
      { { "AVV", "avv" }, { "LBFGS", "lbfgs" }, { "GlobalODT", "global" } },
      "global: L-BFGS + simulated annealing; lbfgs: local L-BFGS only; avv: the AVV baseline"),
    MakeParameter(&P::numberOfInteriorPoints, "NumberOfInteriorPoints", "--points", K::Integer, R::AtLeast(0),
      "number of interior points"),
    MakeParameter(&P::maxIterations, "MaxIterations", "--max-iterations", K::Integer, R::AtLeast(0),
      "iterations of the local phase"),
    MakeParameter(&P::gradientTolerance, "GradientTolerance", "--tolerance", K::Real, R::Closed(0, 1),
      "relative gradient tolerance of L-BFGS"),
    MakeParameter(&P::randomSeed, "RandomSeed", "--seed", K::Integer, R::Closed(0, 2147483647),
      "random seed (the same seed gives the same mesh)"),
    MakeParameter(&P::lbfgsMemory, "LBFGSMemory", "", K::Integer, R::Closed(1, 100), "L-BFGS correction pairs"),
    MakeParameter(&P::globalRounds, "GlobalRounds", "--rounds", K::Integer, R::AtLeast(0),
      "global: number of annealing rounds"),
    MakeParameter(&P::iterationsPerRound, "IterationsPerRound", "", K::Integer, R::AtLeast(1),
      "global: L-BFGS iterations per round"),
    MakeParameter(&P::finalIterations, "FinalIterations", "", K::Integer, R::AtLeast(0),
      "global: L-BFGS iterations after the last round"),
    MakeParameter(&P::perturbationScale, "PerturbationScale", "", K::Real, R::AboveUpTo(0, 1),
      "global: largest random move, a fraction of the mean edge length"),
    MakeParameter(&P::temperature, "Temperature", "", K::Real, R::AtLeast(0),
      "global: initial temperature relative to the first local minimum's energy"),
    MakeParameter(&P::coolingFactor, "CoolingFactor", "", K::Real, R::AboveUpTo(0, 1),
      "global: temperature factor after a rejected round"),
    MakeFlag(&P::sliverPerturbation, "SliverPerturbation", "", "--no-sliver-perturbation",
      "the sliver perturbation post-process (--no-sliver-perturbation skips it)"),
    MakeParameter(&P::sliverAngleBound, "SliverAngleBound", "--sliver-bound", K::Real, R::AboveUpTo(0, 60),
      "sliver perturbation angle bound, degrees"),
    MakeParameter(&P::sliverRounds, "SliverRounds", "", K::Integer, R::AtLeast(0),
      "round budget of the sliver perturbation"),
    MakeParameter(&P::numberOfThreads, "NumberOfThreads", "--threads", K::Integer, R::Closed(0, 1024),
      "threads (0: all cores); the mesh does not depend on it"),
    MakeFlag(&P::qualityImprovement, "QualityImprovement", "--improve", "--no-improve",
      "the mesh improvement after ODT: flips, smoothing, insertion, contraction towards the dihedral targets"),
    MakeNested(&P::improvement, ImproveParameterTable()[0]),
    MakeNested(&P::improvement, ImproveParameterTable()[1]),
    MakeNested(&P::improvement, ImproveParameterTable()[2]),
    MakeFlag(&P::boundaryVertexSliding, "BoundaryVertexSliding", "", "",
      "with the boundary remeshed: the improvement may slide boundary vertices in their face or feature line"),
    MakeFlag(&P::remeshBoundary, "RemeshBoundary", "--remesh-boundary", "--keep-boundary",
      "remesh the surface first (near-equilateral triangles following the density, sharp edges kept); "
      "--keep-boundary keeps the input triangles as the mesh's boundary"),
    MakeParameter(&P::numberOfSurfacePoints, "NumberOfSurfacePoints", "--surface-points", K::Integer, R::AtLeast(0),
      "boundary vertices of the remeshed surface (0: matched to --points or --edge-length)"),
    MakeParameter(&P::featureAngle, "FeatureAngle", "--feature-angle", K::Real, R::Closed(0, 180),
      "sharp-edge angle of the boundary remeshing, degrees"),
    MakeParameter(&P::targetEdgeLength, "TargetEdgeLength", "--edge-length", K::Real, R::AtLeast(0),
      "edge length where the density is largest, in the input's units, instead of --points (0: use --points)"),
    MakeParameter(&P::maximumEdgeLength, "MaximumEdgeLength", "--max-edge-length", K::Real, R::AtLeast(0),
      "cap of the edge length where the density is low, in the input's units (0: none)"),
    MakeParameter(&P::densityGradation, "DensityGradation", "--density-gradation", K::Real, R::AtLeast(0),
      "how fast the edge length may grow away from small sizes (neighbouring edges differ by about 1 + this "
      "at most); the density is raised where it falls faster (0: the density as given)"),
    MakeParameter(&P::densityFloor, "DensityFloor", "", K::Real, R::Closed(MinimumDensityFloor, 1),
      "lower bound of the density, relative to its maximum"),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[0]),
    MakeNested(&P::surfaceRepair, SurfaceRepairParameterTable()[1]),
    MakeParameter(&P::maximumMemory, "MaximumMemory", "--max-memory", K::Real, R::AtLeast(0), "memory limit in MB: a run whose estimated peak is larger is refused (0: the memory available now)"),
  };
  return table;
}

std::string MesherParameters::check() const
{
  if (std::string why = CheckRanges(MesherParameterTable(), *this); !why.empty())
  {
    return why;
  }
  if (!(this->initialStepFraction > 0.0 && this->initialStepFraction <= 1.0))
  {
    return "the initial step fraction must be in (0, 1]";
  }
  SliverParameters sliver;
  sliver.angleBound = this->sliverAngleBound;
  sliver.maxRounds = this->sliverRounds;
  if (std::string why = sliver.check(); !why.empty())
  {
    return why;
  }
  if (std::string why = this->surfaceRepair.check(); !why.empty())
  {
    return why;
  }
  return this->improvement.check();
}

namespace
{

using Clock = std::chrono::steady_clock;

/// Measures the time spent in the wrapped triangulator.
class TimedTriangulator : public Triangulator
{
public:
  explicit TimedTriangulator(Triangulator& inner)
    : Inner(inner)
  {
  }
  IncrementalTriangulator* GetIncremental() override { return this->Inner.GetIncremental(); }
  TriangulationResult Triangulate(const std::vector<Vec3>& points) override
  {
    const auto start = Clock::now();
    TriangulationResult r = this->Inner.Triangulate(points);
    this->Seconds += std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  }
  double Seconds = 0.0;

private:
  Triangulator& Inner;
};

double DomainVolume(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets)
{
  double v = 0.0;
  for (const Tetrahedron& t : tets)
  {
    v += SignedVolume(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  return v;
}

/// Shares of the progress bar: the boundary CDT and the sampling before
/// the stages, the output after them.
constexpr double InitialisationShare = 0.05;
constexpr double FinalisationShare = 0.0;

/// Samplings tried before an untriangulable start is an error, and the
/// sampler's relative clearance of each (the first is the sampler's default):
/// a configuration TetGen cannot triangulate is sampled again, farther from
/// the boundary and without TetGen's Steiner points.
constexpr int MaximumSamplings = 4;
constexpr double MaximumThicknessFraction = 0.2; // SamplerParameters' range
/// Factor on the sampler's margin and thickness fraction of each attempt.
constexpr double ResamplingClearance[MaximumSamplings] = { 1.0, 2.0, 4.0, 8.0 };

/// The boundary's constrained Delaunay tetrahedralisation, the domain the
/// interior points are sampled in.
struct Domain
{
  std::vector<Vec3> points; ///< the boundary's, then TetGen's Steiner points
  std::vector<Tetrahedron> tets;
  std::vector<Vec3> steinerPoints;
  double volume = 0.0;
};

/// Initialisation, first part: the boundary's CDT; false (with Result.error
/// set, or stopReason Aborted) on failure.
bool TetrahedraliseBoundary(OptimizationState& state, Visitor* visitor, Domain& domain)
{
  const SurfaceMesh& boundary = state.Boundary;
  PartVisitor progress(visitor, 0.0, InitialisationShare);
  progress.OnProgress(0.0, "boundary CDT");
  TriangulationResult cdt = state.Tri.Triangulate(boundary.points);
  if (cdt.status == TriangulationStatus::Stopped)
  {
    state.Result.stopReason = StopReason::Aborted;
    return false;
  }
  if (cdt.status != TriangulationStatus::Ok)
  {
    state.Result.error = "constrained Delaunay tetrahedralisation of the boundary failed: " + cdt.message;
    return false;
  }
  domain.points = boundary.points;
  domain.points.insert(domain.points.end(), cdt.steinerPoints.begin(), cdt.steinerPoints.end());
  domain.tets = std::move(cdt.tets);
  domain.steinerPoints = std::move(cdt.steinerPoints);
  domain.volume = DomainVolume(domain.points, domain.tets);
  if (!(domain.volume > 0.0))
  {
    state.Result.error = "the boundary encloses no volume";
    return false;
  }
  return true;
}

/// Initialisation, second part: sampling number `attempt` (0 first) of the
/// interior points into state.X; false (with Result.error set, or
/// stopReason Aborted) on failure.
bool Sample(OptimizationState& state, Visitor* visitor, const Domain& domain, int attempt)
{
  const int nb = state.NumberOfBoundaryPoints();
  PartVisitor progress(visitor, 0.0, InitialisationShare);
  progress.OnProgress(0.4, "sampling");
  SamplerParameters sampler;
  const double factor = ResamplingClearance[std::min(attempt, MaximumSamplings - 1)];
  sampler.margin = factor * state.Guard.GetMargin();
  sampler.thicknessFraction = std::min(MaximumThicknessFraction, factor * sampler.thicknessFraction);
  // TetGen's own Steiner points closer to the boundary than a sample may be
  // would be refused as free points: left out (TetGen adds what it needs
  // again, and the optimiser absorbs it).
  std::vector<Vec3> freePoints;
  if (attempt == 0)
  {
    for (const Vec3& s : domain.steinerPoints)
    {
      if (state.Guard.DistanceToBoundary(s, sampler.minimumClearance) >= sampler.minimumClearance)
      {
        freePoints.push_back(s);
      }
    }
  }
  state.Result.steinerPoints = static_cast<int>(freePoints.size());
  const BoundaryGuard& guard = state.Guard;
  // The shape's density draws from its own (odtShapeSizing.h).
  const auto* shaped = dynamic_cast<const SampledDensity*>(&state.Density);
  const SampleResult samples = SampleInteriorPoints(domain.points, domain.tets,
    shaped ? shaped->SamplingDensity() : state.Density,
    state.Parameters.numberOfInteriorPoints, state.Rng, sampler,
    [&guard](const Vec3& p, double within) { return guard.DistanceToBoundary(p, within); }, [&](double fraction) {
      progress.OnProgress(0.4 + 0.6 * fraction, "sampling");
      return !state.Aborted();
    });
  // The sampler polls every few thousand candidates: a small sample is
  // polled once more when it is done.
  if (samples.aborted || state.Aborted())
  {
    state.Result.stopReason = StopReason::Aborted;
    return false;
  }
  if (!samples.error.empty())
  {
    state.Result.error = samples.error;
    return false;
  }
  freePoints.insert(freePoints.end(), samples.points.begin(), samples.points.end());
  state.X = ODTEnergy::Pack(freePoints);
  state.Spacing = std::cbrt(domain.volume / static_cast<double>(nb + freePoints.size()));
  return true;
}

/// Initialisation from given free points: X is `start.freePoints`.
bool InitialiseFrom(OptimizationState& state, const GivenStart& start)
{
  if (!(start.volume > 0.0))
  {
    state.Result.error = "the domain has no volume";
    return false;
  }
  state.X = ODTEnergy::Pack(start.freePoints);
  const double vertices = static_cast<double>(state.NumberOfBoundaryPoints() + start.freePoints.size());
  state.Spacing = std::cbrt(start.volume / vertices);
  return true;
}

/// The stage list of a run: the optimiser's vertex stages, then the mesh
/// stages.
std::vector<std::unique_ptr<Stage>> BuildStages(const MesherParameters& P)
{
  std::vector<std::unique_ptr<Stage>> stages;
  switch (P.optimizer)
  {
    case Optimizer::LBFGS:
      stages.push_back(std::make_unique<LocalODTStage>("local ODT (L-BFGS)", P.maxIterations, 0, P.maxIterations));
      break;
    case Optimizer::AVV:
      stages.push_back(std::make_unique<AVVStage>(P.maxIterations));
      break;
    case Optimizer::GlobalODT:
      // The local phase usually converges well within its budget: its
      // progress share counts half of it.
      stages.push_back(
        std::make_unique<LocalODTStage>("local ODT (L-BFGS)", P.maxIterations, 0, P.maxIterations / 2));
      stages.push_back(std::make_unique<AnnealingStage>(P));
      if (P.finalIterations > 0)
      {
        stages.push_back(std::make_unique<LocalODTStage>(
          "global ODT (final L-BFGS)", P.finalIterations, P.globalRounds + 1, P.finalIterations));
      }
      break;
  }
  if (P.sliverPerturbation)
  {
    stages.push_back(std::make_unique<SliverPerturbationStage>(P.sliverRounds));
  }
  if (P.qualityImprovement)
  {
    stages.push_back(std::make_unique<ImprovementStage>(P.improvement));
  }
  return stages;
}

/// Runs the stages in order: the vertex stages until one aborts or fails,
/// then the mesh on which the mesh stages run. Returns false (with
/// Result.error set) when the first vertex stage could not start.
bool RunStages(OptimizationState& state, const std::vector<std::unique_ptr<Stage>>& stages)
{
  MesherResult& result = state.Result;
  // Each stage gets the part of what is left of the bar that its planned
  // iterations are of all the remaining stages': a stage that ends early
  // (converged) hands its unused part on instead of making the bar jump.
  const double end = 1.0 - FinalisationShare;
  double start = InitialisationShare;
  StageOutcome outcome;
  bool frozen = false;
  for (size_t i = 0; i < stages.size(); ++i)
  {
    Stage& stage = *stages[i];
    if (stage.IsMeshStage() && !frozen)
    {
      state.FreezeMesh();
      frozen = true;
    }
    double remaining = 0.0;
    for (size_t j = i; j < stages.size(); ++j)
    {
      remaining += std::max(1, stages[j]->PlannedIterations());
    }
    const double share = (end - start) * std::max(1, stage.PlannedIterations()) / remaining;
    state.BeginStage(stage.Name(), start, share, stage.PlannedIterations());
    const double stageStart = state.Elapsed();
    const StageOutcome previous = outcome;
    outcome = stage.Run(state, previous);
    start = std::max(start, state.ProgressReached());
    result.stages.push_back({ stage.Name(), outcome.reason, outcome.iterations, state.Elapsed() - stageStart });
    if (outcome.reason == StopReason::Failed && !stage.IsMeshStage())
    {
      if (i == 0)
      {
        result.error =
          "the initial configuration could not be triangulated: " + state.Energy.GetLastTriangulation().message;
        return false;
      }
      // A later vertex stage could not start from the state it was given
      // (X is unchanged): keep that state, as its own result.
      Eigen::VectorXd grad;
      outcome.energy = state.Energy(state.X, grad);
      outcome.gradientNorm = grad.norm();
      outcome.reason = StopReason::IterationLimit;
    }
    if (!stage.IsMeshStage())
    {
      result.stopReason = outcome.reason;
      result.energy = result.optimizerEnergy = outcome.energy;
      result.finalGradientNorm = outcome.gradientNorm;
    }
    else
    {
      result.energy = outcome.energy;
      if (outcome.reason == StopReason::Aborted)
      {
        result.stopReason = StopReason::Aborted;
      }
    }
    if (outcome.reason == StopReason::Aborted)
    {
      break;
    }
  }
  if (!frozen)
  {
    state.FreezeMesh();
  }
  return true;
}

/// One run of the driver: sampled free points (`start` null) or given ones.
void Run(const SurfaceMesh& boundary, const GivenStart* start, const DensityField& density,
  const MesherParameters& parameters, MesherResult& result, Visitor* visitor, Triangulator* userTriangulator)
{
  const std::string why = parameters.check();
  if (!why.empty())
  {
    result.error = why;
    return;
  }
  const int nb = static_cast<int>(boundary.points.size());
  if (nb < 4 || boundary.triangles.size() < 4)
  {
    result.error = "the boundary needs at least 4 points and 4 triangles";
    return;
  }
  const SurfaceNesting nesting = AnalyseNesting(boundary);
  if (!nesting.error.empty())
  {
    result.error = nesting.error;
    return;
  }
  const int interior = start ? static_cast<int>(start->freePoints.size()) : parameters.numberOfInteriorPoints;
  result.error = CheckMemory(EstimateMesherMemory(nb, interior), parameters.maximumMemory,
    "a mesh of " + std::to_string(nb) + " boundary and " + std::to_string(interior) + " interior points");
  if (!result.error.empty())
  {
    return;
  }
  std::unique_ptr<Triangulator> ownTriangulator;
  if (!userTriangulator)
  {
    ownTriangulator = std::make_unique<IncrementalTriangulator>(
      boundary.triangles, nb, IncrementalTriangulatorOptions(), nesting.HolePoints());
    // The boundary's CDT (TetGen, in its child process) stops on abort.
    ownTriangulator->SetKeepGoing([visitor]() { return !(visitor && visitor->ShouldAbort()); });
    userTriangulator = ownTriangulator.get();
  }
  // One pool for the run: the energy and the triangulation tests (an
  // incremental triangulator the caller set up with its own pool keeps it).
  ThreadPool pool(parameters.numberOfThreads);
  IncrementalTriangulator* incremental = userTriangulator->GetIncremental();
  const bool lendPool = incremental && !incremental->GetThreadPool();
  if (lendPool)
  {
    incremental->SetThreadPool(&pool);
  }
  struct ReturnPool
  {
    IncrementalTriangulator* triangulator;
    ~ReturnPool()
    {
      if (triangulator)
      {
        triangulator->SetThreadPool(nullptr);
      }
    }
  } returnPool{ lendPool ? incremental : nullptr };
  TimedTriangulator triangulator(*userTriangulator);
  OptimizationState state(boundary, density, parameters, result, visitor, triangulator);
  state.Energy.SetThreadPool(&pool);
  const std::vector<std::unique_ptr<Stage>> stages = BuildStages(parameters);
  bool meshed = false;
  if (start)
  {
    meshed = InitialiseFrom(state, *start) && RunStages(state, stages);
  }
  else
  {
    Domain domain;
    if (!TetrahedraliseBoundary(state, visitor, domain))
    {
      result.triangulationSeconds = triangulator.Seconds;
      return;
    }
    for (int attempt = 0; attempt < MaximumSamplings && !meshed; ++attempt)
    {
      if (attempt > 0)
      {
        // RunStages failed at the very first evaluation: nothing was
        // recorded but that stage's entry and the error.
        result.error.clear();
        result.stages.clear();
        result.resamplings = attempt;
      }
      if (!Sample(state, visitor, domain, attempt))
      {
        result.triangulationSeconds = triangulator.Seconds;
        return;
      }
      meshed = RunStages(state, stages);
    }
  }
  if (!meshed)
  {
    if (!start)
    {
      result.error = "no sampling of the interior points could be tetrahedralised with the boundary (" +
        std::to_string(MaximumSamplings) + " tried, each farther from the boundary); the last failure: " +
        state.Energy.GetLastTriangulation().message;
    }
  }
  else
  {
    result.iterations = state.Iteration;
    result.delaunay = IsConstrainedDelaunay(state.Mesh, boundary.triangles);
    result.mesh = std::move(state.Mesh);
    result.density = std::move(state.PointDensity);
    result.regions = LabelRegions(result.mesh.tets, boundary.triangles, nesting.RegionOfTriangles());
    result.numberOfRegions = nesting.regions;
    result.seconds = state.Elapsed();
    if (visitor)
    {
      visitor->OnProgress(1.0, "done");
    }
  }
  result.triangulationSeconds = triangulator.Seconds;
  if (incremental)
  {
    result.relocation = incremental->GetStatistics();
  }
}

/// Run, with every exception turned into result.error.
void GuardedRun(const SurfaceMesh& boundary, const GivenStart* start, const DensityField& density,
  const MesherParameters& parameters, MesherResult& result, Visitor* visitor, Triangulator* triangulator)
{
  result = MesherResult();
  try
  {
    Run(boundary, start, density, parameters, result, visitor, triangulator);
  }
  catch (const std::bad_alloc&)
  {
    result = MesherResult();
    result.error = "out of memory";
  }
  catch (const std::exception& e)
  {
    result = MesherResult();
    result.error = std::string("internal error: ") + e.what();
  }
  if (!result.error.empty())
  {
    result.mesh = TetMesh();
    result.density.clear();
  }
}

} // namespace

void GenerateMesh(const SurfaceMesh& boundary, const DensityField& density, const MesherParameters& parameters,
  MesherResult& result, Visitor* visitor, Triangulator* triangulator)
{
  GuardedRun(boundary, nullptr, density, parameters, result, visitor, triangulator);
}

void GenerateMeshFrom(const SurfaceMesh& constraints, const GivenStart& start, const DensityField& density,
  const MesherParameters& parameters, MesherResult& result, Visitor* visitor, Triangulator* triangulator)
{
  GuardedRun(constraints, &start, density, parameters, result, visitor, triangulator);
}

} // namespace odt
