// SPDX-License-Identifier: BSD-3-Clause
#include "odtParallel.h"

#include "vtkAppendPolyData.h"
#include "vtkCommunicator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <vector>

namespace odt
{
namespace vtkadaptors
{

Processes CurrentProcesses()
{
  Processes p;
  if (vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController())
  {
    p.rank = controller->GetLocalProcessId();
    p.size = controller->GetNumberOfProcesses();
  }
  return p;
}

vtkSmartPointer<vtkPolyData> GatherPolyDataToRankZero(vtkPolyData* piece)
{
  const Processes p = CurrentProcesses();
  if (p.size <= 1)
  {
    return piece;
  }
  // Ghost cells are another rank's cells: each cell comes once.
  vtkNew<vtkPolyData> local;
  if (piece)
  {
    local->ShallowCopy(piece);
    local->RemoveGhostCells();
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  vtkMultiProcessController::GetGlobalController()->Gather(local, pieces, 0);
  if (p.rank != 0)
  {
    return nullptr;
  }
  vtkNew<vtkAppendPolyData> append;
  for (const auto& received : pieces)
  {
    auto* poly = vtkPolyData::SafeDownCast(received);
    if (poly && poly->GetNumberOfPoints() > 0)
    {
      append->AddInputData(poly);
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return vtkSmartPointer<vtkPolyData>::New();
  }
  append->Update();
  return append->GetOutput();
}

bool RequestImageOnRankZero(vtkInformation* inputInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!inputInfo || !inputInfo->Has(SDDP::WHOLE_EXTENT()))
  {
    return false;
  }
  int extent[6];
  inputInfo->Get(SDDP::WHOLE_EXTENT(), extent);
  if (CurrentProcesses().rank != 0)
  {
    const int empty[6] = { 0, -1, 0, -1, 0, -1 };
    std::copy(empty, empty + 6, extent);
  }
  inputInfo->Set(SDDP::UPDATE_EXTENT(), extent, 6);
  inputInfo->Set(SDDP::EXACT_EXTENT(), 1);
  // One piece: with more, the executive splits UPDATE_EXTENT into the
  // pieces again for algorithms that produce sub-extents (image readers).
  inputInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), 0);
  inputInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), 1);
  return true;
}

void RequestSurfacePiece(vtkInformation* inputInfo)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  if (!inputInfo)
  {
    return;
  }
  const Processes p = CurrentProcesses();
  inputInfo->Set(SDDP::UPDATE_PIECE_NUMBER(), p.rank);
  inputInfo->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), p.size);
  inputInfo->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
}

void RequestSurfaceAndGrid(vtkInformationVector** inputVector)
{
  RequestSurfacePiece(inputVector[0]->GetInformationObject(0));
  RequestImageOnRankZero(inputVector[1]->GetInformationObject(0));
}

int KeepRanksInStep(int status)
{
  return CurrentProcesses().size > 1 ? 1 : status;
}

void UniteBoundsOverRanks(double bounds[6])
{
  const Processes p = CurrentProcesses();
  if (p.size <= 1)
  {
    return;
  }
  // Minima as negated maxima: one reduction.
  double local[6], global[6];
  for (int a = 0; a < 3; ++a)
  {
    const bool empty = bounds[2 * a] > bounds[2 * a + 1];
    local[2 * a] = empty ? -VTK_DOUBLE_MAX : -bounds[2 * a];
    local[2 * a + 1] = empty ? -VTK_DOUBLE_MAX : bounds[2 * a + 1];
  }
  vtkMultiProcessController::GetGlobalController()->AllReduce(local, global, 6, vtkCommunicator::MAX_OP);
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = -global[2 * a];
    bounds[2 * a + 1] = global[2 * a + 1];
  }
}

} // namespace vtkadaptors
} // namespace odt
