// SPDX-License-Identifier: BSD-3-Clause
#include "odtPredicates.h"

#define TETLIBRARY
#include <tetgen.h> // exactinit()

#include <mutex>

// Exported by libtet (predicates.cxx) but not declared in tetgen.h: the
// adaptive-precision stages, exact, free of the static filter that depends
// on the bounding box last given to exactinit().
REAL orient3dadapt(REAL* pa, REAL* pb, REAL* pc, REAL* pd, REAL permanent);
REAL insphereadapt(REAL* pa, REAL* pb, REAL* pc, REAL* pd, REAL* pe, REAL permanent);

namespace odt
{
namespace detail
{
namespace
{
/// exactinit() sets the machine constants (epsilon, splitter, the error
/// bound coefficients) the adaptive stages use. Its box arguments only size
/// the static filter of orient3d()/insphere(), which we never call.
void InitialiseOnce()
{
  static std::once_flag initialised;
  std::call_once(initialised, [] { exactinit(0, 0, 0, 1.0, 1.0, 1.0); });
}
}

double Orient3dAdaptive(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, double permanent)
{
  InitialiseOnce();
  double pa[3] = { a.x(), a.y(), a.z() }, pb[3] = { b.x(), b.y(), b.z() }, pc[3] = { c.x(), c.y(), c.z() },
         pd[3] = { d.x(), d.y(), d.z() };
  return orient3dadapt(pa, pb, pc, pd, permanent);
}

double InSphereAdaptive(
  const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e, double permanent)
{
  InitialiseOnce();
  double pa[3] = { a.x(), a.y(), a.z() }, pb[3] = { b.x(), b.y(), b.z() }, pc[3] = { c.x(), c.y(), c.z() },
         pd[3] = { d.x(), d.y(), d.z() }, pe[3] = { e.x(), e.y(), e.z() };
  return insphereadapt(pa, pb, pc, pd, pe, permanent);
}
} // namespace detail
} // namespace odt
