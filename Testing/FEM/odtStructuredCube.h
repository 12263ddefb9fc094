// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtStructuredCube.h
 * @brief Structured tetrahedral meshes of the cube [lo, hi]^3, for the FEM
 *        tests and for the "Structured" row of the paper's Table 1.
 *
 * Both meshes follow the TetMesh conventions: positively oriented
 * tetrahedra, and the boundary vertices first (numberOfBoundaryPoints of
 * them), then the interior ones.
 *
 * About the paper's row: Table 1 has 9009 vertices for every mesh, which is
 * not (n+1)^3 for any n (n = 20 gives 9261, the closest), but is exactly
 * 17^3 + 16^3: the grid of n = 16 plus the centre of every cell. So the
 * paper's structured mesh most likely used cell centres; CentredStructuredCube
 * builds that vertex set. Neither split reproduces the paper's reported
 * dihedral range (30°, 135°) or mean radius ratio (0.596): the Kuhn split
 * has dihedral angles 45°–90° (radius ratio 0.717), the centred one
 * 45°–120° (0.641). The paper does not say how it connected the points.
 */
#ifndef odtStructuredCube_h
#define odtStructuredCube_h

#include "odtTypes.h"

namespace odt
{
namespace fem
{

/**
 * The (n+1)^3 grid on [lo, hi]^3, each of the n^3 cells split into the 6
 * tetrahedra of the Kuhn (Freudenthal) split: the paths from the cell's
 * lowest corner to its highest along the three axes in each of the 3! orders.
 * All cells use the same main diagonal, so the faces match between cells
 * (every square face is cut along the diagonal through its lowest corner).
 * All tetrahedra are congruent: dihedral angles 45°, 60° and 90°.
 */
TetMesh StructuredCube(int n, double lo = -1.0, double hi = 1.0);

/**
 * The (n+1)^3 grid plus the n^3 cell centres ((n+1)^3 + n^3 vertices: 9009
 * for n = 16, the paper's count); each cell split into 12 tetrahedra, the
 * centre joined to the two triangles of each of its 6 faces. Each square face
 * is cut along the diagonal through its lowest corner, so the two cells
 * sharing a face agree. Dihedral angles 45°, 60°, 90° and 120°.
 */
TetMesh CentredStructuredCube(int n, double lo = -1.0, double hi = 1.0);

} // namespace fem
} // namespace odt

#endif
