// SPDX-License-Identifier: BSD-3-Clause
#include "odtMeshFiles.h"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace odt
{

namespace
{

/// Gmsh's element type of the 4-node tetrahedron (both formats).
constexpr int GmshTetrahedron = 4;

/// Nodes per element of the Gmsh types a mesh of tetrahedra may hold next
/// to them (points, lines, triangles, quadrangles, the other linear volumes
/// and their second-order kinds), so that they can be skipped in 4.1 blocks.
int GmshNodesPerElement(int type)
{
  static const std::map<int, int> nodes = { { 1, 2 }, { 2, 3 }, { 3, 4 }, { 4, 4 }, { 5, 8 }, { 6, 6 }, { 7, 5 },
    { 8, 3 }, { 9, 6 }, { 10, 9 }, { 11, 10 }, { 12, 27 }, { 13, 18 }, { 14, 14 }, { 15, 1 }, { 16, 8 },
    { 17, 20 }, { 18, 15 }, { 19, 13 } };
  const auto it = nodes.find(type);
  return it == nodes.end() ? -1 : it->second;
}

/// Whitespace-separated tokens of a file, with the error of the first
/// read that failed; with `comments`, '#' to the end of the line is skipped
/// (Medit's comments).
class Tokens
{
public:
  explicit Tokens(std::istream& in, bool comments = false)
    : In(in)
    , Comments(comments)
  {
  }
  template <typename T>
  bool Read(T& value, const char* what)
  {
    this->SkipComments();
    if (!(this->In >> value))
    {
      if (this->Error.empty())
      {
        this->Error = std::string("unexpected end or bad number while reading ") + what;
      }
      return false;
    }
    return true;
  }
  bool Word(std::string& w)
  {
    this->SkipComments();
    return static_cast<bool>(this->In >> w);
  }
  /// Skips to the token `end` (e.g. "$EndNodes").
  bool SkipTo(const std::string& end)
  {
    std::string w;
    while (this->In >> w)
    {
      if (w == end)
      {
        return true;
      }
    }
    this->Error = "no " + end;
    return false;
  }
  std::string Error;

private:
  std::istream& In;
  bool Comments;

  void SkipComments()
  {
    while (this->Comments && (this->In >> std::ws) && this->In.peek() == '#')
    {
      this->In.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
  }
};

/// The node tag → index map and the tets' node tags turned into indices.
std::string ResolveNodes(const std::unordered_map<long, int>& index, const std::vector<std::array<long, 4>>& tags,
  MeshFile& mesh)
{
  mesh.tets.clear();
  for (const auto& t : tags)
  {
    Tetrahedron tet;
    for (int k = 0; k < 4; ++k)
    {
      const auto it = index.find(t[k]);
      if (it == index.end())
      {
        return "a tetrahedron uses node " + std::to_string(t[k]) + ", which the file does not define";
      }
      tet[k] = it->second;
    }
    mesh.tets.push_back(tet);
  }
  return {};
}

std::string ReadGmsh22(Tokens& in, MeshFile& mesh)
{
  std::unordered_map<long, int> index;
  std::vector<std::array<long, 4>> tags;
  std::string w;
  while (in.Word(w))
  {
    if (w == "$Nodes")
    {
      long n = 0;
      in.Read(n, "the number of nodes");
      for (long i = 0; i < n; ++i)
      {
        long tag;
        Vec3 p;
        if (!(in.Read(tag, "a node") && in.Read(p[0], "a node") && in.Read(p[1], "a node") &&
              in.Read(p[2], "a node")))
        {
          return in.Error;
        }
        index[tag] = static_cast<int>(mesh.points.size());
        mesh.points.push_back(p);
      }
    }
    else if (w == "$Elements")
    {
      long n = 0;
      in.Read(n, "the number of elements");
      for (long e = 0; e < n; ++e)
      {
        long tag;
        int type, ntags;
        if (!(in.Read(tag, "an element") && in.Read(type, "an element") && in.Read(ntags, "an element")))
        {
          return in.Error;
        }
        std::vector<long> t(ntags);
        for (long& v : t)
        {
          in.Read(v, "an element's tags");
        }
        const int nodes = GmshNodesPerElement(type);
        if (nodes < 0)
        {
          return "unknown Gmsh element type " + std::to_string(type);
        }
        std::array<long, 4> tet{};
        for (int k = 0; k < nodes; ++k)
        {
          long v;
          if (!in.Read(v, "an element's nodes"))
          {
            return in.Error;
          }
          if (k < 4)
          {
            tet[k] = v;
          }
        }
        if (type != GmshTetrahedron)
        {
          ++mesh.skippedElements;
          continue;
        }
        tags.push_back(tet);
        const long physical = ntags > 0 ? t[0] : 0, elementary = ntags > 1 ? t[1] : 0;
        mesh.regions.push_back(static_cast<int>(physical != 0 ? physical : elementary));
      }
    }
  }
  if (!in.Error.empty())
  {
    return in.Error;
  }
  return ResolveNodes(index, tags, mesh);
}

/// $Entities of 4.1: the first physical group of each volume entity.
bool ReadEntities41(Tokens& in, std::map<int, int>& volumePhysical)
{
  long counts[4];
  for (long& c : counts)
  {
    if (!in.Read(c, "the entity counts"))
    {
      return false;
    }
  }
  for (int dim = 0; dim < 4; ++dim)
  {
    for (long e = 0; e < counts[dim]; ++e)
    {
      int tag;
      in.Read(tag, "an entity");
      const int coordinates = dim == 0 ? 3 : 6;
      for (int k = 0; k < coordinates; ++k)
      {
        double x;
        in.Read(x, "an entity's box");
      }
      long physicals = 0;
      in.Read(physicals, "an entity's physical groups");
      for (long k = 0; k < physicals; ++k)
      {
        int p;
        in.Read(p, "a physical group");
        if (dim == 3 && k == 0)
        {
          volumePhysical[tag] = p;
        }
      }
      if (dim > 0)
      {
        long bounding = 0;
        in.Read(bounding, "an entity's boundary");
        for (long k = 0; k < bounding; ++k)
        {
          int b;
          in.Read(b, "an entity's boundary");
        }
      }
    }
  }
  return in.Error.empty();
}

std::string ReadGmsh41(Tokens& in, MeshFile& mesh)
{
  std::unordered_map<long, int> index;
  std::vector<std::array<long, 4>> tags;
  std::vector<int> entityOfTet;
  std::map<int, int> volumePhysical;
  std::string w;
  while (in.Word(w))
  {
    if (w == "$Entities" && !ReadEntities41(in, volumePhysical))
    {
      return in.Error;
    }
    if (w == "$Nodes")
    {
      long blocks = 0, n = 0, lo = 0, hi = 0;
      in.Read(blocks, "$Nodes") && in.Read(n, "$Nodes") && in.Read(lo, "$Nodes") && in.Read(hi, "$Nodes");
      for (long b = 0; b < blocks; ++b)
      {
        int dim, tag, parametric;
        long count;
        if (!(in.Read(dim, "a node block") && in.Read(tag, "a node block") && in.Read(parametric, "a node block") &&
              in.Read(count, "a node block")))
        {
          return in.Error;
        }
        std::vector<long> ids(count);
        for (long& id : ids)
        {
          in.Read(id, "a node tag");
        }
        const int values = 3 + (parametric ? dim : 0);
        for (long id : ids)
        {
          Vec3 p;
          for (int k = 0; k < values; ++k)
          {
            double x = 0.0;
            in.Read(x, "a node's coordinates");
            if (k < 3)
            {
              p[k] = x;
            }
          }
          index[id] = static_cast<int>(mesh.points.size());
          mesh.points.push_back(p);
        }
      }
    }
    else if (w == "$Elements")
    {
      long blocks = 0, n = 0, lo = 0, hi = 0;
      in.Read(blocks, "$Elements") && in.Read(n, "$Elements") && in.Read(lo, "$Elements") &&
        in.Read(hi, "$Elements");
      for (long b = 0; b < blocks; ++b)
      {
        int dim, entity, type;
        long count;
        if (!(in.Read(dim, "an element block") && in.Read(entity, "an element block") &&
              in.Read(type, "an element block") && in.Read(count, "an element block")))
        {
          return in.Error;
        }
        const int nodes = GmshNodesPerElement(type);
        if (nodes < 0)
        {
          return "unknown Gmsh element type " + std::to_string(type);
        }
        for (long e = 0; e < count; ++e)
        {
          long tag;
          std::array<long, 4> tet{};
          in.Read(tag, "an element");
          for (int k = 0; k < nodes; ++k)
          {
            long v = 0;
            in.Read(v, "an element's nodes");
            if (k < 4)
            {
              tet[k] = v;
            }
          }
          if (type == GmshTetrahedron)
          {
            tags.push_back(tet);
            entityOfTet.push_back(entity);
          }
          else
          {
            ++mesh.skippedElements;
          }
        }
        if (!in.Error.empty())
        {
          return in.Error;
        }
      }
    }
  }
  if (!in.Error.empty())
  {
    return in.Error;
  }
  for (int entity : entityOfTet)
  {
    const auto it = volumePhysical.find(entity);
    mesh.regions.push_back(it != volumePhysical.end() ? it->second : entity);
  }
  return ResolveNodes(index, tags, mesh);
}

} // namespace

std::string ReadGmsh(const std::string& path, MeshFile& mesh)
{
  mesh = MeshFile();
  std::ifstream file(path);
  if (!file)
  {
    return "cannot open '" + path + "'";
  }
  Tokens in(file);
  std::string w, version;
  int binary = 0, size = 0;
  if (!in.Word(w) || w != "$MeshFormat" || !in.Word(version) || !in.Read(binary, "$MeshFormat") ||
    !in.Read(size, "$MeshFormat"))
  {
    return "'" + path + "' is not a Gmsh mesh (no $MeshFormat header)";
  }
  if (binary != 0)
  {
    return "'" + path + "' is a binary Gmsh file: save it as ASCII (gmsh -save_all -format msh41 -bin 0, or " +
      "Mesh.Binary = 0)";
  }
  if (!in.SkipTo("$EndMeshFormat"))
  {
    return in.Error;
  }
  std::string error;
  if (version.rfind("2.", 0) == 0)
  {
    error = ReadGmsh22(in, mesh);
  }
  else if (version.rfind("4.1", 0) == 0)
  {
    error = ReadGmsh41(in, mesh);
  }
  else
  {
    return "'" + path + "': Gmsh format " + version + " is not read (2.2 and 4.1 are)";
  }
  return error.empty() ? error : "'" + path + "': " + error;
}

std::string ReadMedit(const std::string& path, MeshFile& mesh)
{
  mesh = MeshFile();
  std::ifstream file(path);
  if (!file)
  {
    return "cannot open '" + path + "'";
  }
  Tokens in(file, true);
  std::string w;
  bool formatted = false;
  while (in.Word(w))
  {
    if (w == "MeshVersionFormatted")
    {
      formatted = true;
      int version;
      in.Read(version, "MeshVersionFormatted");
    }
    else if (w == "Dimension")
    {
      int dimension = 0;
      in.Read(dimension, "Dimension");
      if (dimension != 3)
      {
        return "'" + path + "' is a " + std::to_string(dimension) + "D mesh (3 expected)";
      }
    }
    else if (w == "Vertices")
    {
      long n = 0;
      in.Read(n, "the number of vertices");
      for (long i = 0; i < n; ++i)
      {
        Vec3 p;
        int ref;
        in.Read(p[0], "a vertex") && in.Read(p[1], "a vertex") && in.Read(p[2], "a vertex") &&
          in.Read(ref, "a vertex");
        mesh.points.push_back(p);
      }
    }
    else if (w == "Tetrahedra")
    {
      long n = 0;
      in.Read(n, "the number of tetrahedra");
      for (long i = 0; i < n; ++i)
      {
        long v[4];
        int ref = 0;
        in.Read(v[0], "a tetrahedron") && in.Read(v[1], "a tetrahedron") && in.Read(v[2], "a tetrahedron") &&
          in.Read(v[3], "a tetrahedron") && in.Read(ref, "a tetrahedron");
        Tetrahedron t;
        for (int k = 0; k < 4; ++k)
        {
          if (v[k] < 1 || v[k] > static_cast<long>(mesh.points.size()))
          {
            return "'" + path + "': a tetrahedron uses vertex " + std::to_string(v[k]) + " of " +
              std::to_string(mesh.points.size()) + " (the vertices must come first, numbered from 1)";
          }
          t[k] = static_cast<int>(v[k] - 1);
        }
        mesh.tets.push_back(t);
        mesh.regions.push_back(ref);
      }
    }
    else if (w == "Triangles" || w == "Edges" || w == "Quadrilaterals" || w == "Hexahedra" || w == "Corners" ||
      w == "Ridges" || w == "RequiredVertices" || w == "RequiredEdges" || w == "RequiredTriangles")
    {
      // Element lists with a count first: skip their rows.
      static const std::map<std::string, int> width = { { "Triangles", 4 }, { "Edges", 3 },
        { "Quadrilaterals", 5 }, { "Hexahedra", 9 }, { "Corners", 1 }, { "Ridges", 1 }, { "RequiredVertices", 1 },
        { "RequiredEdges", 1 }, { "RequiredTriangles", 1 } };
      long n = 0;
      in.Read(n, w.c_str());
      for (long i = 0; i < n * width.at(w); ++i)
      {
        double x;
        in.Read(x, w.c_str());
      }
      mesh.skippedElements += n;
    }
    else if (w == "End")
    {
      break;
    }
    if (!in.Error.empty())
    {
      return "'" + path + "': " + in.Error;
    }
  }
  if (!formatted)
  {
    return "'" + path + "' is not a Medit mesh (no MeshVersionFormatted; binary .meshb files are not read)";
  }
  return {};
}

namespace
{
/// The line's tokens after removing a '#' comment.
std::vector<std::string> LineTokens(const std::string& line)
{
  std::istringstream in(line.substr(0, line.find('#')));
  std::vector<std::string> tokens;
  for (std::string t; in >> t;)
  {
    tokens.push_back(t);
  }
  return tokens;
}

/// Reads the next line with a token into `tokens`; false at the end.
bool NextTokens(std::istream& in, std::vector<std::string>& tokens)
{
  for (std::string line; std::getline(in, line);)
  {
    tokens = LineTokens(line);
    if (!tokens.empty())
    {
      return true;
    }
  }
  return false;
}

bool ParseLong(const std::string& s, long& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtol(s.c_str(), &end, 10);
  return errno == 0 && end != s.c_str() && *end == '\0';
}

bool ParseDouble(const std::string& s, double& value)
{
  char* end = nullptr;
  value = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}
} // namespace

std::string ReadOFF(const std::string& path, SurfaceFile& surface)
{
  surface = SurfaceFile();
  std::ifstream file(path);
  if (!file)
  {
    return "cannot open '" + path + "'";
  }
  const std::string where = "'" + path + "': ";
  std::vector<std::string> t;
  if (!NextTokens(file, t))
  {
    return where + "empty file";
  }
  // The header: [ST][C][N][4][n]OFF, possibly followed by the counts on
  // the same line.
  const std::string header = t[0];
  if (header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
  {
    return where + "not an OFF file (its first word is '" + header.substr(0, 20) + "', not OFF)";
  }
  if (header.find('4') != std::string::npos || header.find('n') != std::string::npos)
  {
    return where + "a " + header + " file (4D or n-dimensional points): only 3D OFF is read";
  }
  t.erase(t.begin());
  if (!t.empty() && t[0] == "BINARY")
  {
    return where + "a binary OFF file: write it as ASCII OFF, or as .ply or .stl";
  }
  if (t.empty() && !NextTokens(file, t))
  {
    return where + "no vertex and face counts after the header";
  }
  long nv = 0, nf = 0;
  if (t.size() < 2 || !ParseLong(t[0], nv) || !ParseLong(t[1], nf) || nv < 0 || nf < 0)
  {
    return where + "bad vertex and face counts";
  }
  // A file cannot hold more points than it has bytes / 6 ("0 0 0\n").
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && (static_cast<unsigned long long>(nv) > bytes / 6 || static_cast<unsigned long long>(nf) > bytes / 2))
  {
    return where + "counts larger than the file (" + std::to_string(nv) + " vertices, " + std::to_string(nf) +
      " faces)";
  }
  surface.points.reserve(static_cast<std::size_t>(nv));
  for (long i = 0; i < nv; ++i)
  {
    Vec3 p;
    if (!NextTokens(file, t) || t.size() < 3 || !ParseDouble(t[0], p[0]) || !ParseDouble(t[1], p[1]) ||
      !ParseDouble(t[2], p[2]))
    {
      return where + "vertex " + std::to_string(i) + " of " + std::to_string(nv) + " is missing or not 3 numbers";
    }
    // Values after x y z (normal, colour, texture: N, C, ST) are ignored.
    surface.points.push_back(p);
  }
  surface.polygons.reserve(static_cast<std::size_t>(nf));
  for (long f = 0; f < nf; ++f)
  {
    long n = 0;
    if (!NextTokens(file, t) || !ParseLong(t[0], n) || n < 1 || static_cast<std::size_t>(n) + 1 > t.size())
    {
      return where + "face " + std::to_string(f) + " of " + std::to_string(nf) + " is missing or truncated";
    }
    std::vector<int> polygon(static_cast<std::size_t>(n));
    for (long k = 0; k < n; ++k)
    {
      long id = -1;
      if (!ParseLong(t[static_cast<std::size_t>(k) + 1], id) || id < 0 || id >= nv)
      {
        return where + "face " + std::to_string(f) + " uses point " + t[static_cast<std::size_t>(k) + 1] +
          ", out of range [0, " + std::to_string(nv) + ")";
      }
      polygon[static_cast<std::size_t>(k)] = static_cast<int>(id);
    }
    surface.polygons.push_back(std::move(polygon)); // a face colour after the indices is ignored
  }
  return {};
}

std::string ReadOBJ(const std::string& path, SurfaceFile& surface)
{
  surface = SurfaceFile();
  std::ifstream file(path);
  if (!file)
  {
    return "cannot open '" + path + "'";
  }
  const std::string where = "'" + path + "': ";
  long lineNumber = 0;
  std::string line, part;
  while (std::getline(file, line))
  {
    ++lineNumber;
    // Continuation lines.
    while (!line.empty() && (line.back() == '\\' || line.back() == '\r'))
    {
      const bool continued = line.back() == '\\';
      line.pop_back();
      if (continued && std::getline(file, part))
      {
        ++lineNumber;
        line += " " + part;
      }
    }
    const std::vector<std::string> t = LineTokens(line);
    if (t.empty())
    {
      continue;
    }
    const std::string at = " at line " + std::to_string(lineNumber);
    if (t[0] == "v")
    {
      Vec3 p;
      if (t.size() < 4 || !ParseDouble(t[1], p[0]) || !ParseDouble(t[2], p[1]) || !ParseDouble(t[3], p[2]))
      {
        return where + "a vertex that is not 3 numbers" + at;
      }
      surface.points.push_back(p);
    }
    else if (t[0] == "f")
    {
      std::vector<int> polygon;
      for (std::size_t k = 1; k < t.size(); ++k)
      {
        long id = 0;
        const std::string corner = t[k].substr(0, t[k].find('/'));
        const long n = static_cast<long>(surface.points.size());
        if (!ParseLong(corner, id) || id == 0 || id > n || id < -n)
        {
          return where + "a face corner '" + t[k] + "' out of range (" + std::to_string(n) + " vertices so far)" +
            at;
        }
        polygon.push_back(static_cast<int>(id > 0 ? id - 1 : n + id));
      }
      if (polygon.size() < 3)
      {
        return where + "a face with fewer than 3 corners" + at;
      }
      surface.polygons.push_back(std::move(polygon));
    }
  }
  if (file.bad())
  {
    return where + "read error";
  }
  return {};
}

} // namespace odt
