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
}
}
