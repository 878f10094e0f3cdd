// The paper's static point-location structure (sections 3.3 and 5): a segment
// tree over the x extents of the cells' bounding boxes whose nodes hold segment
// trees over the y extents of the boxes stored there (and, for 3D cells, those
// hold segment trees over z).
//
// Each level maps the box end points on its axis to ranks and splits the ranks
// into halves of equal count, so the tree is balanced whatever the grading of
// the mesh. A box is stored in the nodes whose interval it fully covers and not
// in their descendants. A query walks each level once by bisection on its
// coordinate and gathers the boxes of the nodes it passes.
//
// Laid out flat, as the paper's section 2.1 advises against pointer-rich
// recursion on small lists: nodes in depth-first order in one array with
// 32-bit indices; a subtree over few ranks becomes a leaf whose boxes are
// scanned; a node whose list is short scans it instead of owning a subtree.
//
// Boxes are kept as floats rounded outward, so every box can only grow: the
// candidates are always a superset of the boxes that contain the point, and the
// caller decides with the exact cell test.
#pragma once

#include "Common/LargeArray.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

namespace arm
{

template <int Dim>
class SegmentTree
{
public:
  /// Ranks per leaf, and list length below which a node scans instead of
  /// holding a subtree of the next axis. In 3D a query passes three levels,
  /// so smaller leaves pay off there: 4 and 8 answer tetrahedra faster than 8
  /// and 16, for somewhat more memory a cell. In 2D smaller leaves and lists
  /// answer no faster and cost far more memory on graded meshes, and larger
  /// ones answer no faster either (the measurements: docs/design.md, Segment
  /// tree).
  static constexpr int LeafRanks = Dim == 3 ? 4 : 8;
  static constexpr int ScanCutoff = Dim == 3 ? 8 : 16;

  /// `boxes` holds 2 * Dim doubles per cell: lo0, hi0, lo1, hi1 (, lo2, hi2).
  /// Every box is grown by `pad` on each side. Boxes with non-finite bounds are
  /// skipped (never reported).
  void build(const double* boxes, std::int32_t count, double pad);

  /// Calls visit(cell) for every cell whose (padded) box may contain p. A cell
  /// can be reported more than once when p lies exactly on a split coordinate.
  template <class Visit>
  void query(const double* p, Visit&& visit) const
  {
    this->queryBox(p, p, visit);
  }

  /// Calls visit(cell) for every cell whose (padded) box may meet the box
  /// [lo, hi]; a cell can be reported more than once. A visitor that returns
  /// bool ends the query by returning true; the cells are reported in a fixed
  /// order, so the first cell a visitor accepts is always the same.
  template <class Visit>
  void queryBox(const double* lo, const double* hi, Visit&& visit) const
  {
    if (!this->Levels.empty())
    {
      this->queryLevel(0, 0, false, lo, hi, visit);
    }
  }

  std::size_t memoryBytes() const;
  std::int32_t size() const { return this->Count; }
  void clear();

private:
  struct Node
  {
    float Split;         // coordinate that separates the two children
    std::int32_t Right;  // index of the right child; 0 for a leaf
    std::int32_t Items;  // first of this node's boxes in Items, or its child level
    std::int32_t Length; // box count; < 0: -(index of the child level) - 1
  };

  // A segment tree on one axis: its root and the range its ranks span.
  struct Level
  {
    std::int32_t Root;
    float Lo;
    float Hi;
  };

  // Building works on ranges [begin, end) of the scratch stack Work: a node's
  // children append their lists above its own and drop them when done, so the
  // build makes no allocation per node.
  // `partial`: the level is built from a leaf's boxes (see queryLevel).
  std::int32_t buildLevel(int axis, std::size_t begin, std::size_t end, bool partial);
  struct WorkItem;
  void orderByLowEnd(LargeArray<WorkItem>& items, int axis);
  std::int32_t buildNode(int axis, std::int32_t rankCount, std::int32_t lo, std::int32_t hi,
    std::size_t begin, std::size_t end, bool partial);
  void storeItems(
    int axis, std::int32_t node, std::size_t begin, std::size_t end, bool leaf, bool partial);

  // The first axis on which a node's boxes still need testing: Dim when they
  // are reported as they are. Build and query derive it the same way.
  static int checkFrom(int axis, bool leaf, bool partial)
  {
    return partial ? 0 : (leaf ? axis : axis + 1);
  }

  bool overlaps(std::int32_t cell, const double* lo, const double* hi, int fromAxis) const
  {
    const float* b = &this->Boxes[2 * Dim * static_cast<std::size_t>(cell)];
    for (int a = fromAxis; a < Dim; ++a)
    {
      if (hi[a] < b[2 * a] || lo[a] > b[2 * a + 1])
      {
        return false;
      }
    }
    return true;
  }

  // `partial`: the boxes reaching this level came from a leaf above, where they
  // may cover only part of the leaf's interval, so they are tested on every axis.
  // Reports a cell; true when the visitor asks to stop.
  template <class Visit>
  static bool report(Visit& visit, std::int32_t cell)
  {
    if constexpr (std::is_same_v<decltype(visit(cell)), bool>)
    {
      return visit(cell);
    }
    else
    {
      visit(cell);
      return false;
    }
  }

  // Both return true when the visitor stopped the query.
  template <class Visit>
  bool queryLevel(std::int32_t level, int axis, bool partial, const double* lo, const double* hi,
    Visit& visit) const
  {
    const Level& l = this->Levels[level];
    if (hi[axis] < l.Lo || lo[axis] > l.Hi)
    {
      return false; // outside every box of this level
    }
    return this->queryNode(l.Root, axis, partial, lo, hi, visit);
  }

  template <class Visit>
  bool queryNode(std::int32_t node, int axis, bool partial, const double* lo, const double* hi,
    Visit& visit) const
  {
    for (;;)
    {
      const Node& n = this->Nodes[node];
      const bool leaf = n.Right == 0;
      if (n.Length < 0)
      {
        if (this->queryLevel(-n.Length - 1, axis + 1, partial || leaf, lo, hi, visit))
        {
          return true;
        }
      }
      else
      {
        // Boxes of an inner node cover its whole interval on this axis; those
        // of a leaf may cover only part of it.
        const int from = checkFrom(axis, leaf, partial);
        for (std::int32_t k = n.Items; k < n.Items + n.Length; ++k)
        {
          const std::int32_t cell = this->ItemList[k];
          if ((from == Dim || this->overlaps(cell, lo, hi, from)) && report(visit, cell))
          {
            return true;
          }
        }
      }
      if (leaf)
      {
        return false;
      }
      const bool goLeft = lo[axis] <= n.Split;
      const bool goRight = hi[axis] >= n.Split;
      if (goLeft && goRight)
      {
        if (this->queryNode(node + 1, axis, partial, lo, hi, visit)) // both sides
        {
          return true;
        }
        node = n.Right;
      }
      else
      {
        node = goLeft ? node + 1 : n.Right;
      }
    }
  }

  std::int32_t Count = 0;
  LargeArray<float> Boxes; // 2 * Dim floats per cell, rounded outward
  LargeArray<Node> Nodes;
  std::vector<Level> Levels;
  LargeArray<std::int32_t> ItemList;
  // Build scratch: item lists, each item with its extent on the axis being
  // built, so that partitioning streams through Work instead of fetching every
  // item's box from Boxes at every depth.
  struct WorkItem
  {
    // Left uninitialised by default: the stack grows by a list at every node,
    // and the partition writes every slot it uses.
    WorkItem() {} // NOLINT: not = default, which would zero the slots
    WorkItem(std::int32_t cell, float lo, float hi)
      : Cell(cell)
      , Lo(lo)
      , Hi(hi)
    {
    }
    std::int32_t Cell;
    float Lo;
    float Hi;
  };
  LargeArray<WorkItem> Work;
  LargeArray<float> RankWork;     // build scratch: ranks of the levels being built
  LargeArray<std::uint32_t> SortScratch;
  LargeArray<float> MergeScratch; // build scratch: low and high ends to merge
};

extern template class SegmentTree<2>;
extern template class SegmentTree<3>;

} // namespace arm
