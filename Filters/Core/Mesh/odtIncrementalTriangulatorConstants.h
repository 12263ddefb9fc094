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
/// ... an interval that doubles after each probe that did not pay, up to this.
constexpr int MaximumToleranceProbeInterval = 64;

/// Time limit of a local TetGen re-triangulation (a region of tens of
/// points takes milliseconds): RegionTetGenSeconds + RegionTetGenSecondsPerPoint
/// per point. TetGen can loop on a small region (a Schönhardt prism's, in
/// suppresssteinerpoints) as on a whole mesh.
constexpr double RegionTetGenSeconds = 1.0;
constexpr double RegionTetGenSecondsPerPoint = 1e-3;
/// Local re-triangulations that ran into their time limit after which the
/// triangulator stops trying them (the faces they were for are kept as
/// stuck, or the call falls back to a rebuild): each costs the whole limit.
constexpr int MaximumRegionTimeouts = 2;

/// Rebuilds because a local repair failed after which the triangulator
/// gives up on relocation for the rest of its life: every later call is a
/// TetGen CDT of all points, taken as it is (as the TetGen triangulator
/// does). On inputs where TetGen's CDT is far from Delaunay and no flip or
/// local re-triangulation fixes it (a Schönhardt prism: 439 such rebuilds
/// and 23,000 region calls in 92 L-BFGS iterations, 150 s), that is the
/// cheaper path; the cube and the Data/ shapes have none.
constexpr long MaximumFailedRepairRebuilds = 16;

/// Tets per chunk of the parallel test loops (fixed: the results do not
/// depend on the number of threads).
constexpr int TestGrain = 1024;
/// Tets per chunk of the parallel scans over all tets (TetsOf).
constexpr int ScanGrain = 8192;

} // namespace incremental
} // namespace odt

#endif
