// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtTestCheck.h
 * @brief The check helper of the plain C++ tests (core and FEM tiers): prints
 *        each check and counts failures; tests return non-zero from main when
 *        Failures() > 0.
 */
#ifndef odtTestCheck_h
#define odtTestCheck_h

#include <cstdio>

namespace odt
{
namespace test
{

inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool ok, const char* what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what);
  std::fflush(stdout);
  if (!ok)
  {
    ++Failures();
  }
}

} // namespace test
} // namespace odt

#endif
