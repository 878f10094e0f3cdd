// A bounded sample of the fuzz driver's cases (Testing/Fuzz/run_fuzz.sh runs
// any count from any seed): every random valid domain must give a valid mesh,
// checked exactly, that meets the angle bar or carries a warning (and, among
// the domains the default mesher can resolve, 99% meet it away from sharp
// corners), and every bad input an error and no triangles.
#include "FuzzCases.h"

#include <gtest/gtest.h>

#include <cstdlib>

namespace
{
// ARM_FUZZ_SEED and ARM_FUZZ_CASES move or widen the sample.
std::uint64_t firstSeed()
{
  const char* s = std::getenv("ARM_FUZZ_SEED");
  return s ? std::strtoull(s, nullptr, 10) : 1;
}

long caseCount(long fallback)
{
  const char* s = std::getenv("ARM_FUZZ_CASES");
  return s ? std::strtol(s, nullptr, 10) : fallback;
}
} // namespace

TEST(FuzzSample, RandomValidDomainsGiveValidMeshesThatMeetTheAngleBarOrWarn)
{
  int failures = 0;
  long missed = 0;
  // Domains the default mesher can resolve (not the channels, whose gaps are
  // below 1/100 of the size, nor the front alone): at most 1% of them may
  // miss the bar more than a size from a sharp corner.
  long resolvable = 0, resolvableMissed = 0;
  const long n = caseCount(300);
  for (long k = 0; k < n && failures < 10; ++k)
  {
    const std::uint64_t seed = firstSeed() + static_cast<std::uint64_t>(k);
    const armfuzz::ValidCase c = armfuzz::randomValidCase(seed);
    const armfuzz::ValidOutcome r = armfuzz::runValidCase(c);
    missed += r.MissedBar ? 1 : 0;
    if (c.Kind.rfind("channel", 0) != 0 && c.Kind.find("front-alone") == std::string::npos)
    {
      ++resolvable;
      resolvableMissed += r.MissedBar && r.SizesFromSharpCorner > 1.0 ? 1 : 0;
    }
    if (!r.Failure.empty())
    {
      ++failures;
      ADD_FAILURE() << "valid seed " << seed << " (" << c.Kind << "): " << r.Failure;
    }
    if (!r.UnwarnedMiss.empty())
    {
      ++failures;
      ADD_FAILURE() << "valid seed " << seed << " (" << c.Kind << "): " << r.UnwarnedMiss;
    }
  }
  RecordProperty("MissedAngleBar", static_cast<int>(missed));
  EXPECT_GT(resolvable, n / 3);
  EXPECT_LE(100 * resolvableMissed, resolvable) << resolvableMissed << " of " << resolvable;
}

TEST(FuzzSample, RandomBadInputsGiveAnErrorAndNoTriangles)
{
  int failures = 0;
  const long n = caseCount(300);
  for (long k = 0; k < n && failures < 10; ++k)
  {
    const std::uint64_t seed = firstSeed() + static_cast<std::uint64_t>(k);
    const armfuzz::BadCase c = armfuzz::randomBadCase(seed);
    const std::string failure = armfuzz::runBadCase(c);
    if (!failure.empty())
    {
      ++failures;
      ADD_FAILURE() << "bad seed " << seed << " (" << c.Kind << "): " << failure;
    }
  }
}

// The generator's own guarantee: every valid case passes the exact checks on
// its final coordinates, and the corruptions are what they say.
TEST(FuzzSample, GeneratedDomainsAreValid)
{
  for (std::uint64_t seed = 1; seed <= 200; ++seed)
  {
    const armfuzz::ValidCase c = armfuzz::randomValidCase(seed);
    EXPECT_EQ(armfuzz::checkShape(c.Shape), "") << "seed " << seed << " (" << c.Kind << ")";
  }
  armtest::Shape bowTie;
  bowTie.Loops = { { { 0, 0 }, { 1, 1 }, { 1, 0 }, { 0, 1 } } };
  EXPECT_NE(armfuzz::checkShape(bowTie), "");
  armtest::Shape clockwise;
  clockwise.Loops = { armtest::rectLoop(0, 0, 1, 1, true) };
  EXPECT_NE(armfuzz::checkShape(clockwise), "");
}

// A case written to a file reads back bit for bit.
TEST(FuzzSample, CasesRoundTripThroughFiles)
{
  const std::string path = testing::TempDir() + "arm_fuzz_roundtrip.case";
  const armfuzz::ValidCase c = armfuzz::randomValidCase(5);
  armfuzz::writeValidCase(c, path);
  armfuzz::ValidCase v;
  armfuzz::BadCase b;
  bool isValid = false;
  std::string error;
  ASSERT_TRUE(armfuzz::readCase(path, v, b, isValid, error)) << error;
  EXPECT_TRUE(isValid);
  ASSERT_EQ(v.Shape.Loops.size(), c.Shape.Loops.size());
  for (std::size_t l = 0; l < c.Shape.Loops.size(); ++l)
  {
    ASSERT_EQ(v.Shape.Loops[l].size(), c.Shape.Loops[l].size());
    for (std::size_t i = 0; i < c.Shape.Loops[l].size(); ++i)
    {
      EXPECT_EQ(v.Shape.Loops[l][i].x, c.Shape.Loops[l][i].x);
      EXPECT_EQ(v.Shape.Loops[l][i].y, c.Shape.Loops[l][i].y);
    }
  }
  EXPECT_EQ(v.Options.TargetSize, c.Options.TargetSize);
  const armfuzz::BadCase bad = armfuzz::randomBadCase(9);
  armfuzz::writeBadCase(bad, path);
  ASSERT_TRUE(armfuzz::readCase(path, v, b, isValid, error)) << error;
  EXPECT_FALSE(isValid);
  EXPECT_EQ(b.Input.Points.size(), bad.Input.Points.size());
  EXPECT_EQ(b.Input.Loops, bad.Input.Loops);
  EXPECT_EQ(runBadCase(b), "");
}
