// The memory check the mesher and the adaptive step run before meshing.
#include "AddressSpaceCap.h"
#include "Common/MemoryBudget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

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
  double limited = 0.0;
  {
    const armtest::AddressSpaceCap cap(200u << 20);
    ASSERT_TRUE(cap.ok());
    limited = arm::availableMemoryBytes();
  }
  EXPECT_LE(limited, 201.0 * (1 << 20));
  EXPECT_GT(limited, 150.0 * (1 << 20));
}
#endif
