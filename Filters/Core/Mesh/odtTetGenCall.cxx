// SPDX-License-Identifier: BSD-3-Clause
// CallTetGen: tetrahedralize() in a forked child, the result through a pipe
// (why: odtTetGenCall.h).
#include "odtTetGenCall.h"
#include "odtTriangulator.h" // TetGenErrorMessage

#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iomanip>
#include <new>
#include <sstream>

#include <fcntl.h>
#include <poll.h>
#include <sys/types.h>
#include <pthread.h>
#include <sys/wait.h>
#include <unistd.h>

namespace odt
{
namespace detail
{
bool TetGenTerminateReplaced(); // odtTetGenTerminate.cxx
/// Runs function(data); false if it called abort() (a failed TetGen assertion).
bool RunCatchingAbort(void (*function)(void*), void* data); // odtTetGenTerminate.cxx
}

double DefaultTetGenTimeLimit(long long items)
{
  return BaseTetGenSeconds + TetGenSecondsPerItem * static_cast<double>(items < 0 ? 0 : items);
}

namespace detail
{
namespace
{

std::atomic<int> InProcessAborts{ 0 };

bool InProcessFromEnvironment()
{
  const char* value = std::getenv("ODT_TETGEN_IN_PROCESS");
  return value && std::strcmp(value, "1") == 0;
}

std::atomic<bool>& InProcessFlag()
{
  static std::atomic<bool> flag{ InProcessFromEnvironment() };
  return flag;
}

/// tetrahedralize() with TetGen's throws turned into a message.
std::string Tetrahedralize(const char* switches, tetgenio& in, tetgenio& out)
{
  std::string copy = switches; // tetrahedralize takes a char*
  try
  {
    tetrahedralize(&copy[0], &in, &out);
  }
  catch (int code)
  {
    return TetGenErrorMessage(code);
  }
  catch (const std::bad_alloc&)
  {
    return TetGenErrorMessage(1);
  }
  catch (const std::exception& e)
  {
    return std::string("TetGen failed: ") + e.what();
  }
  catch (...)
  {
    return "TetGen failed with an unknown exception";
  }
  return {};
}

std::string CallInProcess(const char* switches, tetgenio& in, tetgenio& out, TetGenOutcome& outcome)
{
  if (InProcessAborts.load() >= MaximumInProcessAborts)
  {
    outcome = TetGenOutcome::Failed;
    return "TetGen aborted " + std::to_string(MaximumInProcessAborts) +
      " times in this process (each abort leaks its memory); no further in-process TetGen calls are made";
  }
  struct Call
  {
    const char* switches;
    tetgenio* in;
    tetgenio* out;
    std::string message;
  } call{ switches, &in, &out, {} };
  auto run = [](void* data) {
    Call& c = *static_cast<Call*>(data);
    c.message = Tetrahedralize(c.switches, *c.in, *c.out);
  };
  if (!RunCatchingAbort(run, &call))
  {
    ++InProcessAborts;
    outcome = TetGenOutcome::Crashed;
    return "TetGen aborted on an internal assertion (a nearly degenerate configuration; TetGen's message is on "
           "the standard error)";
  }
  outcome = call.message.empty() ? TetGenOutcome::Ok : TetGenOutcome::Failed;
  return call.message;
}

// ---- The pipe protocol: a header, the message, then the lists it announces.

constexpr std::uint64_t Magic = 0x6f6474746574676eULL; // "odttetgn"

struct Header
{
  std::uint64_t magic = Magic;
  std::int32_t messageLength = 0;
  std::int32_t numberOfPoints = 0;
  std::int32_t numberOfPointMarkers = 0; ///< 0 or numberOfPoints
  std::int32_t numberOfTetrahedra = 0;
  std::int32_t numberOfCorners = 0;
  std::int32_t hasNeighbors = 0;
  std::int32_t numberOfTrifaces = 0;
  std::int32_t hasTrifaceMarkers = 0;
};

/// Moves exactly `bytes` through `io` (read or write on a pipe), again after
/// an interruption; false at the end of the pipe or on an error.
template <typename Io>
bool TransferAll(Io io, std::size_t bytes)
{
  std::size_t done = 0;
  while (done < bytes)
  {
    const ssize_t n = io(done, bytes - done);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

bool WriteAll(int fd, const void* data, std::size_t bytes)
{
  const char* p = static_cast<const char*>(data);
  return TransferAll([&](std::size_t at, std::size_t left) { return write(fd, p + at, left); }, bytes);
}

/// What every child does first: its standard error to the parent, the
/// default signal handlers, no blocked signals, first pick of the OOM killer.
void PrepareChild(int errorFd)
{
  // TetGen's assertion messages go to the parent, which puts them into the
  // call's message instead of the host's terminal.
  if (errorFd >= 0)
  {
    dup2(errorFd, STDERR_FILENO);
  }
  // The host's handlers (crash reporters, the in-process abort guard of
  // another thread) must not run here: a crash ends the child.
  for (int s : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGPIPE })
  {
    std::signal(s, SIG_DFL);
  }
  sigset_t all;
  sigemptyset(&all);
  sigprocmask(SIG_SETMASK, &all, nullptr);
  // Let the OOM killer choose the child before the host (raising one's own
  // score needs no privilege).
  const int oom = open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC);
  if (oom >= 0)
  {
    (void)!write(oom, "1000", 4);
    close(oom);
  }
}

/// The result of one run in the pipe protocol: a header, the message (empty
/// on success), then the lists of `out`.
bool WriteResult(int fd, const std::string& message, const tetgenio& out)
{
  Header h;
  h.messageLength = static_cast<std::int32_t>(message.size());
  if (message.empty())
  {
    h.numberOfPoints = out.pointlist ? out.numberofpoints : 0;
    h.numberOfPointMarkers = out.pointmarkerlist ? h.numberOfPoints : 0;
    h.numberOfTetrahedra = out.tetrahedronlist ? out.numberoftetrahedra : 0;
    h.numberOfCorners = out.numberofcorners;
    h.hasNeighbors = out.neighborlist != nullptr && h.numberOfTetrahedra > 0;
    h.numberOfTrifaces = out.trifacelist ? out.numberoftrifaces : 0;
    h.hasTrifaceMarkers = out.trifacemarkerlist != nullptr && h.numberOfTrifaces > 0;
  }
  const std::size_t tetInts = static_cast<std::size_t>(h.numberOfTetrahedra) * h.numberOfCorners;
  return WriteAll(fd, &h, sizeof h) && WriteAll(fd, message.data(), message.size()) &&
    WriteAll(fd, out.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(h.numberOfPoints)) &&
    WriteAll(fd, out.pointmarkerlist, sizeof(int) * static_cast<std::size_t>(h.numberOfPointMarkers)) &&
    WriteAll(fd, out.tetrahedronlist, sizeof(int) * tetInts) &&
    WriteAll(fd, out.neighborlist, h.hasNeighbors ? sizeof(int) * 4 * h.numberOfTetrahedra : 0) &&
    WriteAll(fd, out.trifacelist, sizeof(int) * 3 * static_cast<std::size_t>(h.numberOfTrifaces)) &&
    WriteAll(fd, out.trifacemarkerlist, h.hasTrifaceMarkers ? sizeof(int) * h.numberOfTrifaces : 0);
}

/// The child: runs TetGen on its copy-on-write view of `in`, writes the
/// result, and ends without running anything of the host.
[[noreturn]] void ChildMain(int fd, int errorFd, const char* switches, tetgenio& in)
{
  PrepareChild(errorFd);
  tetgenio out;
  const std::string message = Tetrahedralize(switches, in, out);
  _exit(WriteResult(fd, message, out) ? 0 : 3);
}

std::size_t ResultSize(const std::vector<char>& bytes);

/// Reads the child's result (and its standard error) until the result pipe
/// ends, within the deadline, polling keepGoing. Returns Ok when the result
/// pipe reached its end.
TetGenOutcome ReadChild(int fd, int errorFd, double seconds, const std::function<bool()>& keepGoing,
  std::vector<char>& bytes, std::string& errors, bool oneResult = false)
{
  using Clock = std::chrono::steady_clock;
  const auto deadline =
    Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  constexpr int PollMilliseconds = 100;     // how often keepGoing is asked
  constexpr std::size_t KeptErrorBytes = 4096; // the tail of TetGen's messages worth keeping
  char buffer[1 << 16];
  for (;;)
  {
    const auto now = Clock::now();
    if (now >= deadline)
    {
      return TetGenOutcome::TimedOut;
    }
    if (keepGoing && !keepGoing())
    {
      return TetGenOutcome::Stopped;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
    pollfd p[2] = { { fd, POLLIN, 0 }, { errorFd, POLLIN, 0 } };
    const int ready = poll(p, errorFd >= 0 ? 2 : 1, static_cast<int>(std::min<long long>(left, PollMilliseconds)));
    if (ready < 0 && errno != EINTR)
    {
      return TetGenOutcome::Crashed;
    }
    if (ready <= 0)
    {
      continue;
    }
    if (errorFd >= 0 && (p[1].revents & (POLLIN | POLLHUP | POLLERR)))
    {
      const ssize_t n = read(errorFd, buffer, sizeof buffer);
      if (n > 0)
      {
        errors.append(buffer, static_cast<std::size_t>(n));
        if (errors.size() > KeptErrorBytes)
        {
          errors.erase(0, errors.size() - KeptErrorBytes);
        }
      }
      else if (n == 0 || (errno != EINTR && errno != EAGAIN))
      {
        errorFd = -1; // closed: poll the result pipe alone
      }
    }
    if (!(p[0].revents & (POLLIN | POLLHUP | POLLERR)))
    {
      continue;
    }
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN))
    {
      continue;
    }
    if (n <= 0)
    {
      // End of the pipe (or an error: judged by the child's status). A
      // worker ends its pipe only by dying.
      return oneResult ? TetGenOutcome::Crashed : TetGenOutcome::Ok;
    }
    bytes.insert(bytes.end(), buffer, buffer + n);
    const std::size_t whole = oneResult ? ResultSize(bytes) : 0;
    if (whole == SIZE_MAX || (whole > 0 && bytes.size() >= whole))
    {
      return TetGenOutcome::Ok; // a result (or garbage: Unpack refuses it)
    }
  }
}

/// The line of TetGen's standard error that says which assertion failed.
std::string AssertionText(const std::string& errors)
{
  const std::size_t at = errors.rfind("Assertion");
  if (at == std::string::npos)
  {
    return {};
  }
  std::size_t begin = errors.rfind('\n', at);
  begin = begin == std::string::npos ? 0 : begin + 1;
  const std::size_t end = errors.find('\n', at);
  std::string line = errors.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  // "prog: /build/tetgen-X/tetgen-1.5.0/tetgen.cxx:7854: void f(...): Assertion `c' failed."
  const std::size_t file = line.find("tetgen.cxx:");
  return file == std::string::npos ? line : line.substr(file);
}

std::string SignalMessage(int signal)
{
  switch (signal)
  {
    case SIGSEGV:
      return "TetGen crashed (segmentation fault) on this configuration";
    case SIGBUS:
      return "TetGen crashed (bus error) on this configuration";
    case SIGFPE:
      return "TetGen crashed (arithmetic exception) on this configuration";
    case SIGABRT:
      return "TetGen aborted on an internal assertion (a nearly degenerate configuration; TetGen's message is on "
             "the standard error)";
    case SIGKILL:
      return "TetGen's process was killed (out of memory?)";
    default:
      return "TetGen's process died of signal " + std::to_string(signal);
  }
}

/// Reads a call's result from its child (ReadChild) within the call's time
/// limit, which `seconds` gets (the limits', else the default for the size
/// of `in`). A result that does not fit in the host is read as nothing
/// (`bytes` empty), which the caller treats as a failure.
TetGenOutcome ReadCallResult(int fd, int errorFd, const tetgenio& in, const TetGenCallLimits& limits,
  bool oneResult, double& seconds, std::vector<char>& bytes, std::string& errors)
{
  const long long items = static_cast<long long>(in.numberofpoints) + in.numberoffacets;
  seconds = limits.seconds > 0.0 ? limits.seconds : DefaultTetGenTimeLimit(items);
  try
  {
    return ReadChild(fd, errorFd, seconds, limits.keepGoing, bytes, errors, oneResult);
  }
  catch (const std::bad_alloc&)
  {
    bytes.clear();
    return TetGenOutcome::Crashed;
  }
}

/// How a call whose child was read to `read` and then waited for (wait
/// status `status`) ended, when that decides it: past the time limit,
/// stopped, or killed by a signal (with TetGen's assertion from `errors`).
/// Empty otherwise (the child exited: its result decides).
std::string EndedByLimitOrSignal(
  TetGenOutcome read, int status, double seconds, const std::string& errors, TetGenOutcome& outcome)
{
  if (read == TetGenOutcome::TimedOut)
  {
    outcome = TetGenOutcome::TimedOut;
    std::ostringstream m;
    m << "TetGen did not finish within " << std::setprecision(3) << seconds << " s on this configuration (stopped)";
    return m.str();
  }
  if (read == TetGenOutcome::Stopped)
  {
    outcome = TetGenOutcome::Stopped;
    return "TetGen was stopped (abort requested)";
  }
  if (WIFSIGNALED(status))
  {
    outcome = TetGenOutcome::Crashed;
    const std::string assertion = AssertionText(errors);
    return WTERMSIG(status) == SIGABRT && !assertion.empty()
      ? "TetGen aborted on an internal assertion (" + assertion + ")"
      : SignalMessage(WTERMSIG(status));
  }
  return {};
}

/// Copies `count` items of T from the byte stream into a new[] array.
template <typename T>
T* TakeArray(const std::vector<char>& bytes, std::size_t& offset, std::size_t count)
{
  if (count == 0)
  {
    return nullptr;
  }
  T* array = new T[count];
  std::memcpy(array, bytes.data() + offset, sizeof(T) * count);
  offset += sizeof(T) * count;
  return array;
}

/// The size of the whole result whose header starts `bytes`: 0 while the
/// header is incomplete, SIZE_MAX when it is not a header.
std::size_t ResultSize(const std::vector<char>& bytes)
{
  Header h;
  if (bytes.size() < sizeof h)
  {
    return 0;
  }
  std::memcpy(&h, bytes.data(), sizeof h);
  if (h.magic != Magic || h.messageLength < 0 || h.numberOfPoints < 0 || h.numberOfTetrahedra < 0 ||
    h.numberOfCorners < 0 || h.numberOfTrifaces < 0 || h.numberOfPointMarkers < 0)
  {
    return SIZE_MAX;
  }
  const std::size_t points = static_cast<std::size_t>(h.numberOfPoints);
  const std::size_t tetInts = static_cast<std::size_t>(h.numberOfTetrahedra) * h.numberOfCorners;
  const std::size_t faces = static_cast<std::size_t>(h.numberOfTrifaces);
  return sizeof h + h.messageLength + sizeof(REAL) * 3 * points +
    sizeof(int) * static_cast<std::size_t>(h.numberOfPointMarkers) + sizeof(int) * tetInts +
    (h.hasNeighbors ? sizeof(int) * 4 * static_cast<std::size_t>(h.numberOfTetrahedra) : 0) +
    sizeof(int) * 3 * faces + (h.hasTrifaceMarkers ? sizeof(int) * faces : 0);
}

/// Fills `out` from the child's bytes; false if they are not a whole result.
bool Unpack(const std::vector<char>& bytes, tetgenio& out, std::string& message)
{
  const std::size_t expected = ResultSize(bytes);
  if (expected == 0 || expected == SIZE_MAX || bytes.size() != expected)
  {
    return false;
  }
  Header h;
  std::memcpy(&h, bytes.data(), sizeof h);
  const std::size_t points = static_cast<std::size_t>(h.numberOfPoints);
  const std::size_t tetInts = static_cast<std::size_t>(h.numberOfTetrahedra) * h.numberOfCorners;
  const std::size_t faces = static_cast<std::size_t>(h.numberOfTrifaces);
  std::size_t offset = sizeof h;
  message.assign(bytes.data() + offset, h.messageLength);
  offset += h.messageLength;
  if (!message.empty())
  {
    return true;
  }
  out.firstnumber = 0;
  out.numberofpoints = h.numberOfPoints;
  out.pointlist = TakeArray<REAL>(bytes, offset, 3 * points);
  out.pointmarkerlist = TakeArray<int>(bytes, offset, static_cast<std::size_t>(h.numberOfPointMarkers));
  out.numberoftetrahedra = h.numberOfTetrahedra;
  out.numberofcorners = h.numberOfCorners;
  out.tetrahedronlist = TakeArray<int>(bytes, offset, tetInts);
  out.neighborlist =
    TakeArray<int>(bytes, offset, h.hasNeighbors ? 4 * static_cast<std::size_t>(h.numberOfTetrahedra) : 0);
  out.numberoftrifaces = h.numberOfTrifaces;
  out.trifacelist = TakeArray<int>(bytes, offset, 3 * faces);
  out.trifacemarkerlist = TakeArray<int>(bytes, offset, h.hasTrifaceMarkers ? faces : 0);
  return true;
}


// ---- The worker: requests in, results out, one at a time.

constexpr std::uint64_t RequestMagic = 0x6f64747265717374ULL; // "odtrqst"

struct RequestHeader
{
  std::uint64_t magic = RequestMagic;
  std::int32_t switchesLength = 0;
  std::int32_t numberOfPoints = 0;
  std::int32_t numberOfTriangles = 0;
  std::int32_t numberOfHoles = 0;
};

/// Reads exactly `bytes` (blocking); false at the end of the pipe or on an error.
bool ReadAll(int fd, void* data, std::size_t bytes)
{
  char* p = static_cast<char*>(data);
  return TransferAll([&](std::size_t at, std::size_t left) { return read(fd, p + at, left); }, bytes);
}

/// Whether `in` is what the worker carries: points, single-triangle facets
/// without holes or markers, hole points, nothing else.
bool WorkerCarries(const tetgenio& in)
{
  if (in.firstnumber != 0 || in.pointattributelist || in.pointmarkerlist || in.facetmarkerlist ||
    in.regionlist || in.tetrahedronlist || in.numberofpointattributes != 0)
  {
    return false;
  }
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    const tetgenio::facet& facet = in.facetlist[f];
    if (facet.numberofpolygons != 1 || facet.numberofholes != 0 || facet.polygonlist[0].numberofvertices != 3)
    {
      return false;
    }
  }
  return true;
}

bool WriteRequest(int fd, const char* switches, const tetgenio& in)
{
  RequestHeader h;
  h.switchesLength = static_cast<std::int32_t>(std::strlen(switches));
  h.numberOfPoints = in.numberofpoints;
  h.numberOfTriangles = in.numberoffacets;
  h.numberOfHoles = in.numberofholes;
  std::vector<int> triangles(3 * static_cast<std::size_t>(in.numberoffacets));
  for (int f = 0; f < in.numberoffacets; ++f)
  {
    std::memcpy(&triangles[3 * f], in.facetlist[f].polygonlist[0].vertexlist, 3 * sizeof(int));
  }
  return WriteAll(fd, &h, sizeof h) && WriteAll(fd, switches, h.switchesLength) &&
    WriteAll(fd, in.pointlist, sizeof(REAL) * 3 * static_cast<std::size_t>(h.numberOfPoints)) &&
    WriteAll(fd, triangles.data(), sizeof(int) * triangles.size()) &&
    WriteAll(fd, in.holelist, sizeof(REAL) * 3 * static_cast<std::size_t>(h.numberOfHoles));
}

/// The worker: a request at a time until the request pipe ends.
[[noreturn]] void WorkerMain(int requestFd, int resultFd, int errorFd)
{
  PrepareChild(errorFd);
  for (;;)
  {
    RequestHeader h;
    if (!ReadAll(requestFd, &h, sizeof h))
    {
      _exit(0); // the owner is done
    }
    if (h.magic != RequestMagic || h.switchesLength < 0 || h.numberOfPoints < 0 || h.numberOfTriangles < 0 ||
      h.numberOfHoles < 0)
    {
      _exit(4);
    }
    std::string switches(static_cast<std::size_t>(h.switchesLength), '\0');
    std::vector<Vec3> points(static_cast<std::size_t>(h.numberOfPoints));
    std::vector<double> coordinates(3 * points.size());
    std::vector<Triangle> triangles(static_cast<std::size_t>(h.numberOfTriangles));
    std::vector<double> holeCoordinates(3 * static_cast<std::size_t>(h.numberOfHoles));
    if (!ReadAll(requestFd, &switches[0], switches.size()) ||
      !ReadAll(requestFd, coordinates.data(), sizeof(double) * coordinates.size()) ||
      !ReadAll(requestFd, triangles.data(), sizeof(int) * 3 * triangles.size()) ||
      !ReadAll(requestFd, holeCoordinates.data(), sizeof(double) * holeCoordinates.size()))
    {
      _exit(4);
    }
    for (std::size_t i = 0; i < points.size(); ++i)
    {
      points[i] = Vec3(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
    }
    std::vector<Vec3> holes(holeCoordinates.size() / 3);
    for (std::size_t i = 0; i < holes.size(); ++i)
    {
      holes[i] = Vec3(holeCoordinates[3 * i], holeCoordinates[3 * i + 1], holeCoordinates[3 * i + 2]);
    }
    tetgenio in, out;
    SetTetGenPoints(in, points);
    SetTetGenFacets(in, triangles, holes);
    const std::string message = Tetrahedralize(switches.c_str(), in, out);
    if (!WriteResult(resultFd, message, out))
    {
      _exit(3);
    }
    if (!message.empty())
    {
      _exit(0); // TetGen threw: what it had allocated is lost; a fresh worker is next
    }
  }
}

} // namespace

TetGenWorker::~TetGenWorker()
{
  this->Stop(false);
}

bool TetGenWorker::Start()
{
  int request[2], result[2], errors[2] = { -1, -1 };
  if (pipe2(request, O_CLOEXEC) != 0)
  {
    return false;
  }
  if (pipe2(result, O_CLOEXEC) != 0)
  {
    close(request[0]);
    close(request[1]);
    return false;
  }
  if (pipe2(errors, O_CLOEXEC) != 0)
  {
    errors[0] = errors[1] = -1;
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(request[1]);
    close(result[0]);
    if (errors[0] >= 0)
    {
      close(errors[0]);
    }
    WorkerMain(request[0], result[1], errors[1]);
  }
  close(request[0]);
  close(result[1]);
  if (errors[1] >= 0)
  {
    close(errors[1]);
  }
  if (pid < 0)
  {
    for (int f : { request[1], result[0], errors[0] })
    {
      if (f >= 0)
      {
        close(f);
      }
    }
    return false;
  }
  this->Pid = pid;
  this->Request = request[1];
  this->Result = result[0];
  this->Errors = errors[0];
  ++this->Starts;
  return true;
}

int TetGenWorker::Stop(bool killIt)
{
  if (this->Pid < 0)
  {
    return 0;
  }
  if (killIt)
  {
    kill(this->Pid, SIGKILL);
  }
  for (int* f : { &this->Request, &this->Result, &this->Errors })
  {
    if (*f >= 0)
    {
      close(*f);
      *f = -1;
    }
  }
  int status = 0;
  while (waitpid(this->Pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  this->Pid = -1;
  return status;
}

std::string TetGenWorker::Call(const char* switches, tetgenio& in, tetgenio& out, const TetGenCallLimits& limits,
  TetGenOutcome& outcome, bool& ran)
{
  ran = false;
  if (!WorkerCarries(in) || (this->Pid < 0 && !this->Start()))
  {
    return {};
  }
  ran = true;
  // A write to a worker that died since its last call would raise SIGPIPE
  // in the host: blocked for the write, and a pending one taken back.
  sigset_t pipeSignal, old;
  sigemptyset(&pipeSignal);
  sigaddset(&pipeSignal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipeSignal, &old);
  bool sent = WriteRequest(this->Request, switches, in);
  if (!sent)
  {
    // Dead: a fresh one, once.
    this->Stop(true);
    sent = this->Start() && WriteRequest(this->Request, switches, in);
  }
  timespec now{ 0, 0 };
  while (sigtimedwait(&pipeSignal, nullptr, &now) > 0)
  {
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  if (!sent)
  {
    this->Stop(true);
    outcome = TetGenOutcome::Crashed;
    return "TetGen's worker process could not be started or written to";
  }
  double seconds = 0.0;
  std::vector<char> bytes;
  std::string errors;
  const TetGenOutcome read =
    ReadCallResult(this->Result, this->Errors, in, limits, true, seconds, bytes, errors);
  std::string message;
  if (read == TetGenOutcome::Ok && Unpack(bytes, out, message))
  {
    outcome = message.empty() ? TetGenOutcome::Ok : TetGenOutcome::Failed;
    if (!message.empty())
    {
      this->Stop(false); // it exits after a TetGen error (see WorkerMain)
    }
    return message;
  }
  const int status = this->Stop(read != TetGenOutcome::Crashed || !bytes.empty());
  const std::string ended = EndedByLimitOrSignal(read, status, seconds, errors, outcome);
  if (!ended.empty())
  {
    return ended;
  }
  outcome = TetGenOutcome::Crashed;
  return "TetGen's worker process failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
    ", " + std::to_string(bytes.size()) + " bytes of result)";
}

namespace
{

/// The isolated call; `forked` is false when no child could be started.
std::string CallInChild(const char* switches, tetgenio& in, tetgenio& out, const TetGenCallLimits& limits,
  TetGenOutcome& outcome, bool& forked)
{
  int fds[2], errorFds[2] = { -1, -1 };
  forked = false;
  if (pipe2(fds, O_CLOEXEC) != 0)
  {
    return {};
  }
  if (pipe2(errorFds, O_CLOEXEC) != 0)
  {
    errorFds[0] = errorFds[1] = -1; // TetGen's messages then go to the host's stderr
  }
  const auto closeAll = [&]() {
    for (int f : { fds[0], fds[1], errorFds[0], errorFds[1] })
    {
      if (f >= 0)
      {
        close(f);
      }
    }
  };
  const pid_t pid = fork();
  if (pid < 0)
  {
    closeAll();
    return {};
  }
  if (pid == 0)
  {
    close(fds[0]);
    if (errorFds[0] >= 0)
    {
      close(errorFds[0]);
    }
    ChildMain(fds[1], errorFds[1], switches, in);
  }
  forked = true;
  close(fds[1]);
  fds[1] = -1;
  if (errorFds[1] >= 0)
  {
    close(errorFds[1]);
    errorFds[1] = -1;
  }
  double seconds = 0.0;
  std::vector<char> bytes;
  std::string errors;
  const TetGenOutcome read = ReadCallResult(fds[0], errorFds[0], in, limits, false, seconds, bytes, errors);
  if (read != TetGenOutcome::Ok)
  {
    kill(pid, SIGKILL);
  }
  closeAll();
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  const std::string ended = EndedByLimitOrSignal(read, status, seconds, errors, outcome);
  if (!ended.empty())
  {
    return ended;
  }
  std::string message;
  if (read != TetGenOutcome::Ok || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !Unpack(bytes, out, message))
  {
    outcome = TetGenOutcome::Crashed;
    return bytes.empty() && read == TetGenOutcome::Ok && WIFEXITED(status) && WEXITSTATUS(status) == 0
      ? "TetGen's process returned nothing"
      : "TetGen's process failed (exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
        ", " + std::to_string(bytes.size()) + " bytes of result)";
  }
  outcome = message.empty() ? TetGenOutcome::Ok : TetGenOutcome::Failed;
  return message;
}

} // namespace

bool GetTetGenInProcess()
{
  return InProcessFlag().load();
}

void SetTetGenInProcess(bool inProcess)
{
  InProcessFlag().store(inProcess);
}

std::string CallTetGen(
  const char* switches, tetgenio& in, tetgenio& out, const TetGenCallLimits& limits, TetGenOutcome* outcome)
{
  // Links the terminatetetgen() replacement, without which any TetGen error
  // is a crash (see odtTetGenTerminate.cxx).
  static const bool replaced = TetGenTerminateReplaced();
  (void)replaced;
  TetGenOutcome how = TetGenOutcome::Failed;
  std::string message;
  bool forked = false;
  if (!GetTetGenInProcess() && limits.worker)
  {
    message = limits.worker->Call(switches, in, out, limits, how, forked);
  }
  if (!GetTetGenInProcess() && !forked)
  {
    message = CallInChild(switches, in, out, limits, how, forked);
  }
  if (!forked)
  {
    message = CallInProcess(switches, in, out, how);
  }
  if (outcome)
  {
    *outcome = how;
  }
  return message;
}

void SetTetGenPoints(tetgenio& in, const std::vector<Vec3>& points)
{
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = points[i][k];
    }
  }
}

} // namespace detail

std::string TetGenErrorMessage(int code)
{
  switch (code)
  {
    case 1:
      return "TetGen ran out of memory";
    case 2:
      return "TetGen internal error";
    case 3:
      return "TetGen detected a self-intersection of the boundary surface";
    case 4:
      return "TetGen detected a very small input feature (nearly degenerate boundary)";
    case 5:
      return "TetGen detected two very close boundary facets";
    case 10:
      return "TetGen detected an input error in the boundary surface";
    default:
      return "TetGen failed with code " + std::to_string(code);
  }
}

} // namespace odt
