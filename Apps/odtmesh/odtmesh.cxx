// SPDX-License-Identifier: BSD-3-Clause
// odtmesh: fills a closed surface with an Optimal Delaunay tetrahedral mesh
// (vtkODTMesher), writes it in the format of the output's extension
// (vtkODTMeshWriter: .vtu, .vtk, .msh, .inp, .mesh, .e/.exo) and prints the
// quality summary of its field data. The command line comes from the core's parameter tables
// (odtmeshOptions.h).

#include "vtkODTMeshOptimizer.h"
#include "vtkODTMeshWriter.h"
#include "vtkODTMesher.h"
#include "vtkODTSizingField.h"
#include "vtkODTSurfaceRepair.h"

#include "odtPLYCheck.h"
#include "odtSafeFile.h"
#include "odtOptimizeMesh.h"
#include "odtmeshOptions.h"
#include "odtmeshReaders.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDelimitedTextWriter.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTrivialProducer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

namespace
{
struct Failure
{
  std::string reason;
  int code;
};

/// The exit status of a run whose mesh was written but misses the quality
/// floor (odtQualityFloor.h; `odtmesh --help`).
constexpr int QualityNotMetStatus = 3;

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
    // The mesher's verdict on a mesh it did return (odtQualityFloor.h) is
    // not a failure of the run: the file is written, the status is 3.
    if (const std::string line = OneLine(text); line.rfind(QualityFloorPrefix, 0) == 0)
    {
      this->QualityError = line;
      return;
    }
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
  /// The mesher's "Quality floor not met: ..." message, if any.
  std::string QualityError;
  static constexpr const char* QualityFloorPrefix = "Quality floor not met";
};
vtkStandardNewMacro(odtOutputWindow);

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
  if (ext == ".ply")
  {
    // vtkPLYReader crashes on out-of-range face indices: checked first.
    if (const std::string why = odtmesh::CheckPLYFile(path); !why.empty())
    {
      Fail("cannot read '" + path + "': " + why);
    }
    return NewReader<vtkPLYReader>(path);
  }
  if (ext == ".off" || ext == ".obj")
  {
    // The core's readers: VTK reads no OFF, and its OBJ reader refuses a
    // file for a statement it does not know (Rhino's nameless usemtl).
    std::string error;
    vtkSmartPointer<vtkPolyData> polygons = odtmesh::ReadPolygonSurface(path, error);
    if (!polygons)
    {
      Fail("cannot read " + error);
    }
    auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
    producer->SetOutput(polygons);
    return producer;
  }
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
  Fail("'" + path + "': unknown surface format '" + ext + "' (expected .vtp, .stl, .obj, .ply, .off or .vtk)");
}

/// The progress line on stderr: the stage the filter reports
/// (vtkAlgorithm::GetProgressText, set by the core's visitor) and its
/// percent. On a terminal one line updated in place (\r), at most
/// TerminalUpdatesPerSecond times a second; in a log or a pipe, where
/// carriage returns are clutter, a plain line per stage and per
/// PlainLinePercentStep percent, at most one every PlainLineInterval
/// seconds. Nothing in the first FirstLineDelay seconds: a short run prints
/// only its report.
struct ProgressState
{
  bool terminal = false;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last;
  bool shown = false;
  int lastPercent = -1;
  std::string lastStage;
};
ProgressState Progress;

constexpr double FirstLineDelay = 2.0;           // seconds: a run shorter than this shows no progress
constexpr double TerminalUpdatesPerSecond = 10.0; // what the eye follows; more only costs writes
constexpr double PlainLineInterval = 5.0;         // seconds: a log gets a line every few seconds at most
constexpr int PlainLinePercentStep = 10;

void ShowProgress(vtkObject* caller, unsigned long, void*, void* callData)
{
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - Progress.start).count();
  if (elapsed < FirstLineDelay)
    return;
  const int percent = std::clamp(static_cast<int>(100.0 * *static_cast<double*>(callData)), 0, 100);
  const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
  const std::string stage = text && *text ? text : "meshing";
  const double sinceLast = std::chrono::duration<double>(now - Progress.last).count();
  const bool changed = stage != Progress.lastStage;
  if (Progress.terminal)
  {
    if ((percent == Progress.lastPercent && !changed && ProgressLineShown) ||
      (Progress.shown && sinceLast < 1.0 / TerminalUpdatesPerSecond))
      return;
    std::fprintf(stderr, "\r\033[Kodtmesh: %s %3d%%", stage.c_str(), percent);
    ProgressLineShown = true;
  }
  else
  {
    const bool stepped = percent / PlainLinePercentStep != Progress.lastPercent / PlainLinePercentStep;
    if (!(changed || stepped) || (Progress.shown && sinceLast < PlainLineInterval))
      return;
    std::fprintf(stderr, "odtmesh: progress: %s %d%%\n", stage.c_str(), percent);
  }
  std::fflush(stderr);
  Progress.shown = true;
  Progress.last = now;
  Progress.lastPercent = percent;
  Progress.lastStage = stage;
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

// Refuses output paths that would overwrite an input, or each other: the
// overwritten file would be lost and the exit status 0.
void CheckNoCollision(const odtmesh::Options& o)
{
  const auto same = [](const std::string& a, const std::string& b) {
    return !a.empty() && !b.empty() && odt::SameFile(a, b);
  };
  if (same(o.output, o.surface))
    Fail("-o '" + o.output + "' is the input surface: refusing to overwrite it", 2);
  if (same(o.output, o.optimize) || same(o.history, o.optimize))
    Fail("'" + o.optimize + "' is the mesh to optimise and an output: refusing to overwrite it", 2);
  if (same(o.output, o.density))
    Fail("-o '" + o.output + "' is the density grid: refusing to overwrite it", 2);
  if (same(o.history, o.output))
    Fail("--history '" + o.history + "' is also the -o file: give two different files", 2);
  if (same(o.history, o.surface))
    Fail("--history '" + o.history + "' is the input surface: refusing to overwrite it", 2);
  if (same(o.history, o.density))
    Fail("--history '" + o.history + "' is the density grid: refusing to overwrite it", 2);
}

/// The output format from -o's extension; an unknown one is a usage error.
void CheckOutputFormat(const odtmesh::Options& o)
{
  const int format = vtkODTMeshWriter::FormatFromFileName(o.output.c_str());
  if (format < 0)
    Fail("-o '" + o.output + "': unknown mesh format '" + std::filesystem::path(o.output).extension().string() +
        "' (expected " + vtkODTMeshWriter::GetKnownExtensions() + ")",
      2);
  if (o.msh22 && format != vtkODTMeshWriter::GMSH)
    Fail("--msh22 needs a .msh output file", 2);
}

/// A one-value field array of the mesher's output (the quality summary and
/// the run's report are there, as ParaView shows them).
double FieldValue(vtkFieldData* data, const char* name)
{
  vtkDataArray* array = data->GetArray(name);
  if (!array || array->GetNumberOfTuples() == 0)
  {
    Fail(std::string("the mesher's output has no '") + name + "' array");
  }
  return array->GetTuple1(0);
}

std::string FieldString(vtkFieldData* data, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(data->GetAbstractArray(name));
  return array && array->GetNumberOfValues() > 0 ? array->GetValue(0) : "unknown";
}

/// The density grid's array: the one asked for, else the active scalars,
/// else 'Density', else the first point array.
std::string ChooseDensityArray(vtkImageData* grid, const odtmesh::Options& options)
{
  vtkPointData* pd = grid->GetPointData();
  if (!options.densityArray.empty())
  {
    if (!pd->GetArray(options.densityArray.c_str()))
    {
      std::string arrays;
      for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
        arrays += std::string(a ? ", " : "") + (pd->GetArrayName(a) ? pd->GetArrayName(a) : "(unnamed)");
      Fail("the density grid '" + options.density + "' has no point array '" + options.densityArray + "' (" +
        (arrays.empty() ? std::string("it has no point arrays") : "its point arrays: " + arrays) + ")");
    }
    return options.densityArray;
  }
  if (pd->GetScalars() && pd->GetScalars()->GetName())
    return pd->GetScalars()->GetName();
  if (pd->GetArray("Density"))
    return "Density";
  if (pd->GetNumberOfArrays() > 0 && pd->GetArrayName(0))
    return pd->GetArrayName(0);
  Fail("the density grid '" + options.density + "' has no point arrays");
}

/// The mesh and its tagged boundary through vtkODTMeshWriter: the format of
/// the extension, a temporary file and a rename, so that a full disk or a
/// failed write leaves no truncated file.
/// With --density: reads the grid into `grid` and connects it to `filter`'s
/// port 1 with the chosen array; returns the array's name ("" without).
std::string ConnectDensity(
  vtkAlgorithm* filter, vtkXMLImageDataReader* grid, const odtmesh::Options& options, odtOutputWindow* messages)
{
  if (options.density.empty())
    return {};
  CheckFile(options.density, false);
  grid->SetFileName(options.density.c_str());
  grid->Update();
  messages->Check("cannot read '" + options.density + "': ");
  const std::string densityArray = ChooseDensityArray(grid->GetOutput(), options);
  filter->SetInputConnection(1, grid->GetOutputPort());
  filter->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, densityArray.c_str());
  return densityArray;
}

void WriteMesh(
  vtkUnstructuredGrid* mesh, vtkPolyData* boundary, const odtmesh::Options& options, odtOutputWindow* messages)
{
  vtkNew<vtkODTMeshWriter> writer;
  writer->SetInputData(mesh);
  if (boundary)
    writer->SetInputData(1, boundary);
  writer->SetFileName(options.output.c_str());
  writer->SetGmshVersion22(options.msh22);
  if (!writer->Write())
    Fail(writer->GetLastError()[0] ? writer->GetLastError() : "cannot write '" + options.output + "'");
  messages->FirstError.clear(); // reported above, with the file's name
}

/// The history as CSV, in memory first and then written safely.
void WriteHistory(vtkAlgorithm* mesher, const std::string& path)
{
  vtkNew<vtkDelimitedTextWriter> csv;
  csv->SetInputConnection(mesher->GetOutputPort(1));
  csv->SetUseStringDelimiter(false);
  csv->WriteToOutputStringOn();
  if (!csv->Write())
    Fail("cannot write '" + path + "': the CSV writer failed");
  char* text = csv->RegisterAndGetOutputString();
  const std::string content = text ? text : "";
  delete[] text;
  const std::string error = odt::WriteStringSafely(path, content);
  if (!error.empty())
    Fail(error);
}

/// The report's output, optimizer and iterations lines (both modes'), from
/// the output's field data.
void PrintOutputAndOptimizer(vtkUnstructuredGrid* mesh, const odt::MesherParameters& P)
{
  vtkFieldData* fd = mesh->GetFieldData();
  std::printf("output             %lld vertices, %lld tetrahedra (%.0f Steiner points)\n",
    static_cast<long long>(mesh->GetNumberOfPoints()), static_cast<long long>(mesh->GetNumberOfCells()),
    FieldValue(fd, "SteinerPoints"));
  std::printf("optimizer          %s", FieldString(fd, "Optimizer").c_str());
  std::printf(P.optimizer == odt::Optimizer::GlobalODT ? ", %.0f of %d rounds accepted\n" : "\n",
    FieldValue(fd, "AcceptedRounds"), P.globalRounds);
  std::printf("iterations         %.0f, stopped: %s\n", FieldValue(fd, "Iterations"),
    FieldString(fd, "StopReason").c_str());
  std::printf("triangulations     %.0f, %.0f full rebuilds (point set %.0f, many inversions %.0f, failed repair %.0f, "
              "given up %.0f, after a failure %.0f), %.0f local re-triangulations\n",
    FieldValue(fd, "Triangulations"), FieldValue(fd, "Rebuilds"), FieldValue(fd, "RebuildsPointSet"),
    FieldValue(fd, "RebuildsManyInversions"), FieldValue(fd, "RebuildsFailedRepair"),
    FieldValue(fd, "RebuildsFromScratch"), FieldValue(fd, "RebuildsAfterFailure"),
    FieldValue(fd, "RegionRetriangulations"));
}

/// The surface repair's line of the report, from the field data of `fd`.
void PrintRepairLine(vtkFieldData* fd)
{
  std::printf("surface repair     %s\n", FieldString(fd, "SurfaceRepairs").c_str());
}

/// What the run made, from the output's field data: the numbers a user then
/// sees in ParaView.
void PrintReport(const odtmesh::Options& options, vtkODTMesher* mesher, vtkODTSizingField* sizing,
  const std::string& densityArray, double seconds)
{
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  vtkFieldData* fd = mesh->GetFieldData();
  vtkDataArray* locked = mesh->GetPointData()->GetArray("BoundaryPoint");
  vtkIdType boundaryPoints = 0;
  for (vtkIdType p = 0; locked && p < locked->GetNumberOfTuples(); ++p)
    boundaryPoints += locked->GetTuple1(p) != 0;
  const odt::MesherParameters& P = options.mesher;
  std::printf("input              %s\n", options.surface.c_str());
  if (!options.density.empty())
    std::printf("density            %s (array '%s')\n", options.density.c_str(), densityArray.c_str());
  if (options.autoDensity)
  {
    vtkImageData* field = sizing->GetOutput();
    int dims[3];
    field->GetDimensions(dims);
    vtkFieldData* sf = field->GetFieldData();
    std::printf("density            automatic (sizing field %dx%dx%d, gradation %g, feature scale %g)\n", dims[0],
      dims[1], dims[2], options.sizing.gradation, options.sizing.featureScale);
    std::printf("sizing             %.4g .. %.4g (clamps %.4g .. %.4g), %.0f surface samples\n",
      FieldValue(sf, "MinimumSizing"), FieldValue(sf, "MaximumSizing"), FieldValue(sf, "MinimumSize"),
      FieldValue(sf, "MaximumSize"), FieldValue(sf, "SurfaceSamples"));
  }
  std::printf("boundary           %lld vertices, %lld triangles%s\n", static_cast<long long>(boundaryPoints),
    static_cast<long long>(vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(2))->GetNumberOfCells()),
    FieldValue(fd, "BoundaryRemeshed") != 0.0 ? " (remeshed)" : (P.remeshBoundary ? " (kept: see the warning)" : ""));
  PrintRepairLine(fd);
  if (FieldValue(fd, "BoundaryFilledNoiseSpots") > 0.0)
  {
    std::printf("                   %.0f spot(s) of scan noise below the edge length filled by a fan "
                "(BoundaryFilledNoiseSpots)\n",
      FieldValue(fd, "BoundaryFilledNoiseSpots"));
  }
  const double interior = FieldValue(fd, "InteriorPoints");
  if (P.targetEdgeLength > 0.0)
    std::printf("interior points    %.0f (for edge length %g; %s)\n", interior, P.targetEdgeLength,
      FieldString(fd, "InteriorPointsReason").c_str());
  else if (FieldValue(fd, "ShapeThinSources") + FieldValue(fd, "ShapeBoundarySources") > 0 &&
    interior > FieldValue(fd, "RequestedInteriorPoints"))
    std::printf("interior points    %.0f (%d requested; %s)\n", interior, P.numberOfInteriorPoints,
      FieldString(fd, "InteriorPointsReason").c_str());
  else if (interior != P.numberOfInteriorPoints)
    std::printf("interior points    %.0f (%d requested, raised by --max-edge-length)\n", interior,
      P.numberOfInteriorPoints);
  else
    std::printf("interior points    %d requested\n", P.numberOfInteriorPoints);
  std::printf("edge length        %.4g expected where the density is largest\n", FieldValue(fd, "TargetEdgeLength"));
  if (FieldValue(fd, "DensityGraded") > 0.0)
    std::printf("density gradation  %g: the density raised where its sizes grow faster "
                "(--density-gradation 0: as given)\n", P.densityGradation);
  std::printf("regions            %.0f solid\n", FieldValue(fd, "Regions"));
  PrintOutputAndOptimizer(mesh, P);
  std::printf("ODT energy         %.6g\n", FieldValue(fd, "ODTEnergy"));
  std::printf("radius ratio       average %.4f, minimum %.4f\n", FieldValue(fd, "MeanRadiusRatio"),
    FieldValue(fd, "MinRadiusRatio"));
  std::printf("dihedral angles    minimum %.2f°, maximum %.2f°\n", FieldValue(fd, "MinDihedralAngle"),
    FieldValue(fd, "MaxDihedralAngle"));
  std::printf("min dihedral       %.0f tets < 10°, %.0f tets < 20°\n", FieldValue(fd, "SliversBelow10"),
    FieldValue(fd, "SliversBelow20"));
  if (P.sliverPerturbation)
    std::printf("sliver bound       %g°: %.0f tets below it, %.0f of them locked (all 4 vertices on the boundary)\n",
      P.sliverAngleBound, FieldValue(fd, "SliversBelowBound"), FieldValue(fd, "LockedSlivers"));
  else
    std::printf("sliver bound       perturbation off\n");
  if (P.qualityImprovement)
  {
    std::printf("improvement        targets [%g°, %g°]: %.0f tets outside, %.0f operations (%.0f points inserted, "
                "%.0f removed); Delaunay: %s\n",
      P.improvement.minimumDihedralTarget, P.improvement.maximumDihedralTarget,
      FieldValue(fd, "TetsOutsideDihedralTargets"), FieldValue(fd, "ImprovementOperations"),
      FieldValue(fd, "InsertedPoints"), FieldValue(fd, "RemovedPoints"),
      FieldValue(fd, "Delaunay") != 0.0 ? "yes" : "no");
    if (FieldValue(fd, "LockedSliverInsertions") > 0.0)
    {
      std::printf("                   %.0f locked slivers (4 boundary vertices) got an interior vertex\n",
        FieldValue(fd, "LockedSliverInsertions"));
    }
    if (FieldValue(fd, "LockedSliverInsertionDropped") != 0.0 && FieldValue(fd, "ImprovementReverted") == 0.0)
    {
      std::printf("                   locked-sliver insertion dropped: with it the mean radius ratio fell by "
                  "more than %g\n",
        odt::MaximumMeanRadiusRatioLoss);
    }
    // The improvement stage's fallback (odtImprovementStage.cxx).
    if (FieldValue(fd, "ImprovementNarrowed") != 0.0 && FieldValue(fd, "ImprovementReverted") == 0.0)
    {
      const odt::ImproveParameters widened = odt::WithTargetsAtSliverBound(P.improvement, P.sliverAngleBound);
      std::printf("                   run with the targets at the sliver bound [%g°, %g°]: at the targets it "
                  "lowered the mean radius ratio by more than %g\n",
        widened.minimumDihedralTarget, widened.maximumDihedralTarget, odt::MaximumMeanRadiusRatioLoss);
    }
  }
  else
    std::printf("improvement        off\n");
  std::printf("quality floor      %s (no tet with a free vertex below 15°, mean radius ratio >= 0.8)\n",
    FieldValue(fd, "QualityMet") != 0.0 ? "met" : "NOT met");
  std::printf("total volume       %.6g\n", FieldValue(fd, "TotalVolume"));
  std::printf("meshing time       %.2f s\n", seconds);
  std::printf("output file        %s\n", options.output.c_str());
  if (!options.history.empty())
    std::printf("history            %s\n", options.history.c_str());
}

/// Updates `algorithm`, with the progress of `observed` on stderr unless
/// `quiet`, and fails with the first error it raised; returns the wall time.
double UpdateWithProgress(
  vtkAlgorithm* algorithm, std::initializer_list<vtkAlgorithm*> observed, odtOutputWindow* messages, bool quiet)
{
  Progress = ProgressState();
  Progress.terminal = isatty(fileno(stderr)) != 0;
  if (!quiet)
  {
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback(ShowProgress);
    for (vtkAlgorithm* a : observed)
      a->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  const auto start = std::chrono::steady_clock::now();
  algorithm->Update();
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  ClearProgressLine();
  messages->Check("");
  return wall.count();
}

/// `odtmesh --optimize`: the input's quality, then the output's, from the
/// output's field data.
void PrintOptimizeReport(const odtmesh::Options& options, vtkUnstructuredGrid* input, vtkUnstructuredGrid* mesh,
  double seconds)
{
  vtkFieldData* fd = mesh->GetFieldData();
  const odt::MesherParameters& P = options.mesher;
  std::printf("input              %s: %lld points, %lld tetrahedra\n", options.optimize.c_str(),
    static_cast<long long>(input->GetNumberOfPoints()), static_cast<long long>(input->GetNumberOfCells()));
  std::printf("kept               %.0f boundary faces, %.0f region interface faces, %.0f interior vertices "
              "locked next to them\n",
    FieldValue(fd, "BoundaryFaces"), FieldValue(fd, "InterfaceFaces"), FieldValue(fd, "LockedInteriorVertices"));
  PrintOutputAndOptimizer(mesh, P);
  std::printf("radius ratio       average %.4f -> %.4f\n", FieldValue(fd, "InputMeanRadiusRatio"),
    FieldValue(fd, "MeanRadiusRatio"));
  std::printf("dihedral angles    %.2f°-%.2f° -> %.2f°-%.2f°\n", FieldValue(fd, "InputMinDihedralAngle"),
    FieldValue(fd, "InputMaxDihedralAngle"), FieldValue(fd, "MinDihedralAngle"), FieldValue(fd, "MaxDihedralAngle"));
  std::printf("tets < 10°, < 20°  %.0f, %.0f -> %.0f, %.0f\n", FieldValue(fd, "InputSliversBelow10"),
    FieldValue(fd, "InputSliversBelow20"), FieldValue(fd, "SliversBelow10"), FieldValue(fd, "SliversBelow20"));
  std::printf("improvement        %s\n", P.qualityImprovement ? "on" : "off");
  std::printf("total volume       %.6g\n", FieldValue(fd, "TotalVolume"));
  std::printf("optimisation time  %.2f s\n", seconds);
  std::printf("output file        %s\n", options.output.c_str());
  if (!options.history.empty())
    std::printf("history            %s\n", options.history.c_str());
}

/// `odtmesh --optimize MESH`: the ODT Mesh Optimizer on a file.
int RunOptimize(const odtmesh::Options& options, odtOutputWindow* messages)
{
  CheckFile(options.optimize, false);
  CheckFile(options.output, true);
  if (!options.history.empty())
    CheckFile(options.history, true);
  long skipped = 0;
  std::string error;
  vtkSmartPointer<vtkUnstructuredGrid> input = odtmesh::ReadTetMesh(options.optimize, skipped, error);
  messages->Check("cannot read '" + options.optimize + "': ");
  if (!input)
    Fail(error);
  if (skipped > 0)
    std::cerr << "odtmesh: " << skipped << " elements of '" << options.optimize
              << "' that are not tetrahedra (boundary triangles, lines, points) were left out" << std::endl;
  vtkNew<vtkODTMeshOptimizer> optimizer;
  odt::MeshOptimizerParameters parameters;
  parameters.stages = options.mesher;
  optimizer->SetCoreParameters(parameters);
  optimizer->SetRegionArray(options.regionArray.c_str());
  optimizer->SetInputData(input);
  vtkNew<vtkXMLImageDataReader> grid;
  ConnectDensity(optimizer, grid, options, messages);
  const double seconds = UpdateWithProgress(optimizer, { optimizer }, messages, options.quiet);
  vtkUnstructuredGrid* mesh = optimizer->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
    Fail("the optimised mesh has no tetrahedra");
  if (const double inverted = FieldValue(mesh->GetFieldData(), "NonPositiveTetrahedra"); inverted > 0)
    Fail(std::to_string(static_cast<long long>(inverted)) + " tetrahedra have a non-positive volume: no output");
  WriteMesh(mesh, nullptr, options, messages);
  if (!options.history.empty())
    WriteHistory(optimizer, options.history);
  PrintOptimizeReport(options, input, mesh, seconds);
  return 0;
}


/// `odtmesh --repair-only SURFACE -o OUT.vtp`: the ODT Surface Repair filter on a file.
int RunRepairOnly(const odtmesh::Options& options, odtOutputWindow* messages)
{
  if (std::filesystem::path(options.output).extension() != ".vtp")
    Fail("--repair-only writes a surface: -o must name a .vtp file, got '" + options.output + "'", 2);
  CheckFile(options.surface, false);
  CheckFile(options.output, true);
  vtkSmartPointer<vtkAlgorithm> surface = SurfaceReader(options.surface);
  surface->Update();
  messages->Check("cannot read '" + options.surface + "': ");
  vtkNew<vtkODTSurfaceRepair> repair;
  repair->SetSurfaceRepair(static_cast<int>(options.mesher.surfaceRepair.mode));
  repair->SetSurfaceTolerance(options.mesher.surfaceRepair.tolerance);
  repair->SetInputConnection(surface->GetOutputPort());
  const double seconds = UpdateWithProgress(repair, { repair }, messages, options.quiet);
  vtkPolyData* out = repair->GetOutput();
  if (out->GetNumberOfCells() == 0)
    Fail("the repaired surface has no triangles");
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(options.output.c_str());
  writer->SetInputData(out);
  if (writer->Write() != 1)
    Fail("cannot write '" + options.output + "'");
  messages->Check("cannot write '" + options.output + "': ");
  std::printf("input              %s\n", options.surface.c_str());
  PrintRepairLine(out->GetFieldData());
  std::printf("output             %lld points, %lld triangles, %.2f s\n",
    static_cast<long long>(out->GetNumberOfPoints()), static_cast<long long>(out->GetNumberOfCells()), seconds);
  std::printf("output file        %s\n", options.output.c_str());
  return 0;
}

int Run(int argc, char* argv[], odtOutputWindow* messages)
{
  odtmesh::Options options;
  try
  {
    options = odtmesh::ParseCommandLine(argc, argv);
  }
  catch (const odtmesh::UsageError& e)
  {
    Fail(e.message, 2);
  }
  if (options.help)
  {
    std::cout << odtmesh::Usage();
    return 0;
  }
  if (options.version)
  {
    std::cout << "odtmesh " << ODTMESH_VERSION << "\n";
    return 0;
  }
  if (options.listParameters)
  {
    odtmesh::ListParameters(std::cout);
    return 0;
  }

  if (options.repairOnly)
    return RunRepairOnly(options, messages);
  CheckOutputFormat(options);
  CheckNoCollision(options);
  if (!options.optimize.empty())
    return RunOptimize(options, messages);

  // Readers run on their own first, so that their errors name the file.
  CheckFile(options.surface, false);
  CheckFile(options.output, true);
  if (!options.history.empty())
    CheckFile(options.history, true);
  vtkSmartPointer<vtkAlgorithm> surface = SurfaceReader(options.surface);
  surface->Update();
  messages->Check("cannot read '" + options.surface + "': ");
  vtkNew<vtkODTMesher> mesher;
  mesher->SetCoreParameters(options.mesher);
  if (!options.boundaryIdArray.empty())
    mesher->SetBoundaryIdArray(options.boundaryIdArray.c_str());
  mesher->SetInputConnection(surface->GetOutputPort());

  vtkNew<vtkXMLImageDataReader> grid;
  const std::string densityArray = ConnectDensity(mesher, grid, options, messages);
  vtkNew<vtkODTSizingField> sizing;
  sizing->SetCoreParameters(options.sizing);
  sizing->SetMaximumMemory(options.mesher.maximumMemory); // --max-memory bounds every stage
  if (options.autoDensity)
  {
    // The sizing field's Density array is its active scalars, which the
    // mesher uses by default.
    sizing->SetInputConnection(surface->GetOutputPort());
    mesher->SetDensityConnection(sizing->GetOutputPort());
  }
  const double seconds = UpdateWithProgress(mesher, { mesher, sizing }, messages, options.quiet);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (mesh->GetNumberOfCells() == 0)
    Fail("the mesh has no tetrahedra");
  // Never an invalid mesh with exit status 0 (the filter refuses inverted
  // tets already; this is the last line of defence).
  if (const double inverted = FieldValue(mesh->GetFieldData(), "NonPositiveTetrahedra"); inverted > 0)
    Fail(std::to_string(static_cast<long long>(inverted)) + " tetrahedra have a non-positive volume: no output");
  WriteMesh(mesh, vtkPolyData::SafeDownCast(mesher->GetOutputDataObject(2)), options, messages);
  if (!options.history.empty())
    WriteHistory(mesher, options.history);
  PrintReport(options, mesher, sizing, densityArray, seconds);
  if (!messages->QualityError.empty())
  {
    std::cerr << "odtmesh: error: " << messages->QualityError << " (written to '" << options.output
              << "' all the same; exit status 3)" << std::endl;
    return QualityNotMetStatus;
  }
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
