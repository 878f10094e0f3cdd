// The mesh size that reaches a chosen error, from a solution on a triangle
// mesh (the paper's adaptive step: an error estimate at each node, then the
// local size that achieves the error level asked).
//
// The estimate is the interpolation error of linear elements: on a triangle
// whose edges e see the Hessian H, |u - I_h u| <= C max_e e^T |H| e with
// C = 2/9, so a node whose largest |eigenvalue| of H is L reaches error eps
// with edges of h = sqrt(eps / (C L)). The Hessian comes from
// recoverHessians.
#pragma once

#include "Adaptation/HessianRecovery.h"
#include "Common/Result.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

struct SizeFromSolutionOptions
{
  /// Error level asked; relative to each field's range when RelativeError.
  double TargetError = 0.01;
  bool RelativeError = true;
  /// When positive, the error level is found so that a mesh of these sizes has
  /// about this many points (or cells); TargetError is then unused.
  double TargetPoints = 0.0;
  double TargetCells = 0.0;
  double MinimumSize = 0.0; // 0: no bound
  double MaximumSize = 0.0; // 0: the mesh's extent
  /// The new size is at least the current edge length / MaximumRefinement and
  /// at most the current length * MaximumCoarsening.
  double MaximumRefinement = 4.0;
  double MaximumCoarsening = 4.0;
  /// The mesher's gradation: the sizes are limited so neighbours differ by at
  /// most this ratio per edge, as the mesher will, before points are counted.
  double Gradation = 1.25;
};

struct SizeFromSolutionResult
{
  bool Ok = false;
  std::string Error;
  /// Notice::CountAboveLimits: a count above what the limits allow, the
  /// finest sizes they allow (Maximum Refinement, Minimum Size, Gradation);
  /// CountBelowLimits: the coarsest (Maximum Coarsening, Maximum Size, the
  /// mesh's extent). The text names the limit and the value that reaches it.
  WarningList Warnings;
  std::vector<double> Sizes;          // per point
  std::vector<Sym2> Metric;           // per point: (C / eps) |H|, eigenvalues clamped
  std::vector<double> CellError;      // per triangle: the estimated interpolation error
  double ErrorLevel = 0.0;            // eps of the first field (absolute)
  double PredictedPoints = 0.0;       // points of a mesh of these sizes
  double PredictedCells = 0.0;
};

/// The interpolation error constant of linear triangles (see above).
constexpr double InterpolationConstant = 2.0 / 9.0;

/// Fields: one or more nodal fields (the size is the smallest over them).
SizeFromSolutionResult sizeFromSolution(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<double>>& fields, const SizeFromSolutionOptions& options);

/// Points (and cells) a mesh with these nodal sizes has: the integral of
/// 2 / (sqrt 3 h^2) (and 4 / (sqrt 3 h^2)) over the triangles, equilateral
/// triangles of side h having area sqrt 3 h^2 / 4 and two per point.
void predictCounts(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<double>& sizes,
  double& pointCount, double& cellCount);

/// The lengths a metric (positive definite) asks along its eigenvectors, as
/// the tensor M^(-1/2) (xx, xy, yy), and in `anisotropy` their ratio (>= 1).
Sym2 metricLengths(const Sym2& metric, double& anisotropy);

/// Limits sizes so no node's size exceeds a neighbour's plus (g - 1) times
/// their distance, as the mesher's size field does (shortest paths over edges).
void limitGradation(const std::vector<Vec2>& points, const MeshNeighbours& neighbours,
  double gradation, std::vector<double>& sizes);

} // namespace arm
