// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtMeshEnergy.h
 * @brief The weighted ODT energy of a fixed mesh and its gradient: the
 *        quadrature and gradient documented in odtEnergy.h (paper eqs. 4.1,
 *        4.6), as a function of the mesh alone, for the optimiser
 *        (odt::ODTEnergy) and for the mesh stages that move vertices of a
 *        given connectivity (sliver perturbation, improvement).
 */
#ifndef odtMeshEnergy_h
#define odtMeshEnergy_h

#include "odtTypes.h"

#include <vector>

namespace odt
{

/**
 * Energy of a fixed mesh, and optionally its gradient (one Vec3 per point,
 * resized and overwritten). `density` holds ρ at every point; only the
 * points of `tets` are read, so a subset of the tetrahedra (a vertex's star)
 * gives that subset's energy.
 */
double MeshEnergy(const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets,
  const std::vector<double>& density, std::vector<Vec3>* gradient = nullptr);

} // namespace odt

#endif
