// SPDX-License-Identifier: BSD-3-Clause
#include "odtVisitor.h"

namespace odt
{

const char* ToString(StopReason reason)
{
  switch (reason)
  {
    case StopReason::Converged:
      return "converged";
    case StopReason::IterationLimit:
      return "iteration limit";
    case StopReason::Aborted:
      return "aborted";
    case StopReason::Stalled:
      return "line search stalled";
    case StopReason::Failed:
      return "failed";
  }
  return "unknown";
}

} // namespace odt
