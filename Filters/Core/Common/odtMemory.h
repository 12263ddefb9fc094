// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMemory.h
 * @brief Memory estimates of the stages from their requested sizes, checked
 *        against a limit before anything is allocated.
 *
 * A request far beyond the machine (odtmesh --points 100000000) used to
 * allocate for half a minute (7 GB) before failing, or to push the host into
 * swap. Each filter estimates its peak from the sizes it was asked for and
 * refuses above its MaximumMemory (in MB; 0 = the memory available now:
 * MemAvailable of /proc/meminfo, or the cgroup's remaining limit if lower).
 *
 * The estimates are upper bounds measured on this project's runs (peak
 * resident memory of odtmesh and odt_sizing_benchmark, TetGen's child
 * process included; figures in the README's Robustness section): they are
 * meant to refuse what cannot fit, not to predict the peak exactly.
 */
#ifndef odtMemory_h
#define odtMemory_h

#include <string>

namespace odt
{

/// Bytes of memory available to this process now; 0 when unknown.
double AvailableMemoryBytes();

/// Peak of the mesher: a fixed part plus MesherBytesPerPoint per vertex
/// (boundary and interior; the tetrahedra, TetGen's copy, the output arrays).
double EstimateMesherMemory(double boundaryPoints, double interiorPoints);
/// Peak of the boundary remesher for `surfacePoints` output vertices.
double EstimateRemesherMemory(double surfacePoints);
/// Peak of the sizing field: the samples (their Delaunay tetrahedralisation)
/// and the grid's nodes (the field, its propagation, the output arrays).
double EstimateSizingFieldMemory(double samples, double gridNodes);

/// Measured: odtmesh on Data/cube.vtp with 20,000 and 80,000 interior points
/// peaks at 84 and 265 MB (3.0 KB per point, 55 MB without points); the
/// estimate takes 4 KB and 64 MB.
constexpr double MesherBytesPerPoint = 4096.0;
constexpr double FixedBytes = 64.0 * 1024 * 1024;
/// Measured (odt_remesh_benchmark): 70 MB at 10,000 and 113 MB at 20,000
/// output vertices (4.3 KB per vertex); the estimate takes 6 KB.
constexpr double RemesherBytesPerPoint = 6144.0;
/// Measured (odt_sizing_benchmark, README): about 1 KB per sample (the
/// Delaunay tetrahedralisation of the samples, in TetGen's process) and the
/// grid's arrays: 4 output and 2 core doubles, the propagation's source and
/// heap entries, about 100 bytes per node.
constexpr double SizingBytesPerSample = 1024.0;
constexpr double SizingBytesPerNode = 100.0;

/**
 * Empty when `estimateBytes` fits under the limit, else a one-line reason
 * naming `what` was asked for. `maximumMemoryMB` <= 0 means the available
 * memory (no check when that is unknown).
 */
std::string CheckMemory(double estimateBytes, double maximumMemoryMB, const std::string& what);

} // namespace odt

#endif
