// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtPLYCheck.h
 * @brief A structural check of a PLY file before VTK's reader sees it.
 *
 * vtkPLYReader indexes its vertex array with the face indices of the file
 * unchecked: a face with an out-of-range or negative index crashes the
 * process inside the reader, before any check of ours can run. CheckPLYFile
 * reads the header and walks the whole body (ASCII or binary, either byte
 * order) the way the reader will: the element and property declarations,
 * every record's size (a truncated file is reported, not read past its
 * end), list counts, and every vertex index of the faces against the
 * number of vertices.
 */
#ifndef odtPLYCheck_h
#define odtPLYCheck_h

#include <string>

namespace odtmesh
{

/// Empty when `path` is a PLY file vtkPLYReader can read safely (vertices
/// with x, y, z and faces with in-range vertex indices), else the reason.
std::string CheckPLYFile(const std::string& path);

} // namespace odtmesh

#endif
