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
  this->X.emplace(midX, face);
  this->Y.emplace(midY, face);
}

void FrontTree::erase(std::int32_t face, double midX, double midY)
{
  this->X.erase(Key(midX, face));
  this->Y.erase(Key(midY, face));
}

namespace
{
void collectSlab(const std::pmr::set<std::pair<double, std::int32_t>>& tree, double lo, double hi,
  std::vector<std::int32_t>& out)
{
  out.clear();
  auto it = tree.lower_bound({ lo, std::numeric_limits<std::int32_t>::min() });
  for (; it != tree.end() && it->first <= hi; ++it)
  {
    out.push_back(it->second);
  }
  std::sort(out.begin(), out.end());
}
} // namespace

void FrontTree::rangeQuery(
  double x0, double x1, double y0, double y1, std::vector<std::int32_t>& out)
{
  out.clear();
  collectSlab(this->X, x0, x1, this->SlabX);
  collectSlab(this->Y, y0, y1, this->SlabY);
  std::set_intersection(this->SlabX.begin(), this->SlabX.end(), this->SlabY.begin(),
    this->SlabY.end(), std::back_inserter(out));
}

} // namespace arm
