// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtmeshReaders.h
 * @brief The tetrahedral meshes `odtmesh --optimize` reads: VTK XML (.vtu),
 *        legacy VTK (.vtk) unstructured grids, Gmsh (.msh, ASCII 2.2 and
 *        4.1) and Medit (.mesh), as a vtkUnstructuredGrid for the ODT Mesh
 *        Optimizer.
 *
 * .msh and .mesh go through the core's readers (odtMeshFiles.h): their
 * 4-node tetrahedra become VTK_TETRA cells (Gmsh's and Medit's node order is
 * VTK's) with the cell array `RegionId` (physical groups, or references)
 * when there are several regions;
 * their other elements (boundary triangles, lines, points) are left out.
 */
#ifndef odtmeshReaders_h
#define odtmeshReaders_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <string>

namespace odtmesh
{

/// The mesh in `path`, by its extension; null with `error` set (one
/// sentence) when it cannot be read. `skipped` counts the elements of a
/// .msh/.mesh file that are not tetrahedra.
vtkSmartPointer<vtkUnstructuredGrid> ReadTetMesh(const std::string& path, long& skipped, std::string& error);

/// The OFF or OBJ surface in `path` (odt::ReadOFF, odt::ReadOBJ, by the
/// extension) as polygons; null with `error` set when it cannot be read.
vtkSmartPointer<vtkPolyData> ReadPolygonSurface(const std::string& path, std::string& error);

} // namespace odtmesh

#endif
