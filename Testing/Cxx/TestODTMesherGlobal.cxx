// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher's optimisers end to end (issue: global ODT, AVV, history):
//  - on the cube and on the non-convex L-shape: GlobalODT ends below LBFGS
//    from the same start, and the history's best energy is ODTEnergy;
//  - the history table has the documented columns, one row per iteration,
//    and its L-BFGS rows never increase within a round;
//  - AVV runs and converges on the cube;
//  - scale invariance: the cube scaled by 1000 gives the same mesh up to
//    scaling (same connectivity, coordinates within 1e-9 relative);
//  - the same seed gives identical output and history (but Seconds), another
//    seed another mesh.
#include "odtVTKTestUtilities.h"
#include "vtkFieldData.h"
#include "vtkODTMesher.h"
#include "vtkPoints.h"
#include "vtkTable.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

using odttest::Check;

namespace
{

struct Output
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  vtkSmartPointer<vtkTable> history;
  double energy = 0.0;
};

Output Mesh(vtkPolyData* surface, int optimizer, int points, int seed = 5)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetOptimizer(optimizer);
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetRandomSeed(seed);
  mesher->RemeshBoundaryOff(); // the same fixed boundary for every optimiser compared
  mesher->SetGlobalRounds(6);
  mesher->SetIterationsPerRound(15);
  mesher->SetFinalIterations(20);
  mesher->SliverPerturbationOff(); // the history is the optimiser's; see TestODTMesherSlivers
  mesher->QualityImprovementOff(); // and TestODTMesherValidity, TestODTMesherImprovement
  mesher->Update();
  Output o;
  o.mesh = mesher->GetOutput();
  o.history = vtkTable::SafeDownCast(mesher->GetOutputDataObject(1));
  o.energy = o.mesh->GetFieldData()->GetArray("ODTEnergy")->GetTuple1(0);
  return o;
}

double Column(vtkTable* t, const char* name, vtkIdType row)
{
  return t->GetColumnByName(name)->GetVariantValue(row).ToDouble();
}

bool SameConnectivity(vtkUnstructuredGrid* a, vtkUnstructuredGrid* b)
{
  if (a->GetNumberOfCells() != b->GetNumberOfCells() || a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *ia, *ib;
    a->GetCellPoints(c, na, ia);
    b->GetCellPoints(c, nb, ib);
    if (na != nb || !std::equal(ia, ia + na, ib))
    {
      return false;
    }
  }
  return true;
}

void GlobalBeatsLocal(vtkPolyData* surface, const char* name, int points)
{
  std::printf("--- %s, %d interior points\n", name, points);
  const Output local = Mesh(surface, vtkODTMesher::LBFGS, points);
  const Output global = Mesh(surface, vtkODTMesher::GLOBAL_ODT, points);
  std::printf("LBFGS energy %.8e, GlobalODT energy %.8e (%lld history rows)\n", local.energy, global.energy,
    static_cast<long long>(global.history->GetNumberOfRows()));
  Check(global.energy < local.energy, std::string(name) + ": GlobalODT ends below LBFGS from the same start");
  double best = VTK_DOUBLE_MAX;
  bool monotone = true;
  for (vtkIdType r = 0; r < global.history->GetNumberOfRows(); ++r)
  {
    best = std::min(best, Column(global.history, "Energy", r));
    if (r > 0 && Column(global.history, "Round", r) == Column(global.history, "Round", r - 1))
    {
      monotone = monotone && Column(global.history, "Energy", r) <= Column(global.history, "Energy", r - 1);
    }
  }
  Check(std::abs(best - global.energy) <= 1e-12 * global.energy,
    std::string(name) + ": the history's best energy equals ODTEnergy");
  Check(monotone, std::string(name) + ": history energies never increase within a round");
  Check(global.history->GetNumberOfRows() ==
      global.mesh->GetFieldData()->GetArray("Iterations")->GetTuple1(0) + 1,
    std::string(name) + ": one history row per iteration (plus the start)");
  const odttest::MeshCheck c = odttest::CheckMesh(global.mesh, surface);
  Check(c.nonPositive == 0 && c.boundaryIsInput, std::string(name) + ": the GlobalODT mesh is valid");
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  const std::string data = argv[1];
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkSmartPointer<vtkPolyData> lshape = odttest::ReadSurface(data + "/lshape.vtp");

  GlobalBeatsLocal(cube, "cube", 300);
  GlobalBeatsLocal(lshape, "L-shape", 700);

  // The history table's columns.
  const Output global = Mesh(cube, vtkODTMesher::GLOBAL_ODT, 300);
  bool columns = true;
  for (const char* name :
    { "Iteration", "Round", "Energy", "GradientNorm", "ConnectivityChanges", "Accepted", "Seconds", "RelativeEnergy",
      "RelativeGradientNorm", "Rebuilds" })
  {
    columns = columns && global.history->GetColumnByName(name) != nullptr;
  }
  Check(columns && global.history->GetNumberOfColumns() == 10, "the history has the 10 documented columns");
  const vtkIdType rows = global.history->GetNumberOfRows();
  Check(rows > 1 && Column(global.history, "Round", rows - 1) == 7, "the final L-BFGS rows have Round = rounds + 1");

  // AVV on the cube.
  const Output avv = Mesh(cube, vtkODTMesher::AVV, 300);
  const double first = Column(avv.history, "GradientNorm", 0);
  const double last = Column(avv.history, "GradientNorm", avv.history->GetNumberOfRows() - 1);
  std::printf("AVV: %lld iterations, |g| %.3e -> %.3e, stop: %s\n",
    static_cast<long long>(avv.history->GetNumberOfRows() - 1), first, last,
    avv.mesh->GetFieldData()->GetAbstractArray("StopReason")->GetVariantValue(0).ToString().c_str());
  Check(avv.mesh->GetFieldData()->GetAbstractArray("StopReason")->GetVariantValue(0).ToString() == "converged",
    "AVV converges on the cube (relative gradient 1e-3)");

  // Scale invariance.
  vtkNew<vtkTransform> scale;
  scale->Scale(1000, 1000, 1000);
  vtkNew<vtkTransformPolyDataFilter> scaled;
  scaled->SetInputData(cube);
  scaled->SetTransform(scale);
  scaled->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  scaled->Update();
  const Output big = Mesh(scaled->GetOutput(), vtkODTMesher::GLOBAL_ODT, 300);
  double worst = 0.0;
  if (big.mesh->GetNumberOfPoints() == global.mesh->GetNumberOfPoints())
  {
    for (vtkIdType i = 0; i < big.mesh->GetNumberOfPoints(); ++i)
    {
      double p[3], q[3];
      global.mesh->GetPoint(i, p);
      big.mesh->GetPoint(i, q);
      for (int k = 0; k < 3; ++k)
      {
        worst = std::max(worst, std::abs(q[k] / 1000.0 - p[k]) / 2.0);
      }
    }
  }
  std::printf("scaled by 1000: energy ratio %.6e (1000^5 = 1e15), max coordinate difference %.3e (relative)\n",
    big.energy / global.energy, worst);
  Check(SameConnectivity(big.mesh, global.mesh), "scaled by 1000: same connectivity");
  Check(worst < 1e-9, "scaled by 1000: the same coordinates up to scaling (1e-9 relative)");

  // Determinism.
  const Output again = Mesh(cube, vtkODTMesher::GLOBAL_ODT, 300);
  const Output other = Mesh(cube, vtkODTMesher::GLOBAL_ODT, 300, 6);
  bool samePoints = again.mesh->GetNumberOfPoints() == global.mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; samePoints && i < again.mesh->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    global.mesh->GetPoint(i, p);
    again.mesh->GetPoint(i, q);
    samePoints = p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
  }
  bool sameHistory = again.history->GetNumberOfRows() == global.history->GetNumberOfRows();
  for (vtkIdType r = 0; sameHistory && r < rows; ++r)
  {
    for (const char* name : { "Iteration", "Round", "Energy", "GradientNorm", "ConnectivityChanges", "Accepted" })
    {
      sameHistory = sameHistory && Column(again.history, name, r) == Column(global.history, name, r);
    }
  }
  Check(samePoints && SameConnectivity(again.mesh, global.mesh), "the same seed gives a bit-identical mesh");
  Check(sameHistory, "the same seed gives an identical history (all columns but Seconds)");
  Check(other.energy != global.energy, "another seed gives another mesh");
  return odttest::Failures() == 0 ? 0 : 1;
}
