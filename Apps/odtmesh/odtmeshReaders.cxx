// SPDX-License-Identifier: BSD-3-Clause
#include "odtmeshReaders.h"

#include "odtMeshFiles.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <vector>

namespace odtmesh
{

namespace
{
vtkSmartPointer<vtkUnstructuredGrid> FromMeshFile(const odt::MeshFile& file)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(file.points.size()));
  for (std::size_t i = 0; i < file.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), file.points[i].data());
  }
  grid->SetPoints(points);
  grid->AllocateExact(static_cast<vtkIdType>(file.tets.size()), 4);
  vtkNew<vtkIntArray> regions;
  regions->SetName("RegionId");
  for (std::size_t t = 0; t < file.tets.size(); ++t)
  {
    const vtkIdType ids[4] = { file.tets[t][0], file.tets[t][1], file.tets[t][2], file.tets[t][3] };
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    regions->InsertNextValue(file.regions[t]);
  }
  // One region is no region (and 0, Medit's and TetGen's "no reference",
  // is not a valid RegionId for the FEM writers): RegionId only when the
  // file has several.
  if (std::adjacent_find(file.regions.begin(), file.regions.end(), std::not_equal_to<int>()) != file.regions.end())
  {
    grid->GetCellData()->AddArray(regions);
  }
  return grid;
}
} // namespace

vtkSmartPointer<vtkUnstructuredGrid> ReadTetMesh(const std::string& path, long& skipped, std::string& error)
{
  skipped = 0;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".msh" || ext == ".mesh")
  {
    odt::MeshFile file;
    error = ext == ".msh" ? odt::ReadGmsh(path, file) : odt::ReadMedit(path, file);
    skipped = file.skippedElements;
    return error.empty() ? FromMeshFile(file) : nullptr;
  }
  if (ext == ".vtu")
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    return reader->GetOutput();
  }
  if (ext == ".vtk")
  {
    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    if (!reader->IsFileUnstructuredGrid())
    {
      error = "'" + path + "' is not a legacy VTK unstructured grid file";
      return nullptr;
    }
    reader->Update();
    return reader->GetOutput();
  }
  error = "'" + path + "': unknown mesh format '" + ext + "' (expected .vtu, .vtk, .msh or .mesh)";
  return nullptr;
}

vtkSmartPointer<vtkPolyData> ReadPolygonSurface(const std::string& path, std::string& error)
{
  odt::SurfaceFile file;
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  error = ext == ".obj" ? odt::ReadOBJ(path, file) : odt::ReadOFF(path, file);
  if (!error.empty())
  {
    return nullptr;
  }
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(file.points.size()));
  for (std::size_t i = 0; i < file.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), file.points[i].data());
  }
  surface->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  std::vector<vtkIdType> ids;
  for (const std::vector<int>& polygon : file.polygons)
  {
    ids.assign(polygon.begin(), polygon.end());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  surface->SetPolys(polys);
  return surface;
}

} // namespace odtmesh
