// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTetGenCall.h
 * @brief Private to the core: the one way the core calls TetGen.
 *
 * TetGen 1.5 can take its host down in four ways, all seen on valid or
 * nearly valid input: its terminatetetgen() double-frees (replaced in
 * odtTetGenTerminate.cxx so that it throws instead), Debian's build keeps
 * its assert()s (abort()), it dereferences freed or null memory on some
 * configurations (SIGSEGV in removevertexbyflips/lawsonflip3d on a
 * Schönhardt prism), and it can loop for minutes (suppresssteinerpoints with
 * 10,000 points in that prism). No signal handler can make the last two
 * safe in-process: after a SIGSEGV the heap may be corrupt, and a hang can
 * only be interrupted by a signal that may land inside malloc (whose lock is
 * then never released).
 *
 * So CallTetGen runs tetrahedralize() in a forked child process and reads
 * the result back through a pipe:
 *  - a crash, an abort, or an exception only ends the child: the call fails
 *    with a message naming the signal;
 *  - the parent waits with a time limit and polls `keepGoing`: on expiry or
 *    on an abort request the child is killed (SIGKILL), so the call is
 *    time-bounded and interruptible;
 *  - whatever TetGen leaks or corrupts dies with the child: the host's
 *    memory is untouched (the leak of an aborted call is bounded by zero);
 *  - the child asks the kernel's OOM killer to pick it first
 *    (oom_score_adj 1000), so a TetGen that eats the machine's memory is
 *    killed before the host.
 * Why not signal guards: see above. Why not a persistent worker: a worker
 * forked once keeps a copy-on-write snapshot of the host's memory for its
 * whole life, up to doubling a large host's footprint; a child per call
 * lives only while the host waits for it. The cost is one fork per call:
 * its page-table copy is proportional to the host's resident memory
 * (measured in Testing/Benchmarks/odt_tetgen_isolation_benchmark.cxx and in
 * the README), small against a TetGen run of the same size.
 *
 * The child runs only TetGen: no locks of other threads are needed (glibc
 * and the sanitizers' allocators are fork-safe), it ends with _exit()
 * (no atexit handler or destructor of the host runs twice), and TetGen is
 * called quiet (Q), so it writes nothing but an assertion's message.
 *
 * When fork() fails (process limit, strict overcommit) or the environment
 * variable ODT_TETGEN_IN_PROCESS is set to 1 (debugging TetGen in gdb), the
 * call runs in-process: TetGen's throws and aborts are still caught (a
 * SIGABRT handler installed for the call), its crashes and hangs are not,
 * and the memory of each caught abort is leaked; after
 * MaximumInProcessAborts such aborts further in-process calls are refused.
 */
#ifndef odtTetGenCall_h
#define odtTetGenCall_h

#include "odtTriangulator.h"
#include "odtTypes.h"

#include <functional>
#include <string>
#include <vector>

class tetgenio;

namespace odt
{

/// How one guarded TetGen call ended.
enum class TetGenOutcome
{
  Ok,
  Failed,   ///< TetGen reported an error (thrown from terminatetetgen)
  Crashed,  ///< the child died of a signal (SIGSEGV, SIGABRT from an assert, ...)
  TimedOut, ///< killed at the time limit
  Stopped   ///< killed because keepGoing returned false
};

namespace detail
{
class TetGenWorker;
}

/// Limits of one guarded TetGen call.
struct TetGenCallLimits
{
  /// Wall-clock limit in seconds; 0 (default) = DefaultTetGenTimeLimit of
  /// the input's size. Must be >= 0.
  double seconds = 0.0;
  /// Polled about ten times a second while TetGen runs (not in-process);
  /// false stops the call (TetGenOutcome::Stopped).
  std::function<bool()> keepGoing;
  /// A worker process to run the call in (see TetGenWorker) instead of a
  /// child forked for it; null (default): a child per call.
  detail::TetGenWorker* worker = nullptr;
};

/**
 * The automatic time limit for a TetGen run on `items` points plus facets:
 * BaseTetGenSeconds + TetGenSecondsPerItem × items. One constrained Delaunay
 * tetrahedralisation of 156,000 points takes 1.5 s here and a plain Delaunay
 * of 450,000 points 6.6 s (docs/benchmarks.md), about 1e-5 s per point; the
 * samples of a thin slab's sizing field took 5.6e-5 s per point on this
 * machine under a load of 5 on its 2 cores. The limit is twenty times the
 * first, plus a floor for small inputs.
 */
double DefaultTetGenTimeLimit(long long items);
constexpr double BaseTetGenSeconds = 10.0;
constexpr double TetGenSecondsPerItem = 2e-4;

/// In-process calls whose abort was caught (and whose memory was leaked)
/// before further in-process calls are refused: about 3.4 MB each (measured
/// on the calls that abort), so at most about 70 MB.
constexpr int MaximumInProcessAborts = 20;

namespace detail
{

/**
 * tetrahedralize(switches, &in, &out), isolated as described above. Returns
 * an empty string on success, otherwise why not; `outcome` (if not null)
 * says how it ended. On success `out` holds TetGen's point, tetrahedron,
 * neighbour and face lists (those the switches asked for).
 */
std::string CallTetGen(const char* switches, tetgenio& in, tetgenio& out, const TetGenCallLimits& limits = {},
  TetGenOutcome* outcome = nullptr);

/**
 * A child process kept for a series of small TetGen calls, the same
 * isolation as a child per call (its crash, abort, hang or leak ends only
 * the worker, which the next call starts again) without a fork per call.
 *
 * Why: the incremental triangulator re-triangulates small regions (tens of
 * points) locally, up to thousands of times per run on a scan's kept
 * boundary. A fork of the host costs a copy of its page tables and then the
 * copy-on-write faults of every page the host writes next: about 4 ms per
 * call for a 100 MB host, 20 times TetGen's own time on such a region, and
 * 7 in 8 of the whole run on the elephant (the odtTetGenCall.h comment).
 * A worker forks once. Its copy-on-write snapshot (the reason against one
 * worker for the host's whole life) is bounded by its owner: it lives only
 * as long as the object that holds it (one meshing run), and it is started
 * at that object's first call.
 *
 * Only the input that SetTetGenPoints and SetTetGenFacets make (points,
 * single-triangle facets, hole points) goes through the worker; other input
 * takes a child of its own. Not thread-safe: one caller at a time.
 */
class TetGenWorker
{
public:
  TetGenWorker() = default;
  ~TetGenWorker();
  TetGenWorker(const TetGenWorker&) = delete;
  TetGenWorker& operator=(const TetGenWorker&) = delete;

  /// CallTetGen through the worker (started if it is not running); `ran` is
  /// false when it could not be used (no fork, or input it does not carry):
  /// then nothing was done.
  std::string Call(const char* switches, tetgenio& in, tetgenio& out, const TetGenCallLimits& limits,
    TetGenOutcome& outcome, bool& ran);
  /// Processes started so far (the first, then one after each crash, time
  /// limit, stop or TetGen error).
  int GetStarts() const { return this->Starts; }

private:
  int Pid = -1;
  int Request = -1; ///< our end of the request pipe
  int Result = -1;  ///< our end of the result pipe
  int Errors = -1;  ///< our end of its standard error
  int Starts = 0;
  bool Start();
  /// Ends the worker: SIGKILL when `kill`, else the end of its request pipe.
  /// Returns its wait status.
  int Stop(bool kill);
};

/// Sets the (0-based) point list of `in` to `points`.
void SetTetGenPoints(tetgenio& in, const std::vector<Vec3>& points);

/// Whether CallTetGen forks (the default) or runs in-process; for tests and
/// the isolation benchmark. Initially false unless ODT_TETGEN_IN_PROCESS=1.
bool GetTetGenInProcess();
void SetTetGenInProcess(bool inProcess);

/**
 * The one setup of the piecewise linear complex every constrained TetGen
 * call of the core uses: one facet per boundary triangle (0-based point
 * indices) and one hole point inside each cavity, whose region TetGen then
 * removes (without them a cavity is filled with tets like the material).
 */
void SetTetGenFacets(tetgenio& in, const std::vector<Triangle>& triangles, const std::vector<Vec3>& holes);

/**
 * TetGen run with `switches` on the PLC `plc` (any switches with p, e.g.
 * "pq1.414Q" for a quality mesh, as peers and tests make input meshes for
 * the mesh optimiser): `mesh` gets TetGen's points (the PLC's first, then
 * TetGen's) and its tets, positively oriented. Empty on success, else
 * TetGen's failure.
 */
std::string TetGenMesh(const char* switches, const SurfaceMesh& plc, TetMesh& mesh);

/**
 * TetGen's constrained Delaunay tetrahedralisation (-pYQ) of `points` with
 * the PLC `triangles`, through CallTetGen (with `limits`), with the checks
 * every caller needs: a dropped, renumbered or unused point (index >=
 * numberOfBoundaryPoints) gives PointRejected, a TetGen error, crash or time
 * out Failed, a stop by limits.keepGoing Stopped. Tets are positively
 * oriented. With `neighbours`, also TetGen's neighbour list (switch n: entry
 * 4t + f is the tet across the face opposite vertex f of tet t, −1 on the
 * boundary), permuted with the tets' vertices. The clearance check of
 * TetGenTriangulator is the caller's. `holes`: one point inside each
 * cavity (SetTetGenFacets).
 */
TriangulationResult TetGenConstrainedDelaunay(const std::vector<Vec3>& points, const std::vector<Triangle>& triangles,
  int numberOfBoundaryPoints, std::vector<int>* neighbours, const std::vector<Vec3>& holes = {}, const TetGenCallLimits& limits = {});

} // namespace detail
} // namespace odt

#endif
