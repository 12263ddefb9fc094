// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtParallel.h
 * @brief Private to the ODT filters: running under MPI (`mpiexec -n N
 *        pvbatch`) gives the serial result.
 *
 * The filters mesh a whole surface with a whole density grid; they are not
 * distributed (yet). Under MPI every rank runs the pipeline, with a piece of
 * the data: a reader gives the whole surface to rank 0 only, an image reader
 * splits the grid into slabs, RedistributeDataSet spreads the surface over
 * the ranks. So each filter
 * - gathers its input surface to rank 0 (GatherPolyDataToRankZero; ghost
 *   cells dropped, the pieces' shared points merged later by ReadSurface's
 *   exact merge),
 * - asks for the whole extent of its density grid on rank 0 and for nothing
 *   on the other ranks (RequestImageOnRankZero, from RequestUpdateExtent),
 * - computes on rank 0 and leaves the other ranks' outputs empty, without an
 *   error or a warning;
 * - asks each rank for its own piece of the surface (RequestSurfacePiece),
 *   and keeps the ranks in step after an error (KeepRanksInStep).
 * Without MPI (or with one process) every function is a no-op.
 */
#ifndef odtParallel_h
#define odtParallel_h

#include "vtkSmartPointer.h"

class vtkInformation;
class vtkInformationVector;
class vtkPolyData;

namespace odt
{
namespace vtkadaptors
{

/// This process's rank in the global controller and the number of ranks
/// (0 and 1 without MPI).
struct Processes
{
  int rank = 0;
  int size = 1;
};
Processes CurrentProcesses();

/**
 * Every rank's `piece` (may be null or empty), appended on rank 0; null on
 * the other ranks. Collective: every rank must call it. With one process,
 * `piece` itself.
 */
vtkSmartPointer<vtkPolyData> GatherPolyDataToRankZero(vtkPolyData* piece);

/**
 * For an image input's information (in RequestUpdateExtent): the whole
 * extent on rank 0, an empty extent on the other ranks. Returns false when
 * the input has no whole extent (nothing is changed).
 */
bool RequestImageOnRankZero(vtkInformation* inputInfo);

/**
 * For a surface input's information (in RequestUpdateExtent): piece `rank`
 * of `size`, no ghost cells, whatever downstream asked for (a density
 * request of one piece must not give every rank the whole surface, which
 * the gather would then duplicate).
 */
void RequestSurfacePiece(vtkInformation* inputInfo);

/**
 * The requests of a filter with a surface on input port 0 and an optional
 * density grid on port 1: each rank's own piece of the surface (gathered in
 * RequestData), the whole grid on rank 0.
 */
void RequestSurfaceAndGrid(vtkInformationVector** inputVector);

/**
 * The status a request returns: `status` without MPI; under MPI always 1,
 * the error (already reported) leaving empty outputs. A request that fails
 * on rank 0 stops the pipeline there while the other ranks go on into the
 * next filter's gather, which then waits for rank 0 forever.
 */
int KeepRanksInStep(int status);

/**
 * Bounds (xmin, xmax, ...) united over all ranks, so that every rank derives
 * the same grid from them; empty bounds (min > max) take no part.
 * Collective.
 */
void UniteBoundsOverRanks(double bounds[6]);

} // namespace vtkadaptors
} // namespace odt

#endif
