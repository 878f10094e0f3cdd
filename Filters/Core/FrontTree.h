// The advancing front's search structure (paper, sections 3.2 and 4): each front
// face is stored in two balanced binary trees, one keyed on the x and one on the
// y of its mid-point. An orthogonal range query is the intersection of the two
// one-dimensional answers (the x slab and the y slab).
//
// The paper sorts both slabs and merges them. Here the two slabs are walked in
// lock step until the shorter one ends; the intersection is then that slab's
// faces whose other coordinate lies in range. The answer is the same, and the
// cost is twice the shorter slab instead of both slabs plus two sorts: on a
// square the x slab through a vertical stretch of front holds hundreds of
// faces while the y slab holds a handful.
#pragma once

#include "LargeArray.h"

#include <cstdint>
#include <memory_resource>
#include <set>
#include <utility>
#include <vector>

namespace arm
{

class FrontTree
{
public:
  FrontTree();
  FrontTree(const FrontTree&) = delete;
  FrontTree& operator=(const FrontTree&) = delete;

  void insert(std::int32_t face, double midX, double midY);
  /// Removes a face (nothing if it is not in the trees).
  void erase(std::int32_t face);

  /// Faces whose mid-point lies in [x0,x1] x [y0,y1], in increasing face order.
  void rangeQuery(double x0, double x1, double y0, double y1, std::vector<std::int32_t>& out);

  std::size_t size() const { return this->X.size(); }
  /// Room for faces numbered below `faces` without regrowing.
  void reserve(std::size_t faces)
  {
    if (this->MidX.size() < faces)
    {
      this->MidX.resize(faces);
      this->MidY.resize(faces);
      this->AtX.resize(faces, this->X.end());
      this->AtY.resize(faces, this->Y.end());
    }
  }

private:
  // Ties on a coordinate are broken by face number so every key is unique.
  using Key = std::pair<double, std::int32_t>;
  // The trees' nodes come from a pool: the front inserts and erases millions of
  // nodes of one size, and a pool keeps that off the general allocator.
  std::pmr::unsynchronized_pool_resource Pool;
  std::pmr::set<Key> X;
  std::pmr::set<Key> Y;
  LargeArray<double> MidX; // by face number, for the filter of the shorter slab
  LargeArray<double> MidY;
  // Where each face sits in X and Y (end() once erased), so erasing needs no search.
  LargeArray<std::pmr::set<Key>::iterator> AtX;
  LargeArray<std::pmr::set<Key>::iterator> AtY;
  std::vector<std::int32_t> SlabX; // scratch: the slabs walked so far
  std::vector<std::int32_t> SlabY;
};

} // namespace arm
