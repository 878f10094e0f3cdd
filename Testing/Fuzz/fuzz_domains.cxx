// The fuzz driver: meshes random valid and bad inputs from a seed, prints a
// summary, and keeps each failing case as a file that --replay runs again.
//   fuzz_domains [--seed S] [--count N] [--bad-count M] [--out DIR] [--verbose]
//   fuzz_domains --replay FILE...
#include "FuzzCases.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <sys/stat.h>

int main(int argc, char** argv)
{
  std::uint64_t seed = 1;
  long count = 200;
  long badCount = -1;
  std::string out;
  bool verbose = false;
  std::vector<std::string> replay;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seed")
    {
      seed = std::strtoull(value(), nullptr, 10);
    }
    else if (a == "--count")
    {
      count = std::strtol(value(), nullptr, 10);
    }
    else if (a == "--bad-count")
    {
      badCount = std::strtol(value(), nullptr, 10);
    }
    else if (a == "--out")
    {
      out = value();
    }
    else if (a == "--verbose")
    {
      verbose = true;
    }
    else if (a == "--replay")
    {
      while (i + 1 < argc)
      {
        replay.push_back(argv[++i]);
      }
    }
    else
    {
      std::fprintf(stderr,
        "usage: fuzz_domains [--seed S] [--count N] [--bad-count M] [--out DIR] [--verbose]\n"
        "       fuzz_domains --replay FILE...\n");
      return 2;
    }
  }
  int failures = 0;
  if (!replay.empty())
  {
    for (const auto& path : replay)
    {
      armfuzz::ValidCase v;
      armfuzz::BadCase b;
      bool isValid = false;
      std::string error;
      if (!armfuzz::readCase(path, v, b, isValid, error))
      {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 2;
      }
      const armfuzz::ValidOutcome r = isValid ? armfuzz::runValidCase(v) : armfuzz::ValidOutcome{};
      const std::string failure = isValid ? r.Failure + r.UnwarnedMiss : armfuzz::runBadCase(b);
      std::printf("%s (%s): %s\n", path.c_str(), isValid ? v.Kind.c_str() : b.Kind.c_str(),
        failure.empty() ? "passes" : failure.c_str());
      failures += failure.empty() ? 0 : 1;
    }
    return failures == 0 ? 0 : 1;
  }
  if (badCount < 0)
  {
    badCount = count / 2;
  }
  if (!out.empty())
  {
    mkdir(out.c_str(), 0755);
  }
  long missed = 0;
  long missedUnwarned = 0;
  long missedFar = 0; // worst triangle more than 1 size from a sharp corner
  long warned = 0;
  std::size_t triangles = 0;
  std::map<std::string, int> failedKinds;
  for (long k = 0; k < count; ++k)
  {
    const std::uint64_t s = seed + static_cast<std::uint64_t>(k);
    const armfuzz::ValidCase c = armfuzz::randomValidCase(s);
    const armfuzz::ValidOutcome r = armfuzz::runValidCase(c);
    triangles += r.Triangles;
    warned += r.Warned ? 1 : 0;
    if (r.MissedBar)
    {
      ++missed;
      missedUnwarned += r.Warned ? 0 : 1;
      missedFar += r.SizesFromSharpCorner > 1.0 ? 1 : 0;
    }
    const std::string failure = r.Failure + r.UnwarnedMiss;
    if (verbose)
    {
      std::printf("valid %llu %s: %zu triangles, shortfall %.2f, %.1f sizes from a sharp corner%s%s\n",
        static_cast<unsigned long long>(s), c.Kind.c_str(), r.Triangles, r.Shortfall,
        r.SizesFromSharpCorner, r.Warned ? ", warned" : "", failure.empty() ? "" : " FAILS");
    }
    if (!failure.empty())
    {
      ++failures;
      ++failedKinds[c.Kind.substr(0, c.Kind.find_first_of("+@"))];
      std::printf("valid seed %llu (%s): %s\n", static_cast<unsigned long long>(s), c.Kind.c_str(),
        failure.c_str());
      if (!out.empty())
      {
        armfuzz::writeValidCase(c, out + "/valid-" + std::to_string(s) + ".case");
      }
    }
  }
  for (long k = 0; k < badCount; ++k)
  {
    const std::uint64_t s = seed + static_cast<std::uint64_t>(k);
    const armfuzz::BadCase c = armfuzz::randomBadCase(s);
    const std::string failure = armfuzz::runBadCase(c);
    if (!failure.empty())
    {
      ++failures;
      ++failedKinds["bad:" + c.Kind.substr(0, c.Kind.find('('))];
      std::printf("bad seed %llu (%s): %s\n", static_cast<unsigned long long>(s), c.Kind.c_str(),
        failure.c_str());
      if (!out.empty())
      {
        armfuzz::writeBadCase(c, out + "/bad-" + std::to_string(s) + ".case");
      }
    }
  }
  std::printf("%ld valid cases (%zu triangles, %ld warned): %ld miss the angle bar, %ld of them "
              "without a warning, %ld of them more than a size from a sharp corner; %ld bad cases; "
              "%d failures\n",
    count, triangles, warned, missed, missedUnwarned, missedFar, badCount, failures);
  for (const auto& [kind, n] : failedKinds)
  {
    std::printf("  %s: %d\n", kind.c_str(), n);
  }
  return failures == 0 ? 0 : 1;
}
