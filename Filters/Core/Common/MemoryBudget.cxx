#include "Common/MemoryBudget.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#define ARM_HAVE_RLIMIT 1
#endif

namespace arm
{
namespace
{
// The first number after `key` in the file (bytes, scaled by `unit`), or -1.
double numberIn(const char* path, const std::string& key, double unit)
{
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, key.size(), key) == 0)
    {
      std::istringstream rest(line.substr(key.size()));
      double value = -1.0;
      return rest >> value ? value * unit : -1.0;
    }
  }
  return -1.0;
}

// The whole of a one-number file ("max" or unreadable: -1).
double fileNumber(const char* path)
{
  std::ifstream in(path);
  double value = -1.0;
  return in >> value ? value : -1.0;
}

std::string gigabytes(double bytes)
{
  std::ostringstream out;
  out.precision(bytes < 1e9 ? 2 : 3);
  out << bytes / 1e9 << " GB";
  return out.str();
}

std::string count(double n)
{
  std::ostringstream out;
  out.precision(2);
  out << n;
  return out.str();
}
} // namespace

double availableMemoryBytes()
{
  double available = HUGE_VAL;
  const double system = numberIn("/proc/meminfo", "MemAvailable:", 1024.0);
  if (system > 0.0)
  {
    available = system;
  }
  const double cgroupMax = fileNumber("/sys/fs/cgroup/memory.max");
  const double cgroupUsed = fileNumber("/sys/fs/cgroup/memory.current");
  if (cgroupMax > 0.0 && cgroupUsed >= 0.0)
  {
    available = std::min(available, std::max(0.0, cgroupMax - cgroupUsed));
  }
#ifdef ARM_HAVE_RLIMIT
  const double vmSize = numberIn("/proc/self/status", "VmSize:", 1024.0);
  const double vmData = numberIn("/proc/self/status", "VmData:", 1024.0);
  for (int resource : { RLIMIT_AS, RLIMIT_DATA })
  {
    rlimit limit{};
    if (getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    {
      const double used = resource == RLIMIT_AS ? vmSize : vmData;
      available = std::min(available, std::max(0.0, double(limit.rlim_cur) - std::max(0.0, used)));
    }
  }
#endif
  return available;
}

std::string meshMemoryRefusal(double triangles, double available, const std::string& what)
{
  const double needed = triangles * MeshBytesPerTriangle;
  if (!(needed > available))
  {
    return {};
  }
  // The count goes as 1 / h^2: sizes f times larger need f^2 times less.
  const double factor = std::sqrt(needed / std::max(available, 1.0));
  std::ostringstream msg;
  msg << "the mesh would have at least " << count(triangles) << " triangles and need about "
      << gigabytes(needed) << " of memory, where " << gigabytes(available)
      << " are available: make " << what << " at least ";
  if (factor >= 10.0)
  {
    msg << std::llround(std::ceil(factor));
  }
  else
  {
    msg << std::ceil(factor * 10.0) / 10.0;
  }
  msg << " times larger";
  return msg.str();
}

std::string largeMeshWarning(double triangles, double available)
{
  if (!(triangles > LargeMeshTriangles))
  {
    return {};
  }
  std::ostringstream msg;
  msg << "a large mesh: about " << count(triangles) << " triangles, which need about "
      << gigabytes(triangles * MeshBytesPerTriangle) << " of memory";
  if (std::isfinite(available))
  {
    msg << " of the " << gigabytes(available) << " available";
  }
  return msg.str();
}

} // namespace arm
