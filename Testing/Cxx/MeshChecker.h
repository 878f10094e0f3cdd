// The validity checker every mesh test uses. It knows nothing of how the mesh
// was made: it takes points, triangles and the input boundary and checks the
// properties a conforming triangulation of that boundary must have.
#pragma once

#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace armtest
{

struct CheckInput
{
  std::vector<arm::Vec2> Points;
  std::vector<std::array<std::int64_t, 3>> Triangles;
  /// Input boundary edges (loops) as coordinate pairs.
  std::vector<std::array<arm::Vec2, 2>> BoundaryEdges;
  /// Input constraint edges (inside the domain, meshed on both sides).
  std::vector<std::array<arm::Vec2, 2>> ConstraintEdges;
  /// Input vertices that must appear at their exact coordinates.
  std::vector<arm::Vec2> InputVertices;
  double DomainArea = 0.0;
};

/// Empty when the mesh is valid; otherwise what is wrong, and where.
std::string checkMesh(const CheckInput& in);

struct QualityStats
{
  double MinAngle = 180.0;
  double MeanQuality = 0.0;
  std::size_t Triangles = 0;
};

QualityStats qualityOf(const std::vector<arm::Vec2>& points,
  const std::vector<std::array<std::int64_t, 3>>& triangles);

/// How closely the triangles' edges follow the target sizes (`sizes`, one per
/// point; an edge's target is the mean at its ends).
struct EdgeSizeStats
{
  /// The edge bar: the share of edges within a factor sqrt 2 of it.
  double FractionInBand = 0.0;
  /// Mean |ln(length / target)| over the edges.
  double MeanLogDeviation = 0.0;
};

EdgeSizeStats edgeSizeStats(const std::vector<arm::Vec2>& points, const std::vector<double>& sizes,
  const std::vector<std::array<std::int64_t, 3>>& triangles);

/// Shoelace area of a closed polygon (absolute value).
double polygonArea(const std::vector<arm::Vec2>& loop);

} // namespace armtest
