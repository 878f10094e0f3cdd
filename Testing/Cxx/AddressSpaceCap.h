// A cap on the test process's address space for the scope of one object:
// what the process maps now plus `extraBytes`, the previous limit restored on
// destruction. Linux only (/proc/self/statm); ok() is false where the cap
// could not be set.
#pragma once

#ifdef __linux__
#include <cstddef>
#include <cstdio>
#include <sys/resource.h>
#include <unistd.h>

namespace armtest
{
class AddressSpaceCap
{
public:
  explicit AddressSpaceCap(std::size_t extraBytes)
  {
    long pages = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r"))
    {
      if (std::fscanf(f, "%ld", &pages) != 1)
      {
        pages = 0;
      }
      std::fclose(f);
    }
    if (pages > 0 && getrlimit(RLIMIT_AS, &this->Before) == 0)
    {
      rlimit capped = this->Before;
      capped.rlim_cur = static_cast<rlim_t>(pages) * sysconf(_SC_PAGESIZE) + extraBytes;
      this->Set = setrlimit(RLIMIT_AS, &capped) == 0;
    }
  }
  ~AddressSpaceCap()
  {
    if (this->Set)
    {
      setrlimit(RLIMIT_AS, &this->Before);
    }
  }
  AddressSpaceCap(const AddressSpaceCap&) = delete;
  AddressSpaceCap& operator=(const AddressSpaceCap&) = delete;
  bool ok() const { return this->Set; }

private:
  rlimit Before{};
  bool Set = false;
};
} // namespace armtest
#endif
