// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtBenchmarkUtilities.h
 * @brief Helpers shared by the benchmark programs (odt_benchmark, odt_table1):
 *        reading a boundary surface from a .vtp and adapting a density grid
 *        (.vti) to odt::DensityField.
 *
 * Header-only on purpose: each benchmark is a single translation unit, and a
 * library for two small functions would only add a target to keep in sync.
 */
#ifndef odtBenchmarkUtilities_h
#define odtBenchmarkUtilities_h

#include "odtDensity.h"
#include "odtTypes.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkImageBSplineCoefficients.h"
#include "vtkImageBSplineInterpolator.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <sys/resource.h>

#include <algorithm>
#include <string>

namespace odt
{
namespace bench
{

/// The density grid through the same cubic B-spline interpolation as
/// vtkODTMesher (floor 1e-6 of the maximum). Uses the image's active point
/// scalars; Evaluate() takes normalised coordinates and maps them back to the
/// image's (user) coordinates with `n`.
class GridDensity : public odt::DensityField
{
public:
  GridDensity(vtkImageData* image, const odt::Normalisation& n)
    : Norm(n)
  {
    vtkNew<vtkImageBSplineCoefficients> coefficients;
    coefficients->SetInputData(image);
    coefficients->SetOutputScalarTypeToDouble();
    coefficients->Update();
    this->Coefficients = coefficients->GetOutput();
    this->Interpolator->SetSplineDegree(3);
    this->Interpolator->Initialize(this->Coefficients);
    this->Interpolator->Update();
    double range[2];
    image->GetPointData()->GetScalars()->GetRange(range);
    this->Max = range[1];
    this->Coefficients->GetBounds(this->Bounds);
  }
  double Evaluate(const odt::Vec3& u) const override
  {
    odt::Vec3 p = this->Norm.FromUnit(u);
    double q[3];
    for (int k = 0; k < 3; ++k)
    {
      q[k] = std::clamp(p[k], this->Bounds[2 * k], this->Bounds[2 * k + 1]);
    }
    double v = 0.0;
    this->Interpolator->Interpolate(q, &v);
    return std::max(v, 1e-6 * this->Max);
  }
  double UpperBound() const override { return 1.25 * this->Max; }

private:
  odt::Normalisation Norm;
  vtkSmartPointer<vtkImageData> Coefficients;
  vtkNew<vtkImageBSplineInterpolator> Interpolator;
  double Max = 1.0;
  double Bounds[6];
};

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
