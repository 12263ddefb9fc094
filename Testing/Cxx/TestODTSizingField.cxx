// SPDX-License-Identifier: BSD-3-Clause
// vtkODTSizingField:
// - bad input (empty, open surface) and bad parameters (MinimumSize >
//   MaximumSize, non-positive FeatureScale or Gradation, negative sizes or
//   spacing, Dimensions < 2) give an error naming the problem and an empty
//   output, never a crash; the filter works again afterwards;
// - the output covers the surface's bounding box, has the promised arrays
//   (Density the active scalars, maximum 1, = (min μ / μ)^5; SurfaceDensity
//   = (min μ / μ)^4) and stays within the clamps reported in the field data;
// - MinimumPoleAngle 100 makes the block's right-angle edges coarse and
//   leaves the fin's sizing unchanged (within 10%);
// - SampleSpacing mode: the spacing is the one asked for, the extent is set
//   at RequestData (WHOLE_EXTENT too) and works in a pipeline feeding
//   vtkODTMesher;
// - end to end on Data/thin_thick.vtp (a 2 x 2 x 2 block with a 0.2 thick
//   fin): ODTSizingField -> port 1 of ODTMesher with no array selection
//   gives a graded mesh whose mean tet edge length in the fin is at least
//   1.8 times smaller than in the block's core (with the uniform density the
//   ratio is printed for comparison).
#include "odtVTKTestUtilities.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkODTMesher.h"
#include "vtkODTSizingField.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <functional>

using odttest::Check;

namespace
{

struct Run
{
  vtkSmartPointer<vtkImageData> output;
  std::string errors;
};

Run Size(vtkPolyData* surface, const std::function<void(vtkODTSizingField*)>& configure)
{
  vtkNew<vtkODTSizingField> f;
  f->SetInputData(surface);
  f->SetDimensions(16, 16, 16);
  configure(f);
  vtkNew<odttest::MessageCatcher> catcher;
  f->AddObserver(vtkCommand::ErrorEvent, catcher);
  f->AddObserver(vtkCommand::WarningEvent, catcher);
  f->Update();
  Run r;
  r.output = f->GetOutput();
  r.errors = catcher->Errors;
  return r;
}

void ExpectError(const Run& r, const std::string& substring, const std::string& what)
{
  const bool hasMessage = r.errors.find(substring) != std::string::npos;
  Check(hasMessage && r.output->GetNumberOfPoints() == 0 && r.output->GetPointData()->GetNumberOfArrays() == 0,
    what + ": error mentioning '" + substring + "', empty output");
  if (!hasMessage)
  {
    std::printf("      got errors: %s\n", r.errors.c_str());
  }
}

double FieldValue(vtkDataObject* d, const char* name)
{
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : std::nan("");
}

/// Mean edge length of the tets whose centroid satisfies `where`.
double MeanEdgeLength(vtkUnstructuredGrid* mesh, const std::function<bool(const double*)>& where, int& count)
{
  double sum = 0;
  count = 0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    double p[4][3], centre[3] = { 0, 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
      for (int a = 0; a < 3; ++a)
        centre[a] += 0.25 * p[k][a];
    }
    if (!where(centre))
      continue;
    double length = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        length += std::sqrt(vtkMath::Distance2BetweenPoints(p[i], p[j])) / 6.0;
    sum += length;
    ++count;
  }
  return count ? sum / count : 0.0;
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
  vtkSmartPointer<vtkPolyData> sphere = odttest::ReadSurface(data + "/sphere.vtp");
  vtkSmartPointer<vtkPolyData> thinThick = odttest::ReadSurface(data + "/thin_thick.vtp");
  Check(cube->GetNumberOfPoints() > 0 && sphere->GetNumberOfPoints() > 0 && thinThick->GetNumberOfPoints() > 0,
    "Data surfaces read");
  // Reduced (the sanitizer tier): the thin_thick fields on a coarser grid and
  // the end-to-end meshes with fewer points and iterations; the same checks.
  const bool reduced = odttest::Reduced();
  const int finX = reduced ? 40 : 64, finYZ = reduced ? 23 : 36;
  const int e2ePoints = reduced ? 500 : 1000, e2eIterations = reduced ? 10 : 30;
  if (reduced)
  {
    std::printf("reduced (ODT_TEST_REDUCED): thin_thick fields %d x %d x %d (of 64 x 36 x 36), end to end %d of 1000 "
                "points, %d of 30 iterations and 2 of 8 improvement passes\n",
      finX, finYZ, finYZ, e2ePoints, e2eIterations);
  }

  std::printf("--- bad input and bad parameters\n");
  {
    vtkNew<vtkPolyData> empty;
    ExpectError(Size(empty, [](vtkODTSizingField*) {}), "Empty input", "empty polydata");
  }
  {
    ExpectError(Size(odttest::WithoutFirstTriangle(cube), [](vtkODTSizingField*) {}), "open surface", "open surface (cube minus a triangle)");
  }
  ExpectError(Size(cube,
                [](vtkODTSizingField* f) {
                  f->SetMinimumSize(0.5);
                  f->SetMaximumSize(0.1);
                }),
    "larger than MaximumSize", "MinimumSize > MaximumSize");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetFeatureScale(0); }), "FeatureScale", "FeatureScale 0");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetFeatureScale(-2); }), "FeatureScale", "FeatureScale -2");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetGradation(0); }), "Gradation", "Gradation 0");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetGradation(-0.3); }), "Gradation", "Gradation -0.3");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetMinimumSize(-1); }), "MinimumSize", "MinimumSize -1");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetMaximumSize(-1); }), "MaximumSize", "MaximumSize -1");
  ExpectError(
    Size(cube, [](vtkODTSizingField* f) { f->SetSampleSpacing(-0.1); }), "SampleSpacing", "SampleSpacing -0.1");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetDimensions(16, 1, 16); }), "Dimensions", "Dimensions 16 1 16");
  ExpectError(Size(cube, [](vtkODTSizingField* f) { f->SetSampleSpacing(1e-4); }), "50 million",
    "SampleSpacing 1e-4 (a grid of 8e12 points)");
  {
    const Run again = Size(cube, [](vtkODTSizingField*) {});
    Check(again.errors.empty() && again.output->GetNumberOfPoints() == 16 * 16 * 16,
      "a good surface gives a 16^3 field after the failures");
  }

  std::printf("--- output of sphere.vtp, Dimensions 24 x 20 x 16\n");
  {
    const Run r = Size(sphere, [](vtkODTSizingField* f) { f->SetDimensions(24, 20, 16); });
    vtkImageData* image = r.output;
    int dims[3];
    image->GetDimensions(dims);
    Check(r.errors.empty() && dims[0] == 24 && dims[1] == 20 && dims[2] == 16, "extent from Dimensions");
    double ib[6], sb[6];
    image->GetBounds(ib);
    sphere->GetBounds(sb);
    bool covers = true;
    for (int a = 0; a < 3; ++a)
    {
      const double margin = 0.05 * 2.0; // Margin 0.05 x largest extent 2
      covers = covers && std::abs(ib[2 * a] - (sb[2 * a] - margin)) < 1e-9 &&
        std::abs(ib[2 * a + 1] - (sb[2 * a + 1] + margin)) < 1e-9;
    }
    Check(covers, "the grid covers the bounding box plus the margin (5% of the largest extent each side)");
    vtkDataArray* mu = image->GetPointData()->GetArray("Sizing");
    vtkDataArray* rho = image->GetPointData()->GetArray("Density");
    vtkDataArray* surf = image->GetPointData()->GetArray("SurfaceDensity");
    vtkDataArray* lfs = image->GetPointData()->GetArray("LocalFeatureSize");
    Check(mu && rho && surf && lfs, "arrays Sizing, Density, SurfaceDensity, LocalFeatureSize");
    Check(image->GetPointData()->GetScalars() == rho, "Density is the active point scalars");
    if (mu && rho && surf && lfs)
    {
      const double lo = FieldValue(image, "MinimumSize"), hi = FieldValue(image, "MaximumSize");
      double mumin = VTK_DOUBLE_MAX, rhomax = 0, surfmax = 0, worst = 0;
      bool clamped = true;
      for (vtkIdType i = 0; i < mu->GetNumberOfTuples(); ++i)
      {
        mumin = std::min(mumin, mu->GetTuple1(i));
        clamped = clamped && mu->GetTuple1(i) >= lo && mu->GetTuple1(i) <= hi;
        rhomax = std::max(rhomax, rho->GetTuple1(i));
        surfmax = std::max(surfmax, surf->GetTuple1(i));
      }
      for (vtkIdType i = 0; i < mu->GetNumberOfTuples(); ++i)
      {
        const double ratio = mumin / mu->GetTuple1(i);
        worst = std::max(worst, std::abs(rho->GetTuple1(i) - std::pow(ratio, 5)));
        worst = std::max(worst, std::abs(surf->GetTuple1(i) - std::pow(ratio, 4)));
      }
      std::printf("      clamps [%g, %g], sizing from %g, lfs on the surface %g .. %g\n", lo, hi, mumin,
        FieldValue(image, "MinimumLocalFeatureSize"), FieldValue(image, "MaximumLocalFeatureSize"));
      Check(clamped, "every Sizing value within [MinimumSize, MaximumSize] of the field data");
      Check(std::abs(lo - 0.01 * std::sqrt(12.0)) < 1e-12 && std::abs(hi - 0.15 * std::sqrt(12.0)) < 1e-12,
        "automatic clamps: 1% and 15% of the diagonal");
      Check(rhomax == 1.0 && surfmax == 1.0, "Density and SurfaceDensity have maximum 1");
      Check(worst < 1e-12, "Density = (min mu / mu)^5, SurfaceDensity = (min mu / mu)^4");
      // Unit sphere: the lfs is about 1 on the surface (the polyhedron is
      // sampled at the grid spacing, 0.1).
      Check(FieldValue(image, "MinimumLocalFeatureSize") > 0.8 && FieldValue(image, "MaximumLocalFeatureSize") < 1.1,
        "sphere: surface lfs within [0.8, 1.1]");
    }
  }

  std::printf("--- MinimumPoleAngle 100 on thin_thick.vtp: the block's right-angle edges are no features\n");
  {
    double edge[2], fin[2];
    for (int filtered = 0; filtered < 2; ++filtered)
    {
      const Run r = Size(thinThick, [filtered, finX, finYZ](vtkODTSizingField* f) {
        f->SetDimensions(finX, finYZ, finYZ);
        f->SetMinimumPoleAngle(filtered ? 100.0 : 0.0);
      });
      double e[3] = { -1.0, -1.0, 0.0 }, c[3] = { 1.8, 0.0, 0.0 };
      vtkDataArray* mu = r.output->GetPointData()->GetArray("Sizing");
      edge[filtered] = mu ? mu->GetTuple1(r.output->FindPoint(e)) : -1;
      fin[filtered] = mu ? mu->GetTuple1(r.output->FindPoint(c)) : -1;
      Check(r.errors.empty() && mu, filtered ? "field with the filter" : "field without the filter");
    }
    std::printf("      sizing at the block's edge (-1, -1, 0): %.4f without, %.4f with; in the fin %.4f and %.4f\n",
      edge[0], edge[1], fin[0], fin[1]);
    Check(edge[1] > 3 * edge[0], "with the filter the block's edge is 3 times coarser or more");
    Check(std::abs(fin[1] - fin[0]) < 0.1 * fin[0], "the fin's sizing stays within 10%");
  }

  std::printf("--- SampleSpacing 0.1 on sphere.vtp, in a pipeline feeding vtkODTMesher\n");
  {
    vtkNew<vtkODTSizingField> sizing;
    sizing->SetInputData(sphere);
    sizing->SetSampleSpacing(0.1);
    vtkNew<vtkODTMesher> mesher;
    mesher->SetInputData(sphere);
    mesher->SetInputConnection(1, sizing->GetOutputPort());
    mesher->SetNumberOfInteriorPoints(200);
    mesher->RemeshBoundaryOff(); // the sizing field's input reaches the mesher unchanged
    mesher->SetOptimizerToLBFGS();
    mesher->SetMaxIterations(10);
    vtkNew<odttest::MessageCatcher> catcher;
    mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
    mesher->AddObserver(vtkCommand::WarningEvent, catcher);
    sizing->AddObserver(vtkCommand::ErrorEvent, catcher);
    mesher->Update();
    vtkImageData* image = sizing->GetOutput();
    int dims[3], whole[6];
    double spacing[3];
    image->GetDimensions(dims);
    image->GetSpacing(spacing);
    sizing->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    std::printf("      dimensions %d %d %d, spacing %g, whole extent %d..%d\n", dims[0], dims[1], dims[2], spacing[0],
      whole[0], whole[1]);
    // 2 + 2 x 0.1 margin = 2.2 -> 22 cells, 23 points.
    Check(dims[0] == 23 && dims[1] == 23 && dims[2] == 23 && spacing[0] == 0.1 && spacing[2] == 0.1,
      "23^3 points at spacing 0.1");
    Check(whole[1] == 22 && whole[3] == 22 && whole[5] == 22, "WHOLE_EXTENT set from the data (0..22)");
    // The one warning allowed is the quality floor's verdict on this quick,
    // kept-boundary run (issue 34: a warning, not an error, for a run the
    // user cut short).
    const auto count = [](const std::string& text, const std::string& what) {
      int n = 0;
      for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
      {
        ++n;
      }
      return n;
    };
    Check(catcher->Errors.empty() &&
        count(catcher->Warnings, "Warning: In") == count(catcher->Warnings, "Quality floor not met"),
      "no errors or warnings in the pipeline (but the quality floor's)");
    if (!catcher->Errors.empty() || !catcher->Warnings.empty())
      std::printf("      errors: %s\n      warnings: %s\n", catcher->Errors.c_str(), catcher->Warnings.c_str());
    Check(mesher->GetOutput()->GetNumberOfCells() > 0, "the mesher meshes with the sizing field on port 1");
    const vtkMTimeType before = image->GetMTime();
    mesher->Update();
    Check(sizing->GetOutput()->GetMTime() == before, "a second Update does not recompute the field");
  }

  std::printf("--- end to end: thin_thick.vtp -> ODTSizingField -> ODTMesher port 1\n");
  {
    const auto inFin = [](const double* c) { return c[0] > 1.1; };
    const auto inCore = [](const double* c) {
      return std::abs(c[0]) < 0.7 && std::abs(c[1]) < 0.7 && std::abs(c[2]) < 0.7;
    };
    double ratio[2] = { 0, 0 };
    for (int graded = 1; graded >= 0; --graded)
    {
      vtkNew<vtkODTSizingField> sizing;
      sizing->SetInputData(thinThick);
      sizing->SetDimensions(finX, finYZ, finYZ);
      vtkNew<vtkODTMesher> mesher;
      mesher->SetInputData(thinThick);
      if (graded)
      {
        mesher->SetInputConnection(1, sizing->GetOutputPort());
      }
      mesher->SetNumberOfInteriorPoints(e2ePoints);
      mesher->RemeshBoundaryOff(); // the grading is the interior points' alone
      mesher->SetOptimizerToLBFGS();
      mesher->SetMaxIterations(e2eIterations);
      if (reduced)
      {
        mesher->SetImprovementPasses(2); // the quality improvement is most of the time under the sanitizers
      }
      mesher->SetRandomSeed(1);
      vtkNew<odttest::MessageCatcher> catcher;
      mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
      sizing->AddObserver(vtkCommand::ErrorEvent, catcher);
      mesher->Update();
      vtkUnstructuredGrid* mesh = mesher->GetOutput();
      Check(catcher->Errors.empty() && mesh->GetNumberOfCells() > 0, graded ? "graded mesh" : "uniform mesh");
      if (graded)
      {
        vtkImageData* image = sizing->GetOutput();
        double fin[3] = { 1.8, 0, 0 }, core[3] = { 0, 0, 0 };
        const vtkIdType f = image->FindPoint(fin), c = image->FindPoint(core);
        vtkDataArray* mu = image->GetPointData()->GetArray("Sizing");
        std::printf("      sizing: %g in the fin (x = 1.8), %g at the block's centre\n", mu->GetTuple1(f),
          mu->GetTuple1(c));
        Check(mu->GetTuple1(f) < 0.5 * mu->GetTuple1(c), "the sizing in the fin is less than half the block's");
      }
      int nFin = 0, nCore = 0;
      const double hFin = MeanEdgeLength(mesh, inFin, nFin), hCore = MeanEdgeLength(mesh, inCore, nCore);
      ratio[graded] = hFin > 0 ? hCore / hFin : 0;
      std::printf("      %s: %lld tets; fin %d tets, mean edge %.4f; block core %d tets, mean edge %.4f; ratio %.3f\n",
        graded ? "graded " : "uniform", static_cast<long long>(mesh->GetNumberOfCells()), nFin, hFin, nCore, hCore,
        ratio[graded]);
      Check(nFin > 50 && nCore > 50, "tets in the fin and in the block's core");
    }
    Check(ratio[1] >= 1.8, "graded: mean edge length in the block's core >= 1.8 x that in the fin");
    Check(ratio[1] > 1.3 * ratio[0], "the sizing field grades the mesh more than the uniform density (x 1.3)");
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
