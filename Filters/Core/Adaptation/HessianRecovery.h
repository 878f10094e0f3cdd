// Second derivatives of a nodal field on a triangle mesh, recovered at each
// node by a least-squares quadratic fit over the node's patch.
//
// A quadratic fit is used rather than a double gradient recovery because it
// reproduces any quadratic exactly at every node, boundary nodes included
// (there the patch is widened to two rings), where averaging gradients twice
// is one-sided and loses the second derivative at the boundary.
#pragma once

#include "Common/Geometry.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace arm
{

/// Node neighbourhoods of a triangle mesh: the nodes sharing an edge with each
/// node (compressed rows), and which nodes lie on the boundary (an edge with
/// one triangle).
struct MeshNeighbours
{
  std::vector<std::int32_t> Offsets; // node i's neighbours: Ids[Offsets[i] .. Offsets[i+1])
  std::vector<std::int32_t> Ids;
  std::vector<char> OnBoundary;
};

MeshNeighbours meshNeighbours(
  std::size_t pointCount, const std::vector<std::array<std::int32_t, 3>>& triangles);

/// Symmetric 2x2 tensor (xx, xy, yy).
using Sym2 = std::array<double, 3>;

/// The Hessian of field u (one value per point) at every point. Each node's
/// patch is its one ring (two rings on the boundary), widened ring by ring up
/// to four until the fit is well posed; a node whose patch still cannot fix a
/// quadratic (an isolated triangle) gets a zero Hessian and is listed in
/// `unfitted` when given.
std::vector<Sym2> recoverHessians(const std::vector<Vec2>& points, const MeshNeighbours& neighbours,
  const std::vector<double>& u, std::vector<std::int32_t>* unfitted = nullptr);

/// Eigenvalues (ascending) of a symmetric 2x2 tensor and the unit eigenvector
/// of the first.
void eigenSym2(const Sym2& m, double& l1, double& l2, Vec2& v1);

} // namespace arm
