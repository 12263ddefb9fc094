// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMeshOptimizer on a TetGen -pq1.414 mesh of Data/cube_coarse.vtp with two
// regions (RegionId by the side of x = 0), a linear point array and a cell
// array:
//  - the boundary faces and the region interfaces of the output are the
//    input's, bit for bit (coordinate triples);
//  - every tet has a positive volume, the volume is the input's;
//  - the quality improves (field MeanRadiusRatio above InputMeanRadiusRatio,
//    MinDihedralAngle above InputMinDihedralAngle);
//  - the point data are carried: a linear field stays exactly linear
//    (barycentric interpolation), the cell data follow the regions;
//  - the field data and the history are there;
//  - bad input (non-tet cells, an inverted tet, a non-manifold boundary, an
//    empty mesh, a missing region array) gives an error and an empty output.
#include "odtVTKTestUtilities.h"

#include "odtTetGenCall.h"

#include "vtkCellTypes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkODTMeshOptimizer.h"
#include "vtkPoints.h"
#include "vtkTable.h"

using odttest::Check;

namespace
{

using FaceKey = std::array<double, 9>;

double Linear(const double p[3])
{
  return 1.0 + 2.0 * p[0] - 3.0 * p[1] + 0.5 * p[2];
}

/// A TetGen -pq1.414 mesh of `surface` as a grid of tets, with the point
/// array `Linear`, the cell arrays `RegionId` (1 for centroids at x < 0, 2
/// else) and `Material` (10 × RegionId).
vtkSmartPointer<vtkUnstructuredGrid> TetGenGrid(vtkPolyData* surface, double maxVolume)
{
  odt::SurfaceMesh plc;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    plc.points.emplace_back(surface->GetPoint(i));
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    surface->GetCellPoints(c, ids);
    plc.triangles.push_back({ int(ids->GetId(0)), int(ids->GetId(1)), int(ids->GetId(2)) });
  }
  odt::TetMesh mesh;
  const std::string switches = "pq1.414a" + std::to_string(maxVolume) + "Q";
  const std::string error = odt::detail::TetGenMesh(switches.c_str(), plc, mesh);
  Check(error.empty(), "TetGen meshes the input (" + error + ")");
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> linear;
  linear->SetName("Linear");
  for (const odt::Vec3& p : mesh.points)
  {
    points->InsertNextPoint(p.data());
    linear->InsertNextValue(Linear(p.data()));
  }
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(linear);
  vtkNew<vtkIntArray> region, material;
  region->SetName("RegionId");
  material->SetName("Material");
  for (const odt::Tetrahedron& t : mesh.tets)
  {
    const vtkIdType cell[4] = { t[0], t[1], t[2], t[3] };
    grid->InsertNextCell(VTK_TETRA, 4, cell);
    double x = 0.0;
    for (int v : t)
    {
      x += mesh.points[v][0];
    }
    region->InsertNextValue(x < 0.0 ? 1 : 2);
    material->InsertNextValue(x < 0.0 ? 10 : 20);
  }
  grid->GetCellData()->AddArray(region);
  grid->GetCellData()->AddArray(material);
  return grid;
}

/// The faces of one tet, and those between tets of different RegionId, as
/// sorted coordinate triples (equal only when bit for bit the same).
void Faces(vtkUnstructuredGrid* grid, std::set<FaceKey>& boundary, std::set<FaceKey>& interfaces)
{
  vtkDataArray* region = grid->GetCellData()->GetArray("RegionId");
  std::map<std::array<vtkIdType, 3>, std::vector<vtkIdType>> faces;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (int f = 0; f < 4; ++f)
    {
      std::array<vtkIdType, 3> key = { ids->GetId((f + 1) % 4), ids->GetId((f + 2) % 4), ids->GetId((f + 3) % 4) };
      std::sort(key.begin(), key.end());
      faces[key].push_back(c);
    }
  }
  for (const auto& [key, cells] : faces)
  {
    std::array<std::array<double, 3>, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      grid->GetPoint(key[k], p[k].data());
    }
    std::sort(p.begin(), p.end());
    const FaceKey coordinates = { p[0][0], p[0][1], p[0][2], p[1][0], p[1][1], p[1][2], p[2][0], p[2][1], p[2][2] };
    if (cells.size() == 1)
    {
      boundary.insert(coordinates);
    }
    else if (region && region->GetTuple1(cells[0]) != region->GetTuple1(cells[1]))
    {
      interfaces.insert(coordinates);
    }
  }
}

struct Run
{
  vtkSmartPointer<vtkUnstructuredGrid> output;
  vtkSmartPointer<vtkTable> history;
  std::string errors, warnings;
};

Run Optimize(vtkUnstructuredGrid* input, const char* regionArray = "RegionId")
{
  vtkNew<vtkODTMeshOptimizer> optimizer;
  optimizer->SetInputData(input);
  optimizer->SetOptimizerToLBFGS();
  optimizer->SetMaxIterations(60);
  optimizer->SetRegionArray(regionArray);
  vtkNew<odttest::MessageCatcher> catcher;
  optimizer->AddObserver(vtkCommand::ErrorEvent, catcher);
  optimizer->AddObserver(vtkCommand::WarningEvent, catcher);
  optimizer->Update();
  Run r;
  r.output = optimizer->GetOutput();
  r.history = vtkTable::SafeDownCast(optimizer->GetOutputDataObject(1));
  r.errors = catcher->Errors;
  r.warnings = catcher->Warnings;
  return r;
}

void TestCube(const std::string& data)
{
  std::printf("--- a TetGen -pq1.414 mesh of Data/cube_coarse.vtp, two regions, LBFGS + sliver + improvement\n");
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkSmartPointer<vtkUnstructuredGrid> input = TetGenGrid(surface, 0.005);
  const Run r = Optimize(input);
  vtkUnstructuredGrid* out = r.output;
  Check(r.errors.empty(), "no error (got '" + r.errors + "')");
  std::printf("  %lld -> %lld points, %lld -> %lld tets\n", (long long)input->GetNumberOfPoints(),
    (long long)out->GetNumberOfPoints(), (long long)input->GetNumberOfCells(), (long long)out->GetNumberOfCells());

  std::set<FaceKey> inBoundary, inInterfaces, outBoundary, outInterfaces;
  Faces(input, inBoundary, inInterfaces);
  Faces(out, outBoundary, outInterfaces);
  Check(inBoundary == outBoundary,
    "the boundary faces are the input's, bit for bit (" + std::to_string(outBoundary.size()) + " vs " +
      std::to_string(inBoundary.size()) + ")");
  Check(!inInterfaces.empty() && inInterfaces == outInterfaces,
    "the region interfaces are the input's, bit for bit (" + std::to_string(outInterfaces.size()) + " vs " +
      std::to_string(inInterfaces.size()) + "), RegionId carried to every tet");

  double inVolume = 0.0, outVolume = 0.0;
  vtkIdType nonPositive = 0;
  vtkDataArray* volume = out->GetCellData()->GetArray("Volume");
  for (vtkIdType c = 0; volume && c < out->GetNumberOfCells(); ++c)
  {
    outVolume += volume->GetTuple1(c);
    nonPositive += !(volume->GetTuple1(c) > 0.0);
  }
  const odttest::MeshCheck inCheck = odttest::CheckMesh(input, surface);
  const odttest::MeshCheck outCheck = odttest::CheckMesh(out, surface);
  inVolume = inCheck.volume;
  std::printf("  volume %.15f -> %.15f (array %.15f)\n", inVolume, outCheck.volume, outVolume);
  Check(volume && nonPositive == 0 && outCheck.nonPositive == 0, "every tet has a positive volume");
  Check(std::abs(outCheck.volume - inVolume) <= 1e-12 * inVolume, "the volume is the input's (relative 1e-12)");

  const double meanIn = odttest::FieldValue(out, "InputMeanRadiusRatio"), meanOut = odttest::FieldValue(out, "MeanRadiusRatio");
  const double minIn = odttest::FieldValue(out, "InputMinDihedralAngle"), minOut = odttest::FieldValue(out, "MinDihedralAngle");
  std::printf("  mean radius ratio %.4f -> %.4f, min dihedral %.2f -> %.2f, below 20° %.0f -> %.0f\n", meanIn,
    meanOut, minIn, minOut, odttest::FieldValue(out, "InputSliversBelow20"), odttest::FieldValue(out, "SliversBelow20"));
  Check(meanOut > meanIn + 0.02, "the mean radius ratio improves by more than 0.02");
  Check(minOut > minIn, "the smallest dihedral angle gets larger");
  Check(odttest::FieldValue(out, "InterfaceFaces") == static_cast<double>(inInterfaces.size()) &&
      odttest::FieldValue(out, "BoundaryFaces") == static_cast<double>(inBoundary.size()),
    "field data BoundaryFaces and InterfaceFaces count the kept faces");

  vtkDataArray* linear = out->GetPointData()->GetArray("Linear");
  double worst = 0.0;
  for (vtkIdType i = 0; linear && i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    worst = std::max(worst, std::abs(linear->GetTuple1(i) - Linear(p)));
  }
  std::printf("  the linear point array: largest error %.3g\n", worst);
  Check(linear && worst < 1e-12, "a linear point array stays linear (barycentric interpolation, error < 1e-12)");
  vtkDataArray* material = out->GetCellData()->GetArray("Material");
  vtkDataArray* region = out->GetCellData()->GetArray("RegionId");
  bool follows = material && region;
  for (vtkIdType c = 0; follows && c < out->GetNumberOfCells(); ++c)
  {
    follows = material->GetTuple1(c) == 10.0 * region->GetTuple1(c);
  }
  Check(follows, "the cell arrays come from the input tet of the same region");
  Check(out->GetPointData()->GetArray("Density") && out->GetPointData()->GetArray("BoundaryPoint") &&
      out->GetCellData()->GetArray("RadiusRatio") && out->GetCellData()->GetArray("Sliver"),
    "the mesher's point and cell arrays");
  Check(r.history && r.history->GetNumberOfRows() > 1 && r.history->GetColumnByName("Energy"),
    "the convergence history has rows");
  const vtkIdType rows = r.history ? r.history->GetNumberOfRows() : 0;
  Check(rows > 1 && r.history->GetValueByName(rows - 1, "Energy").ToDouble() <
      r.history->GetValueByName(0, "Energy").ToDouble(),
    "the energy went down");
}

vtkSmartPointer<vtkUnstructuredGrid> Grid(const std::vector<std::array<double, 3>>& points,
  const std::vector<std::vector<vtkIdType>>& cells, const std::vector<int>& types)
{
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> p;
  for (const auto& x : points)
  {
    p->InsertNextPoint(x.data());
  }
  grid->SetPoints(p);
  for (std::size_t c = 0; c < cells.size(); ++c)
  {
    grid->InsertNextCell(types[c], static_cast<vtkIdType>(cells[c].size()), cells[c].data());
  }
  return grid;
}

void ExpectError(const Run& r, const std::string& substring, const std::string& what)
{
  const bool has = r.errors.find(substring) != std::string::npos;
  Check(has && r.output->GetNumberOfCells() == 0 && r.output->GetNumberOfPoints() == 0,
    what + ": an error mentioning '" + substring + "', an empty output");
  std::printf("      error: %s", r.errors.c_str());
}

/// The density array is looked up in the density grid even when the
/// request names port 0 (as ParaView's DensityArray property does) and port
/// 0 has a point array of the same name (the mesher's output has
/// `Density`): once the source of a heap overflow.
void TestDensityArrayPort(const std::string& data)
{
  std::printf("--- a density array requested on port 0, with an array of that name on the mesh\n");
  vtkSmartPointer<vtkPolyData> surface = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkSmartPointer<vtkUnstructuredGrid> input = TetGenGrid(surface, 0.05);
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(5, 5, 5);
  grid->SetOrigin(-1.2, -1.2, -1.2);
  grid->SetSpacing(0.6, 0.6, 0.6);
  vtkNew<vtkDoubleArray> rho;
  rho->SetName("Linear");
  rho->SetNumberOfTuples(grid->GetNumberOfPoints());
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    rho->SetValue(i, 1.0 + grid->GetPoint(i)[0] + 1.2);
  }
  grid->GetPointData()->AddArray(rho);
  vtkNew<vtkODTMeshOptimizer> optimizer;
  optimizer->SetInputData(input);
  optimizer->SetInputData(1, grid);
  optimizer->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Linear");
  optimizer->SetOptimizerToLBFGS();
  optimizer->SetMaxIterations(10);
  vtkNew<odttest::MessageCatcher> catcher;
  optimizer->AddObserver(vtkCommand::ErrorEvent, catcher);
  optimizer->Update();
  vtkUnstructuredGrid* out = optimizer->GetOutput();
  vtkDataArray* density = out->GetPointData()->GetArray("Density");
  double worst = 0.0;
  for (vtkIdType i = 0; density && i < out->GetNumberOfPoints(); ++i)
  {
    worst = std::max(worst, std::abs(density->GetTuple1(i) - (2.2 + out->GetPoint(i)[0])));
  }
  // Cubic B-splines with clamped borders reproduce a linear function only
  // inside: 0.1 (the mesh's own 'Linear', 1 + 2x - 3y + z/2, differs from
  // 2.2 + x by up to 5 on the cube).
  Check(catcher->Errors.empty() && density && worst < 0.1,
    "the grid's 'Linear' is the density (Density = 2.2 + x within 0.1, got " + std::to_string(worst) + ")");
  optimizer->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Missing");
  optimizer->Update();
  Check(catcher->Errors.find("no point array 'Missing'") != std::string::npos &&
      optimizer->GetOutput()->GetNumberOfCells() == 0,
    "a density array the grid lacks: an error naming it, an empty output");
}

void TestBadInput()
{
  std::printf("--- bad input\n");
  const std::vector<std::array<double, 3>> cube = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  ExpectError(Optimize(Grid(cube, { { 0, 1, 2, 3, 4, 5, 6, 7 } }, { VTK_HEXAHEDRON })), "Tetrahedralize",
    "a hexahedron");
  ExpectError(Optimize(Grid(cube, { { 0, 1, 3, 4 }, { 0, 1, 2 } }, { VTK_TETRA, VTK_TRIANGLE })),
    "Extract Cells By Type", "a tet and a triangle");
  ExpectError(Optimize(Grid(cube, { { 0, 1, 4, 3 } }, { VTK_TETRA })), "inverted", "an inverted tet");
  // Two tets touching at vertex 0 only.
  const std::vector<std::array<double, 3>> bowtie = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, -1 } };
  ExpectError(Optimize(Grid(bowtie, { { 0, 1, 2, 3 }, { 0, 5, 4, 6 } }, { VTK_TETRA, VTK_TETRA })),
    "not manifold", "two tets touching at a vertex");
  ExpectError(Optimize(vtkSmartPointer<vtkUnstructuredGrid>::New()), "empty", "an empty mesh");
  ExpectError(Optimize(Grid(cube, { { 0, 1, 3, 4 } }, { VTK_TETRA }), "Phase"), "no cell array 'Phase'",
    "a region array the input lacks");
  vtkNew<vtkODTMeshOptimizer> bad;
  bad->SetInputData(Grid(cube, { { 0, 1, 3, 4 } }, { VTK_TETRA }));
  bad->SetMinimumDihedralTarget(80.0);
  vtkNew<odttest::MessageCatcher> catcher;
  bad->AddObserver(vtkCommand::ErrorEvent, catcher);
  bad->Update();
  Check(catcher->Errors.find("MinimumDihedralTarget") != std::string::npos && bad->GetOutput()->GetNumberOfCells() == 0,
    "an out-of-range property: an error naming it, an empty output");
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  TestCube(data);
  TestDensityArrayPort(data);
  TestBadInput();
  std::printf("%d failure(s)\n", odttest::Failures());
  return odttest::Failures() == 0 ? 0 : 1;
}
