// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTMeshWriter
 * @brief   Writes a tetrahedral mesh with tagged boundary faces in the file
 *          formats FEM codes read.
 *
 * The format comes from the file name's extension (Format AUTOMATIC, the
 * default) or is set:
 *
 * | extension | format | volume groups | boundary tags |
 * |---|---|---|---|
 * | `.vtu` | VTK XML, inline binary, zlib | `RegionId` cell array (when present) | (none; see the Boundary output) |
 * | `.vtk` | legacy VTK, binary | `RegionId` cell array (when present) | (none) |
 * | `.msh` | Gmsh MSH 4.1, or 2.2 with GmshVersion22 | physical volumes | physical surfaces |
 * | `.inp` | Abaqus / CalculiX input | ELSET `Region<id>` | NSET and element SURFACE `Boundary<id>` |
 * | `.mesh` | Medit (INRIA), version 2 | tetrahedron references | triangle references |
 * | `.e`, `.exo` | Exodus II (vtkExodusIIWriter) | element blocks | side sets and node sets |
 *
 * Ports:
 * - input 0 (required): vtkUnstructuredGrid of VTK_TETRA cells, positively
 *   oriented (vtkODTMesher's output 0). Its optional cell array `RegionId`
 *   (whole numbers >= 1) groups the tetrahedra; without it every
 *   tetrahedron is in region 1.
 * - input 1 (optional): vtkPolyData of boundary triangles with the cell
 *   arrays `BoundaryId` (whole numbers >= 1), `TetId` and `FaceIndex`
 *   (vtkODTMesher's output 2). Without it the boundary faces are found from
 *   the tetrahedra and all get BoundaryId 1.
 *
 * Text arrays (vtkStringArray) cannot be read by meshio: in `.vtu` and
 * `.vtk` files each text field array (such as vtkODTMesher's `StopReason`
 * and `Optimizer`) is written as an unsigned char array of its UTF-8 bytes
 * under the same name (in Python: `bytes(mesh.field_data["StopReason"]).decode()`);
 * text point and cell arrays are left out with a warning. Abaqus and Medit
 * files get the one-value field arrays as comments. Exodus files carry no
 * field data.
 *
 * Every file is written to a temporary file in the same directory, checked
 * (the writer's error code, the stream, the flush to the disk) and then
 * renamed over FileName (Filters/Core/IO/odtSafeFile.h).
 *
 * @warning A full disk or a failing writer leaves no truncated file and an
 * existing file untouched: errors set the error code
 * (vtkErrorCode::OutOfDiskSpaceError, FileFormatError, ...), GetLastError()
 * says why, and Write() returns 0.
 *
 * @warning Text arrays are not written as text (above); Exodus files carry
 * no field data.
 *
 * @sa
 * vtkODTMesher and vtkODTMeshOptimizer (the meshes and boundaries it writes),
 * vtkXMLUnstructuredGridWriter, vtkUnstructuredGridWriter, vtkExodusIIWriter;
 * README.md (the formats and the FEM codes that read them)
 */
#ifndef vtkODTMeshWriter_h
#define vtkODTMeshWriter_h

#include "vtkIOODTModule.h" // for export macro, VTK_ABI_NAMESPACE_BEGIN
#include "vtkWriter.h"

#include <string> // for the last error

VTK_ABI_NAMESPACE_BEGIN
class vtkAlgorithmOutput;

class VTKIOODT_EXPORT vtkODTMeshWriter : public vtkWriter
{
public:
  static vtkODTMeshWriter* New();
  vtkTypeMacro(vtkODTMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The formats.
  enum FormatType
  {
    AUTOMATIC = 0, ///< from the file name's extension
    VTU = 1,
    VTK_LEGACY = 2,
    GMSH = 3, ///< MSH 4.1 (MSH 2.2 with GmshVersion22)
    ABAQUS = 4,
    MEDIT = 5,
    EXODUS = 6
  };

  ///@{
  /**
   * The file to write; its extension gives the format when Format is
   * AUTOMATIC. Default nullptr (Write() fails with an error).
   */
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * The format: AUTOMATIC (default: from the extension of FileName; an
   * unknown extension is an error) or one of FormatType. Clamped to
   * [AUTOMATIC, EXODUS].
   */
  vtkSetClampMacro(Format, int, AUTOMATIC, EXODUS);
  vtkGetMacro(Format, int);
  ///@}

  ///@{
  /**
   * Gmsh files in the older MSH 2.2 format (for codes that do not read
   * 4.1) instead of MSH 4.1. Ignored for the other formats. Default false.
   */
  vtkSetMacro(GmshVersion22, bool);
  vtkGetMacro(GmshVersion22, bool);
  vtkBooleanMacro(GmshVersion22, bool);
  ///@}

  /// Set the boundary (input port 1), for instance vtkODTMesher's output 2.
  void SetBoundaryConnection(vtkAlgorithmOutput* port) { this->SetInputConnection(1, port); }

  /**
   * The format of a file name's extension (case-insensitive), or -1 for an
   * unknown extension.
   */
  static int FormatFromFileName(const char* fileName);

  /// The extensions this writer knows, for messages: ".vtu, .vtk, ...".
  static const char* GetKnownExtensions();

  /// Why the last Write() failed (one sentence), empty after a success.
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkODTMeshWriter();
  ~vtkODTMeshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

  char* FileName = nullptr;
  int Format = AUTOMATIC;
  bool GmshVersion22 = false;
  std::string LastError;

private:
  vtkODTMeshWriter(const vtkODTMeshWriter&) = delete;
  void operator=(const vtkODTMeshWriter&) = delete;
};
VTK_ABI_NAMESPACE_END

#endif
