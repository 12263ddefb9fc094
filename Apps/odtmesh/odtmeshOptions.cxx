// SPDX-License-Identifier: BSD-3-Clause
#include "odtmeshOptions.h"

#include "odtOptimizeMesh.h"

#include "odtSurfaceRemesher.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace odtmesh
{

namespace
{

[[noreturn]] void Refuse(const std::string& message)
{
  throw UsageError{ message };
}

/// The options that are not parameters, with their help.
struct PlainOption
{
  const char* flag;
  const char* value; ///< placeholder, or null for a switch
  const char* help;
};

const PlainOption PlainOptions[] = {
  { "-o", "OUT",
    "output file (required), in the format of its extension: .vtu (VTK XML), .vtk (legacy VTK), .msh (Gmsh 4.1), "
    ".inp (Abaqus), .mesh (Medit), .e or .exo (Exodus II); .msh, .inp, .mesh and .exo carry the boundary tags and "
    "the volume groups (RegionId)" },
  { "--msh22", nullptr, "write .msh files as Gmsh 2.2 instead of 4.1" },
  { "--boundary-id-array", "NAME",
    "cell array of SURFACE (whole numbers from 1) that tags the boundary faces (default: the remeshed boundary's "
    "patches, else 1)" },
  { "--density", "GRID.vti", "density grid; the mesh is finer where it is high" },
  { "--density-array", "NAME",
    "point array of GRID.vti to use (default: the active scalars, else 'Density', else the first point array)" },
  { "--auto-density", nullptr,
    "compute the density from the surface's local feature size (ODT Sizing Field: finer where the part is thin "
    "or detailed); not with --density" },
  { "--history", "FILE.csv", "write the convergence history (one row per iteration)" },
  { "--optimize", "MESH",
    "optimise the tetrahedral mesh MESH (.vtu .vtk .msh .mesh) instead of meshing a surface (the ODT Mesh "
    "Optimizer filter): its boundary faces and region interfaces are kept, its interior vertices move by ODT; the "
    "optimisation, sliver and improvement options below apply, the sampling and boundary ones do not" },
  { "--region-array", "NAME",
    "with --optimize: the cell array of regions whose interfaces are kept (default RegionId; .msh: physical "
    "groups, .mesh: references)" },
  { "--dihedral-targets", "MIN MAX",
    "the improvement's dihedral range in degrees: MinimumDihedralTarget and MaximumDihedralTarget (default 30 "
    "135)" },
  { "--repair-only", nullptr,
    "only repair the surface (the ODT Surface Repair filter, --surface-repair and --surface-tolerance apply) and "
    "write it to -o OUT.vtp" },
  { "--list-parameters", nullptr, "print every parameter's property, flag, default and range, tab-separated" },
  { "-q, --quiet", nullptr, "no progress line on stderr (by default a run longer than a few seconds shows its stage "
    "and percent: in place on a terminal, as plain lines otherwise)" },
  { "--version", nullptr, "print the version and exit" },
  { "-h, --help", nullptr, "show this help" },
};

const PlainOption* FindPlain(const std::string& flag)
{
  for (const PlainOption& o : PlainOptions)
  {
    // "-h, --help": either spelling.
    const std::string spellings = o.flag;
    const auto comma = spellings.find(", ");
    if (flag == spellings ||
      (comma != std::string::npos && (flag == spellings.substr(0, comma) || flag == spellings.substr(comma + 2))))
    {
      return &o;
    }
  }
  return nullptr;
}

/// Strict numbers: strtoll/strtod alone would accept " 5", "+5", "nan" or
/// "5x".
double ParseValue(const std::string& flag, const std::string& text, odt::ParameterKind kind)
{
  const char* s = text.c_str();
  const bool negative = s[0] == '-';
  const char* digits = negative ? s + 1 : s;
  const bool plain = std::isdigit(static_cast<unsigned char>(digits[0])) ||
    (kind == odt::ParameterKind::Real && digits[0] == '.' && std::isdigit(static_cast<unsigned char>(digits[1])));
  char* end = nullptr;
  errno = 0;
  const double v = kind == odt::ParameterKind::Integer ? static_cast<double>(std::strtoll(s, &end, 10))
                                                       : std::strtod(s, &end);
  if (!plain || *end != '\0' || errno == ERANGE || !std::isfinite(v))
  {
    Refuse(flag + ": expected " + (kind == odt::ParameterKind::Integer ? "a whole number" : "a number") + ", got '" +
      text + "'");
  }
  return v;
}

/// Reads the value of a table parameter into `parameters`; true if `flag`
/// is one of the table's.
template <typename P>
bool ParseParameter(const odt::ParameterTable<P>& table, const std::string& flag, int& i, int argc, char* argv[],
  P& parameters)
{
  for (const odt::Parameter<P>& p : table)
  {
    if (p.kind == odt::ParameterKind::Flag && (flag == p.flag || flag == p.offFlag))
    {
      p.set(parameters, flag == p.flag ? 1.0 : 0.0);
      return true;
    }
    if (p.kind == odt::ParameterKind::Flag || flag != p.flag)
    {
      continue;
    }
    if (i + 1 >= argc)
    {
      Refuse("option '" + flag + "' needs a value");
    }
    const std::string text = argv[++i];
    double v = 0.0;
    if (p.kind == odt::ParameterKind::Choice)
    {
      std::string names;
      bool found = false;
      for (std::size_t c = 0; c < p.choices.size(); ++c)
      {
        names += std::string(c ? ", " : "") + p.choices[c].flag;
        if (text == p.choices[c].flag)
        {
          v = static_cast<double>(c);
          found = true;
        }
      }
      if (!found)
      {
        Refuse(flag + ": expected one of " + names + ", got '" + text + "'");
      }
    }
    else
    {
      v = ParseValue(flag, text, p.kind);
      // Whole numbers are ints in the core: no wider than their type.
      const double largest = p.kind == odt::ParameterKind::Integer ? std::min(p.range.maximum, double(INT_MAX))
                                                                  : p.range.maximum;
      odt::ParameterRange range = p.range;
      range.maximum = largest;
      if (!range.Contains(v))
      {
        Refuse(flag + ": expected " + (p.kind == odt::ParameterKind::Integer ? "a whole number" : "a number") +
          " in " + range.ToString() + ", got '" + text + "'");
      }
    }
    p.set(parameters, v);
    return true;
  }
  return false;
}

std::string FormatNumber(double v)
{
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

/// "--points N", "--optimizer NAME", "--remesh-boundary".
template <typename P>
std::string Spelling(const odt::Parameter<P>& p, bool on)
{
  switch (p.kind)
  {
    case odt::ParameterKind::Flag:
      return on ? p.flag : p.offFlag;
    case odt::ParameterKind::Integer:
      return std::string(p.flag) + " N";
    case odt::ParameterKind::Real:
      return std::string(p.flag) + " X";
    case odt::ParameterKind::Choice:
      return std::string(p.flag) + " NAME";
  }
  return p.flag;
}

template <typename P>
std::string DefaultText(const odt::Parameter<P>& p)
{
  const double d = p.Default();
  if (p.kind == odt::ParameterKind::Choice)
  {
    return p.choices[static_cast<std::size_t>(d)].flag;
  }
  if (p.kind == odt::ParameterKind::Flag)
  {
    return d != 0.0 ? "on" : "off";
  }
  return FormatNumber(d);
}

/// "  --flag VALUE   help", the help wrapped at 79 columns.
void HelpLine(std::ostringstream& out, const std::string& spelling, const std::string& help)
{
  constexpr std::size_t column = 26, width = 79;
  out << "  " << spelling;
  std::size_t at = 2 + spelling.size();
  if (at + 1 >= column)
  {
    out << "\n";
    at = 0;
  }
  out << std::string(column - at, ' ');
  at = column;
  std::istringstream words(help);
  std::string word;
  bool first = true;
  while (words >> word)
  {
    if (!first && at + 1 + word.size() > width)
    {
      out << "\n" << std::string(column, ' ');
      at = column;
    }
    else if (!first)
    {
      out << ' ';
      ++at;
    }
    out << word;
    at += word.size();
    first = false;
  }
  out << "\n";
}

template <typename P>
void TableHelp(std::ostringstream& out, const odt::ParameterTable<P>& table)
{
  for (const odt::Parameter<P>& p : table)
  {
    if (p.kind == odt::ParameterKind::Flag)
    {
      // The switch and its negation on one line: one help text for both.
      std::string spelling;
      for (const bool on : { true, false })
      {
        if ((on ? p.flag : p.offFlag)[0] != '\0')
        {
          spelling += (spelling.empty() ? "" : ", ") + Spelling(p, on);
        }
      }
      if (!spelling.empty())
      {
        HelpLine(out, spelling, std::string(p.help) + " (default " + DefaultText(p) + ")");
      }
      continue;
    }
    if (p.flag[0] == '\0')
    {
      continue;
    }
    std::string help = p.help;
    if (p.kind == odt::ParameterKind::Choice)
    {
      help += "; default " + DefaultText(p);
    }
    else
    {
      // The range as one word, so that the wrapping keeps it whole.
      std::string range = p.range.ToString();
      range.erase(std::remove(range.begin(), range.end(), ' '), range.end());
      help += " (default " + DefaultText(p) + ", range " + range + ")";
    }
    HelpLine(out, Spelling(p, true), help);
  }
}

template <typename P>
void ListTable(std::ostream& out, const char* proxy, const odt::ParameterTable<P>& table)
{
  static const char* const kinds[] = { "Integer", "Real", "Flag", "Choice" };
  for (const odt::Parameter<P>& p : table)
  {
    std::string choices;
    for (std::size_t c = 0; c < p.choices.size(); ++c)
    {
      choices += std::string(c ? "," : "") + p.choices[c].property;
    }
    // An enumeration's default by its name (one of the choices column's).
    const std::string defaultText = p.kind == odt::ParameterKind::Choice
      ? p.choices[static_cast<std::size_t>(p.Default())].property
      : FormatNumber(p.Default());
    out << proxy << '\t' << p.property << '\t' << p.flag << '\t' << kinds[static_cast<int>(p.kind)] << '\t'
        << defaultText << '\t' << FormatNumber(p.range.minimum) << '\t'
        << FormatNumber(p.range.maximum) << '\t' << p.range.minimumOpen << '\t' << p.range.maximumOpen << '\t'
        << choices << '\n';
  }
}

/// The rules between options that no single table entry knows.
/// --optimize takes a mesh, not a surface, and no option of the sampling,
/// the boundary or the automatic density.
void CheckOptimizeCombinations(const Options& o)
{
  if (!o.surface.empty())
    Refuse("--optimize takes the mesh to optimise; '" + o.surface + "' is one input too many");
  if (o.autoDensity)
    Refuse("--auto-density is a mesher option (a density for a surface), not one of --optimize");
  if (o.given.count("--boundary-id-array"))
    Refuse("--boundary-id-array is a mesher option, not one of --optimize");
  const auto& optimizer = odt::MeshOptimizerParameterTable();
  for (const auto& p : odt::MesherParameterTable())
  {
    const bool used = odt::FindParameter(optimizer, p.property) != nullptr;
    for (const char* flag : { p.flag, p.offFlag })
    {
      if (!used && flag[0] != '\0' && o.given.count(flag))
        Refuse(std::string(flag) + " is a mesher option, not one of --optimize (the mesh's points are kept)");
    }
  }
}

void CheckCombinations(const Options& o)
{
  const auto given = [&](const char* flag) { return o.given.count(flag) > 0; };
  if (o.help || o.listParameters || o.version)
  {
    return;
  }
  if (!o.optimize.empty())
    CheckOptimizeCombinations(o);
  else if (o.surface.empty())
    Refuse("no input surface given (see odtmesh --help)");
  if (given("--region-array") && o.optimize.empty())
    Refuse("--region-array needs --optimize");
  if (o.repairOnly && !o.optimize.empty())
    Refuse("--repair-only takes a surface, not --optimize");
  if (o.output.empty())
    Refuse("no output file given: use -o OUT.vtu (or .vtk, .msh, .inp, .mesh, .e, .exo)");
  if (!o.densityArray.empty() && o.density.empty())
    Refuse("--density-array needs --density");
  if (given("--keep-boundary") && given("--remesh-boundary"))
    Refuse("--keep-boundary and --remesh-boundary exclude each other");
  for (const char* remeshOnly : { "--surface-points", "--feature-angle" })
  {
    if (given(remeshOnly) && !o.mesher.remeshBoundary)
      Refuse(std::string(remeshOnly) + " remeshes the boundary: not with --keep-boundary");
  }
  if (given("--points") && given("--edge-length"))
    Refuse("--points and --edge-length exclude each other: give one size");
  if (o.autoDensity && !o.density.empty())
    Refuse("--auto-density and --density exclude each other: give one density");
  if (!o.autoDensity)
  {
    for (const auto& p : odt::SizingFieldParameterTable())
    {
      if (p.flag[0] != '\0' && given(p.flag))
        Refuse(std::string(p.flag) + " needs --auto-density");
    }
  }
}

} // namespace

Options ParseCommandLine(int argc, char* argv[])
{
  Options o;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    o.given.insert(arg);
    if (arg == "-h" || arg == "--help")
    {
      o.help = true;
    }
    else if (arg == "--list-parameters")
    {
      o.listParameters = true;
    }
    else if (arg == "--version")
    {
      o.version = true;
    }
    else if (arg == "-q" || arg == "--quiet")
    {
      o.quiet = true;
    }
    else if (arg == "--auto-density")
    {
      o.autoDensity = true;
    }
    else if (arg == "--dihedral-targets")
    {
      // Two table parameters behind one option: each value is read and
      // range-checked as its own entry.
      if (i + 2 >= argc)
      {
        Refuse("option '--dihedral-targets' needs two values, MIN and MAX");
      }
      const odt::ParameterTable<odt::ImproveParameters>& table = odt::ImproveParameterTable();
      for (const char* property : { "MinimumDihedralTarget", "MaximumDihedralTarget" })
      {
        const odt::Parameter<odt::ImproveParameters>* p = odt::FindParameter(table, property);
        const std::string text = argv[++i];
        const double v = ParseValue(arg, text, p->kind);
        if (!p->range.Contains(v))
        {
          const char* which = std::string(property) == "MinimumDihedralTarget" ? "MIN" : "MAX";
          Refuse(arg + ": expected " + which + " in " + p->range.ToString() + ", got '" + text + "'");
        }
        p->set(o.mesher.improvement, v);
      }
    }
    else if (arg == "--msh22")
    {
      o.msh22 = true;
    }
    else if (arg == "--repair-only")
    {
      o.repairOnly = true;
    }
    else if (const PlainOption* plain = FindPlain(arg); plain && plain->value)
    {
      // "-o --points 5" forgot the file name.
      if (i + 1 >= argc || (argv[i + 1][0] == '-' && argv[i + 1][1] != '\0'))
      {
        Refuse("option '" + arg + "' needs a value");
      }
      const std::string value = argv[++i];
      (arg == "-o"                    ? o.output
          : arg == "--density"          ? o.density
          : arg == "--density-array"    ? o.densityArray
          : arg == "--boundary-id-array" ? o.boundaryIdArray
          : arg == "--optimize"          ? o.optimize
          : arg == "--region-array"      ? o.regionArray
                                         : o.history) = value;
    }
    else if (ParseParameter(odt::MesherParameterTable(), arg, i, argc, argv, o.mesher) ||
      ParseParameter(odt::SizingFieldParameterTable(), arg, i, argc, argv, o.sizing))
    {
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      Refuse("unknown option '" + arg + "' (see odtmesh --help)");
    }
    else if (!o.surface.empty())
    {
      Refuse("more than one input surface: '" + o.surface + "' and '" + arg + "'");
    }
    else
    {
      o.surface = arg;
    }
  }
  CheckCombinations(o);
  return o;
}

std::string Usage()
{
  std::ostringstream out;
  out << "usage: odtmesh SURFACE [options] -o OUT.{vtu,vtk,msh,inp,mesh,e,exo}\n"
         "       odtmesh --optimize MESH [options] -o OUT.{vtu,vtk,msh,inp,mesh,e,exo}\n"
         "       odtmesh --help | --list-parameters | --version\n"
         "\n"
         "Fills the closed triangle surface SURFACE (.vtp .stl .obj .ply .off .vtk) with\n"
         "tetrahedra by Optimal Delaunay Triangulation and writes OUT in the format\n"
         "of its extension. With --optimize, improves the tetrahedral mesh MESH (from\n"
         "TetGen, Gmsh, ...) by the same optimiser instead, its boundary and region\n"
         "interfaces kept.\n"
         "\n"
         "options:\n";
  for (const PlainOption& o : PlainOptions)
  {
    HelpLine(out, std::string(o.flag) + (o.value ? std::string(" ") + o.value : ""), o.help);
  }
  out << "\nmesher (the ODT Mesher filter's parameters):\n";
  TableHelp(out, odt::MesherParameterTable());
  out << "\nautomatic density (the ODT Sizing Field filter's parameters, with --auto-density):\n";
  TableHelp(out, odt::SizingFieldParameterTable());
  out << "\nExit status: 0 on success, 1 on a meshing or I/O error, 2 on a usage error, 3 when the mesh was\n"
         "written but misses the quality floor (a tet with a free vertex below 15 degrees, or a mean radius\n"
         "ratio below 0.8; QualityMet 0 in its field data).\n";
  return out.str();
}

void ListParameters(std::ostream& out)
{
  out << "proxy\tproperty\tflag\tkind\tdefault\tminimum\tmaximum\tminimumOpen\tmaximumOpen\tchoices\n";
  ListTable(out, "ODTMesher", odt::MesherParameterTable());
  ListTable(out, "ODTMeshOptimizer", odt::MeshOptimizerParameterTable());
  ListTable(out, "ODTSizingField", odt::SizingFieldParameterTable());
  ListTable(out, "ODTSurfaceRemesher", odt::SurfaceRemeshParameterTable());
  ListTable(out, "ODTSurfaceRepair", odt::SurfaceRepairParameterTable());
}

} // namespace odtmesh
