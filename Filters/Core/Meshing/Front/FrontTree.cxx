#include "Meshing/Front/FrontTree.h"

#include <algorithm>

namespace arm
{

void FrontOrderTree::reserve(std::size_t faces)
{
  if (this->NodeOf.size() < faces)
  {
    this->NodeOf.resize(faces, -1);
  }
}

void FrontOrderTree::update(std::int32_t n)
{
  Node& node = this->Nodes[n];
  node.Height = 1 + std::max(this->heightOf(node.Left), this->heightOf(node.Right));
}

void FrontOrderTree::replaceChild(std::int32_t parent, std::int32_t from, std::int32_t to)
{
  if (parent < 0)
  {
    this->Root = to;
  }
  else if (this->Nodes[parent].Left == from)
  {
    this->Nodes[parent].Left = to;
  }
  else
  {
    this->Nodes[parent].Right = to;
  }
}

// Turns the subtree at x so that its child on the side away from `left`
// becomes its root (a left rotation when `left`), returning that new root.
std::int32_t FrontOrderTree::rotate(std::int32_t x, bool left)
{
  auto child = [this](std::int32_t n, bool right) -> std::int32_t& {
    return right ? this->Nodes[n].Right : this->Nodes[n].Left;
  };
  const std::int32_t y = child(x, left);
  const std::int32_t between = child(y, !left);
  const std::int32_t parent = this->Nodes[x].Parent;
  child(x, left) = between;
  if (between >= 0)
  {
    this->Nodes[between].Parent = x;
  }
  this->Nodes[y].Parent = parent;
  this->replaceChild(parent, x, y);
  child(y, !left) = x;
  this->Nodes[x].Parent = y;
  this->update(x);
  this->update(y);
  return y;
}

std::int32_t FrontOrderTree::rebalance(std::int32_t n)
{
  const std::int32_t left = this->Nodes[n].Left;
  const std::int32_t right = this->Nodes[n].Right;
  const int balance = this->heightOf(left) - this->heightOf(right);
  if (balance > 1)
  {
    if (this->heightOf(this->Nodes[left].Left) < this->heightOf(this->Nodes[left].Right))
    {
      this->rotate(left, true);
    }
    return this->rotate(n, false);
  }
  if (balance < -1)
  {
    if (this->heightOf(this->Nodes[right].Right) < this->heightOf(this->Nodes[right].Left))
    {
      this->rotate(right, false);
    }
    return this->rotate(n, true);
  }
  this->update(n);
  return n;
}

// Upward from n, at most the tree's height of steps, each O(1), until a
// subtree's height comes out as it was: its ancestors' heights and balances
// then are as they were too.
void FrontOrderTree::retrace(std::int32_t n)
{
  while (n >= 0)
  {
    const int before = this->Nodes[n].Height;
    const std::int32_t top = this->rebalance(n);
    if (this->Nodes[top].Height == before)
    {
      return;
    }
    n = this->Nodes[top].Parent;
  }
}

void FrontOrderTree::insert(std::int32_t face, double key, double other)
{
  if (static_cast<std::size_t>(face) >= this->NodeOf.size())
  {
    this->reserve(2 * static_cast<std::size_t>(face) + 16);
  }
  if (this->NodeOf[face] >= 0)
  {
    return; // in the tree already
  }
  std::int32_t n;
  if (!this->Free.empty())
  {
    n = this->Free.back();
    this->Free.pop_back();
  }
  else
  {
    n = static_cast<std::int32_t>(this->Nodes.size());
    this->Nodes.emplace_back();
  }
  this->Nodes[n] = { key, other, face, -1, -1, -1, -1, -1, 1 };
  this->NodeOf[face] = n;
  ++this->Count;
  if (this->Root < 0)
  {
    this->Root = n;
    this->LastInserted = n;
    return;
  }
  std::int32_t parent = -1;
  bool asLeft = false;
  // New faces come next to the last one: walk the thread from it a few steps
  // to the in-order neighbours, then attach below one of them.
  std::int32_t h = this->LastInserted;
  if (h >= 0 && h != n && this->NodeOf[this->Nodes[h].Face] == h)
  {
    std::int32_t pred = -1; // last node before (key, face)
    std::int32_t succ = -1; // first node after
    if (this->before(key, face, h))
    {
      succ = h;
      for (int step = 0; step < 8 && succ >= 0; ++step)
      {
        const std::int32_t p = this->Nodes[succ].Prev;
        if (p < 0 || !this->before(key, face, p))
        {
          pred = p;
          break;
        }
        succ = p;
      }
      if (succ >= 0 && (pred >= 0 || this->Nodes[succ].Prev < 0))
      {
        parent = -2; // found
      }
    }
    else
    {
      pred = h;
      for (int step = 0; step < 8 && pred >= 0; ++step)
      {
        const std::int32_t q = this->Nodes[pred].Next;
        if (q < 0 || this->before(key, face, q))
        {
          succ = q;
          break;
        }
        pred = q;
      }
      if (pred >= 0 && (succ >= 0 || this->Nodes[pred].Next < 0))
      {
        parent = -2;
      }
    }
    if (parent == -2)
    {
      // Between pred and succ: the right child of pred if it has none, else
      // the left child of succ (the leftmost of pred's right subtree).
      if (pred >= 0 && this->Nodes[pred].Right < 0)
      {
        parent = pred;
        asLeft = false;
      }
      else
      {
        parent = succ;
        asLeft = true;
      }
    }
  }
  if (parent < 0)
  {
    // Down to a free slot, by (key, face).
    parent = this->Root;
    for (;;)
    {
      const Node& p = this->Nodes[parent];
      const bool left = key < p.Key || (key == p.Key && face < p.Face);
      const std::int32_t child = left ? p.Left : p.Right;
      if (child < 0)
      {
        asLeft = left;
        break;
      }
      parent = child;
    }
  }
  this->LastInserted = n;
  Node& p = this->Nodes[parent];
  Node& node = this->Nodes[n];
  node.Parent = parent;
  if (asLeft)
  {
    // A new left leaf comes right before its parent in order.
    p.Left = n;
    node.Next = parent;
    node.Prev = p.Prev;
    if (p.Prev >= 0)
    {
      this->Nodes[p.Prev].Next = n;
    }
    p.Prev = n;
  }
  else
  {
    p.Right = n;
    node.Prev = parent;
    node.Next = p.Next;
    if (p.Next >= 0)
    {
      this->Nodes[p.Next].Prev = n;
    }
    p.Next = n;
  }
  this->retrace(parent);
}

void FrontOrderTree::erase(std::int32_t face)
{
  if (face < 0 || static_cast<std::size_t>(face) >= this->NodeOf.size() || this->NodeOf[face] < 0)
  {
    return;
  }
  const std::int32_t n = this->NodeOf[face];
  this->NodeOf[face] = -1;
  // A node with two children takes its successor's face, and the successor's
  // node (which has no left child) goes instead.
  std::int32_t gone = n;
  if (this->Nodes[n].Left >= 0 && this->Nodes[n].Right >= 0)
  {
    gone = this->Nodes[n].Next;
    Node& keep = this->Nodes[n];
    const Node& next = this->Nodes[gone];
    keep.Key = next.Key;
    keep.Other = next.Other;
    keep.Face = next.Face;
    this->NodeOf[next.Face] = n;
  }
  const Node g = this->Nodes[gone];
  const std::int32_t child = g.Left >= 0 ? g.Left : g.Right;
  this->replaceChild(g.Parent, gone, child);
  if (child >= 0)
  {
    this->Nodes[child].Parent = g.Parent;
  }
  if (g.Prev >= 0)
  {
    this->Nodes[g.Prev].Next = g.Next;
  }
  if (g.Next >= 0)
  {
    this->Nodes[g.Next].Prev = g.Prev;
  }
  this->Free.push_back(gone);
  --this->Count;
  this->retrace(g.Parent);
}

std::int32_t FrontOrderTree::lowerBound(double key) const
{
  std::int32_t best = -1;
  std::int32_t n = this->Root;
  while (n >= 0)
  {
    const Node& node = this->Nodes[n];
    if (node.Key >= key)
    {
      best = n;
      n = node.Left;
    }
    else
    {
      n = node.Right;
    }
  }
  return best;
}

void FrontTree::insert(std::int32_t face, double midX, double midY)
{
  this->X.insert(face, midX, midY);
  this->Y.insert(face, midY, midX);
}

void FrontTree::erase(std::int32_t face)
{
  this->X.erase(face);
  this->Y.erase(face);
}

void FrontTree::rangeQuery(
  double x0, double x1, double y0, double y1, std::vector<std::int32_t>& out)
{
  std::int32_t ix = this->X.lowerBound(x0);
  std::int32_t iy = this->Y.lowerBound(y0);
  // Walk both slabs one step at a time, keeping the faces whose other
  // coordinate is in range; the first slab to end is the shorter, and what was
  // kept of it is the answer.
  this->SlabX.clear();
  this->SlabY.clear();
  for (;;)
  {
    if (ix < 0 || this->X.node(ix).Key > x1)
    {
      out.swap(this->SlabX);
      break;
    }
    if (iy < 0 || this->Y.node(iy).Key > y1)
    {
      out.swap(this->SlabY);
      break;
    }
    const FrontOrderTree::Node& nx = this->X.node(ix);
    if (nx.Other >= y0 && nx.Other <= y1)
    {
      this->SlabX.push_back(nx.Face);
    }
    ix = nx.Next;
    const FrontOrderTree::Node& ny = this->Y.node(iy);
    if (ny.Other >= x0 && ny.Other <= x1)
    {
      this->SlabY.push_back(ny.Face);
    }
    iy = ny.Next;
  }
  std::sort(out.begin(), out.end());
}

} // namespace arm
