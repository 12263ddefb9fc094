// SPDX-License-Identifier: BSD-3-Clause
#include "vtkODTMeshWriter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExodusIIWriter.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtk_exodusII.h"

#include "odtBoundaryFaces.h"
#include "odtMeshFormats.h"
#include "odtSafeFile.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include <sys/statvfs.h>

vtkStandardNewMacro(vtkODTMeshWriter);

namespace
{

/**
 * The serial Exodus writer, always: vtkExodusIIWriter::New() gives the
 * parallel vtkPExodusIIWriter when that library is loaded (pvpython, a
 * Python `import vtk`), which needs every MPI rank to join the write and
 * crashes without a global controller. This subclass has its own New(), so
 * the object factory's override does not apply to it.
 */
class odtSerialExodusWriter : public vtkExodusIIWriter
{
public:
  static odtSerialExodusWriter* New()
  {
    auto* writer = new odtSerialExodusWriter;
    writer->InitializeObjectBase();
    return writer;
  }
  vtkTypeMacro(odtSerialExodusWriter, vtkExodusIIWriter);
};

bool WholeNumberAtLeastOne(double v)
{
  return v >= 1.0 && v <= VTK_INT_MAX && v == std::floor(v);
}

std::string NotAnId(const char* array, double value, const std::string& where)
{
  std::ostringstream m;
  m << "the " << array << " array has the value " << value << " on " << where
    << "; ids must be whole numbers from 1 up";
  return m.str();
}

/// A copy of `fields` that meshio can read: text arrays become the UTF-8
/// bytes of their values (joined by newlines). Returns the names of the
/// arrays dropped (none for field data).
vtkSmartPointer<vtkFieldData> NumericFieldData(vtkFieldData* fields)
{
  auto copy = vtkSmartPointer<vtkFieldData>::New();
  for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(i);
    if (auto* text = vtkStringArray::SafeDownCast(array))
    {
      std::string joined;
      for (vtkIdType k = 0; k < text->GetNumberOfValues(); ++k)
      {
        joined += (k ? "\n" : "") + text->GetValue(k);
      }
      vtkNew<vtkUnsignedCharArray> bytes;
      bytes->SetName(text->GetName());
      bytes->SetNumberOfTuples(static_cast<vtkIdType>(joined.size()));
      std::copy(joined.begin(), joined.end(), bytes->GetPointer(0));
      copy->AddArray(bytes);
    }
    else if (vtkDataArray::SafeDownCast(array))
    {
      copy->AddArray(array);
    }
  }
  return copy;
}

/// Removes the point and cell arrays of `data` that are not numeric (text
/// arrays: neither meshio nor Exodus variables can hold them); returns their
/// names, comma separated.
std::string RemoveTextArrays(vtkDataSet* data)
{
  std::string dropped;
  for (vtkDataSetAttributes* attributes :
    { static_cast<vtkDataSetAttributes*>(data->GetPointData()), static_cast<vtkDataSetAttributes*>(data->GetCellData()) })
  {
    for (int i = attributes->GetNumberOfArrays() - 1; i >= 0; --i)
    {
      vtkAbstractArray* array = attributes->GetAbstractArray(i);
      if (!vtkDataArray::SafeDownCast(array))
      {
        dropped += std::string(dropped.empty() ? "" : ", ") + (array->GetName() ? array->GetName() : "(unnamed)");
        attributes->RemoveArray(i);
      }
    }
  }
  return dropped;
}

/// A shallow copy of `mesh` that meshio reads: text field arrays as bytes,
/// text point and cell arrays left out (their names in `dropped`).
vtkSmartPointer<vtkUnstructuredGrid> MeshioReadableCopy(vtkUnstructuredGrid* mesh, std::string& dropped)
{
  auto copy = vtkSmartPointer<vtkUnstructuredGrid>::New();
  copy->ShallowCopy(mesh);
  copy->SetFieldData(NumericFieldData(mesh->GetFieldData()));
  dropped = RemoveTextArrays(copy);
  return copy;
}

/// The one-value field arrays as "name: value" lines (file comments).
std::vector<std::string> FieldComments(vtkFieldData* fields)
{
  std::vector<std::string> lines;
  for (int i = 0; i < fields->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(i);
    if (!array->GetName() || array->GetNumberOfTuples() != 1 || array->GetNumberOfComponents() != 1)
    {
      continue;
    }
    std::ostringstream line;
    line.precision(10);
    line << array->GetName() << ": ";
    if (auto* text = vtkStringArray::SafeDownCast(array))
    {
      line << text->GetValue(0);
    }
    else if (auto* data = vtkDataArray::SafeDownCast(array))
    {
      line << data->GetTuple1(0);
    }
    lines.push_back(line.str());
  }
  return lines;
}

/// `mesh` (and `boundary`, if given) as the formats' plain description.
/// Returns the reason when it cannot be written.
std::string ToFemMesh(vtkUnstructuredGrid* mesh, vtkPolyData* boundary, odt::FemMesh& fem)
{
  const vtkIdType np = mesh->GetNumberOfPoints(), nt = mesh->GetNumberOfCells();
  if (nt == 0)
  {
    return "the mesh has no cells";
  }
  fem.points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    mesh->GetPoint(i, fem.points[i].data());
  }
  fem.tets.resize(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    if (mesh->GetCellType(c) != VTK_TETRA)
    {
      std::ostringstream m;
      m << "cell " << c << " is not a tetrahedron (VTK cell type " << mesh->GetCellType(c)
        << "); only tetrahedral meshes can be written";
      return m.str();
    }
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    fem.tets[c] = { ids[0], ids[1], ids[2], ids[3] };
  }
  if (vtkDataArray* regions = mesh->GetCellData()->GetArray("RegionId"))
  {
    fem.regionIds.resize(nt);
    for (vtkIdType c = 0; c < nt; ++c)
    {
      const double v = regions->GetComponent(c, 0);
      if (!WholeNumberAtLeastOne(v))
      {
        return NotAnId("RegionId", v, "cell " + std::to_string(c));
      }
      fem.regionIds[c] = static_cast<int>(v);
    }
  }
  if (boundary)
  {
    vtkDataArray* ids = boundary->GetCellData()->GetArray("BoundaryId");
    vtkDataArray* tets = boundary->GetCellData()->GetArray("TetId");
    vtkDataArray* faces = boundary->GetCellData()->GetArray("FaceIndex");
    if (!ids || !tets || !faces)
    {
      return "the boundary (input 1) needs the cell arrays BoundaryId, TetId and FaceIndex (vtkODTMesher's output "
             "2 has them)";
    }
    const vtkIdType nf = boundary->GetNumberOfCells();
    fem.boundary.resize(nf);
    for (vtkIdType i = 0; i < nf; ++i)
    {
      odt::FemMesh::Face& f = fem.boundary[i];
      f.tet = static_cast<std::int64_t>(tets->GetComponent(i, 0));
      f.face = static_cast<int>(faces->GetComponent(i, 0));
      const double id = ids->GetComponent(i, 0);
      if (!WholeNumberAtLeastOne(id))
      {
        return NotAnId("BoundaryId", id, "boundary face " + std::to_string(i));
      }
      f.id = static_cast<int>(id);
      vtkIdType n;
      const vtkIdType* v;
      boundary->GetCellPoints(i, n, v);
      if (n != 3)
      {
        std::ostringstream m;
        m << "boundary cell " << i << " is not a triangle";
        return m.str();
      }
      f.vertices = { v[0], v[1], v[2] };
    }
  }
  else
  {
    std::vector<odt::Tetrahedron> tets(nt);
    for (vtkIdType c = 0; c < nt; ++c)
    {
      for (int k = 0; k < 4; ++k)
      {
        tets[c][k] = static_cast<int>(fem.tets[c][k]);
      }
    }
    for (const odt::BoundaryFace& b : odt::ExtractBoundaryFaces(tets))
    {
      fem.boundary.push_back({ b.tet, b.face, { b.vertices[0], b.vertices[1], b.vertices[2] }, 1 });
    }
  }
  fem.comments = FieldComments(mesh->GetFieldData());
  return fem.Check();
}

/// The multiblock vtkExodusIIWriter turns into element blocks (RegionId),
/// side sets (BoundaryId: element, side) and node sets: the layout
/// vtkExodusIIReader produces, which is the only way the writer writes sets.
vtkSmartPointer<vtkMultiBlockDataSet> ExodusInput(vtkUnstructuredGrid* mesh, const odt::FemMesh& fem)
{
  const vtkIdType np = mesh->GetNumberOfPoints(), nt = mesh->GetNumberOfCells();
  auto volume = vtkSmartPointer<vtkUnstructuredGrid>::New();
  volume->ShallowCopy(mesh);
  volume->SetFieldData(vtkSmartPointer<vtkFieldData>::New());
  vtkNew<vtkIntArray> blockIds;
  blockIds->SetName("ObjectId");
  blockIds->SetNumberOfTuples(nt);
  vtkNew<vtkIdTypeArray> elementIds;
  elementIds->SetName("GlobalElementId");
  elementIds->SetNumberOfTuples(nt);
  for (vtkIdType c = 0; c < nt; ++c)
  {
    blockIds->SetValue(c, fem.RegionOf(c));
    elementIds->SetValue(c, c + 1);
  }
  vtkNew<vtkIdTypeArray> nodeIds;
  nodeIds->SetName("GlobalNodeId");
  nodeIds->SetNumberOfTuples(np);
  for (vtkIdType p = 0; p < np; ++p)
  {
    nodeIds->SetValue(p, p + 1);
  }
  volume->GetCellData()->AddArray(blockIds);
  volume->GetCellData()->AddArray(elementIds);
  volume->GetPointData()->AddArray(nodeIds);
  RemoveTextArrays(volume); // not Exodus variables

  vtkNew<vtkMultiBlockDataSet> elementBlocks, sideSets, nodeSets;
  elementBlocks->SetBlock(0, volume);
  elementBlocks->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "");
  const std::vector<int> ids = fem.BoundaryIds();
  for (unsigned int b = 0; b < ids.size(); ++b)
  {
    const int id = ids[b];
    vtkNew<vtkUnstructuredGrid> sides;
    sides->SetPoints(mesh->GetPoints());
    vtkNew<vtkIdTypeArray> sourceElement;
    sourceElement->SetName("SourceElementId");
    vtkNew<vtkIntArray> sourceSide;
    sourceSide->SetName("SourceElementSide");
    std::vector<bool> inSet(np, false);
    for (const odt::FemMesh::Face& f : fem.boundary)
    {
      if (f.id == id)
      {
        const vtkIdType v[3] = { f.vertices[0], f.vertices[1], f.vertices[2] };
        sides->InsertNextCell(VTK_TRIANGLE, 3, v);
        // 0-based, as vtkExodusIIReader gives them: the writer adds 1 to
        // both; VTK's tetrahedron faces are Exodus' sides in the same order.
        sourceElement->InsertNextValue(f.tet);
        sourceSide->InsertNextValue(f.face);
        for (vtkIdType p : v)
        {
          inSet[p] = true;
        }
      }
    }
    sides->GetCellData()->AddArray(sourceElement);
    sides->GetCellData()->AddArray(sourceSide);
    sideSets->SetBlock(b, sides);
    // The writer takes the set's id from the "ID:" in its name; the set is
    // renamed "Boundary<id>" afterwards (NameExodusSets), a longer name that
    // overwrites every byte of this one.
    const std::string name = "ID:" + std::to_string(id);
    sideSets->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name.c_str());

    vtkNew<vtkUnstructuredGrid> nodes;
    nodes->SetPoints(mesh->GetPoints());
    nodes->GetPointData()->AddArray(nodeIds);
    for (vtkIdType p = 0; p < np; ++p)
    {
      if (inSet[p])
      {
        nodes->InsertNextCell(VTK_VERTEX, 1, &p);
      }
    }
    nodeSets->SetBlock(b, nodes);
    nodeSets->GetMetaData(b)->Set(vtkCompositeDataSet::NAME(), name.c_str());
  }
  auto root = vtkSmartPointer<vtkMultiBlockDataSet>::New();
  root->SetBlock(0, elementBlocks);
  root->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Element Blocks");
  root->SetBlock(1, sideSets);
  root->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Side Sets");
  root->SetBlock(2, nodeSets);
  root->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "Node Sets");
  return root;
}

/// The reason of a failed exodusII call: errno (ENOSPC for a full disk)
/// when set, the library's own message otherwise.
std::string ExodusError(const std::string& what)
{
  const int error = errno;
  return what + (error ? std::string(": ") + std::strerror(error) : std::string());
}

/// netCDF does not always pass a full disk's ENOSPC on: say so when the
/// filesystem of `path` has no free block left.
std::string WithDiskFullHint(const std::string& error, const std::string& path)
{
  const std::filesystem::path p(path);
  struct statvfs fs;
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  if (!error.empty() && error.find(std::strerror(ENOSPC)) == std::string::npos &&
    statvfs(dir.c_str(), &fs) == 0 && fs.f_bavail == 0)
  {
    return error + " (" + std::strerror(ENOSPC) + ")";
  }
  return error;
}

/// The coordinates and each block's connectivity read back from an open
/// Exodus file are `fem`'s (blocks keep the mesh's order of their tets).
bool SameExodusContent(int file, const odt::FemMesh& fem)
{
  const std::size_t np = fem.points.size();
  std::vector<double> x(np), y(np), z(np);
  if (ex_get_coord(file, x.data(), y.data(), z.data()) < 0)
  {
    return false;
  }
  for (std::size_t i = 0; i < np; ++i)
  {
    if (x[i] != fem.points[i][0] || y[i] != fem.points[i][1] || z[i] != fem.points[i][2])
    {
      return false;
    }
  }
  for (int r : fem.Regions())
  {
    std::vector<int> expected;
    for (std::size_t t = 0; t < fem.tets.size(); ++t)
    {
      if (fem.RegionOf(t) == r)
      {
        for (std::int64_t v : fem.tets[t])
        {
          expected.push_back(static_cast<int>(v + 1));
        }
      }
    }
    std::vector<int> conn(expected.size());
    if (ex_get_conn(file, EX_ELEM_BLOCK, r, conn.data(), nullptr, nullptr) < 0 || conn != expected)
    {
      return false;
    }
  }
  return true;
}

/**
 * Checks the file vtkExodusIIWriter wrote (it ignores the exodusII
 * library's errors, so a full disk leaves a truncated file and success) by
 * reading back its sizes, coordinates and connectivity, and names its sets
 * and blocks. vtkExodusIIWriter
 * names a set by its block's name, which must carry the id ("ID:1"); they
 * get the names FEM input decks use ("Boundary1", "Region1"). ex_put_name
 * writes the new name and its terminating zero only, so the new names are
 * longer than the old ones, leaving no old bytes behind.
 */
std::string FinishExodusFile(const std::string& path, const odt::FemMesh& fem)
{
  int computeWordSize = sizeof(double), ioWordSize = 0;
  float version = 0.0f;
  errno = 0;
  const int file = ex_open(path.c_str(), EX_WRITE, &computeWordSize, &ioWordSize, &version);
  if (file < 0)
  {
    return ExodusError("the Exodus II file is unreadable after writing");
  }
  ex_init_params sizes;
  std::string error;
  if (ex_get_init_ext(file, &sizes) < 0 || sizes.num_nodes != static_cast<int64_t>(fem.points.size()) ||
    sizes.num_elem != static_cast<int64_t>(fem.tets.size()) ||
    sizes.num_side_sets != static_cast<int64_t>(fem.BoundaryIds().size()) ||
    !SameExodusContent(file, fem))
  {
    error = ExodusError("the Exodus II file is incomplete after writing");
  }
  for (int id : fem.BoundaryIds())
  {
    const std::string name = "Boundary" + std::to_string(id);
    if (error.empty() &&
      (ex_put_name(file, EX_SIDE_SET, id, name.c_str()) < 0 || ex_put_name(file, EX_NODE_SET, id, name.c_str()) < 0))
    {
      error = ExodusError("cannot name the sets of the Exodus II file");
    }
  }
  for (int r : fem.Regions())
  {
    if (error.empty() && ex_put_name(file, EX_ELEM_BLOCK, r, ("Region" + std::to_string(r)).c_str()) < 0)
    {
      error = ExodusError("cannot name the blocks of the Exodus II file");
    }
  }
  if (ex_close(file) < 0 && error.empty())
  {
    error = ExodusError("cannot close the Exodus II file");
  }
  return error;
}

const char* FormatName(int format)
{
  switch (format)
  {
    case vtkODTMeshWriter::VTU:
      return "VTK XML (.vtu)";
    case vtkODTMeshWriter::VTK_LEGACY:
      return "legacy VTK (.vtk)";
    case vtkODTMeshWriter::GMSH:
      return "Gmsh (.msh)";
    case vtkODTMeshWriter::ABAQUS:
      return "Abaqus (.inp)";
    case vtkODTMeshWriter::MEDIT:
      return "Medit (.mesh)";
    case vtkODTMeshWriter::EXODUS:
      return "Exodus II (.e, .exo)";
    default:
      return "automatic";
  }
}

} // namespace

vtkODTMeshWriter::vtkODTMeshWriter()
{
  this->SetNumberOfInputPorts(2);
}

vtkODTMeshWriter::~vtkODTMeshWriter()
{
  this->SetFileName(nullptr);
}

int vtkODTMeshWriter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

int vtkODTMeshWriter::FormatFromFileName(const char* fileName)
{
  if (!fileName)
  {
    return -1;
  }
  std::string ext = std::filesystem::path(fileName).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  static const std::map<std::string, int> formats = { { ".vtu", VTU }, { ".vtk", VTK_LEGACY }, { ".msh", GMSH },
    { ".inp", ABAQUS }, { ".mesh", MEDIT }, { ".e", EXODUS }, { ".exo", EXODUS } };
  const auto it = formats.find(ext);
  return it == formats.end() ? -1 : it->second;
}

const char* vtkODTMeshWriter::GetKnownExtensions()
{
  return ".vtu, .vtk, .msh, .inp, .mesh, .e or .exo";
}

void vtkODTMeshWriter::WriteData()
{
  this->LastError.clear();
  const auto fail = [this](const std::string& why, unsigned long code) {
    this->LastError = why;
    this->SetErrorCode(code);
    vtkErrorMacro(<< why);
  };
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::SafeDownCast(this->GetInputDataObject(0, 0));
  vtkPolyData* boundary = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::SafeDownCast(this->GetInputDataObject(1, 0))
    : nullptr;
  if (!this->FileName || !*this->FileName)
  {
    fail("No file name given.", vtkErrorCode::NoFileNameError);
    return;
  }
  const std::string path = this->FileName;
  const int format = this->Format == AUTOMATIC ? FormatFromFileName(this->FileName) : this->Format;
  if (format < 0)
  {
    fail("cannot write '" + path + "': unknown mesh format '" +
        std::filesystem::path(path).extension().string() + "' (expected " + GetKnownExtensions() + ")",
      vtkErrorCode::FileFormatError);
    return;
  }
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    fail("cannot write '" + path + "': the mesh is empty", vtkErrorCode::UserError);
    return;
  }

  odt::FemMesh fem;
  const std::string problem = ToFemMesh(mesh, boundary, fem);
  if (!problem.empty())
  {
    fail("cannot write '" + path + "' as " + FormatName(format) + ": " + problem, vtkErrorCode::UserError);
    return;
  }

  std::string error;
  if (format == VTU || format == VTK_LEGACY)
  {
    std::string dropped;
    vtkSmartPointer<vtkUnstructuredGrid> copy = MeshioReadableCopy(mesh, dropped);
    if (!dropped.empty())
    {
      vtkWarningMacro("Text point or cell arrays are not written (meshio cannot read them): " << dropped);
    }
    // In memory first: VTK's writers crash on a full disk (issue 17).
    std::string content;
    if (format == VTU)
    {
      vtkNew<vtkXMLUnstructuredGridWriter> writer;
      writer->SetInputData(copy);
      writer->WriteToOutputStringOn();
      // Inline binary, never appended: ParaView 5.11 with Debian 12's expat
      // cannot read appended raw data.
      writer->SetDataModeToBinary();
      writer->SetHeaderTypeToUInt64();
      writer->SetCompressorTypeToZLib();
      if (!writer->Write())
      {
        fail("cannot write '" + path + "': the VTK XML writer failed", writer->GetErrorCode());
        return;
      }
      content = writer->GetOutputString();
    }
    else
    {
      vtkNew<vtkUnstructuredGridWriter> writer;
      writer->SetInputData(copy);
      writer->WriteToOutputStringOn();
      writer->SetFileTypeToBinary();
      // Version 4.2, not VTK 9's default 5.1: meshio 5.3.5 misreads 5.1's header.
      writer->SetFileVersion(vtkDataWriter::VTK_LEGACY_READER_VERSION_4_2);
      if (!writer->Write())
      {
        fail("cannot write '" + path + "': the legacy VTK writer failed", writer->GetErrorCode());
        return;
      }
      content = writer->GetOutputStdString();
    }
    error = odt::WriteStringSafely(path, content);
  }
  else if (format == GMSH || format == ABAQUS || format == MEDIT)
  {
    error = odt::WriteStreamSafely(path, [&](std::ostream& out) {
      if (format == GMSH)
        odt::WriteGmsh(out, fem, this->GmshVersion22);
      else if (format == ABAQUS)
        odt::WriteAbaqus(out, fem);
      else
        odt::WriteMedit(out, fem);
    });
  }
  else
  {
    vtkSmartPointer<vtkMultiBlockDataSet> blocks = ExodusInput(mesh, fem);
    error = odt::WriteFileSafely(path, [&](const std::string& temporary) -> std::string {
      vtkNew<odtSerialExodusWriter> writer;
      writer->SetInputData(blocks);
      writer->SetFileName(temporary.c_str());
      writer->WriteAllTimeStepsOff();
      if (!writer->Write())
      {
        return WithDiskFullHint("the Exodus II writer failed", temporary);
      }
      return WithDiskFullHint(FinishExodusFile(temporary, fem), temporary);
    });
  }
  if (!error.empty())
  {
    const bool full = error.find(std::strerror(ENOSPC)) != std::string::npos;
    fail(error, full ? vtkErrorCode::OutOfDiskSpaceError : vtkErrorCode::CannotOpenFileError);
  }
}

void vtkODTMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Format: " << FormatName(this->Format) << "\n";
  os << indent << "GmshVersion22: " << (this->GmshVersion22 ? "on" : "off") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
