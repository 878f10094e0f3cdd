// The peers of BenchLocator's segment tree: VTK's locators by name, and the
// query rates of a locator and of the straightforward search on one or more
// threads.
#include "BenchLocator.h"

#include "vtkCellLocator.h"
#include "vtkCellTreeLocator.h"
#include "vtkGenericCell.h"
#include "vtkSMPTools.h"
#include "vtkSegmentTreeCellLocator.h"
#include "vtkStaticCellLocator.h"

#include <atomic>

namespace armbench
{
vtkSmartPointer<vtkAbstractCellLocator> makeLocator(const std::string& name)
{
  if (name == "SegmentTree")
  {
    return vtkSmartPointer<vtkSegmentTreeCellLocator>::New();
  }
  if (name == "Static")
  {
    return vtkSmartPointer<vtkStaticCellLocator>::New();
  }
  if (name == "CellTree")
  {
    return vtkSmartPointer<vtkCellTreeLocator>::New();
  }
  return vtkSmartPointer<vtkCellLocator>::New();
}

double queryRate(vtkAbstractCellLocator* locator, const Points& p, int threads, vtkIdType* found)
{
  std::atomic<vtkIdType> hits{ 0 };
  const auto t0 = Clock::now();
  // Debian's VTK defaults to the Sequential backend; STDThread is built in.
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false }, [&]() {
    vtkSMPTools::For(0, static_cast<vtkIdType>(p.size()), [&](vtkIdType begin, vtkIdType end) {
      vtkNew<vtkGenericCell> cell;
      double pcoords[3], weights[8];
      int subId;
      vtkIdType local = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        double x[3] = { p[i][0], p[i][1], p[i][2] };
        local += locator->FindCell(x, 0.0, cell, subId, pcoords, weights) >= 0;
      }
      hits += local;
    });
  });
  const double s = seconds(t0);
  if (found)
  {
    *found = hits;
  }
  return p.size() / s;
}

double bruteForceRate(const BruteForceSearch& search, const Points& p, int threads, vtkIdType* found)
{
  std::atomic<vtkIdType> hits{ 0 };
  const auto count = static_cast<vtkIdType>(search.queryCount(p.size()));
  const auto t0 = Clock::now();
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, "STDThread", false }, [&]() {
    vtkSMPTools::For(0, count, [&](vtkIdType begin, vtkIdType end) {
      vtkIdType local = 0;
      for (vtkIdType i = begin; i < end; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(i) * p.size() / static_cast<std::size_t>(count);
        local += search.find(p[k].data()) >= 0;
      }
      hits += local;
    });
  });
  const double s = seconds(t0);
  if (found)
  {
    *found = hits;
  }
  return count / s;
}
} // namespace armbench
