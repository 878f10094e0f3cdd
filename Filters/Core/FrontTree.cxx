#include "FrontTree.h"

#include <algorithm>
#include <limits>

namespace arm
{

FrontTree::FrontTree()
  : X(&this->Pool)
  , Y(&this->Pool)
{
}

void FrontTree::insert(std::int32_t face, double midX, double midY)
{
  const auto inX = this->X.emplace(midX, face);
  const auto inY = this->Y.emplace(midY, face);
  if (static_cast<std::size_t>(face) >= this->MidX.size())
  {
    this->reserve(2 * static_cast<std::size_t>(face) + 16);
  }
  this->MidX[face] = midX;
  this->MidY[face] = midY;
  this->AtX[face] = inX.first;
  this->AtY[face] = inY.first;
}

void FrontTree::erase(std::int32_t face)
{
  // By the positions kept at insertion: no search. A face not in the trees
  // (never inserted, or erased already) is left alone.
  if (static_cast<std::size_t>(face) >= this->AtX.size() || this->AtX[face] == this->X.end())
  {
    return;
  }
  this->X.erase(this->AtX[face]);
  this->Y.erase(this->AtY[face]);
  this->AtX[face] = this->X.end();
  this->AtY[face] = this->Y.end();
}

void FrontTree::rangeQuery(
  double x0, double x1, double y0, double y1, std::vector<std::int32_t>& out)
{
  out.clear();
  constexpr auto lowest = std::numeric_limits<std::int32_t>::min();
  auto itX = this->X.lower_bound({ x0, lowest });
  auto itY = this->Y.lower_bound({ y0, lowest });
  const auto endX = this->X.end();
  const auto endY = this->Y.end();
  // Walk both slabs one step at a time; the first to end is the shorter, and
  // what was gathered of it is then the whole slab.
  this->SlabX.clear();
  this->SlabY.clear();
  for (;;)
  {
    if (itX == endX || itX->first > x1)
    {
      for (std::int32_t f : this->SlabX)
      {
        if (this->MidY[f] >= y0 && this->MidY[f] <= y1)
        {
          out.push_back(f);
        }
      }
      break;
    }
    if (itY == endY || itY->first > y1)
    {
      for (std::int32_t f : this->SlabY)
      {
        if (this->MidX[f] >= x0 && this->MidX[f] <= x1)
        {
          out.push_back(f);
        }
      }
      break;
    }
    this->SlabX.push_back(itX->second);
    this->SlabY.push_back(itY->second);
    ++itX;
    ++itY;
  }
  std::sort(out.begin(), out.end());
}

} // namespace arm
