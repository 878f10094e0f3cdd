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
//
// Each tree is an AVL tree (heights of sibling subtrees differ by at most one,
// so the depth stays below 1.44 log2 n) laid out in one array with 32-bit
// links, and threaded: every node also links to its in-order successor, so a
// slab is walked one load a step, and an insertion first walks a few steps
// from the last node inserted (the front adds faces next to each other)
// before it falls back to a descent from the root. Each node keeps the face's other coordinate
// too, so filtering the shorter slab reads no other array. (Walking a
// std::set's nodes costs one library call a step, a large share of the run on
// fronts with many holes.)
#pragma once

#include "Common/LargeArray.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace arm
{

// One of the two trees: faces ordered by (key, face number).
class FrontOrderTree
{
public:
  struct Node
  {
    double Key;
    double Other; // the face's mid-point on the other axis
    std::int32_t Face;
    std::int32_t Left;
    std::int32_t Right;
    std::int32_t Parent;
    std::int32_t Next; // in-order successor, -1 after the last
    std::int32_t Prev;
    std::int32_t Height; // of the subtree; a leaf has 1
  };

  void insert(std::int32_t face, double key, double other);
  /// Removes a face; nothing if it is not in the tree.
  void erase(std::int32_t face);
  /// The first node whose key is at least `key`, or -1.
  std::int32_t lowerBound(double key) const;
  const Node& node(std::int32_t n) const { return this->Nodes[n]; }
  std::size_t size() const { return this->Count; }
  /// The height of the whole tree (0 when empty).
  int height() const { return this->heightOf(this->Root); }
  void reserve(std::size_t faces);

private:
  int heightOf(std::int32_t n) const { return n < 0 ? 0 : this->Nodes[n].Height; }
  void update(std::int32_t n);
  void replaceChild(std::int32_t parent, std::int32_t from, std::int32_t to);
  std::int32_t rotate(std::int32_t x, bool left);
  // Restores the AVL condition at n, returning the subtree's new root.
  std::int32_t rebalance(std::int32_t n);
  void retrace(std::int32_t n);

  LargeArray<Node> Nodes;
  std::vector<std::int32_t> Free;    // nodes to reuse
  LargeArray<std::int32_t> NodeOf;   // face -> node, -1 when not in the tree
  std::int32_t Root = -1;
  std::size_t Count = 0;
  std::int32_t LastInserted = -1; // where the next insertion's walk starts
  bool before(double key, std::int32_t face, std::int32_t n) const
  {
    const Node& node = this->Nodes[n];
    return key < node.Key || (key == node.Key && face < node.Face);
  }
};

class FrontTree
{
public:
  void insert(std::int32_t face, double midX, double midY);
  /// Removes a face (nothing if it is not in the trees).
  void erase(std::int32_t face);

  /// Faces whose mid-point lies in [x0,x1] x [y0,y1], in increasing face order.
  void rangeQuery(double x0, double x1, double y0, double y1, std::vector<std::int32_t>& out);

  std::size_t size() const { return this->X.size(); }
  /// The larger of the two trees' heights.
  int height() const { return std::max(this->X.height(), this->Y.height()); }
  /// Room for faces numbered below `faces` without regrowing.
  void reserve(std::size_t faces)
  {
    this->X.reserve(faces);
    this->Y.reserve(faces);
  }

private:
  FrontOrderTree X;
  FrontOrderTree Y;
  std::vector<std::int32_t> SlabX; // scratch: the filtered slabs walked so far
  std::vector<std::int32_t> SlabY;
};

} // namespace arm
