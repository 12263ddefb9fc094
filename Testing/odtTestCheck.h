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
#include <cstdlib>
#include <cstring>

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

// The reduced mode of the sanitizer tier (scripts/check-sanitizers.sh sets
// ODT_TEST_REDUCED=1): the heavy tests run the same checks on fewer points,
// seeds and cases, so every code path still runs under ASan and UBSan in a
// few minutes. True when the variable is set and not "0"; read once.
inline bool Reduced()
{
  static const bool reduced = []
  {
    const char* value = std::getenv("ODT_TEST_REDUCED");
    return value != nullptr && *value != '\0' && std::strcmp(value, "0") != 0;
  }();
  return reduced;
}

} // namespace test
} // namespace odt

#endif
