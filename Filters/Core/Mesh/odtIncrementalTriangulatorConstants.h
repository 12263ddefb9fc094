// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtIncrementalTriangulatorConstants.h
 * @brief Private to odtIncrementalTriangulator*.cxx: its named constants.
 */
#ifndef odtIncrementalTriangulatorConstants_h
#define odtIncrementalTriangulatorConstants_h

#include <chrono>
#include <cstddef>

namespace odt
{
namespace incremental
{
using Clock = std::chrono::steady_clock;

inline double Since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The clearance to the boundary is measured up to this many probe scales
/// (TetGenTriangulator::ClearanceProbeScale): a vertex that moves less than
/// the clearance found, minus the refusal distance, needs no new distance
/// query.
constexpr double ClearanceProbeMargins = 256.0;

/// Flip budget of one repair, per queued face, before it is declared stuck
/// (a guard against cycling on inconsistent input; never reached in tests).
constexpr long FlipBudgetPerFace = 64;

/// Rounds of (flips, re-triangulation of the stuck faces' regions) before a
/// full rebuild.
constexpr int RepairRounds = 3;

/// A face that no flip makes locally Delaunay is re-triangulated locally when
/// at most this many of its five points (its two tets) are boundary
/// vertices; with more, the boundary itself keeps it non-Delaunay (measured:
/// every such face of TetGen's CDT of the torus and the L-shape has 3 or
/// more), and it is kept.
constexpr int MaxLockedVerticesForRegion = 2;

/// Tets of a vertex set are found by one pass over all tets when the set has
/// more than 1/StarsVersusScan of the vertices, else star by star.
constexpr size_t StarsVersusScan = 16;

/// Tolerances are computed in a call when at least this share of the moved
/// vertices was certified in it: with a share p scattered over the mesh, a
/// share of about p⁵ of the face tests is saved, worth their cost (as much
/// again as the tests) only for p above about 1/2 (measured on the cube:
/// computing them every call cost 17% of a run that certified 7% of moves).
constexpr double CertifiedShareWorthTolerances = 0.5;
/// ... and once every this many calls regardless, to see whether they pay.
constexpr int ToleranceProbeInterval = 8;

/// Visibility walk steps before a point location gives up.
constexpr int WalkLimit = 1 << 20;
} // namespace incremental
} // namespace odt

#endif
