// SPDX-License-Identifier: BSD-3-Clause
#include "odtMeshFormats.h"

#include "odtBoundaryFaces.h"

#include <algorithm>
#include <limits>
#include <locale>
#include <map>
#include <set>
#include <sstream>

namespace odt
{
namespace
{

/// Digits that make a double read back bit for bit.
constexpr int RoundTripDigits = std::numeric_limits<double>::max_digits10;

/// Abaqus accepts at most 16 entries on a data line.
constexpr int AbaqusEntriesPerLine = 16;

/// Numbers in the C locale whatever the host application set (a German
/// locale would write "0,5"), at full precision.
void PrepareStream(std::ostream& out)
{
  out.imbue(std::locale::classic());
  out.precision(RoundTripDigits);
}

std::string RegionName(int id)
{
  return "Region" + std::to_string(id);
}

std::string BoundaryName(int id)
{
  return "Boundary" + std::to_string(id);
}

/// The physical groups of both Gmsh versions: a surface per boundary id, a
/// volume per region.
void WritePhysicalNames(std::ostream& out, const std::vector<int>& ids, const std::vector<int>& regions)
{
  out << "$PhysicalNames\n" << ids.size() + regions.size() << "\n";
  for (int id : ids)
  {
    out << "2 " << id << " \"" << BoundaryName(id) << "\"\n";
  }
  for (int r : regions)
  {
    out << "3 " << r << " \"" << RegionName(r) << "\"\n";
  }
  out << "$EndPhysicalNames\n";
}

/// The Gmsh entity each node is classified on: the smallest boundary id of
/// its faces for a boundary node (dimension 2), else the smallest region of
/// its tetrahedra (dimension 3).
struct NodeEntities
{
  std::vector<int> dimension, tag;
};

NodeEntities ClassifyNodes(const FemMesh& mesh)
{
  const std::size_t n = mesh.points.size();
  NodeEntities e;
  e.dimension.assign(n, 3);
  e.tag.assign(n, std::numeric_limits<int>::max());
  std::vector<bool> onBoundary(n, false);
  for (const FemMesh::Face& f : mesh.boundary)
  {
    for (std::int64_t v : f.vertices)
    {
      if (!onBoundary[v] || f.id < e.tag[v])
      {
        e.tag[v] = f.id;
      }
      onBoundary[v] = true;
      e.dimension[v] = 2;
    }
  }
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    for (std::int64_t v : mesh.tets[t])
    {
      if (!onBoundary[v])
      {
        e.tag[v] = std::min(e.tag[v], mesh.RegionOf(t));
      }
    }
  }
  const int firstRegion = mesh.tets.empty() ? 1 : mesh.Regions().front();
  for (std::size_t v = 0; v < n; ++v)
  {
    if (e.tag[v] == std::numeric_limits<int>::max())
    {
      e.tag[v] = firstRegion; // a point no element uses
    }
  }
  return e;
}

using Box = std::array<double, 6>;

Box EmptyBox()
{
  const double inf = std::numeric_limits<double>::infinity();
  return { inf, inf, inf, -inf, -inf, -inf };
}

void Grow(Box& box, const std::array<double, 3>& p)
{
  for (int k = 0; k < 3; ++k)
  {
    box[k] = std::min(box[k], p[k]);
    box[k + 3] = std::max(box[k + 3], p[k]);
  }
}

void WriteGmsh41(std::ostream& out, const FemMesh& mesh)
{
  const std::vector<int> regions = mesh.Regions(), ids = mesh.BoundaryIds();
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tets.size());
  const std::int64_t nf = static_cast<std::int64_t>(mesh.boundary.size());

  // Entities: one surface per boundary id, one volume per region, each with
  // its bounding box, the volumes with the surfaces that bound them.
  std::map<int, Box> surfaceBox, volumeBox;
  std::map<int, std::set<int>> volumeSurfaces;
  for (const FemMesh::Face& f : mesh.boundary)
  {
    Box& box = surfaceBox.emplace(f.id, EmptyBox()).first->second;
    for (std::int64_t v : f.vertices)
    {
      Grow(box, mesh.points[v]);
    }
    volumeSurfaces[mesh.RegionOf(f.tet)].insert(f.id);
  }
  for (std::int64_t t = 0; t < nt; ++t)
  {
    Box& box = volumeBox.emplace(mesh.RegionOf(t), EmptyBox()).first->second;
    for (std::int64_t v : mesh.tets[t])
    {
      Grow(box, mesh.points[v]);
    }
  }
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  WritePhysicalNames(out, ids, regions);
  out << "$Entities\n0 0 " << ids.size() << " " << regions.size() << "\n";
  for (int id : ids)
  {
    const Box& b = surfaceBox[id];
    out << id << " " << b[0] << " " << b[1] << " " << b[2] << " " << b[3] << " " << b[4] << " " << b[5] << " 1 "
        << id << " 0\n";
  }
  for (int r : regions)
  {
    const Box& b = volumeBox[r];
    const std::set<int>& bounding = volumeSurfaces[r];
    out << r << " " << b[0] << " " << b[1] << " " << b[2] << " " << b[3] << " " << b[4] << " " << b[5] << " 1 " << r
        << " " << bounding.size();
    for (int s : bounding)
    {
      out << " " << s;
    }
    out << "\n";
  }
  out << "$EndEntities\n";

  // Nodes, in one block per entity.
  const NodeEntities entities = ClassifyNodes(mesh);
  std::map<std::pair<int, int>, std::vector<std::int64_t>> blocks;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    blocks[{ entities.dimension[v], entities.tag[v] }].push_back(static_cast<std::int64_t>(v));
  }
  const std::size_t np = mesh.points.size();
  out << "$Nodes\n" << blocks.size() << " " << np << " " << (np ? 1 : 0) << " " << np << "\n";
  for (const auto& [entity, nodes] : blocks)
  {
    out << entity.first << " " << entity.second << " 0 " << nodes.size() << "\n";
    for (std::int64_t v : nodes)
    {
      out << v + 1 << "\n";
    }
    for (std::int64_t v : nodes)
    {
      const auto& p = mesh.points[v];
      out << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
  }
  out << "$EndNodes\n";

  // Elements: tetrahedra are 1..nt in the mesh's order (as in the .vtu),
  // boundary triangles nt+1..nt+nf.
  std::map<int, std::vector<std::int64_t>> tetsOf, facesOf;
  for (std::int64_t t = 0; t < nt; ++t)
  {
    tetsOf[mesh.RegionOf(t)].push_back(t);
  }
  for (std::int64_t i = 0; i < nf; ++i)
  {
    facesOf[mesh.boundary[i].id].push_back(i);
  }
  const std::int64_t ne = nt + nf;
  out << "$Elements\n" << facesOf.size() + tetsOf.size() << " " << ne << " " << (ne ? 1 : 0) << " " << ne << "\n";
  for (const auto& [id, faces] : facesOf)
  {
    out << "2 " << id << " 2 " << faces.size() << "\n";
    for (std::int64_t i : faces)
    {
      const auto& v = mesh.boundary[i].vertices;
      out << nt + i + 1 << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << "\n";
    }
  }
  for (const auto& [region, tets] : tetsOf)
  {
    out << "3 " << region << " 4 " << tets.size() << "\n";
    for (std::int64_t t : tets)
    {
      const auto& v = mesh.tets[t];
      out << t + 1 << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << v[3] + 1 << "\n";
    }
  }
  out << "$EndElements\n";
}

void WriteGmsh22(std::ostream& out, const FemMesh& mesh)
{
  const std::vector<int> regions = mesh.Regions(), ids = mesh.BoundaryIds();
  const std::int64_t nt = static_cast<std::int64_t>(mesh.tets.size());
  const std::int64_t nf = static_cast<std::int64_t>(mesh.boundary.size());
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  WritePhysicalNames(out, ids, regions);
  out << "$Nodes\n" << mesh.points.size() << "\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const auto& p = mesh.points[v];
    out << v + 1 << " " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  out << "$EndNodes\n";
  // Element: id, type (2 triangle, 4 tetrahedron), 2 tags (physical group,
  // elementary entity: the same id), nodes.
  out << "$Elements\n" << nt + nf << "\n";
  for (std::int64_t t = 0; t < nt; ++t)
  {
    const auto& v = mesh.tets[t];
    const int r = mesh.RegionOf(t);
    out << t + 1 << " 4 2 " << r << " " << r << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " "
        << v[3] + 1 << "\n";
  }
  for (std::int64_t i = 0; i < nf; ++i)
  {
    const FemMesh::Face& f = mesh.boundary[i];
    out << nt + i + 1 << " 2 2 " << f.id << " " << f.id << " " << f.vertices[0] + 1 << " " << f.vertices[1] + 1 << " "
        << f.vertices[2] + 1 << "\n";
  }
  out << "$EndElements\n";
}

/// `values` (1-based ids) as Abaqus data lines.
void WriteAbaqusList(std::ostream& out, const std::vector<std::int64_t>& values)
{
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    out << values[i] << ((i + 1) % AbaqusEntriesPerLine == 0 || i + 1 == values.size() ? "\n" : ", ");
  }
}

} // namespace

std::vector<int> FemMesh::Regions() const
{
  std::set<int> r(this->regionIds.begin(), this->regionIds.end());
  if (this->regionIds.empty() && !this->tets.empty())
  {
    r.insert(1);
  }
  return { r.begin(), r.end() };
}

std::vector<int> FemMesh::BoundaryIds() const
{
  std::set<int> ids;
  for (const Face& f : this->boundary)
  {
    ids.insert(f.id);
  }
  return { ids.begin(), ids.end() };
}

std::string FemMesh::Check() const
{
  std::ostringstream why;
  const std::int64_t np = static_cast<std::int64_t>(this->points.size());
  const std::int64_t nt = static_cast<std::int64_t>(this->tets.size());
  if (!this->regionIds.empty() && this->regionIds.size() != this->tets.size())
  {
    why << "RegionId has " << this->regionIds.size() << " values for " << nt << " tetrahedra";
    return why.str();
  }
  for (std::int64_t t = 0; t < nt; ++t)
  {
    for (std::int64_t v : this->tets[t])
    {
      if (v < 0 || v >= np)
      {
        why << "tetrahedron " << t << " has the point id " << v << " (the mesh has " << np << " points)";
        return why.str();
      }
    }
    if (this->RegionOf(t) < 1)
    {
      why << "tetrahedron " << t << " has RegionId " << this->RegionOf(t) << "; region ids must be at least 1";
      return why.str();
    }
  }
  for (std::size_t i = 0; i < this->boundary.size(); ++i)
  {
    const Face& f = this->boundary[i];
    if (f.tet < 0 || f.tet >= nt || f.face < 0 || f.face > 3)
    {
      why << "boundary face " << i << " refers to tetrahedron " << f.tet << ", face " << f.face << " (the mesh has "
          << nt << " tetrahedra)";
      return why.str();
    }
    std::array<std::int64_t, 3> own = { this->tets[f.tet][TetFaces[f.face][0]],
      this->tets[f.tet][TetFaces[f.face][1]], this->tets[f.tet][TetFaces[f.face][2]] };
    std::array<std::int64_t, 3> given = f.vertices;
    std::sort(own.begin(), own.end());
    std::sort(given.begin(), given.end());
    if (own != given)
    {
      why << "boundary face " << i << " is not face " << f.face << " of tetrahedron " << f.tet;
      return why.str();
    }
    if (f.id < 1)
    {
      why << "boundary face " << i << " has BoundaryId " << f.id << "; boundary ids must be at least 1";
      return why.str();
    }
  }
  return {};
}

void WriteGmsh(std::ostream& out, const FemMesh& mesh, bool version22)
{
  PrepareStream(out);
  if (version22)
  {
    WriteGmsh22(out, mesh);
  }
  else
  {
    WriteGmsh41(out, mesh);
  }
}

void WriteAbaqus(std::ostream& out, const FemMesh& mesh)
{
  PrepareStream(out);
  for (const std::string& c : mesh.comments)
  {
    out << "** " << c << "\n";
  }
  out << "*HEADING\nTetrahedral mesh by Optimal Delaunay Triangulation (ODT Mesher)\n";
  out << "*NODE\n";
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
  {
    const auto& p = mesh.points[v];
    out << v + 1 << ", " << p[0] << ", " << p[1] << ", " << p[2] << "\n";
  }
  // One element block per region; element ids are the mesh's order + 1.
  for (int r : mesh.Regions())
  {
    out << "*ELEMENT, TYPE=C3D4, ELSET=" << RegionName(r) << "\n";
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    {
      if (mesh.RegionOf(t) == r)
      {
        const auto& v = mesh.tets[t];
        out << t + 1 << ", " << v[0] + 1 << ", " << v[1] + 1 << ", " << v[2] + 1 << ", " << v[3] + 1 << "\n";
      }
    }
  }
  for (int id : mesh.BoundaryIds())
  {
    // The nodes (for boundary conditions on nodes) and the element faces
    // (for loads on surfaces), as Abaqus and CalculiX name them.
    std::set<std::int64_t> nodes;
    std::array<std::vector<std::int64_t>, 4> elementsBySide;
    for (const FemMesh::Face& f : mesh.boundary)
    {
      if (f.id == id)
      {
        nodes.insert(f.vertices.begin(), f.vertices.end());
        elementsBySide[AbaqusFaceNumber(f.face) - 1].push_back(f.tet + 1);
      }
    }
    std::vector<std::int64_t> nodeIds;
    for (std::int64_t v : nodes)
    {
      nodeIds.push_back(v + 1);
    }
    out << "*NSET, NSET=" << BoundaryName(id) << "\n";
    WriteAbaqusList(out, nodeIds);
    for (int side = 1; side <= 4; ++side)
    {
      std::vector<std::int64_t>& elements = elementsBySide[side - 1];
      if (!elements.empty())
      {
        std::sort(elements.begin(), elements.end());
        out << "*ELSET, ELSET=" << BoundaryName(id) << "_S" << side << "\n";
        WriteAbaqusList(out, elements);
      }
    }
    out << "*SURFACE, NAME=" << BoundaryName(id) << ", TYPE=ELEMENT\n";
    for (int side = 1; side <= 4; ++side)
    {
      if (!elementsBySide[side - 1].empty())
      {
        out << BoundaryName(id) << "_S" << side << ", S" << side << "\n";
      }
    }
  }
}

void WriteMedit(std::ostream& out, const FemMesh& mesh)
{
  PrepareStream(out);
  for (const std::string& c : mesh.comments)
  {
    out << "# " << c << "\n";
  }
  out << "MeshVersionFormatted 2\nDimension 3\n";
  out << "Vertices\n" << mesh.points.size() << "\n";
  for (const auto& p : mesh.points)
  {
    out << p[0] << " " << p[1] << " " << p[2] << " 0\n";
  }
  out << "Triangles\n" << mesh.boundary.size() << "\n";
  for (const FemMesh::Face& f : mesh.boundary)
  {
    out << f.vertices[0] + 1 << " " << f.vertices[1] + 1 << " " << f.vertices[2] + 1 << " " << f.id << "\n";
  }
  out << "Tetrahedra\n" << mesh.tets.size() << "\n";
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const auto& v = mesh.tets[t];
    out << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << v[3] + 1 << " " << mesh.RegionOf(t) << "\n";
  }
  out << "End\n";
}

} // namespace odt
