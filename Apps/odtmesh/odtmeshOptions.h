// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtmeshOptions.h
 * @brief odtmesh's command line, read from the core's parameter tables.
 *
 * Every flag that sets a parameter comes from a table of odtParameters.h
 * (MesherParameterTable, SizingFieldParameterTable): its name, its kind,
 * its range, its default and its help line are those of the core, so the
 * help text, the parser and the check cannot disagree with the filters.
 * Only the options that are not parameters (files, --auto-density, --help,
 * --list-parameters) are written here.
 */
#ifndef odtmeshOptions_h
#define odtmeshOptions_h

#include "odtMesher.h"
#include "odtSizingField.h"

#include <ostream>
#include <set>
#include <string>

namespace odtmesh
{

/// A bad command line: the message and the exit status 2.
struct UsageError
{
  std::string message;
};

struct Options
{
  std::string surface;      ///< the input surface
  std::string output;       ///< -o
  std::string density;      ///< --density GRID.vti
  std::string densityArray; ///< --density-array NAME
  std::string history;      ///< --history FILE.csv
  std::string optimize;     ///< --optimize MESH: optimise a mesh instead of meshing a surface
  std::string regionArray = "RegionId"; ///< --region-array NAME (with --optimize)
  bool autoDensity = false; ///< --auto-density
  bool help = false;        ///< -h, --help
  bool listParameters = false; ///< --list-parameters
  bool version = false;        ///< --version
  bool quiet = false;          ///< -q, --quiet: no progress line
  bool msh22 = false;          ///< --msh22: Gmsh files as MSH 2.2
  std::string boundaryIdArray; ///< --boundary-id-array NAME
  /// The mesher's parameters; with --optimize, those of them that the mesh
  /// optimiser has (odt::MeshOptimizerParameterTable) are its parameters.
  odt::MesherParameters mesher;
  odt::SizingFieldParameters sizing;
  /// The flags given, as spelt (for the rules between options).
  std::set<std::string> given;
};

/// Reads argv; throws UsageError.
Options ParseCommandLine(int argc, char* argv[]);

/// The text of `odtmesh --help`.
std::string Usage();

/**
 * The parameter tables, one line per parameter, tab-separated: proxy,
 * property, flag, kind, default (an enumeration's by its name, one of the
 * choices), minimum, maximum, minimum open (0/1),
 * maximum open (0/1), choices (comma-separated XML names). What a test
 * compares with the ParaView XML.
 */
void ListParameters(std::ostream& out);

} // namespace odtmesh

#endif
