// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtVTKTestUtilities.h
 * @brief Shared checks of the VTK-level tests: reading Data/, catching the
 *        filter's error and warning messages, and the mesh properties a user
 *        relies on.
 */
#ifndef odtVTKTestUtilities_h
#define odtVTKTestUtilities_h

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMassProperties.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLPolyDataReader.h"

#include "odtGeometry.h"
#include "odtSurfaceCheck.h"
#include "odtTestCheck.h"
#include "odtTypes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace odttest
{

// The sanitizer tier's reduced mode (ODT_TEST_REDUCED): one definition, the
// core tests' (Testing/odtTestCheck.h).
using odt::test::Reduced;

inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  std::fflush(stdout);
  if (!ok)
  {
    ++Failures();
  }
}

/// The value of the one-tuple field data array `name` of `data` (the
/// filters' run figures), or `missing` when there is no such array.
inline double FieldValue(vtkDataObject* data, const char* name, double missing = std::nan(""))
{
  vtkDataArray* a = data ? data->GetFieldData()->GetArray(name) : nullptr;
  return a && a->GetNumberOfTuples() == 1 ? a->GetTuple1(0) : missing;
}

inline vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> pd = reader->GetOutput();
  return pd;
}

/// Records the error and warning events of an algorithm (instead of
/// printing them), so tests can assert on the message.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings) += text + "\n";
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
  std::string Errors, Warnings;
};

struct MeshCheck
{
  vtkIdType nonTetra = 0;
  vtkIdType nonPositive = 0;
  double volume = 0.0;
  bool boundaryIsInput = false;
  vtkIdType movedInputVertices = 0;
};

/// The corners of cell `cell` (a tetrahedron) into p; returns its point ids.
inline const vtkIdType* TetPoints(vtkUnstructuredGrid* mesh, vtkIdType cell, double p[4][3])
{
  vtkIdType n;
  const vtkIdType* ids;
  mesh->GetCellPoints(cell, n, ids);
  for (int k = 0; k < 4; ++k)
  {
    mesh->GetPoint(ids[k], p[k]);
  }
  return ids;
}

/// The properties promised by vtkODTMesher, against the (clean, closed)
/// input surface: tetrahedra only, positive volumes, the boundary faces are
/// exactly the input triangles (as vertex triples), the input vertices come
/// first and unmoved.
inline MeshCheck CheckMesh(vtkUnstructuredGrid* mesh, vtkPolyData* surface)
{
  MeshCheck c;
  std::map<std::array<vtkIdType, 3>, int> faces;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    if (mesh->GetCellType(cell) != VTK_TETRA)
    {
      ++c.nonTetra;
      continue;
    }
    double p[4][3];
    const vtkIdType* ids = TetPoints(mesh, cell, p);
    double a[3], b[3], d[3];
    for (int k = 0; k < 3; ++k)
    {
      a[k] = p[1][k] - p[0][k];
      b[k] = p[2][k] - p[0][k];
      d[k] = p[3][k] - p[0][k];
    }
    const double vol =
      (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0])) /
      6.0;
    c.volume += vol;
    c.nonPositive += !(vol > 0.0);
    const int f[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
    for (const auto& face : f)
    {
      std::array<vtkIdType, 3> key = { ids[face[0]], ids[face[1]], ids[face[2]] };
      std::sort(key.begin(), key.end());
      ++faces[key];
    }
  }
  std::set<std::array<vtkIdType, 3>> hull, input;
  for (const auto& [key, count] : faces)
  {
    if (count == 1)
    {
      hull.insert(key);
    }
  }
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    std::array<vtkIdType, 3> key = { ids[0], ids[1], ids[2] };
    std::sort(key.begin(), key.end());
    input.insert(key);
  }
  c.boundaryIsInput = hull == input;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    surface->GetPoint(i, p);
    if (i >= mesh->GetNumberOfPoints())
    {
      ++c.movedInputVertices;
      continue;
    }
    mesh->GetPoint(i, q);
    c.movedInputVertices += !(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]);
  }
  return c;
}

/// Smallest and largest dihedral angle (degrees) of a tet, computed
/// independently of the filter: at each edge (a, b), the angle between the
/// other two vertices projected onto the plane orthogonal to the edge.
inline std::pair<double, double> DihedralRange(const double p[4][3])
{
  double lo = 180.0, hi = 0.0;
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      int others[2], n = 0;
      for (int k = 0; k < 4; ++k)
      {
        if (k != a && k != b)
        {
          others[n++] = k;
        }
      }
      double e[3], u[3], v[3];
      for (int k = 0; k < 3; ++k)
      {
        e[k] = p[b][k] - p[a][k];
        u[k] = p[others[0]][k] - p[a][k];
        v[k] = p[others[1]][k] - p[a][k];
      }
      const double ee = vtkMath::Dot(e, e), ue = vtkMath::Dot(u, e) / ee, ve = vtkMath::Dot(v, e) / ee;
      for (int k = 0; k < 3; ++k)
      {
        u[k] -= ue * e[k];
        v[k] -= ve * e[k];
      }
      const double angle = vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v));
      lo = std::min(lo, angle);
      hi = std::max(hi, angle);
    }
  }
  return { lo, hi };
}

/// The MinDihedralAngle and MaxDihedralAngle cell arrays of an output against
/// DihedralRange on every tet: the largest difference (NaN without the
/// arrays), and the extremes over the mesh.
struct DihedralArrayCheck
{
  double error = std::nan("");
  double lo = 180.0;
  double hi = 0.0;
};

inline DihedralArrayCheck CheckDihedralArrays(vtkUnstructuredGrid* mesh)
{
  DihedralArrayCheck c;
  vtkDataArray* minAngle = mesh->GetCellData()->GetArray("MinDihedralAngle");
  vtkDataArray* maxAngle = mesh->GetCellData()->GetArray("MaxDihedralAngle");
  if (!minAngle || !maxAngle)
  {
    return c;
  }
  c.error = 0.0;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    double p[4][3];
    TetPoints(mesh, cell, p);
    const auto [lo, hi] = DihedralRange(p);
    c.error = std::max({ c.error, std::abs(lo - minAngle->GetTuple1(cell)), std::abs(hi - maxAngle->GetTuple1(cell)) });
    c.lo = std::min(c.lo, lo);
    c.hi = std::max(c.hi, hi);
  }
  return c;
}

/// A copy of a closed surface without its first triangle: the open surface
/// every filter must refuse.
inline vtkSmartPointer<vtkPolyData> WithoutFirstTriangle(vtkPolyData* closed)
{
  auto open = vtkSmartPointer<vtkPolyData>::New();
  open->DeepCopy(closed);
  vtkNew<vtkCellArray> polys;
  for (vtkIdType c = 1; c < closed->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    closed->GetCellPoints(c, n, ids);
    polys->InsertNextCell(n, ids);
  }
  open->SetPolys(polys);
  return open;
}

/// The edges of a tet mesh, each once, as (smaller id, larger id).
inline std::set<std::pair<vtkIdType, vtkIdType>> UniqueEdges(vtkUnstructuredGrid* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        edges.insert(std::minmax(ids[i], ids[j]));
      }
    }
  }
  return edges;
}

/// A core surface (odtTestShapes.h) as vtkPolyData, points and triangles in order.
inline vtkSmartPointer<vtkPolyData> ToPolyData(const odt::SurfaceMesh& s)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const odt::Vec3& p : s.points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const odt::Triangle& t : s.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

/// What the default (remeshed-boundary) mode promises about the output's boundary.
struct RemeshedBoundaryCheck
{
  bool closedManifold = false; ///< the faces used by one tet pass the mesher's own surface check
  std::string problem;         ///< that check's message when not
  int components = 0;          ///< closed components of the boundary
  bool flagsMatch = false;     ///< BoundaryPoint is 1 exactly on the boundary faces' vertices
  double maxDistance = 0.0;    ///< largest distance of a boundary vertex to the input surface
  double enclosedVolume = 0.0; ///< volume the boundary faces enclose
};

/// The faces of `mesh` used by exactly one tet, as a surface on the mesh's points.
inline odt::SurfaceMesh BoundaryFaces(vtkUnstructuredGrid* mesh)
{
  std::map<std::array<vtkIdType, 3>, std::pair<int, std::array<vtkIdType, 3>>> faces; // sorted -> (count, oriented)
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(cell, n, ids);
    // Outward faces of a positively oriented tet.
    const int f[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
    for (const auto& face : f)
    {
      std::array<vtkIdType, 3> oriented = { ids[face[0]], ids[face[1]], ids[face[2]] };
      std::array<vtkIdType, 3> key = oriented;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      ++entry.first;
      entry.second = oriented;
    }
  }
  odt::SurfaceMesh s;
  s.points.resize(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, s.points[i].data());
  }
  for (const auto& [key, entry] : faces)
  {
    if (entry.first == 1)
    {
      s.triangles.push_back({ static_cast<int>(entry.second[0]), static_cast<int>(entry.second[1]),
        static_cast<int>(entry.second[2]) });
    }
  }
  return s;
}

inline RemeshedBoundaryCheck CheckRemeshedBoundary(vtkUnstructuredGrid* mesh, vtkPolyData* input)
{
  RemeshedBoundaryCheck c;
  odt::SurfaceMesh boundary = BoundaryFaces(mesh);
  std::vector<char> onBoundary(boundary.points.size(), 0);
  for (const odt::Triangle& t : boundary.triangles)
  {
    for (const int v : t)
    {
      onBoundary[v] = 1;
    }
  }
  vtkDataArray* flags = mesh->GetPointData()->GetArray("BoundaryPoint");
  c.flagsMatch = flags != nullptr;
  for (vtkIdType i = 0; flags && i < flags->GetNumberOfTuples(); ++i)
  {
    c.flagsMatch = c.flagsMatch && (flags->GetTuple1(i) != 0) == (onBoundary[i] != 0);
  }
  odt::SurfaceMesh checked = boundary;
  const odt::SurfaceReport report = odt::CheckAndRepairSurface(checked);
  c.closedManifold = report.ok && report.reorientedTriangles == 0 && !report.flipped;
  c.problem = report.ok ? (c.closedManifold ? "" : "the boundary faces needed an orientation repair") : report.message;
  c.components = report.components;
  c.enclosedVolume = report.enclosedVolume;
  std::vector<std::array<odt::Vec3, 3>> triangles;
  auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    std::array<odt::Vec3, 3> t;
    for (int k = 0; k < 3; ++k)
    {
      input->GetPoint(ids[k], t[k].data());
    }
    triangles.push_back(t);
  }
  for (std::size_t v = 0; v < boundary.points.size(); ++v)
  {
    if (!onBoundary[v])
    {
      continue;
    }
    double best = VTK_DOUBLE_MAX;
    for (const auto& t : triangles)
    {
      best = std::min(best, (odt::ClosestPointOnTriangle(boundary.points[v], t[0], t[1], t[2]) - boundary.points[v]).norm());
    }
    c.maxDistance = std::max(c.maxDistance, best);
  }
  return c;
}

inline double EnclosedVolume(vtkPolyData* surface)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(surface);
  mass->Update();
  return mass->GetVolume();
}

} // namespace odttest

#endif
