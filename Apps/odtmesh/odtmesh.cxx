// SPDX-License-Identifier: BSD-3-Clause
// odtmesh: fills a closed surface with an Optimal Delaunay tetrahedral mesh
// (vtkODTMesher), writes it as .vtu and prints a quality summary.

#include "vtkODTMesher.h"
#include "vtkODTSizingField.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDelimitedTextWriter.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
const char* const Usage =
  "usage: odtmesh SURFACE [options] -o OUT.vtu\n"
  "       odtmesh --help\n"
  "\n"
  "Fills the closed triangle surface SURFACE (.vtp .stl .obj .ply .vtk) with\n"
  "tetrahedra by Optimal Delaunay Triangulation and writes OUT.vtu.\n"
  "\n"
  "options:\n"
  "  --density GRID.vti     density grid; the mesh is finer where it is high\n"
  "  --density-array NAME   point array of GRID.vti to use (default: the active\n"
  "                         scalars, else 'Density', else the first point array)\n"
  "  --auto-density         compute the density from the surface's local feature\n"
  "                         size (vtkODTSizingField: finer where the part is thin\n"
  "                         or detailed); not with --density\n"
  "  --sizing-dimensions N  --auto-density: grid points per axis (default 64)\n"
  "  --gradation G          --auto-density: growth rate of the size with distance,\n"
  "                         > 0 (default 0.4)\n"
  "  --feature-scale F      --auto-density: size = lfs / F near the surface, > 0\n"
  "                         (default 1)\n"
  "  --min-size H           --auto-density: smallest size (default 0: 1% of the\n"
  "                         bounding-box diagonal)\n"
  "  --max-size H           --auto-density: largest size (default 0: 15% of the\n"
  "                         diagonal)\n"
  "  --min-pole-angle DEG   --auto-density: ignore medial-axis branches whose ball\n"
  "                         spans less than DEG (100: blunt edges such as a box's\n"
  "                         right angles are not refined; default 0: off)\n"
  "  --points N             number of interior points (default 1000)\n"
  "  --seed S               random seed of the interior points (default 0)\n"
  "  --optimizer NAME       global (default: L-BFGS + simulated annealing),\n"
  "                         lbfgs (local L-BFGS only) or avv (the AVV baseline)\n"
  "  --rounds M             global: number of annealing rounds (default 20)\n"
  "  --max-iterations K     iterations of the local phase (default 200)\n"
  "  --sliver-bound DEG     sliver perturbation angle bound (default 15)\n"
  "  --no-sliver-perturbation   skip the sliver perturbation post-process\n"
  "  --remesh-boundary      remesh the surface first (near-equilateral triangles\n"
  "                         following the density, sharp edges kept); for raw\n"
  "                         CAD/scan surfaces with thin triangles\n"
  "  --surface-points N     with --remesh-boundary: boundary vertices (default:\n"
  "                         matched to --points)\n"
  "  --feature-angle DEG    with --remesh-boundary: sharp-edge angle (default 60)\n"
  "  --tolerance T          relative gradient tolerance in [0,1] (default 1e-3)\n"
  "  --threads N            threads, 0 for all cores (default 0); the mesh is the\n"
  "                         same for any number\n"
  "  --history FILE.csv     write the convergence history (one row per iteration)\n"
  "  -o OUT.vtu             output file (required)\n"
  "  -h, --help             show this help\n"
  "\n"
  "Exit status: 0 on success, 1 on a meshing or I/O error, 2 on a usage error.\n";

struct Failure
{
  std::string reason;
  int code;
};

[[noreturn]] void Fail(const std::string& reason, int code = 1)
{
  throw Failure{ reason, code };
}

// A progress line is on screen: anything else printed must clear it first.
bool ProgressLineShown = false;

void ClearProgressLine()
{
  if (ProgressLineShown)
  {
    std::fputs("\r\033[K", stderr);
    ProgressLineShown = false;
  }
}

// VTK formats "ERROR: In file.cxx, line N\nvtkClass (0x...): text\n\n"; the
// user only needs the text, on one line.
std::string OneLine(const char* message)
{
  static const std::regex where(R"(^(ERROR|Warning|Generic Warning): In [^\n]*\n)");
  static const std::regex who(R"(^\w+ \(0x[0-9a-fA-F]+\): )");
  std::string s = std::regex_replace(std::regex_replace(message, where, ""), who, "");
  std::replace(s.begin(), s.end(), '\n', ' ');
  const auto first = s.find_first_not_of(" \t\r");
  return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// Catches every VTK message, also those of the objects the readers and the
// filter create inside, which no observer of ours could reach. The first
// error is the reason to report: later ones (the executive's "returned
// failure" and the like) only follow from it.
class odtOutputWindow : public vtkOutputWindow
{
public:
  static odtOutputWindow* New();
  vtkTypeMacro(odtOutputWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    if (this->FirstError.empty())
    {
      this->FirstError = OneLine(text);
    }
  }
  void DisplayWarningText(const char* text) override
  {
    ClearProgressLine();
    std::cerr << "odtmesh: warning: " << OneLine(text) << std::endl;
  }
  void DisplayGenericWarningText(const char* text) override { this->DisplayWarningText(text); }
  void DisplayDebugText(const char*) override {}
  void DisplayText(const char* text) override { std::cerr << text; }

  // Fails with the first error raised since the last check, if any.
  void Check(const std::string& context)
  {
    if (!this->FirstError.empty())
    {
      Fail(context + this->FirstError);
    }
  }
  std::string FirstError;
};
vtkStandardNewMacro(odtOutputWindow);

// Strict: strtoll/strtod alone would accept " 5", "+5", "-0", "nan" or "5x".
/// A whole number in [0, INT_MAX], or a real number in [0, `largest`].
double ParseNumber(const std::string& option, const char* text, bool whole, double largest = 1.0)
{
  char* end = nullptr;
  errno = 0;
  const double v = whole ? static_cast<double>(std::strtoll(text, &end, 10)) : std::strtod(text, &end);
  const bool plain = std::isdigit(static_cast<unsigned char>(text[0])) || (!whole && text[0] == '.');
  if (!plain || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v > (whole ? VTK_INT_MAX : largest))
  {
    Fail(option +
        (whole ? std::string(": expected a whole number from 0 to 2147483647")
               : ": expected a number from 0 to " + std::to_string(static_cast<int>(largest))) +
        ", got '" + text + "'",
      2);
  }
  return v;
}

// Checked up front so that the messages name the file and the system's
// reason, and so that an unwritable output fails before a long meshing.
void CheckFile(const std::string& path, bool forWriting)
{
  const char* verb = forWriting ? "cannot write '" : "cannot read '";
  if (std::filesystem::is_directory(path))
  {
    Fail(verb + path + "': is a directory");
  }
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int ok = forWriting ? access(dir.empty() ? "." : dir.c_str(), W_OK) : access(path.c_str(), R_OK);
  if (ok != 0)
  {
    Fail(verb + path + "': " + std::strerror(errno));
  }
}

template <class Reader>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

vtkSmartPointer<vtkAlgorithm> SurfaceReader(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".vtp")
    return NewReader<vtkXMLPolyDataReader>(path);
  if (ext == ".stl")
    return NewReader<vtkSTLReader>(path);
  if (ext == ".obj")
    return NewReader<vtkOBJReader>(path);
  if (ext == ".ply")
    return NewReader<vtkPLYReader>(path);
  if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataReader> probe;
    probe->SetFileName(path.c_str());
    // vtkPolyDataReader would read nothing, silently, from another data type.
    if (!probe->IsFilePolyData())
    {
      Fail("'" + path + "' is not a legacy VTK polydata file");
    }
    return NewReader<vtkPolyDataReader>(path);
  }
  Fail("'" + path + "': unknown surface format '" + ext + "' (expected .vtp, .stl, .obj, .ply or .vtk)");
}

// Only on a terminal: in a log or a pipe the carriage returns are clutter.
void ShowProgress(vtkObject* caller, unsigned long, void*, void* callData)
{
  static int lastPercent = -1;
  static std::string lastStage;
  const int percent = static_cast<int>(100.0 * *static_cast<double*>(callData));
  const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
  const std::string stage = text ? text : "";
  if (percent != lastPercent || stage != lastStage || !ProgressLineShown)
  {
    std::fprintf(stderr, "\r\033[Kodtmesh: %3d%% %s", percent, stage.c_str());
    ProgressLineShown = true;
    lastPercent = percent;
    lastStage = stage;
  }
}

vtkDataArray* RequiredArray(vtkFieldData* data, const char* name)
{
  vtkDataArray* array = data->GetArray(name);
  if (!array || array->GetNumberOfTuples() == 0)
  {
    Fail(std::string("the mesher's output has no '") + name + "' array");
  }
  return array;
}

// Faces used by exactly one tetrahedron: the boundary triangles of the mesh.
// A sorted vector, not a map: a million tets would make four million nodes.
vtkIdType CountBoundaryFaces(vtkUnstructuredGrid* mesh)
{
  std::vector<std::array<vtkIdType, 3>> faces;
  faces.reserve(4 * mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* p;
    mesh->GetCellPoints(c, n, p);
    for (int k = 0; k < 4; ++k)
    {
      faces.push_back({ p[(k + 1) % 4], p[(k + 2) % 4], p[(k + 3) % 4] });
      std::sort(faces.back().begin(), faces.back().end());
    }
  }
  std::sort(faces.begin(), faces.end());
  vtkIdType count = 0;
  for (size_t i = 0, j = 0; i < faces.size(); i = j)
  {
    for (j = i + 1; j < faces.size() && faces[j] == faces[i]; ++j)
    {
    }
    count += j == i + 1;
  }
  return count;
}

int Run(int argc, char* argv[], odtOutputWindow* messages)
{
  std::string surfacePath, densityPath, densityArray, outPath, historyPath;
  bool surfacePointsGiven = false, featureAngleGiven = false;
  vtkNew<vtkODTMesher> mesher;
  vtkNew<vtkODTSizingField> sizing;
  bool autoDensity = false;
  std::string sizingOption; // the first --auto-density tuning option given
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool takesPath = arg == "-o" || arg == "--density" || arg == "--density-array" || arg == "--history" ||
      arg == "--optimizer";
    const bool sizingNumber = arg == "--sizing-dimensions" || arg == "--gradation" || arg == "--feature-scale" ||
      arg == "--min-size" || arg == "--max-size" || arg == "--min-pole-angle";
    const bool takesNumber = arg == "--points" || arg == "--seed" || arg == "--max-iterations" ||
      arg == "--tolerance" || arg == "--rounds" || arg == "--sliver-bound" || arg == "--surface-points" ||
      arg == "--feature-angle" || arg == "--threads" || sizingNumber;
    if (sizingNumber && sizingOption.empty())
      sizingOption = arg;
    if (arg == "-h" || arg == "--help")
    {
      std::cout << Usage;
      return 0;
    }
    else if (arg == "--no-sliver-perturbation")
      mesher->SliverPerturbationOff();
    else if (arg == "--remesh-boundary")
      mesher->RemeshBoundaryOn();
    else if (arg == "--auto-density")
      autoDensity = true;
    else if (takesPath || takesNumber)
    {
      // "-o --points 5" forgot the file name, but "--points -3" is a bad number.
      if (i + 1 >= argc || (takesPath && argv[i + 1][0] == '-' && argv[i + 1][1] != '\0'))
      {
        Fail("option '" + arg + "' needs a value", 2);
      }
      const char* value = argv[++i];
      if (arg == "-o")
        outPath = value;
      else if (arg == "--density")
        densityPath = value;
      else if (arg == "--density-array")
        densityArray = value;
      else if (arg == "--history")
        historyPath = value;
      else if (arg == "--optimizer")
      {
        const std::string name = value;
        if (name == "global")
          mesher->SetOptimizerToGlobalODT();
        else if (name == "lbfgs")
          mesher->SetOptimizerToLBFGS();
        else if (name == "avv")
          mesher->SetOptimizerToAVV();
        else
          Fail("--optimizer: expected global, lbfgs or avv, got '" + name + "'", 2);
      }
      else if (arg == "--rounds")
        mesher->SetGlobalRounds(ParseNumber(arg, value, true));
      else if (arg == "--sliver-bound")
      {
        const double bound = ParseNumber(arg, value, false, 60.0);
        if (bound < 1.0)
          Fail("--sliver-bound: expected a number from 1 to 60, got '" + std::string(value) + "'", 2);
        mesher->SetSliverAngleBound(bound);
      }
      else if (arg == "--surface-points")
      {
        surfacePointsGiven = true;
        const double n = ParseNumber(arg, value, true);
        if (n < 4)
          Fail("--surface-points: expected at least 4, got '" + std::string(value) + "'", 2);
        mesher->SetNumberOfSurfacePoints(static_cast<int>(n));
      }
      else if (arg == "--feature-angle")
      {
        featureAngleGiven = true;
        mesher->SetFeatureAngle(ParseNumber(arg, value, false, 180.0));
      }
      else if (arg == "--sizing-dimensions")
      {
        const int n = static_cast<int>(ParseNumber(arg, value, true));
        if (n < 2 || n > 1024)
          Fail("--sizing-dimensions: expected a whole number from 2 to 1024, got '" + std::string(value) + "'", 2);
        sizing->SetDimensions(n, n, n);
      }
      else if (arg == "--gradation" || arg == "--feature-scale")
      {
        const double v = ParseNumber(arg, value, false, 100.0);
        if (!(v > 0.0))
          Fail(arg + ": expected a positive number, got '" + std::string(value) + "'", 2);
        if (arg == "--gradation")
          sizing->SetGradation(v);
        else
          sizing->SetFeatureScale(v);
      }
      else if (arg == "--min-size")
        sizing->SetMinimumSize(ParseNumber(arg, value, false, 1e9));
      else if (arg == "--max-size")
        sizing->SetMaximumSize(ParseNumber(arg, value, false, 1e9));
      else if (arg == "--min-pole-angle")
        sizing->SetMinimumPoleAngle(ParseNumber(arg, value, false, 179.0));
      else if (arg == "--points")
        mesher->SetNumberOfInteriorPoints(ParseNumber(arg, value, true));
      else if (arg == "--seed")
        mesher->SetRandomSeed(ParseNumber(arg, value, true));
      else if (arg == "--max-iterations")
        mesher->SetMaxIterations(ParseNumber(arg, value, true));
      else if (arg == "--threads")
        mesher->SetNumberOfThreads(static_cast<int>(ParseNumber(arg, value, true)));
      else
        mesher->SetGradientTolerance(ParseNumber(arg, value, false));
    }
    else if (arg.size() > 1 && arg[0] == '-')
      Fail("unknown option '" + arg + "' (see odtmesh --help)", 2);
    else if (!surfacePath.empty())
      Fail("more than one input surface: '" + surfacePath + "' and '" + arg + "'", 2);
    else
      surfacePath = arg;
  }
  if (surfacePath.empty())
    Fail("no input surface given (see odtmesh --help)", 2);
  if (outPath.empty())
    Fail("no output file given: use -o OUT.vtu", 2);
  if (!densityArray.empty() && densityPath.empty())
    Fail("--density-array needs --density", 2);
  if ((surfacePointsGiven || featureAngleGiven) && !mesher->GetRemeshBoundary())
    Fail(std::string(surfacePointsGiven ? "--surface-points" : "--feature-angle") + " needs --remesh-boundary", 2);
  if (autoDensity && !densityPath.empty())
    Fail("--auto-density and --density exclude each other: give one density", 2);
  if (!sizingOption.empty() && !autoDensity)
    Fail(sizingOption + " needs --auto-density", 2);

  // Readers run on their own first, so that their errors name the file.
  CheckFile(surfacePath, false);
  CheckFile(outPath, true);
  if (!historyPath.empty())
    CheckFile(historyPath, true);
  vtkSmartPointer<vtkAlgorithm> surface = SurfaceReader(surfacePath);
  surface->Update();
  messages->Check("cannot read '" + surfacePath + "': ");
  mesher->SetInputConnection(surface->GetOutputPort());

  vtkNew<vtkXMLImageDataReader> grid;
  if (!densityPath.empty())
  {
    CheckFile(densityPath, false);
    grid->SetFileName(densityPath.c_str());
    grid->Update();
    messages->Check("cannot read '" + densityPath + "': ");
    vtkPointData* pd = grid->GetOutput()->GetPointData();
    if (densityArray.empty() && pd->GetScalars() && pd->GetScalars()->GetName())
      densityArray = pd->GetScalars()->GetName();
    else if (densityArray.empty() && pd->GetArray("Density"))
      densityArray = "Density";
    else if (densityArray.empty() && pd->GetNumberOfArrays() > 0 && pd->GetArrayName(0))
      densityArray = pd->GetArrayName(0);
    else if (densityArray.empty())
      Fail("the density grid '" + densityPath + "' has no point arrays");
    else if (!pd->GetArray(densityArray.c_str()))
      Fail("the density grid '" + densityPath + "' has no point array '" + densityArray + "'");
    mesher->SetDensityConnection(grid->GetOutputPort());
    mesher->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, densityArray.c_str());
  }

  if (autoDensity)
  {
    // The sizing field's Density array is its active scalars, which the
    // mesher uses by default.
    sizing->SetInputConnection(surface->GetOutputPort());
    mesher->SetDensityConnection(sizing->GetOutputPort());
  }

  if (isatty(fileno(stderr)))
  {
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback(ShowProgress);
    mesher->AddObserver(vtkCommand::ProgressEvent, progress);
    sizing->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  const auto start = std::chrono::steady_clock::now();
  mesher->Update();
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  ClearProgressLine();
  messages->Check("");
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  const vtkIdType nt = mesh->GetNumberOfCells();
  if (nt == 0)
    Fail("the mesh has no tetrahedra");

  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetInputData(mesh);
  writer->SetFileName(outPath.c_str());
  // Inline binary, never appended: ParaView 5.11 with Debian 12's expat
  // cannot read appended raw data.
  writer->SetDataModeToBinary();
  writer->SetHeaderTypeToUInt64();
  writer->SetCompressorTypeToZLib();
  const int written = writer->Write();
  messages->Check("cannot write '" + outPath + "': ");
  if (!written)
    Fail("cannot write '" + outPath + "'");

  if (!historyPath.empty())
  {
    vtkNew<vtkDelimitedTextWriter> csv;
    csv->SetInputConnection(mesher->GetOutputPort(1));
    csv->SetFileName(historyPath.c_str());
    csv->SetUseStringDelimiter(false);
    const int ok = csv->Write();
    messages->Check("cannot write '" + historyPath + "': ");
    if (!ok)
      Fail("cannot write '" + historyPath + "'");
  }

  // The summary comes from the output arrays: the numbers a user then sees
  // in ParaView.
  vtkDataArray* radius = RequiredArray(mesh->GetCellData(), "RadiusRatio");
  vtkDataArray* minAngle = RequiredArray(mesh->GetCellData(), "MinDihedralAngle");
  vtkDataArray* maxAngle = RequiredArray(mesh->GetCellData(), "MaxDihedralAngle");
  vtkDataArray* volume = RequiredArray(mesh->GetCellData(), "Volume");
  vtkDataArray* locked = RequiredArray(mesh->GetPointData(), "BoundaryPoint");
  double sumRadius = 0, minRadius = VTK_DOUBLE_MAX, minDihedral = 180, maxDihedral = 0, total = 0;
  vtkIdType below10 = 0, below20 = 0, inverted = 0, boundaryPoints = 0;
  for (vtkIdType c = 0; c < nt; ++c)
  {
    sumRadius += radius->GetTuple1(c);
    minRadius = std::min(minRadius, radius->GetTuple1(c));
    minDihedral = std::min(minDihedral, minAngle->GetTuple1(c));
    maxDihedral = std::max(maxDihedral, maxAngle->GetTuple1(c));
    below10 += minAngle->GetTuple1(c) < 10.0;
    below20 += minAngle->GetTuple1(c) < 20.0;
    total += volume->GetTuple1(c);
    inverted += volume->GetTuple1(c) <= 0.0;
  }
  for (vtkIdType p = 0; p < locked->GetNumberOfTuples(); ++p)
    boundaryPoints += locked->GetTuple1(p) != 0;
  if (inverted > 0)
    std::cerr << "odtmesh: warning: " << inverted << " tetrahedra have a non-positive volume" << std::endl;
  vtkFieldData* fd = mesh->GetFieldData();
  auto* reason = vtkStringArray::SafeDownCast(fd->GetAbstractArray("StopReason"));
  vtkDataArray* steiner = fd->GetArray("SteinerPoints");

  std::printf("input              %s\n", surfacePath.c_str());
  if (!densityPath.empty())
    std::printf("density            %s (array '%s')\n", densityPath.c_str(), densityArray.c_str());
  std::printf("boundary           %lld vertices, %lld triangles%s\n", static_cast<long long>(boundaryPoints),
    static_cast<long long>(CountBoundaryFaces(mesh)), mesher->GetRemeshBoundary() ? " (remeshed)" : "");
  if (autoDensity)
  {
    vtkImageData* field = sizing->GetOutput();
    int dims[3];
    field->GetDimensions(dims);
    const auto value = [field](const char* name) {
      vtkDataArray* a = field->GetFieldData()->GetArray(name);
      return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : 0.0;
    };
    std::printf("density            automatic (sizing field %dx%dx%d, gradation %g, feature scale %g)\n", dims[0],
      dims[1], dims[2], sizing->GetGradation(), sizing->GetFeatureScale());
    std::printf("sizing             %.4g .. %.4g (clamps %.4g .. %.4g), %.0f surface samples\n",
      value("MinimumSizing"), value("MaximumSizing"), value("MinimumSize"), value("MaximumSize"),
      value("SurfaceSamples"));
  }
  std::printf("boundary           %lld vertices, %lld triangles\n", static_cast<long long>(boundaryPoints),
    static_cast<long long>(CountBoundaryFaces(mesh)));
  std::printf("interior points    %d requested\n", mesher->GetNumberOfInteriorPoints());
  std::printf("output             %lld vertices, %lld tetrahedra", static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(nt));
  std::printf(steiner ? " (%.0f Steiner points)\n" : "\n", steiner ? steiner->GetTuple1(0) : 0.0);
  auto* optimizer = vtkStringArray::SafeDownCast(fd->GetAbstractArray("Optimizer"));
  std::printf("optimizer          %s", optimizer ? optimizer->GetValue(0).c_str() : "unknown");
  std::printf(mesher->GetOptimizer() == vtkODTMesher::GLOBAL_ODT ? ", %.0f of %d rounds accepted\n" : "\n",
    RequiredArray(fd, "AcceptedRounds")->GetTuple1(0), mesher->GetGlobalRounds());
  std::printf("iterations         %.0f, stopped: %s\n", RequiredArray(fd, "Iterations")->GetTuple1(0),
    reason && reason->GetNumberOfValues() > 0 ? reason->GetValue(0).c_str() : "unknown");
  std::printf("ODT energy         %.6g\n", RequiredArray(fd, "ODTEnergy")->GetTuple1(0));
  std::printf("radius ratio       average %.4f, minimum %.4f\n", sumRadius / nt, minRadius);
  std::printf("dihedral angles    minimum %.2f°, maximum %.2f°\n", minDihedral, maxDihedral);
  std::printf("min dihedral       %lld tets < 10°, %lld tets < 20°\n", static_cast<long long>(below10),
    static_cast<long long>(below20));
  if (mesher->GetSliverPerturbation())
    std::printf("sliver bound       %g°: %.0f tets below it, %.0f of them locked (all 4 vertices on the boundary)\n",
      mesher->GetSliverAngleBound(), RequiredArray(fd, "SliversBelowBound")->GetTuple1(0),
      RequiredArray(fd, "LockedSlivers")->GetTuple1(0));
  else
    std::printf("sliver bound       perturbation off\n");
  std::printf("total volume       %.6g\n", total);
  std::printf("meshing time       %.2f s\n", wall.count());
  std::printf("output file        %s\n", outPath.c_str());
  if (!historyPath.empty())
    std::printf("history            %s\n", historyPath.c_str());
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  vtkNew<odtOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  vtkObject::GlobalWarningDisplayOn();
  // ParaView's VTK also logs every error to stderr through vtkLogger; the
  // output window above already reports them, once and on one line.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  try
  {
    return Run(argc, argv, messages);
  }
  catch (const Failure& failure)
  {
    ClearProgressLine();
    std::cerr << "odtmesh: error: " << failure.reason << std::endl;
    return failure.code;
  }
}
