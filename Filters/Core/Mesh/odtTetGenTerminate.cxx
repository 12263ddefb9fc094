// SPDX-License-Identifier: BSD-3-Clause
// A replacement for TetGen 1.5's terminatetetgen().
//
// TetGen 1.5.0's terminatetetgen(m, code) (an inline function of tetgen.h,
// emitted as a weak symbol in Debian's libtet and called through the PLT)
// frees the mesh's memory pools and then, in library mode, throws `code`.
// The tetgenmesh it freed lives on tetrahedralize()'s stack, so while the
// exception unwinds its destructor frees the same pools again: a double free
// that crashes the host application before any catch can run. Every TetGen
// error in a library call is therefore a crash (reproduced in
// Testing/Core/TestTriangulator with a self-intersecting boundary).
//
// This strong definition takes precedence over the library's weak one (the
// dynamic linker finds it first: this library comes before libtet in the
// lookup order of every program and plugin using it). It throws without
// freeing; the destructor then frees the pools once. This file must not
// include tetgen.h, where the inline definition lives.

//
// It also holds the guard against TetGen's assertions: Debian builds libtet
// with assert() enabled, and a few inputs (nearly degenerate boundaries)
// make an internal assertion fail, which calls abort() and would kill the
// host application (ParaView) with it. RunCatchingAbort() turns that abort
// into a failed call: a SIGABRT handler, installed only for the duration of
// the call, jumps back out of abort(). The TetGen objects of the aborted
// call are leaked (their destructors are skipped), which is the price of
// keeping the host alive.

#include <csetjmp>
#include <csignal>

class tetgenmesh;

__attribute__((visibility("default"))) void terminatetetgen(tetgenmesh*, int code)
{
  throw code;
}

namespace odt
{
namespace detail
{
/// Referenced from odtTriangulator.cxx so that this object file is always
/// linked from the static core library.
bool TetGenTerminateReplaced()
{
  return true;
}

namespace
{
thread_local sigjmp_buf* AbortJump = nullptr;

extern "C" void OnAbort(int signal)
{
  if (AbortJump)
  {
    siglongjmp(*AbortJump, 1);
  }
  // Not ours: let the default action end the process, as abort() intends.
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}
}

bool RunCatchingAbort(void (*function)(void*), void* data)
{
  struct sigaction ours = {}, previous = {};
  ours.sa_handler = OnAbort;
  sigemptyset(&ours.sa_mask);
  sigaction(SIGABRT, &ours, &previous);
  sigjmp_buf jump;
  sigjmp_buf* const outer = AbortJump;
  bool completed = false;
  if (sigsetjmp(jump, 1) == 0)
  {
    AbortJump = &jump;
    function(data);
    completed = true;
  }
  AbortJump = outer;
  sigaction(SIGABRT, &previous, nullptr);
  return completed;
}
}
}
