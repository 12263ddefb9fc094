// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBenchmarkUtilities.h
 * @brief Helpers shared by the benchmark programs (odt_benchmark, odt_table1):
 *        reading a boundary surface from a .vtp and reading a density grid
 *        (.vti) through the filters' odt::DensityField adaptor.
 *
 * Header-only on purpose: each benchmark is a single translation unit, and a
 * library for two small functions would only add a target to keep in sync.
 */
#ifndef odtBenchmarkUtilities_h
#define odtBenchmarkUtilities_h

#include "odtDensity.h"
#include "odtTypes.h"
#include "odtVTKAdaptors.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace odt
{
namespace bench
{

/**
 * The density grid as vtkODTMesher reads it: its active point scalars
 * through the filters' density adaptor (odt::vtkadaptors::MakeImageDensity:
 * cubic B-spline interpolation, floored at DefaultDensityFloor of the
 * maximum, clamped to the grid outside it). Evaluate() takes normalised
 * coordinates and maps them back to the image's (user) coordinates with
 * `n`. Exits with the reason when the grid is not a valid density.
 */
inline std::unique_ptr<odt::DensityField> MakeGridDensity(vtkImageData* image, const odt::Normalisation& n)
{
  double bounds[6];
  image->GetBounds(bounds);
  std::string error, warning;
  std::unique_ptr<odt::DensityField> density = odt::vtkadaptors::MakeImageDensity(
    image, image->GetPointData()->GetScalars(), bounds, n, odt::DefaultDensityFloor, error, warning);
  if (!density)
  {
    std::fprintf(stderr, "density grid: %s\n", error.c_str());
    std::exit(1);
  }
  return density;
}

/// Peak resident memory of this process so far, in MB (getrusage).
inline double PeakMemoryMB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

/// The points and triangles of a polydata's triangles, in its coordinates.
inline odt::SurfaceMesh FromPolyData(vtkPolyData* pd)
{
  odt::SurfaceMesh s;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    s.points.emplace_back(p[0], p[1], p[2]);
  }
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    if (n == 3)
    {
      s.triangles.push_back({ static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
    }
  }
  return s;
}

/// The points and triangles of a .vtp surface, in its own coordinates
/// (empty when the file cannot be read).
inline odt::SurfaceMesh ReadSurface(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return FromPolyData(reader->GetOutput());
}

} // namespace bench
} // namespace odt

#endif
