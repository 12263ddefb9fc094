// SPDX-License-Identifier: BSD-3-Clause
// vtkODTMesher's third output, Boundary: the boundary triangles of the mesh
// with the tags FEM codes need. Checked on Data/cube_coarse.vtp:
// - as given: the triangles are the input's, outward (they enclose the mesh's
//   volume), each is face FaceIndex of tet TetId, BoundaryId is 1, the
//   input's point arrays pass through unchanged;
// - BoundaryIdArray (a cell array numbering the cube's six faces 1..6): every
//   triangle gets its face's number, also with a remeshed boundary (closest
//   input triangle);
// - remeshed without an array: the remesher's six patches, numbered 1..6,
//   one per cube face;
// - bad arrays (missing, 3 components, a 0 value) are refused with a message
//   and empty outputs.
#include "odtVTKTestUtilities.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkODTMesher.h"
#include "vtkPoints.h"
#include "vtkTetra.h"

#include <cmath>
#include <set>

using odttest::Check;

namespace
{

/// The number (1..6) of the cube face a point or normal direction is on:
/// the axis of its largest |component|, and its sign.
int CubeFace(const double n[3])
{
  int axis = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(n[k]) > std::abs(n[axis]))
    {
      axis = k;
    }
  }
  return 1 + 2 * axis + (n[axis] > 0.0 ? 1 : 0);
}

/// The cube with a `FaceNumber` cell array (CubeFace of each triangle's
/// centroid) and a linear point array `Temperature` = x + 2y + 3z.
vtkSmartPointer<vtkPolyData> TaggedCube(const std::string& data)
{
  vtkSmartPointer<vtkPolyData> cube = odttest::ReadSurface(data + "/cube_coarse.vtp");
  vtkNew<vtkIntArray> face;
  face->SetName("FaceNumber");
  for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    cube->GetCellPoints(c, n, ids);
    double centre[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      cube->GetPoint(ids[k], p);
      for (int d = 0; d < 3; ++d)
      {
        centre[d] += p[d] / n;
      }
    }
    face->InsertNextValue(CubeFace(centre));
  }
  cube->GetCellData()->AddArray(face);
  vtkNew<vtkDoubleArray> temperature;
  temperature->SetName("Temperature");
  for (vtkIdType i = 0; i < cube->GetNumberOfPoints(); ++i)
  {
    double p[3];
    cube->GetPoint(i, p);
    temperature->InsertNextValue(p[0] + 2 * p[1] + 3 * p[2]);
  }
  cube->GetPointData()->AddArray(temperature);
  return cube;
}

struct Run
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  vtkSmartPointer<vtkPolyData> boundary;
  std::string errors;
};

Run Mesh(vtkPolyData* surface, const char* idArray, bool remesh)
{
  vtkNew<vtkODTMesher> mesher;
  mesher->SetInputData(surface);
  mesher->SetNumberOfInteriorPoints(150);
  mesher->SetOptimizerToLBFGS();
  mesher->SetMaxIterations(5);
  mesher->SetBoundaryIdArray(idArray);
  mesher->SetRemeshBoundary(remesh);
  if (remesh)
  {
    mesher->SetNumberOfSurfacePoints(300);
  }
  vtkNew<odttest::MessageCatcher> catcher;
  mesher->AddObserver(vtkCommand::ErrorEvent, catcher);
  mesher->Update();
  Run r;
  r.mesh = mesher->GetOutput();
  r.boundary = vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(2));
  r.errors = catcher->Errors;
  return r;
}

/// The properties every Boundary output has, whatever its tags: each
/// triangle is face FaceIndex of tet TetId with the same vertices, the
/// triangles are the boundary faces of the mesh, outward (their signed
/// enclosed volume is the mesh's volume), the points are the mesh's.
void CheckStructure(const Run& r, const std::string& what)
{
  vtkPolyData* b = r.boundary;
  vtkDataArray* tet = b->GetCellData()->GetArray("TetId");
  vtkDataArray* face = b->GetCellData()->GetArray("FaceIndex");
  vtkDataArray* id = b->GetCellData()->GetArray("BoundaryId");
  Check(tet && face && id, what + ": cell arrays TetId, FaceIndex, BoundaryId");
  if (!tet || !face || !id)
  {
    return;
  }
  vtkIdType wrongFace = 0, wrongPoint = 0;
  double signedVolume = 0.0;
  for (vtkIdType c = 0; c < b->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    b->GetCellPoints(c, n, ids);
    const vtkIdType t = static_cast<vtkIdType>(tet->GetTuple1(c));
    const int f = static_cast<int>(face->GetTuple1(c));
    vtkIdType np;
    const vtkIdType* tetIds;
    r.mesh->GetCellPoints(t, np, tetIds);
    const vtkIdType* local = vtkTetra::GetFaceArray(f);
    std::set<vtkIdType> mine(ids, ids + 3), theirs = { tetIds[local[0]], tetIds[local[1]], tetIds[local[2]] };
    wrongFace += mine != theirs;
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      b->GetPoint(ids[k], p[k]);
      double q[3];
      r.mesh->GetPoint(ids[k], q);
      wrongPoint += !(p[k][0] == q[0] && p[k][1] == q[1] && p[k][2] == q[2]);
    }
    // Divergence theorem: the volume enclosed by outward triangles.
    signedVolume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) -
                      p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
                      p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
      6.0;
  }
  Check(wrongFace == 0, what + ": every triangle is face FaceIndex of tet TetId (wrong: " +
      std::to_string(wrongFace) + ")");
  Check(wrongPoint == 0, what + ": boundary vertex ids are the mesh's point ids (wrong: " +
      std::to_string(wrongPoint) + ")");
  const odttest::MeshCheck m = odttest::CheckMesh(r.mesh, b);
  Check(m.boundaryIsInput, what + ": the triangles are exactly the boundary faces of the mesh");
  Check(std::abs(signedVolume - 8.0) < 1e-9,
    what + ": outward: enclosed signed volume " + std::to_string(signedVolume) + " = 8 within 1e-9");
}

/// Number of triangles whose BoundaryId differs from the cube face of their
/// normal.
vtkIdType WrongFaceIds(vtkPolyData* b)
{
  vtkDataArray* id = b->GetCellData()->GetArray("BoundaryId");
  vtkIdType wrong = 0;
  for (vtkIdType c = 0; c < b->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    b->GetCellPoints(c, n, ids);
    double p[3][3], u[3], v[3], normal[3];
    for (int k = 0; k < 3; ++k)
    {
      b->GetPoint(ids[k], p[k]);
    }
    for (int d = 0; d < 3; ++d)
    {
      u[d] = p[1][d] - p[0][d];
      v[d] = p[2][d] - p[0][d];
    }
    vtkMath::Cross(u, v, normal);
    wrong += static_cast<int>(id->GetTuple1(c)) != CubeFace(normal);
  }
  return wrong;
}

std::set<int> Ids(vtkPolyData* b)
{
  std::set<int> ids;
  vtkDataArray* id = b->GetCellData()->GetArray("BoundaryId");
  for (vtkIdType c = 0; id && c < b->GetNumberOfCells(); ++c)
  {
    ids.insert(static_cast<int>(id->GetTuple1(c)));
  }
  return ids;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string data = argc > 1 ? argv[1] : "Data";
  vtkSmartPointer<vtkPolyData> cube = TaggedCube(data);

  // As given, no array.
  {
    const Run r = Mesh(cube, nullptr, false);
    Check(r.errors.empty() && r.mesh->GetNumberOfCells() > 0, "plain: meshed without errors");
    CheckStructure(r, "plain");
    Check(r.boundary->GetNumberOfCells() == cube->GetNumberOfCells(),
      "plain: " + std::to_string(r.boundary->GetNumberOfCells()) + " boundary triangles = the input's " +
        std::to_string(cube->GetNumberOfCells()));
    Check(Ids(r.boundary) == std::set<int>{ 1 }, "plain: BoundaryId is 1 everywhere");
    vtkDataArray* t = r.boundary->GetPointData()->GetArray("Temperature");
    vtkDataArray* source = cube->GetPointData()->GetArray("Temperature");
    vtkIdType wrong = t ? 0 : -1;
    for (vtkIdType i = 0; t && i < r.boundary->GetNumberOfPoints(); ++i)
    {
      wrong += t->GetTuple1(i) != source->GetTuple1(i);
    }
    Check(wrong == 0, "plain: the input point array Temperature passes through unchanged (wrong: " +
        std::to_string(wrong) + ")");
  }

  // BoundaryIdArray on the input triangles.
  {
    const Run r = Mesh(cube, "FaceNumber", false);
    CheckStructure(r, "FaceNumber");
    Check(Ids(r.boundary) == std::set<int>{ 1, 2, 3, 4, 5, 6 }, "FaceNumber: ids 1..6");
    const vtkIdType wrong = WrongFaceIds(r.boundary);
    Check(wrong == 0, "FaceNumber: every triangle has the number of its cube face (wrong: " +
        std::to_string(wrong) + ")");
  }

  // BoundaryIdArray through boundary remeshing (closest input triangle).
  {
    const Run r = Mesh(cube, "FaceNumber", true);
    CheckStructure(r, "remeshed + FaceNumber");
    const vtkIdType wrong = WrongFaceIds(r.boundary);
    Check(wrong == 0, "remeshed + FaceNumber: every triangle has the number of its cube face (wrong: " +
        std::to_string(wrong) + " of " + std::to_string(r.boundary->GetNumberOfCells()) + ")");
    // New vertices get 0, input vertices (the cube's corners are kept)
    // their value: the corner (1,1,1) has 6.
    vtkDataArray* t = r.boundary->GetPointData()->GetArray("Temperature");
    bool corner = false;
    for (vtkIdType i = 0; t && i < r.boundary->GetNumberOfPoints(); ++i)
    {
      double p[3];
      r.boundary->GetPoint(i, p);
      corner = corner || (p[0] == 1.0 && p[1] == 1.0 && p[2] == 1.0 && t->GetTuple1(i) == 6.0);
    }
    Check(corner, "remeshed: the kept corner (1,1,1) has its input Temperature 6");
  }

  // Remeshed without an array: the remesher's patches.
  {
    const Run r = Mesh(cube, nullptr, true);
    CheckStructure(r, "remeshed patches");
    const std::set<int> ids = Ids(r.boundary);
    Check(ids == std::set<int>{ 1, 2, 3, 4, 5, 6 }, "remeshed patches: ids 1..6 (" + std::to_string(ids.size()) +
        " distinct)");
    // One patch per cube face: the patch id is a function of the face.
    std::map<int, std::set<int>> faceOfPatch;
    vtkDataArray* id = r.boundary->GetCellData()->GetArray("BoundaryId");
    for (vtkIdType c = 0; c < r.boundary->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* v;
      r.boundary->GetCellPoints(c, n, v);
      double p[3][3], u[3], w[3], normal[3];
      for (int k = 0; k < 3; ++k)
      {
        r.boundary->GetPoint(v[k], p[k]);
      }
      for (int d = 0; d < 3; ++d)
      {
        u[d] = p[1][d] - p[0][d];
        w[d] = p[2][d] - p[0][d];
      }
      vtkMath::Cross(u, w, normal);
      faceOfPatch[static_cast<int>(id->GetTuple1(c))].insert(CubeFace(normal));
    }
    bool onePerFace = faceOfPatch.size() == 6;
    for (const auto& [patch, faces] : faceOfPatch)
    {
      onePerFace = onePerFace && faces.size() == 1;
    }
    Check(onePerFace, "remeshed patches: each patch is one cube face");
  }

  // Bad arrays.
  {
    const Run missing = Mesh(cube, "NoSuchArray", false);
    Check(missing.errors.find("no numeric cell array 'NoSuchArray'") != std::string::npos &&
        missing.mesh->GetNumberOfCells() == 0 && missing.boundary->GetNumberOfCells() == 0,
      "missing BoundaryIdArray: error, empty outputs");
    vtkNew<vtkPolyData> withVector;
    withVector->DeepCopy(cube);
    vtkNew<vtkDoubleArray> vector;
    vector->SetName("Vector");
    vector->SetNumberOfComponents(3);
    vector->SetNumberOfTuples(cube->GetNumberOfCells());
    vector->Fill(1.0);
    withVector->GetCellData()->AddArray(vector);
    vtkNew<vtkIntArray> zero;
    zero->SetName("Zero");
    zero->SetNumberOfTuples(cube->GetNumberOfCells());
    zero->Fill(1);
    zero->SetValue(5, 0);
    withVector->GetCellData()->AddArray(zero);
    const Run three = Mesh(withVector, "Vector", false);
    Check(three.errors.find("has 3 components") != std::string::npos && three.mesh->GetNumberOfCells() == 0,
      "3-component BoundaryIdArray: error, empty output");
    const Run nonPositive = Mesh(withVector, "Zero", false);
    Check(nonPositive.errors.find("the value 0 on input cell 5") != std::string::npos &&
        nonPositive.mesh->GetNumberOfCells() == 0,
      "BoundaryIdArray with a 0: error naming the cell, empty output");
    if (nonPositive.errors.find("the value 0 on input cell 5") == std::string::npos)
    {
      std::printf("      got: %s\n", nonPositive.errors.c_str());
    }
    const Run none = Mesh(cube, "None", false);
    Check(none.errors.empty() && Ids(none.boundary) == std::set<int>{ 1 }, "\"None\" is no array: ids 1");
  }
  return odttest::Failures() == 0 ? 0 : 1;
}
