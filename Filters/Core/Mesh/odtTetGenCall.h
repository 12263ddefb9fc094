// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTetGenCall.h
 * @brief Private to the core: the one way the core calls TetGen.
 *
 * TetGen reports errors by terminatetetgen() (replaced in
 * odtTetGenTerminate.cxx so that it throws instead of double-freeing) and, in
 * Debian's build, by failed assert()s, which abort() the process. CallTetGen
 * turns both into an error message, so no TetGen failure ever takes the host
 * application down.
 */
#ifndef odtTetGenCall_h
#define odtTetGenCall_h

#include "odtTypes.h"

#include <string>
#include <vector>

class tetgenio;

namespace odt
{
namespace detail
{

/// tetrahedralize(switches, &in, &out); empty on success, otherwise why not.
std::string CallTetGen(const char* switches, tetgenio& in, tetgenio& out);

/// Sets the (0-based) point list of `in` to `points`.
void SetTetGenPoints(tetgenio& in, const std::vector<Vec3>& points);

/**
 * The one setup of the piecewise linear complex every constrained TetGen
 * call of the core uses: one facet per boundary triangle (0-based point
 * indices) and one hole point inside each cavity, whose region TetGen then
 * removes (without them a cavity is filled with tets like the material).
 */
void SetTetGenFacets(tetgenio& in, const std::vector<Triangle>& triangles, const std::vector<Vec3>& holes);

} // namespace detail
} // namespace odt

#endif
