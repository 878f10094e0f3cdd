// The local frame the mesher computes in. Input far from the origin or at any
// scale is moved to a frame centred on its bounding box with an extent near 1,
// so absolute coordinates never swamp the lengths the mesher compares: user
// coordinates = Origin + Scale * local. Scale is a power of two and Origin a
// multiple of 16 Scale, so the move is exact for the input's own points.
#pragma once

#include "Common/Geometry.h"

#include <string>

namespace arm
{

struct Frame
{
  Vec2 Origin{ 0.0, 0.0 };
  double Scale = 1.0;

  Vec2 toLocal(Vec2 p) const { return (1.0 / this->Scale) * (p - this->Origin); }
  Vec2 toUser(Vec2 p) const { return this->Origin + this->Scale * p; }
};

/// The frame for points whose bounding box is [lo, hi] (finite, lo <= hi).
Frame frameFor(Vec2 lo, Vec2 hi);

/// While alive, messages made on this thread (describePoint, userLength,
/// userArea) name points and lengths in the user coordinates of frame.
class FrameScope
{
public:
  explicit FrameScope(const Frame& frame);
  ~FrameScope();
  FrameScope(const FrameScope&) = delete;
  FrameScope& operator=(const FrameScope&) = delete;

private:
  Frame Saved;
};

/// "(x, y)" of a local point in the user's coordinates, to 17 digits.
std::string describePoint(Vec2 local);
/// A local length or area in the user's units.
double userLength(double local);
double userArea(double local);

} // namespace arm
