// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtQualityFloor.h
 * @brief The quality a default run must reach before it is called a
 *        success (issue 34), and the check of a mesh against it.
 *
 * The mesher always returns the best mesh it made; whether that mesh is
 * usable is a separate verdict, made once here so that the VTK filter's
 * `QualityMet` field array, its error message and odtmesh's exit status 3
 * all say the same. The floor is deliberately below the defaults' targets
 * (no tet with a free vertex below 15°, mean radius ratio ≥ 0.87,
 * Testing/Benchmarks/default_quality.py): a mesh between the floor and the
 * targets is a usable mesh; one below it (the toy figure of issue 34: mean
 * radius ratio 0.43, free tets at 0.02°) is not, and must not pass as one.
 * Tets whose four vertices are on the boundary ("locked") are not counted
 * against the angle: no free vertex can move them, they are reported apart
 * (LockedSlivers), as in the benchmark's table.
 */
#ifndef odtQualityFloor_h
#define odtQualityFloor_h

#include "odtQuality.h"
#include "odtTypes.h"

#include <string>

namespace odt
{

/// No tet with a free vertex may have a dihedral angle below this (degrees):
/// the default sliver bound, which the defaults' stages (sliver
/// perturbation, improvement) aim at.
constexpr double QualityFloorMinimumDihedral = 15.0;
/// The mean radius ratio must be at least this (issue 34's floor; the
/// defaults' target is 0.87).
constexpr double QualityFloorMeanRadiusRatio = 0.8;

struct QualityFloorReport
{
  bool met = true;
  /// Tets with a free vertex and a dihedral angle below the floor.
  int freeTetsBelow = 0;
  /// The smallest dihedral angle of a tet with a free vertex (180 if none).
  double minimumFreeDihedral = 180.0;
  double meanRadiusRatio = 0.0;
  /// Empty when met, else one sentence with the figures against the floor.
  std::string reason;
};

/// `mesh` (its first numberOfBoundaryPoints points are the boundary) with
/// `quality` (MeasureQuality of it) against the floor above.
QualityFloorReport CheckQualityFloor(const TetMesh& mesh, const MeshQuality& quality);

} // namespace odt

#endif
