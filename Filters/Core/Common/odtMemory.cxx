// SPDX-License-Identifier: BSD-3-Clause
#include "odtMemory.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace odt
{
namespace
{

/// The first number after `key` in /proc/meminfo, in bytes (it is in kB); 0 if absent.
double MemInfo(const std::string& key)
{
  std::ifstream in("/proc/meminfo");
  std::string name;
  double value = 0.0;
  std::string unit;
  while (in >> name >> value)
  {
    std::getline(in, unit);
    if (name == key + ":")
    {
      return value * 1024.0;
    }
  }
  return 0.0;
}

/// What the cgroup (v2) still allows: memory.max − memory.current; 0 if unlimited or unknown.
double CgroupRemaining()
{
  std::ifstream maxFile("/sys/fs/cgroup/memory.max"), currentFile("/sys/fs/cgroup/memory.current");
  std::string max;
  double current = 0.0;
  if (!(maxFile >> max) || max == "max" || !(currentFile >> current))
  {
    return 0.0;
  }
  const double limit = std::strtod(max.c_str(), nullptr);
  return limit > current ? limit - current : 1.0;
}

std::string Megabytes(double bytes)
{
  std::ostringstream s;
  s << std::llround(bytes / (1024.0 * 1024.0)) << " MB";
  return s.str();
}

} // namespace

double AvailableMemoryBytes()
{
  const double available = MemInfo("MemAvailable");
  const double cgroup = CgroupRemaining();
  if (available > 0.0 && cgroup > 0.0)
  {
    return std::min(available, cgroup);
  }
  return std::max(available, cgroup);
}

double EstimateMesherMemory(double boundaryPoints, double interiorPoints)
{
  return FixedBytes + MesherBytesPerPoint * (std::max(0.0, boundaryPoints) + std::max(0.0, interiorPoints));
}

double EstimateRemesherMemory(double surfacePoints)
{
  return FixedBytes + RemesherBytesPerPoint * std::max(0.0, surfacePoints);
}

double EstimateSizingFieldMemory(double samples, double gridNodes)
{
  return FixedBytes + SizingBytesPerSample * std::max(0.0, samples) + SizingBytesPerNode * std::max(0.0, gridNodes);
}

std::string CheckMemory(double estimateBytes, double maximumMemoryMB, const std::string& what)
{
  const bool automatic = !(maximumMemoryMB > 0.0);
  const double limit = automatic ? AvailableMemoryBytes() : maximumMemoryMB * 1024.0 * 1024.0;
  if (!(limit > 0.0) || estimateBytes <= limit)
  {
    return {};
  }
  return what + " needs about " + Megabytes(estimateBytes) + " of memory, more than " +
    (automatic ? "the " + Megabytes(limit) + " available" : "MaximumMemory (" + Megabytes(limit) + ")") +
    ": ask for less, or raise MaximumMemory";
}

} // namespace odt
