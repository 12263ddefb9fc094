// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtStageProperties.h
 * @brief Private to the ODT filters: the properties of the driver's stages
 *        that vtkODTMesher and vtkODTMeshOptimizer both have (the same
 *        names, defaults and ranges: odt::MesherParameters'), mapped to and
 *        from the core's struct in one place.
 *
 * Templates on the filter class, since the two filters share the property
 * names but no base class (their inputs differ).
 */
#ifndef odtStageProperties_h
#define odtStageProperties_h

#include "odtMesher.h"

#include <algorithm>
#include <cstdint>
#include <string>

namespace odt
{
namespace vtkadaptors
{

/// The filter's stage properties into `p` (the rest of `p` is left).
template <class Filter>
void ReadStageProperties(Filter* self, MesherParameters& p)
{
  p.optimizer = static_cast<Optimizer>(self->GetOptimizer());
  p.maxIterations = self->GetMaxIterations();
  p.gradientTolerance = self->GetGradientTolerance();
  // A negative seed is refused (UnrepresentableStageValue), not wrapped.
  p.randomSeed = static_cast<std::uint64_t>(std::max(0, self->GetRandomSeed()));
  p.lbfgsMemory = self->GetLBFGSMemory();
  p.numberOfThreads = self->GetNumberOfThreads();
  p.globalRounds = self->GetGlobalRounds();
  p.iterationsPerRound = self->GetIterationsPerRound();
  p.finalIterations = self->GetFinalIterations();
  p.perturbationScale = self->GetPerturbationScale();
  p.temperature = self->GetTemperature();
  p.coolingFactor = self->GetCoolingFactor();
  p.sliverPerturbation = self->GetSliverPerturbation();
  p.sliverAngleBound = self->GetSliverAngleBound();
  p.sliverRounds = self->GetSliverRounds();
  p.densityFloor = self->GetDensityFloor();
  p.maximumMemory = self->GetMaximumMemory();
  p.qualityImprovement = self->GetQualityImprovement();
  p.improvement.minimumDihedralTarget = self->GetMinimumDihedralTarget();
  p.improvement.maximumDihedralTarget = self->GetMaximumDihedralTarget();
  p.improvement.passes = self->GetImprovementPasses();
}

/// `p`'s stage parameters as the filter's properties.
template <class Filter>
void WriteStageProperties(Filter* self, const MesherParameters& p)
{
  self->SetOptimizer(static_cast<int>(p.optimizer));
  self->SetMaxIterations(p.maxIterations);
  self->SetGradientTolerance(p.gradientTolerance);
  self->SetRandomSeed(static_cast<int>(p.randomSeed));
  self->SetLBFGSMemory(p.lbfgsMemory);
  self->SetNumberOfThreads(p.numberOfThreads);
  self->SetGlobalRounds(p.globalRounds);
  self->SetIterationsPerRound(p.iterationsPerRound);
  self->SetFinalIterations(p.finalIterations);
  self->SetPerturbationScale(p.perturbationScale);
  self->SetTemperature(p.temperature);
  self->SetCoolingFactor(p.coolingFactor);
  self->SetSliverPerturbation(p.sliverPerturbation);
  self->SetSliverAngleBound(p.sliverAngleBound);
  self->SetSliverRounds(p.sliverRounds);
  self->SetDensityFloor(p.densityFloor);
  self->SetMaximumMemory(p.maximumMemory);
  self->SetQualityImprovement(p.qualityImprovement);
  self->SetMinimumDihedralTarget(p.improvement.minimumDihedralTarget);
  self->SetMaximumDihedralTarget(p.improvement.maximumDihedralTarget);
  self->SetImprovementPasses(p.improvement.passes);
}

/// A property value ReadStageProperties cannot carry over as it is (an
/// optimiser out of the enumeration, a negative seed), else empty.
template <class Filter>
std::string UnrepresentableStageValue(Filter* self)
{
  if (self->GetOptimizer() < Filter::AVV || self->GetOptimizer() > Filter::GLOBAL_ODT)
  {
    return "Optimizer must be 0 (AVV), 1 (LBFGS) or 2 (GlobalODT), got " + std::to_string(self->GetOptimizer());
  }
  if (self->GetRandomSeed() < 0)
  {
    return "RandomSeed must be non-negative, got " + std::to_string(self->GetRandomSeed());
  }
  return {};
}

/// The stage properties for PrintSelf.
template <class Filter>
void PrintStageProperties(Filter* self, std::ostream& os, const char* indent)
{
  const int o = self->GetOptimizer();
  os << indent << "Optimizer: " << (o == Filter::AVV ? "AVV" : o == Filter::LBFGS ? "LBFGS" : "GlobalODT") << "\n";
  os << indent << "MaxIterations: " << self->GetMaxIterations() << "\n";
  os << indent << "GradientTolerance: " << self->GetGradientTolerance() << "\n";
  os << indent << "RandomSeed: " << self->GetRandomSeed() << "\n";
  os << indent << "LBFGSMemory: " << self->GetLBFGSMemory() << "\n";
  os << indent << "NumberOfThreads: " << self->GetNumberOfThreads() << "\n";
  os << indent << "GlobalRounds: " << self->GetGlobalRounds() << "\n";
  os << indent << "IterationsPerRound: " << self->GetIterationsPerRound() << "\n";
  os << indent << "FinalIterations: " << self->GetFinalIterations() << "\n";
  os << indent << "PerturbationScale: " << self->GetPerturbationScale() << "\n";
  os << indent << "Temperature: " << self->GetTemperature() << "\n";
  os << indent << "CoolingFactor: " << self->GetCoolingFactor() << "\n";
  os << indent << "SliverPerturbation: " << (self->GetSliverPerturbation() ? "On" : "Off") << "\n";
  os << indent << "SliverAngleBound: " << self->GetSliverAngleBound() << "\n";
  os << indent << "SliverRounds: " << self->GetSliverRounds() << "\n";
  os << indent << "DensityFloor: " << self->GetDensityFloor() << "\n";
  os << indent << "MaximumMemory: " << self->GetMaximumMemory()
     << (self->GetMaximumMemory() > 0 ? " MB" : " (the memory available)") << "\n";
  os << indent << "QualityImprovement: " << (self->GetQualityImprovement() ? "On" : "Off") << "\n";
  os << indent << "MinimumDihedralTarget: " << self->GetMinimumDihedralTarget() << "\n";
  os << indent << "MaximumDihedralTarget: " << self->GetMaximumDihedralTarget() << "\n";
  os << indent << "ImprovementPasses: " << self->GetImprovementPasses() << "\n";
}

} // namespace vtkadaptors
} // namespace odt

#endif
