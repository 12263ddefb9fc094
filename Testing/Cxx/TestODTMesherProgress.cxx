// SPDX-License-Identifier: BSD-3-Clause
// The progress a user watches (ParaView's bar, odtmesh's line) moves
// smoothly to 1: on Data/cube_coarse.vtp with global ODT (local L-BFGS,
// annealing rounds, final L-BFGS, sliver perturbation), with and without
// boundary remeshing, the ProgressEvent values never go backward, start
// below 0.05 and end at 1, and no stage boundary makes the bar jump: every
// step before the last stage is at most 0.05 (a stage that converges
// before its budget hands the rest of its share on). The last stage (the
// sliver perturbation, done in a few rounds or none) can still end in one
// step to 1.
#include "odtVTKTestUtilities.h"
#include "vtkODTMesher.h"

#include <string>
#include <utility>
#include <vector>

using odttest::Check;

namespace
{

class ProgressRecorder : public vtkCommand
{
public:
  static ProgressRecorder* New() { return new ProgressRecorder; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    const char* text = algorithm->GetProgressText();
    this->Events.emplace_back(*static_cast<double*>(data), text ? text : "");
  }
  std::vector<std::pair<double, std::string>> Events;
};

void CheckRun(vtkPolyData* surface, bool remesh, const std::string& what)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetNumberOfInteriorPoints(300);
  mesher->SetGlobalRounds(5);
  mesher->SetRemeshBoundary(remesh);
  vtkNew<ProgressRecorder> recorder;
  mesher->AddObserver(vtkCommand::ProgressEvent, recorder);
  mesher->Update();
  const auto& e = recorder->Events;
  Check(mesher->GetOutput()->GetNumberOfCells() > 0 && e.size() > 10,
    what + ": meshed, " + std::to_string(e.size()) + " progress events");
  if (e.size() < 2)
  {
    return;
  }
  bool monotone = true;
  for (std::size_t i = 1; i < e.size(); ++i)
  {
    monotone = monotone && e[i].first >= e[i - 1].first;
  }
  Check(monotone, what + ": the progress never goes backward");
  Check(e.front().first <= 0.05 && e.back().first == 1.0,
    what + ": starts at " + std::to_string(e.front().first) + " (<= 0.05), ends at " + std::to_string(e.back().first) +
      " (1)");
  // The last stage: the events from the first one with the final stage's
  // text (the one before "done") on.
  std::size_t lastStage = e.size() - 1;
  while (lastStage > 0 && e[lastStage].second == "done")
  {
    --lastStage;
  }
  const std::string finalStage = e[lastStage].second;
  while (lastStage > 0 && e[lastStage - 1].second == finalStage)
  {
    --lastStage;
  }
  double largest = 0.0;
  std::string where;
  for (std::size_t i = 1; i <= lastStage; ++i)
  {
    if (e[i].first - e[i - 1].first > largest)
    {
      largest = e[i].first - e[i - 1].first;
      where = "'" + e[i - 1].second + "' -> '" + e[i].second + "'";
    }
  }
  Check(largest <= 0.05, what + ": largest step before the last stage (" + e[lastStage].second + ") " +
      std::to_string(largest) + " <= 0.05 (at " + where + ")");
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube_coarse.vtp");
  CheckRun(cube, false, "global ODT");
  CheckRun(cube, true, "global ODT, remeshed boundary");
  return odttest::Failures() == 0 ? 0 : 1;
}
