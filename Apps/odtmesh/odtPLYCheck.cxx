// SPDX-License-Identifier: BSD-3-Clause
#include "odtPLYCheck.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace odtmesh
{
namespace
{

enum class Type
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
  Invalid
};

/// PLY's type names (both spellings vtkPLY accepts).
Type TypeOf(const std::string& name)
{
  static const struct
  {
    const char* name;
    Type type;
  } names[] = { { "char", Type::Int8 }, { "int8", Type::Int8 }, { "uchar", Type::UInt8 }, { "uint8", Type::UInt8 },
    { "short", Type::Int16 }, { "int16", Type::Int16 }, { "ushort", Type::UInt16 }, { "uint16", Type::UInt16 },
    { "int", Type::Int32 }, { "int32", Type::Int32 }, { "uint", Type::UInt32 }, { "uint32", Type::UInt32 },
    { "float", Type::Float32 }, { "float32", Type::Float32 }, { "double", Type::Float64 },
    { "float64", Type::Float64 } };
  for (const auto& n : names)
  {
    if (name == n.name)
    {
      return n.type;
    }
  }
  return Type::Invalid;
}

int SizeOf(Type t)
{
  switch (t)
  {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsInteger(Type t)
{
  return t != Type::Float32 && t != Type::Float64;
}

struct Property
{
  std::string name;
  bool list = false;
  Type count = Type::Invalid; ///< lists: the type of the count
  Type value = Type::Invalid; ///< the scalar's, or the list items' type
};

struct Element
{
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

/// The longest list vtkPLY is asked to read (a polygon's vertex count).
constexpr long long MaximumListLength = 1 << 20;

/// Reads the values of the body, ASCII or binary, with end-of-file and
/// syntax checks.
class Body
{
public:
  Body(std::ifstream& in, int format)
    : In(in)
    , Format(format)
  {
  }

  /// The next value of type `t`; false at the end of the file or on a
  /// token that is not a number of that type.
  bool Read(Type t, double& value)
  {
    if (this->Format == 0)
    {
      std::string token;
      if (!(this->In >> token))
      {
        return false;
      }
      char* end = nullptr;
      value = IsInteger(t) ? static_cast<double>(std::strtoll(token.c_str(), &end, 10))
                           : std::strtod(token.c_str(), &end);
      return end && *end == '\0' && !token.empty();
    }
    unsigned char bytes[8];
    const int n = SizeOf(t);
    if (!this->In.read(reinterpret_cast<char*>(bytes), n))
    {
      return false;
    }
    const bool bigEndian = this->Format == 2;
    if (bigEndian != (HostIsBigEndian()))
    {
      for (int i = 0; i < n / 2; ++i)
      {
        std::swap(bytes[i], bytes[n - 1 - i]);
      }
    }
    switch (t)
    {
      case Type::Int8:
        value = static_cast<std::int8_t>(bytes[0]);
        break;
      case Type::UInt8:
        value = bytes[0];
        break;
      case Type::Int16:
        value = Decode<std::int16_t>(bytes);
        break;
      case Type::UInt16:
        value = Decode<std::uint16_t>(bytes);
        break;
      case Type::Int32:
        value = Decode<std::int32_t>(bytes);
        break;
      case Type::UInt32:
        value = Decode<std::uint32_t>(bytes);
        break;
      case Type::Float32:
        value = Decode<float>(bytes);
        break;
      default:
        value = Decode<double>(bytes);
        break;
    }
    return true;
  }

private:
  static bool HostIsBigEndian()
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }
  template <typename T>
  static double Decode(const unsigned char* bytes)
  {
    T v;
    std::memcpy(&v, bytes, sizeof v);
    return static_cast<double>(v);
  }

  std::ifstream& In;
  int Format; ///< 0 ascii, 1 binary little endian, 2 binary big endian
};

} // namespace

std::string CheckPLYFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open the file";
  }
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
  {
    return "not a PLY file (no 'ply' first line)";
  }
  int format = -1;
  std::vector<Element> elements;
  constexpr int MaximumHeaderLines = 100000;
  bool ended = false;
  for (int lines = 0; lines < MaximumHeaderLines && std::getline(in, line); ++lines)
  {
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header")
    {
      ended = true;
      break;
    }
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info")
    {
      continue;
    }
    if (keyword == "format")
    {
      std::string name, version;
      words >> name >> version;
      format = name == "ascii" ? 0 : name == "binary_little_endian" ? 1 : name == "binary_big_endian" ? 2 : -1;
      if (format < 0)
      {
        return "unknown PLY format '" + name + "'";
      }
    }
    else if (keyword == "element")
    {
      Element e;
      std::string count;
      words >> e.name >> count;
      char* end = nullptr;
      e.count = std::strtoll(count.c_str(), &end, 10);
      if (e.name.empty() || count.empty() || *end != '\0' || e.count < 0)
      {
        return "bad element declaration '" + line + "'";
      }
      elements.push_back(e);
    }
    else if (keyword == "property")
    {
      if (elements.empty())
      {
        return "a property before any element ('" + line + "')";
      }
      Property p;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType, valueType;
        words >> countType >> valueType >> p.name;
        p.list = true;
        p.count = TypeOf(countType);
        p.value = TypeOf(valueType);
        if (p.count == Type::Invalid || !IsInteger(p.count))
        {
          return "bad list count type in '" + line + "'";
        }
      }
      else
      {
        p.value = TypeOf(type);
        words >> p.name;
      }
      if (p.value == Type::Invalid || p.name.empty())
      {
        return "bad property declaration '" + line + "'";
      }
      elements.back().properties.push_back(p);
    }
    else
    {
      return "unknown header line '" + line + "'";
    }
  }
  if (!ended)
  {
    return "the header has no end_header line";
  }
  if (format < 0)
  {
    return "the header has no format line";
  }
  long long vertices = -1;
  bool faces = false;
  for (const Element& e : elements)
  {
    if (e.name == "vertex")
    {
      int xyz = 0;
      for (const Property& p : e.properties)
      {
        xyz += !p.list && (p.name == "x" || p.name == "y" || p.name == "z");
      }
      if (xyz != 3)
      {
        return "the vertex element has no x, y and z";
      }
      vertices = e.count;
    }
    faces = faces || (e.name == "face" && e.count > 0);
  }
  if (vertices < 0 || !faces)
  {
    return vertices < 0 ? "the file has no vertex element" : "the file has no faces";
  }
  Body body(in, format);
  for (const Element& e : elements)
  {
    const bool isFace = e.name == "face";
    for (long long r = 0; r < e.count; ++r)
    {
      for (const Property& p : e.properties)
      {
        const bool indices = isFace && p.list && (p.name == "vertex_indices" || p.name == "vertex_index");
        double count = 1.0, value = 0.0;
        if (p.list && !body.Read(p.count, count))
        {
          return "the file ends (or has a bad value) inside " + e.name + " " + std::to_string(r);
        }
        if (!(count >= 0 && count <= MaximumListLength) || count != std::floor(count))
        {
          return "bad list length " + std::to_string(count) + " in " + e.name + " " + std::to_string(r);
        }
        if (indices && count < 3)
        {
          return "face " + std::to_string(r) + " has fewer than 3 vertices";
        }
        for (long long k = 0; k < static_cast<long long>(count); ++k)
        {
          if (!body.Read(p.value, value))
          {
            return "the file ends (or has a bad value) inside " + e.name + " " + std::to_string(r);
          }
          if (indices && !(value >= 0 && value < static_cast<double>(vertices)))
          {
            std::ostringstream m;
            m << "face " << r << " uses vertex " << value << ", outside the " << vertices << " vertices";
            return m.str();
          }
        }
      }
    }
  }
  return {};
}

} // namespace odtmesh
