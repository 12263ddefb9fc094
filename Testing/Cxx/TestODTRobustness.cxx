// SPDX-License-Identifier: BSD-3-Clause
// Hostile input to the three filters (issue 17, issue 12 item 2): each case
// gives a clear error and an empty output, or a valid mesh; never a crash
// or a hang.
//  - a UV sphere with pole fans of thin triangles (vtkSphereSource 48 x 32,
//    scaled and rotated) meshes in kept-boundary mode for every seed and
//    point count tried (it failed for all before: "a free point is on or too
//    close to the boundary");
//  - Schönhardt prisms (TetGen segfaulted in the evaluation), a 12-triangle
//    slab 1 x 1 x 0.02 (the sampler looped forever) and a box stretched 1e6
//    times mesh; a slab 1e-7 thick is refused as thinner than the sampling
//    can resolve;
//  - a cube 1e15 from the origin is refused (its coordinates lost their
//    precision), one 1e8 away meshes with its boundary points unmoved;
//  - a density scaled by 2^±664 (about 1e±200; powers of two keep the
//    normalisation exact) gives the same mesh bit for bit and an energy
//    scaled by the same factor;
//  - cells with an out-of-range or a negative point id are refused (they
//    crashed the surface clean-up);
//  - input points no triangle uses, and exact duplicates, are left out, and
//    InputPointId maps every boundary vertex back to its input point;
//  - an abort is not remembered by the next execution, and is reported as
//    "Aborted while ...: no output." in every stage that has no mesh yet;
//  - a request beyond MaximumMemory is refused before anything is
//    allocated, in the mesher, the remesher and the sizing field.
#include "odtVTKTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkImageData.h"
#include "vtkODTMesher.h"
#include "vtkODTSizingField.h"
#include "vtkODTSurfaceRemesher.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <vector>

using odttest::Check;

namespace
{

struct Outcome
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  std::string errors, warnings;
};

Outcome Mesh(vtkODTMesher* mesher)
{
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Modified();
  mesher->Update();
  mesher->RemoveObserver(catcher);
  Outcome o;
  o.mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  o.mesh->DeepCopy(mesher->GetOutput());
  o.errors = catcher->Errors;
  o.warnings = catcher->Warnings;
  return o;
}

vtkSmartPointer<vtkODTMesher> NewMesher(vtkPolyData* surface, int points, int iterations = 10)
{
  auto mesher = vtkSmartPointer<vtkODTMesher>::New();
  mesher->SetInputData(surface);
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetOptimizerToLBFGS();
  // Reduced (the sanitizer tier): at most 3 iterations. Under ASan each
  // TetGen call (a forked child of a process of ~500 MB) costs ~0.1-0.3 s,
  // and the small hostile shapes need many (the Schönhardt prism took
  // 100-300 s at 10 iterations).
  mesher->SetMaxIterations(odttest::Reduced() ? std::min(iterations, 3) : iterations);
  // The input triangles kept: these cases are about what the triangulation
  // of a given boundary survives (the default remeshes it).
  mesher->SetRemeshBoundary(false);
  if (odttest::Reduced())
  {
    // Reduced: 2 of the 8 improvement passes (the stage runs; on the UV
    // sphere's pole fans, thousands of locked slivers, its full run is most
    // of the test's time under the sanitizers).
    mesher->SetImprovementPasses(2);
  }
  return mesher;
}

vtkSmartPointer<vtkPolyData> Surface(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& cells)
{
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& c : cells)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(c.size()), c.data());
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(p);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkPolyData> Transformed(vtkAlgorithmOutput* source, vtkTransform* transform)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source);
  vtkNew<vtkTransformPolyDataFilter> move;
  move->SetInputConnection(triangles->GetOutputPort());
  move->SetTransform(transform);
  move->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(move->GetOutput());
  return out;
}

/// An axis-aligned box of 8 points and 12 triangles, outward, centred at
/// (offset, offset, offset).
vtkSmartPointer<vtkPolyData> Box(double sx, double sy, double sz, double offset = 0.0)
{
  std::vector<std::array<double, 3>> points;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x)
        points.push_back({ offset + sx * (x - 0.5), offset + sy * (y - 0.5), offset + sz * (z - 0.5) });
  const vtkIdType quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  std::vector<std::vector<vtkIdType>> cells;
  for (const auto& q : quads)
  {
    cells.push_back({ q[0], q[1], q[2] });
    cells.push_back({ q[0], q[2], q[3] });
  }
  return Surface(points, cells);
}

/// A twisted triangular prism whose sides are split along their reflex
/// diagonals: valid, but not tetrahedralisable without interior points.
vtkSmartPointer<vtkPolyData> Schonhardt(double twistDegrees)
{
  std::vector<std::array<double, 3>> points;
  for (int level = 0; level < 2; ++level)
  {
    for (int k = 0; k < 3; ++k)
    {
      const double a = 2.0 * M_PI * k / 3.0 + level * twistDegrees * M_PI / 180.0;
      points.push_back({ std::cos(a), std::sin(a), static_cast<double>(level) });
    }
  }
  std::vector<std::vector<vtkIdType>> cells = { { 0, 2, 1 }, { 3, 4, 5 } };
  for (vtkIdType k = 0; k < 3; ++k)
  {
    const vtkIdType a = k, b = (k + 1) % 3;
    if (twistDegrees > 0)
    {
      cells.push_back({ a, b, 3 + b });
      cells.push_back({ a, 3 + b, 3 + a });
    }
    else
    {
      cells.push_back({ a, b, 3 + a });
      cells.push_back({ b, 3 + b, 3 + a });
    }
  }
  return Surface(points, cells);
}

bool Valid(const Outcome& o, vtkPolyData* surface, const std::string& what)
{
  const odttest::MeshCheck c = odttest::CheckMesh(o.mesh, surface);
  const bool ok = o.errors.empty() && o.mesh->GetNumberOfCells() > 0 && c.nonTetra == 0 && c.nonPositive == 0 &&
    c.boundaryIsInput && c.movedInputVertices == 0;
  Check(ok, what + ": a valid mesh (positive volumes, boundary = input triangles, input vertices unmoved)");
  if (!ok)
  {
    std::printf("      %lld tets, %lld non-positive, boundary %s; errors: %s\n",
      static_cast<long long>(o.mesh->GetNumberOfCells()), static_cast<long long>(c.nonPositive),
      c.boundaryIsInput ? "= input" : "differs", o.errors.c_str());
  }
  return ok;
}

void ExpectError(const Outcome& o, const std::string& word, const std::string& what)
{
  const bool ok = o.errors.find(word) != std::string::npos && o.mesh->GetNumberOfCells() == 0;
  Check(ok, what + ": an error mentioning '" + word + "' and an empty output");
  if (!ok)
  {
    std::printf("      got errors: %s\n", o.errors.c_str());
  }
}

double Field(vtkDataSet* data, const char* name)
{
  vtkDataArray* a = data->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : std::nan("");
}

/// A 9³ grid over [-1.2, 1.2]³ with ρ = scale · exp(x).
vtkSmartPointer<vtkImageData> ExpDensity(double scale)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(-1.2, -1.2, -1.2);
  image->SetSpacing(0.3, 0.3, 0.3);
  vtkNew<vtkDoubleArray> rho;
  rho->SetName("Density");
  rho->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    rho->SetValue(i, scale * std::exp(image->GetPoint(i)[0]));
  }
  image->GetPointData()->SetScalars(rho);
  return image;
}

/// Sets AbortExecute when the progress text contains `stage`.
struct AbortAt
{
  std::string stage;
  static void Callback(vtkObject* caller, unsigned long, void* client, void*)
  {
    auto* self = static_cast<AbortAt*>(client);
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    const char* text = algorithm->GetProgressText();
    if (!self->stage.empty() && text && std::string(text).find(self->stage) != std::string::npos)
    {
      algorithm->SetAbortExecute(1);
    }
  }
};

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(std::string(argv[1]) + "/cube_coarse.vtp");
  // Reduced (the sanitizer tier): the UV sphere with 100 points and seed 0
  // only; every other case is as small as it is and runs.
  const bool reduced = odttest::Reduced();
  const std::vector<int> uvPoints = reduced ? std::vector<int>{ 100 } : std::vector<int>{ 100, 1000 };
  const std::vector<int> uvSeeds = reduced ? std::vector<int>{ 0 } : std::vector<int>{ 0, 1, 2 };
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): the UV sphere 24 x 16 (of 48 x 32) with 1 of 2 point "
                "counts and 1 of 3 seeds; 1 of 2 Schönhardt prisms; at most 3 iterations and 2 of 8 "
                "improvement passes\n");
    std::fflush(stdout);
  }

  // --- Issue 12 item 2: the UV sphere -----------------------------------------
  {
    // Reduced: a 24 x 16 UV sphere, pole fans of thin triangles all the same
    // (the quality improvement on the 48 x 32 one's locked slivers takes
    // minutes under the sanitizers).
    const int theta = reduced ? 24 : 48, phi = reduced ? 16 : 32;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(theta);
    sphere->SetPhiResolution(phi);
    vtkNew<vtkTransform> t;
    t->RotateZ(20);
    t->RotateX(30);
    t->Scale(3.0, 1.5, 1.0);
    vtkSmartPointer<vtkPolyData> uv = Transformed(sphere->GetOutputPort(), t);
    for (int points : uvPoints)
    {
      for (int seed : uvSeeds)
      {
        auto mesher = NewMesher(uv, points, 5);
        mesher->SetRandomSeed(seed);
        Valid(Mesh(mesher), uv,
          "UV sphere " + std::to_string(theta) + "x" + std::to_string(phi) + ", " + std::to_string(points) + " points, seed " + std::to_string(seed));
      }
    }
  }
  // --- Shapes TetGen and the sampler could not handle ---------------------------
  for (double twist : reduced ? std::vector<double>{ 25.0 } : std::vector<double>{ 25.0, -25.0 })
  {
    vtkSmartPointer<vtkPolyData> prism = Schonhardt(twist);
    Valid(Mesh(NewMesher(prism, 60)), prism, "Schönhardt prism, twist " + std::to_string(static_cast<int>(twist)));
  }
  {
    vtkSmartPointer<vtkPolyData> slab = Box(1, 1, 0.02);
    Valid(Mesh(NewMesher(slab, 1)), slab, "12-triangle slab 1 x 1 x 0.02, 1 point");
    Valid(Mesh(NewMesher(slab, 30, 3)), slab, "12-triangle slab 1 x 1 x 0.02, 30 points");
    vtkSmartPointer<vtkPolyData> stretched = Box(1e6, 1, 1);
    Valid(Mesh(NewMesher(stretched, 30, 3)), stretched, "a box stretched 1e6 times, 30 points");
    ExpectError(Mesh(NewMesher(Box(1, 1, 1e-7), 10)), "thinner than the sampling", "a slab 1e-7 thick");
  }
  // --- Coordinates far from the origin -------------------------------------------
  {
    ExpectError(Mesh(NewMesher(Box(1, 1, 1, 1e15), 20)), "lost their precision", "a unit cube 1e15 from the origin");
    vtkSmartPointer<vtkPolyData> far = Box(1, 1, 1, 1e8);
    Valid(Mesh(NewMesher(far, 20)), far, "a unit cube 1e8 from the origin");
  }
  // --- The density's scale --------------------------------------------------------
  {
    const double scales[] = { 1.0, std::ldexp(1.0, 664), std::ldexp(1.0, -664) }; // 1, ~1e200, ~1e-200
    std::vector<Outcome> runs;
    for (double s : scales)
    {
      auto mesher = NewMesher(cube, 60, 15);
      mesher->SetInputData(1, ExpDensity(s));
      runs.push_back(Mesh(mesher));
    }
    for (int k = 1; k < 3; ++k)
    {
      const Outcome &a = runs[0], &b = runs[k];
      bool same = a.mesh->GetNumberOfPoints() == b.mesh->GetNumberOfPoints() &&
        a.mesh->GetNumberOfCells() == b.mesh->GetNumberOfCells() && a.mesh->GetNumberOfCells() > 0;
      for (vtkIdType i = 0; same && i < a.mesh->GetNumberOfPoints(); ++i)
      {
        same = a.mesh->GetPoint(i)[0] == b.mesh->GetPoint(i)[0] && a.mesh->GetPoint(i)[1] == b.mesh->GetPoint(i)[1] &&
          a.mesh->GetPoint(i)[2] == b.mesh->GetPoint(i)[2];
      }
      const double ratio = Field(b.mesh, "ODTEnergy") / (Field(a.mesh, "ODTEnergy") * scales[k]);
      std::printf("density x 2^%+d: %.0f iterations (unscaled %.0f), energy ratio / scale - 1 = %.2e\n",
        k == 1 ? 664 : -664, Field(b.mesh, "Iterations"), Field(a.mesh, "Iterations"), ratio - 1.0);
      Check(same && Field(a.mesh, "Iterations") > 0 && std::abs(ratio - 1.0) < 1e-12,
        std::string("a density scaled by 2^") + (k == 1 ? "664" : "-664") +
          " gives the same mesh bit for bit, its energy scaled by the same factor (1e-12)");
    }
  }
  // --- Point ids out of range and negative; unused and duplicate points ----------
  {
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<vtkIdType>> cells;
    for (vtkIdType i = 0; i < cube->GetNumberOfPoints(); ++i)
    {
      points.push_back({ cube->GetPoint(i)[0], cube->GetPoint(i)[1], cube->GetPoint(i)[2] });
    }
    for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      cube->GetCellPoints(c, n, ids);
      cells.emplace_back(ids, ids + n);
    }
    const vtkIdType n = static_cast<vtkIdType>(points.size());
    for (vtkIdType bad : { n + 7, static_cast<vtkIdType>(-5) })
    {
      auto corrupt = cells;
      corrupt[3][1] = bad;
      ExpectError(Mesh(NewMesher(Surface(points, corrupt), 20)), "point id",
        "a triangle with point id " + std::to_string(bad) + " (of " + std::to_string(n) + " points)");
    }
    // Two unused points first (ids shift), then a duplicate of point 0 used
    // by one triangle.
    std::vector<std::array<double, 3>> shifted = { { 5, 5, 5 }, { -7, 0, 1 } };
    shifted.insert(shifted.end(), points.begin(), points.end());
    shifted.push_back(points[0]);
    auto renumbered = cells;
    for (auto& c : renumbered)
    {
      for (vtkIdType& id : c)
      {
        id += 2;
      }
    }
    for (vtkIdType& id : renumbered[0])
    {
      id = id == 2 ? n + 2 : id; // point 0 (now 2) replaced by its duplicate (n + 2)
    }
    vtkSmartPointer<vtkPolyData> messy = Surface(shifted, renumbered);
    Outcome o = Mesh(NewMesher(messy, 20));
    auto* inputId = vtkIntArray::SafeDownCast(o.mesh->GetPointData()->GetArray("InputPointId"));
    bool mapped = inputId && o.mesh->GetNumberOfPoints() > n;
    for (vtkIdType i = 0; mapped && i < o.mesh->GetNumberOfPoints(); ++i)
    {
      const vtkIdType id = inputId->GetValue(i);
      const bool boundary = i < n;
      mapped = boundary ? (id >= 2 && id < n + 2 && o.mesh->GetPoint(i)[0] == shifted[id][0] &&
                            o.mesh->GetPoint(i)[1] == shifted[id][1] && o.mesh->GetPoint(i)[2] == shifted[id][2])
                        : id == -1;
    }
    const odttest::MeshCheck c = odttest::CheckMesh(o.mesh, cube);
    Check(o.errors.empty() && mapped && c.boundaryIsInput && c.nonPositive == 0,
      "unused and duplicate input points are left out; InputPointId maps each of the " + std::to_string(n) +
        " boundary vertices to its input point (-1 for interior points); the boundary is the input's");
  }
  // --- Abort: not remembered, and reported the same way ---------------------------
  {
    AbortAt abort;
    vtkNew<vtkCallbackCommand> callback;
    callback->SetCallback(AbortAt::Callback);
    callback->SetClientData(&abort);
    auto mesher = NewMesher(cube, 50);
    mesher->AddObserver(vtkCommand::ProgressEvent, callback);
    abort.stage = "sampling";
    const Outcome aborted = Mesh(mesher);
    Check(aborted.errors.empty() && aborted.warnings.find("Aborted while sampling the interior points: no output.") !=
          std::string::npos && aborted.mesh->GetNumberOfCells() == 0,
      "an abort while sampling: the warning 'Aborted while sampling the interior points: no output.', no error");
    abort.stage.clear();
    const Outcome next = Mesh(mesher);
    Check(next.warnings.find("Aborted") == std::string::npos && next.mesh->GetNumberOfCells() > 0,
      "the next execution is not aborted (the flag is cleared at its start)");

    vtkNew<vtkODTSurfaceRemesher> remesher;
    remesher->SetInputData(cube);
    remesher->AddObserver(vtkCommand::ProgressEvent, callback);
    vtkNew<odttest::MessageCatcher> catcher;
    remesher->AddObserver(vtkCommand::WarningEvent, catcher);
    remesher->AddObserver(vtkCommand::ErrorEvent, catcher);
    abort.stage = "remesh";
    remesher->Update();
    const bool remesherAborted = catcher->Warnings.find("Aborted while remeshing the surface: no output.") !=
      std::string::npos && catcher->Errors.empty();
    catcher->Clear();
    abort.stage.clear();
    remesher->Modified();
    remesher->Update();
    Check(remesherAborted && remesher->GetOutput()->GetNumberOfCells() > 0 && catcher->Warnings.empty(),
      "the remesher: 'Aborted while remeshing the surface: no output.', and the next execution runs");

    vtkNew<vtkODTSizingField> sizing;
    sizing->SetInputData(cube);
    sizing->SetDimensions(16, 16, 16);
    sizing->AddObserver(vtkCommand::ProgressEvent, callback);
    sizing->AddObserver(vtkCommand::WarningEvent, catcher);
    sizing->AddObserver(vtkCommand::ErrorEvent, catcher);
    abort.stage = "Delaunay";
    sizing->Update();
    const bool sizingAborted = catcher->Warnings.find("Aborted while computing the sizing field: no output.") !=
      std::string::npos && catcher->Errors.empty();
    catcher->Clear();
    abort.stage.clear();
    sizing->Modified();
    sizing->Update();
    Check(sizingAborted && sizing->GetOutput()->GetNumberOfPoints() > 1 && catcher->Warnings.empty(),
      "the sizing field: 'Aborted while computing the sizing field: no output.', and the next execution runs");
  }
  // --- Memory -------------------------------------------------------------------------
  {
    ExpectError(Mesh(NewMesher(cube, 100000000)), "memory", "100,000,000 interior points");
    auto small = NewMesher(cube, 20);
    small->SetMaximumMemory(1.0);
    ExpectError(Mesh(small), "MaximumMemory", "MaximumMemory 1 MB");

    vtkNew<odttest::MessageCatcher> catcher;
    vtkNew<vtkODTSurfaceRemesher> remesher;
    remesher->SetInputData(cube);
    remesher->SetMaximumMemory(1.0);
    remesher->AddObserver(vtkCommand::ErrorEvent, catcher);
    remesher->Update();
    Check(catcher->Errors.find("MaximumMemory") != std::string::npos && remesher->GetOutput()->GetNumberOfCells() == 0,
      "the remesher with MaximumMemory 1 MB: an error and an empty output");
    catcher->Clear();
    vtkNew<vtkODTSizingField> sizing;
    sizing->SetInputData(cube);
    sizing->SetMaximumMemory(1.0);
    sizing->AddObserver(vtkCommand::ErrorEvent, catcher);
    sizing->Update();
    Check(catcher->Errors.find("MaximumMemory") != std::string::npos && sizing->GetOutput()->GetNumberOfPoints() <= 1,
      "the sizing field with MaximumMemory 1 MB: an error and an empty output");
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
