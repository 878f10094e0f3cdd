// The mesher's quality bars as GoogleTest assertions, and the options and
// shape the mesher's tests share (TestMesher.cxx, TestMesherFeatures.cxx).
#pragma once

#include "MesherCases.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace armtest
{
// The quality bars: smallest angle 30 degrees (half the corner at input
// corners sharper than 60), mean quality 0.90, 95% of edges within a factor
// sqrt 2 of the target size at their mid-point.
inline armtest::Report expectGoodMesh(const Shape& shape, const arm::MesherOptions& options)
{
  const armtest::Report r = armtest::meshAndCheck(shape, options);
  EXPECT_EQ(r.Validity, "");
  if (!r.Validity.empty())
  {
    return r;
  }
  std::printf("  measured: %zu triangles, min angle %.2f, mean quality %.4f, edges in range %.3f\n",
    r.Triangles, r.Quality.MinAngle, r.Quality.MeanQuality, r.EdgeFractionInRange);
  EXPECT_LE(r.AngleShortfall, 0.0)
    << "min angle " << r.Quality.MinAngle << " over " << r.Triangles << " triangles";
  EXPECT_GE(r.Quality.MeanQuality, 0.90);
  EXPECT_GE(r.EdgeFractionInRange, 0.95);
  // The same shape with the front alone (no post-pass) meets the bars too.
  arm::MesherOptions raw = options;
  raw.OptimizePasses = 0;
  const armtest::Report front = armtest::meshAndCheck(shape, raw);
  EXPECT_EQ(front.Validity, "");
  std::printf("  front alone: %zu triangles, min angle %.2f, mean quality %.4f, edges in range %.3f\n",
    front.Triangles, front.Quality.MinAngle, front.Quality.MeanQuality, front.EdgeFractionInRange);
  EXPECT_LE(front.AngleShortfall, 0.0) << "front alone: min angle " << front.Quality.MinAngle;
  EXPECT_GE(front.Quality.MeanQuality, 0.90) << "front alone";
  EXPECT_GE(front.EdgeFractionInRange, 0.95) << "front alone";
  return r;
}

inline arm::MesherOptions withSize(double h)
{
  arm::MesherOptions o;
  o.TargetSize = h;
  return o;
}

inline Shape square()
{
  Shape s;
  s.Loops = { rectLoop(0, 0, 1, 1, false) };
  return s;
}
} // namespace armtest
