// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkODTSurfaceRepair
 * @brief   Turns any triangle surface or soup into a closed, manifold,
 *          consistently oriented, non-self-intersecting surface within a
 *          stated distance of the input: the boundary vtkODTMesher meshes.
 *
 * The surfaces users bring are scans with holes, 3D-printing STL files,
 * CAD exports with cracks between their patches, models with separate
 * intersecting shells. This filter runs the repair vtkODTMesher and
 * vtkODTSurfaceRemesher run first with their SurfaceRepair property
 * (odtRepairSurface.h), so that the boundary that will be meshed can be
 * looked at: with SurfaceRepair Auto a valid surface passes untouched (only
 * re-oriented outward), a broken one is repaired locally (cracks welded,
 * duplicate and zero-area triangles dropped, non-manifold vertices split,
 * borders stitched, holes filled with a faired cap) and, if it still fails
 * the check (self-intersections, crossing shells, open sheets), rebuilt by
 * CGAL's alpha wrap at SurfaceTolerance; Wrap always wraps.
 *
 * Ports:
 * - input 0: vtkPolyData of polygons or strips (triangulated, exactly
 *   coincident points merged).
 * - output 0: vtkPolyData of triangles, closed, manifold, outward oriented,
 *   free of self-intersections. Point array `InputPointId` (the input point
 *   with the same coordinates, else -1). Field data `SurfaceRepairs` (a text
 *   summary), `HolesFilled`, `NonManifoldEdgesResolved`,
 *   `IntersectionsResolved`, `FacesReoriented`, `FacesDiscarded` and
 *   `SurfaceDistance` (the largest distance from the input that bounds the
 *   solid to the output, relative to the bounding-box diagonal).
 *
 * Parameters: the defaults and ranges are odt::SurfaceRepairParameters'
 * (SurfaceRepairParameterTable(), which the ParaView XML and odtmesh
 * follow); out-of-range values make RequestData fail with an error.
 *
 * Bad input (empty, non-finite, a surface that encloses no volume such as a
 * single open sheet, a broken surface with SurfaceRepair Off) gives a
 * vtkErrorMacro message and an empty output. Progress is reported by step;
 * AbortExecute stops the repair (also inside the wrap) with an empty output.
 */
#ifndef vtkODTSurfaceRepair_h
#define vtkODTSurfaceRepair_h

#include "vtkFiltersODTModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKFILTERSODT_EXPORT vtkODTSurfaceRepair : public vtkPolyDataAlgorithm
{
public:
  static vtkODTSurfaceRepair* New();
  vtkTypeMacro(vtkODTSurfaceRepair, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * 0 Off: only check (a broken surface is an error); 1 Auto (default): a
   * valid surface untouched, a broken one repaired locally, else wrapped;
   * 2 Wrap: always rebuild the surface by alpha wrapping. Range [0, 2].
   */
  vtkSetMacro(SurfaceRepair, int);
  vtkGetMacro(SurfaceRepair, int);
  ///@}

  ///@{
  /**
   * Largest distance allowed between the input and the output, as a
   * fraction of the bounding-box diagonal (fTetWild's envelope). Default
   * 1e-3, range (0, 0.1].
   */
  vtkSetMacro(SurfaceTolerance, double);
  vtkGetMacro(SurfaceTolerance, double);
  ///@}

protected:
  vtkODTSurfaceRepair();
  ~vtkODTSurfaceRepair() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The defaults are odt::SurfaceRepairParameters' (set by the constructor).
  int SurfaceRepair{};
  double SurfaceTolerance{};

private:
  vtkODTSurfaceRepair(const vtkODTSurfaceRepair&) = delete;
  void operator=(const vtkODTSurfaceRepair&) = delete;
};

#endif
