// Gaps far narrower than the size asked, and the angle bar. Two unit squares joined by a
// channel, alone or next to a thin spike, at several turns. The mesh is valid
// and the warning names the gap; a gap never stops the front with a generic
// failure.
#include "MesherCases.h"

#include <gtest/gtest.h>

#include <sstream>

namespace
{
struct Channel
{
  double Width;
  double Length = 0.5;
  double Centre = 0.5; // the channel's axis, as a height on the squares' side
  double Taper = 0.0;  // share of the width the far end is narrower by
  double SpikeDegrees = 0.0;
  double Turn = 0.0; // radians
};

// The squares [0,1]^2 and [1+L, 2+L] x [0,1], the channel between them, and
// a spike rising from the left square's bottom next to the channel's mouth.
armtest::Shape channelShape(const Channel& c)
{
  const double y0 = c.Centre - c.Width / 2;
  const double y1 = c.Centre + c.Width / 2;
  const double t = c.Taper * c.Width / 2;
  const double len = c.Length;
  std::vector<arm::Vec2> loop{ { 0, 0 } };
  if (c.SpikeDegrees > 0.0)
  {
    const double height = 0.8 * c.Centre;
    const double half = height * std::tan(0.5 * c.SpikeDegrees * M_PI / 180.0);
    loop.insert(loop.end(), { { 0.85 - half, 0 }, { 0.85, height }, { 0.85 + half, 0 } });
  }
  loop.insert(loop.end(), { { 1, 0 }, { 1, y0 }, { 1 + len, y0 + t }, { 1 + len, 0 },
    { 2 + len, 0 }, { 2 + len, 1 }, { 1 + len, 1 }, { 1 + len, y1 - t }, { 1, y1 }, { 1, 1 },
    { 0, 1 } });
  const double cs = std::cos(c.Turn);
  const double sn = std::sin(c.Turn);
  for (arm::Vec2& p : loop)
  {
    p = { cs * p.x - sn * p.y, sn * p.x + cs * p.y };
  }
  armtest::Shape s;
  s.Loops = { loop };
  return s;
}

std::string describe(const Channel& c, double size)
{
  std::ostringstream s;
  s << "channel " << c.Width << " wide (" << c.Width / size << " of the size " << size
    << "), turned " << c.Turn << ", spike " << c.SpikeDegrees << " degrees";
  return s.str();
}

void expectMeshedWithAGapWarning(const Channel& c, double size)
{
  arm::MesherOptions o;
  o.TargetSize = size;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(channelShape(c), o, &m);
  EXPECT_EQ(r.Validity, "") << describe(c, size);
  EXPECT_NE(m.Warnings.text().find("two boundaries"), std::string::npos)
    << describe(c, size) << "; the warning was: " << m.Warnings.text();
}
} // namespace

// The report's two cases, axis-aligned: 1.7e-3 of the size, and 1.4e-3 next
// to a 1.7-degree spike.
TEST(MesherGaps, ChannelsAThousandTimesNarrowerThanTheSizeMeshWithAWarning)
{
  expectMeshedWithAGapWarning({ 1.7e-3 * 0.05 }, 0.05);
  Channel spiked{ 1.4e-3 * 0.05 };
  spiked.SpikeDegrees = 1.7;
  expectMeshedWithAGapWarning(spiked, 0.05);
}

// Turned channels whose mouth's two corners lie on the square's wall with the
// wall's next node: the front's last cavity there is a triangle flat to
// rounding (twice its area 3e-15 of its longest side squared), which it could
// not fill ("the front cannot close at the face ... 23 front faces remain").
TEST(MesherGaps, TurnedChannelsWhoseMouthLeavesAFlatCavityMesh)
{
  const double size = 0.0207;
  int cases = 0;
  for (double turn : { 1.8087, 0.3, 2.5, 4.1 })
  {
    for (double widthShare : { 2.3e-4, 1.4e-3, 1.7e-3 })
    {
      for (double spike : { 0.0, 1.7, 11.7 })
      {
        Channel c{ widthShare * size };
        c.Length = 0.29;
        c.Centre = 0.274;
        c.Taper = 0.42;
        c.SpikeDegrees = spike;
        c.Turn = turn;
        expectMeshedWithAGapWarning(c, size);
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 36);
}

// A channel just wide enough to resolve (a fiftieth of the size) is resolved:
// no warning, and the bar is met.
TEST(MesherGaps, ChannelAFiftiethOfTheSizeIsResolved)
{
  arm::MesherOptions o;
  o.TargetSize = 0.05;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(channelShape({ 0.02 * 0.05 }), o, &m);
  EXPECT_EQ(r.Validity, "");
  EXPECT_EQ(m.Warnings.text(), "");
  EXPECT_LE(r.AngleShortfall, 0.0);
}

// Where the mesher misses the angle bar (30 degrees; half the corner's angle
// at an input corner sharper than 60) it says so, naming the worst triangle's
// place and the sharp corner nearest to it: a 5-degree wedge meshed by the
// front alone has triangles of about 23 degrees next to its corner.
TEST(MesherGaps, AMissedAngleBarIsNamedInAWarning)
{
  const double half = 2.5 * M_PI / 180.0;
  armtest::Shape wedge;
  wedge.Loops = { { { 0, 0 }, { std::cos(half), -std::sin(half) }, { 1.2, 0 },
    { std::cos(half), std::sin(half) } } };
  arm::MesherOptions o;
  o.TargetSize = 0.05;
  o.OptimizePasses = 0;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(wedge, o, &m);
  ASSERT_EQ(r.Validity, "");
  ASSERT_GT(r.AngleShortfall, 0.0) << "the wedge meets the bar: pick a shape that does not";
  EXPECT_NE(m.Warnings.text().find("a smallest angle below the bar of 30 degrees"), std::string::npos)
    << m.Warnings.text();
  EXPECT_NE(m.Warnings.text().find("from the input corner of 5 degrees at (0, 0)"), std::string::npos)
    << m.Warnings.text();
}

// A mesh that meets the bar carries no such warning.
TEST(MesherGaps, AMetAngleBarGivesNoWarning)
{
  armtest::Shape square;
  square.Loops = { armtest::rectLoop(0, 0, 1, 1, false) };
  arm::MesherOptions o;
  o.TargetSize = 0.1;
  arm::MeshResult m;
  const armtest::Report r = armtest::meshAndCheck(square, o, &m);
  ASSERT_EQ(r.Validity, "");
  EXPECT_LE(r.AngleShortfall, 0.0);
  EXPECT_EQ(m.Warnings.text(), "");
}
