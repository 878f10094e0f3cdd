// The memory check the mesher and the adaptive step run before meshing.
#include "Common/MemoryBudget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#ifdef __linux__
#include <sys/resource.h>
#endif

TEST(MemoryBudget, RefusesWhatCannotFitAndSaysByHowMuchTheSizesMustGrow)
{
  // 1e9 triangles at 120 bytes need 120 GB; in 1 GB the sizes must grow by
  // sqrt(120) = 10.95, so 11 times.
  const std::string refusal = arm::meshMemoryRefusal(1e9, 1e9, "the sizes");
  EXPECT_NE(refusal.find("1e+09 triangles"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("120 GB"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("the sizes at least 11 times larger"), std::string::npos) << refusal;
  EXPECT_TRUE(arm::meshMemoryRefusal(1e6, 1e9, "the sizes").empty());
  EXPECT_TRUE(arm::meshMemoryRefusal(1e6, HUGE_VAL, "the sizes").empty());
}

TEST(MemoryBudget, WarnsAboveFiftyMillionTriangles)
{
  EXPECT_TRUE(arm::largeMeshWarning(4e7, 1e12).empty());
  const std::string warning = arm::largeMeshWarning(1e8, 1e12);
  EXPECT_NE(warning.find("about 1e+08 triangles"), std::string::npos) << warning;
  EXPECT_NE(warning.find("12 GB"), std::string::npos) << warning;
}

#ifdef __linux__
// The address-space limit counts: under a limit 200 MB above what the
// process maps, at most 200 MB are available.
TEST(MemoryBudget, AvailableMemoryHonoursTheAddressSpaceLimit)
{
  const double unlimited = arm::availableMemoryBytes();
  EXPECT_GT(unlimited, 0.0);
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_AS, &before), 0);
  long pages = 0;
  if (std::FILE* f = std::fopen("/proc/self/statm", "r"))
  {
    if (std::fscanf(f, "%ld", &pages) != 1)
    {
      pages = 0;
    }
    std::fclose(f);
  }
  ASSERT_GT(pages, 0);
  rlimit capped = before;
  capped.rlim_cur = static_cast<rlim_t>(pages) * 4096 + (200u << 20);
  ASSERT_EQ(setrlimit(RLIMIT_AS, &capped), 0);
  const double limited = arm::availableMemoryBytes();
  ASSERT_EQ(setrlimit(RLIMIT_AS, &before), 0);
  EXPECT_LE(limited, 201.0 * (1 << 20));
  EXPECT_GT(limited, 150.0 * (1 << 20));
}
#endif
