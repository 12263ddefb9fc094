// SPDX-License-Identifier: BSD-3-Clause
// Every bad input gives a clear error message and an empty output, never a
// crash; repairable input (inconsistent or inward orientation) is repaired
// with a warning; degenerate requests (0 interior points) still give a mesh.
#include "odtVTKTestUtilities.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkODTMesher.h"
#include "vtkPoints.h"
#include "vtkReverseSense.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <limits>

using odttest::Check;

namespace
{

struct Run
{
  vtkSmartPointer<vtkUnstructuredGrid> output;
  std::string errors, warnings;
};

Run Mesh(vtkPolyData* surface, vtkImageData* density = nullptr, int points = 100, bool remesh = false,
  const char* arrayName = nullptr)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  if (density)
  {
    mesher->SetInputData(1, density);
  }
  mesher->SetNumberOfInteriorPoints(points);
  mesher->SetMaxIterations(30);
  // The input triangles kept unless asked: the refusals are the mesher's
  // own (the default, remeshed mode is checked at the end).
  mesher->SetRemeshBoundary(remesh);
  // The refusals of a broken surface are those of SurfaceRepair Off: the
  // default (Auto) repairs it (TestODTSurfaceRepair).
  mesher->SetSurfaceRepair(vtkODTMesher::SURFACE_REPAIR_OFF);
  if (arrayName)
  {
    mesher->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, arrayName);
  }
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->AddObserver(vtkCommand::WarningEvent, catcher);
  mesher->Update();
  Run r;
  r.output = mesher->GetOutput();
  r.errors = catcher->Errors;
  r.warnings = catcher->Warnings;
  return r;
}

void ExpectError(const Run& r, const std::string& substring, const std::string& what)
{
  const bool hasMessage = r.errors.find(substring) != std::string::npos;
  Check(hasMessage && r.output->GetNumberOfCells() == 0 && r.output->GetNumberOfPoints() == 0,
    what + ": error mentioning '" + substring + "', empty output");
  if (!hasMessage)
  {
    std::printf("      got errors: %s\n", r.errors.c_str());
  }
}

vtkSmartPointer<vtkPolyData> Copy(vtkPolyData* in)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(in);
  return out;
}

/// A uniform grid over [lo, hi]^3 with a point array `name`.
vtkSmartPointer<vtkImageData> Grid(double lo, double hi, double value, const char* name = "Density", int comps = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(9, 9, 9);
  image->SetOrigin(lo, lo, lo);
  image->SetSpacing((hi - lo) / 8, (hi - lo) / 8, (hi - lo) / 8);
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(image->GetNumberOfPoints());
  a->Fill(value);
  image->GetPointData()->SetScalars(a);
  return image;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
    return 2;
  }
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(std::string(argv[1]) + "/cube_coarse.vtp");

  // Empty input.
  {
    vtkNew<vtkPolyData> empty;
    ExpectError(Mesh(empty), "Empty input", "empty polydata");
  }
  // Open surface: one triangle removed.
  {
    ExpectError(Mesh(odttest::WithoutFirstTriangle(cube)), "open surface", "open surface");
  }
  // Non-manifold: a triangle glued onto an existing edge (3 triangles there).
  {
    auto nm = Copy(cube);
    vtkIdType n;
    const vtkIdType* ids;
    nm->GetCellPoints(0, n, ids);
    const double apex[3] = { 0.1, 0.2, 2.5 };
    const vtkIdType extra = nm->GetPoints()->InsertNextPoint(apex);
    const vtkIdType tri[3] = { ids[0], ids[1], extra };
    nm->GetPolys()->InsertNextCell(3, tri);
    nm->DeleteCells(); // drop the cell index built by GetCellPoints
    ExpectError(Mesh(nm), "non-manifold", "non-manifold edge");
  }
  // Self-intersecting: the cube plus a copy shifted by half its size.
  {
    vtkNew<vtkTransform> shift;
    shift->Translate(0.7, 0.3, 0.2);
    vtkNew<vtkTransformPolyDataFilter> moved;
    moved->SetInputData(cube);
    moved->SetTransform(shift);
    moved->Update();
    auto both = Copy(cube);
    const vtkIdType offset = both->GetNumberOfPoints();
    vtkPolyData* m = moved->GetOutput();
    for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
    {
      both->GetPoints()->InsertNextPoint(m->GetPoint(i));
    }
    for (vtkIdType c = 0; c < m->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      m->GetCellPoints(c, n, ids);
      const vtkIdType tri[3] = { ids[0] + offset, ids[1] + offset, ids[2] + offset };
      both->GetPolys()->InsertNextCell(3, tri);
    }
    ExpectError(Mesh(both), "self-intersect", "self-intersecting surface");
  }
  // NaN and infinite coordinates.
  for (double bad : { std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    auto nan = Copy(cube);
    nan->GetPoints()->SetPoint(5, bad, 0.0, 0.0);
    ExpectError(Mesh(nan), "non-finite", std::isnan(bad) ? "NaN coordinates" : "infinite coordinates");
  }
  // Inward orientation: repaired with a warning, valid mesh.
  {
    vtkNew<vtkReverseSense> reverse;
    reverse->SetInputData(cube);
    reverse->ReverseCellsOn();
    reverse->Update();
    Run r = Mesh(reverse->GetOutput());
    const odttest::MeshCheck c = odttest::CheckMesh(r.output, cube);
    Check(r.errors.empty() && r.warnings.find("flipped") != std::string::npos && c.nonPositive == 0 &&
        r.output->GetNumberOfCells() > 0 && c.boundaryIsInput,
      "inward-facing surface: flipped with a warning, valid mesh");
  }
  // Inconsistent orientation: a few triangles reversed, repaired.
  {
    auto mixed = Copy(cube);
    mixed->BuildLinks();
    for (vtkIdType c : { 3, 17, 40 })
    {
      mixed->ReverseCell(c);
    }
    Run r = Mesh(mixed);
    Check(r.errors.empty() && r.warnings.find("re-oriented") != std::string::npos && r.output->GetNumberOfCells() > 0,
      "inconsistent orientation: re-oriented with a warning, mesh produced");
  }
  // Density: array missing, NaN, negative, multi-component, all zero, not
  // overlapping; partial coverage is a warning.
  {
    vtkNew<vtkImageData> noArray;
    noArray->SetDimensions(4, 4, 4);
    noArray->SetOrigin(-1.5, -1.5, -1.5);
    ExpectError(Mesh(cube, noArray), "no point scalar array", "density grid without an array");
    auto nanGrid = Grid(-1.2, 1.2, 1.0);
    nanGrid->GetPointData()->GetScalars()->SetTuple1(10, std::numeric_limits<double>::quiet_NaN());
    ExpectError(Mesh(cube, nanGrid), "non-finite", "NaN density");
    auto negative = Grid(-1.2, 1.2, 1.0);
    negative->GetPointData()->GetScalars()->SetTuple1(10, -0.5);
    ExpectError(Mesh(cube, negative), "negative", "negative density");
    ExpectError(Mesh(cube, Grid(-1.2, 1.2, 1.0, "Density", 3)), "components", "vector density array");
    ExpectError(Mesh(cube, Grid(-1.2, 1.2, 0.0)), "zero everywhere", "zero density");
    ExpectError(Mesh(cube, Grid(5.0, 7.0, 1.0)), "does not overlap", "density grid away from the domain");
    Run partial = Mesh(cube, Grid(0.0, 1.2, 1.0));
    Check(partial.errors.empty() && partial.warnings.find("covers only") != std::string::npos &&
        partial.output->GetNumberOfCells() > 0,
      "density grid covering part of the domain: warning, mesh produced");
  }
  // The density array by name: an unknown name is an error (it used to
  // fall back to the active scalars silently); a known one that is not the
  // active scalars is used.
  {
    auto two = Grid(-1.2, 1.2, 1.0, "Flat");
    vtkNew<vtkDoubleArray> steep;
    steep->SetName("Steep");
    steep->SetNumberOfTuples(two->GetNumberOfPoints());
    for (vtkIdType i = 0; i < two->GetNumberOfPoints(); ++i)
    {
      steep->SetValue(i, std::exp(3.0 * two->GetPoint(i)[0]));
    }
    two->GetPointData()->AddArray(steep);
    ExpectError(Mesh(cube, two, 50, false, "NoSuchArray"), "no point array 'NoSuchArray'", "unknown density array");
    Run steepRun = Mesh(cube, two, 50, false, "Steep");
    vtkDataArray* rho = steepRun.output->GetPointData()->GetArray("Density");
    double range[2] = { 0, 0 };
    if (rho)
    {
      rho->GetRange(range);
    }
    Check(steepRun.errors.empty() && rho && range[1] > 100 * range[0],
      "a named density array that is not the active scalars is the one used");
  }
  // The same refusals in the default mode (boundary remeshed first).
  {
    ExpectError(Mesh(odttest::WithoutFirstTriangle(cube), nullptr, 100, true), "open surface",
      "default mode: open surface");
    auto nan = Copy(cube);
    nan->GetPoints()->SetPoint(5, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    ExpectError(Mesh(nan, nullptr, 100, true), "non-finite", "default mode: NaN coordinates");
    ExpectError(Mesh(cube, Grid(-1.2, 1.2, 1.0), 100, true, "NoSuchArray"), "no point array 'NoSuchArray'",
      "default mode: unknown density array");
    ExpectError(Mesh(cube, Grid(-1.2, 1.2, 0.0), 100, true), "zero everywhere", "default mode: zero density");
  }
  // 0 interior points: the boundary's CDT, with the quality arrays.
  {
    Run r = Mesh(cube, nullptr, 0);
    const odttest::MeshCheck c = odttest::CheckMesh(r.output, cube);
    Check(r.errors.empty() && r.output->GetNumberOfCells() > 0 && c.nonPositive == 0 && c.boundaryIsInput &&
        r.output->GetCellData()->GetArray("RadiusRatio") != nullptr,
      "0 interior points: the boundary's constrained Delaunay tetrahedralisation with quality arrays");
  }
  // Out-of-range parameters are refused with a message naming the property
  // (the one policy of every filter: no silent clamping), never run.
  {
    const struct
    {
      const char* property;
      void (*set)(vtkODTMesher*);
    } cases[] = {
      { "NumberOfInteriorPoints", [](vtkODTMesher* m) { m->SetNumberOfInteriorPoints(-5); } },
      { "GradientTolerance", [](vtkODTMesher* m) { m->SetGradientTolerance(1.5); } },
      { "SliverAngleBound", [](vtkODTMesher* m) { m->SetSliverAngleBound(0.0); } },
      { "CoolingFactor", [](vtkODTMesher* m) { m->SetCoolingFactor(2.0); } },
      { "FeatureAngle", [](vtkODTMesher* m) { m->SetFeatureAngle(-1.0); } },
      { "Optimizer", [](vtkODTMesher* m) { m->SetOptimizer(7); } },
      { "RandomSeed", [](vtkODTMesher* m) { m->SetRandomSeed(-1); } },
    };
    for (const auto& c : cases)
    {
      vtkNew<vtkODTMesher> mesher;
      mesher->SetInputData(cube);
      c.set(mesher);
      vtkNew<odttest::MessageCatcher> catcher;
      mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
      mesher->Update();
      Run r{ mesher->GetOutput(), catcher->Errors, catcher->Warnings };
      ExpectError(r, c.property, std::string("out-of-range ") + c.property);
    }
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
