#include "Adaptation/SizeFromSolution.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <sstream>

namespace arm
{

void predictCounts(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles, const std::vector<double>& sizes,
  double& pointCount, double& cellCount)
{
  double density = 0.0; // integral of 1 / h^2
  for (const auto& t : triangles)
  {
    const double area =
      0.5 * std::fabs(cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]));
    // The mean of 1 / h^2 for h linear over the triangle, from its edges:
    // along an edge it is 1 / (h_a h_b) exactly (the mean of the nodal
    // 1 / h^2 overestimates it twice where h changes fourfold).
    const double h0 = sizes[t[0]], h1 = sizes[t[1]], h2 = sizes[t[2]];
    const double inv = (1.0 / (h0 * h1) + 1.0 / (h1 * h2) + 1.0 / (h2 * h0)) / 3.0;
    density += area * inv;
  }
  pointCount = 2.0 / std::sqrt(3.0) * density;
  cellCount = 4.0 / std::sqrt(3.0) * density;
}

Sym2 metricLengths(const Sym2& metric, double& anisotropy)
{
  double m1, m2;
  Vec2 v;
  eigenSym2(metric, m1, m2, v);
  const double h1 = 1.0 / std::sqrt(m1), h2 = 1.0 / std::sqrt(m2);
  anisotropy = std::max(h1, h2) / std::min(h1, h2);
  // h1 v v^T + h2 w w^T with w perpendicular to v.
  return { h1 * v.x * v.x + h2 * v.y * v.y, (h1 - h2) * v.x * v.y, h1 * v.y * v.y + h2 * v.x * v.x };
}

void limitGradation(const std::vector<Vec2>& points, const MeshNeighbours& neighbours,
  double gradation, std::vector<double>& sizes)
{
  // Dijkstra from every node at once: a node's final size is the smallest
  // cone h_j + (g - 1) d_ij over paths along edges. The sources are taken in
  // order of their own size from one sorted list, and only the sizes lowered
  // on the way go through the heap: a node is final when it is the smallest
  // of both. Few sizes are lowered where the field grades well, so this runs
  // at about the speed of the sort.
  const double growth = gradation - 1.0;
  using Item = std::pair<double, std::int32_t>;
  std::vector<Item> order(sizes.size());
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    order[i] = { sizes[i], static_cast<std::int32_t>(i) };
  }
  std::sort(order.begin(), order.end());
  std::vector<char> done(sizes.size(), 0);
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> lowered;
  std::size_t next = 0;
  while (next < order.size() || !lowered.empty())
  {
    Item item;
    if (lowered.empty() || (next < order.size() && order[next] < lowered.top()))
    {
      item = order[next++];
    }
    else
    {
      item = lowered.top();
      lowered.pop();
    }
    const auto [h, i] = item;
    if (done[i] || h > sizes[i])
    {
      continue; // final already, or a smaller size reached i first
    }
    done[i] = 1;
    for (std::int32_t o = neighbours.Offsets[i]; o < neighbours.Offsets[i + 1]; ++o)
    {
      const std::int32_t j = neighbours.Ids[o];
      const double reach = h + growth * dist(points[i], points[j]);
      if (reach < sizes[j])
      {
        sizes[j] = reach;
        lowered.push({ reach, j });
      }
    }
  }
}

namespace
{
SizeFromSolutionResult fail(const std::string& message)
{
  SizeFromSolutionResult r;
  r.Error = message;
  return r;
}

struct FieldCurvature
{
  std::vector<double> Largest; // per node, max |eigenvalue|
  double Range = 0.0;
};

// The bounds on the sizes: against the current edge lengths and absolute.
struct SizeLimits
{
  double Refinement, Coarsening, HMin, HMax;
};

// The result for nodal sizes at error level `level`: the predicted counts,
// the metric and each cell's estimated error.
SizeFromSolutionResult finishSizes(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<Sym2>>& hessians, const std::vector<FieldCurvature>& curvature,
  std::vector<double> sizes, double level, const SizeLimits& limits,
  const std::function<double(std::size_t)>& scaleOf)
{
  const std::size_t n = points.size();
  SizeFromSolutionResult r;
  r.Sizes = std::move(sizes);
  r.ErrorLevel = level * scaleOf(0);
  predictCounts(points, triangles, r.Sizes, r.PredictedPoints, r.PredictedCells);

  // Metric: (C / eps) |H| of the field that asks the most, eigenvalues
  // clamped to the sizes' bounds.
  r.Metric.assign(n, Sym2{ 0.0, 0.0, 0.0 });
  for (std::size_t i = 0; i < n; ++i)
  {
    std::size_t worst = 0;
    double worstValue = -1.0;
    for (std::size_t f = 0; f < curvature.size(); ++f)
    {
      const double v = curvature[f].Largest[i] / scaleOf(f);
      if (v > worstValue)
      {
        worstValue = v;
        worst = f;
      }
    }
    double l1, l2;
    Vec2 v;
    eigenSym2(hessians[worst][i], l1, l2, v);
    const double eps = level * scaleOf(worst);
    const double lowest = 1.0 / (limits.HMax * limits.HMax);
    const double highest = limits.HMin > 0.0 ? 1.0 / (limits.HMin * limits.HMin) : HUGE_VAL;
    const double m1 = std::clamp(InterpolationConstant * std::fabs(l1) / eps, lowest, highest);
    const double m2 = std::clamp(InterpolationConstant * std::fabs(l2) / eps, lowest, highest);
    // M = m1 v v^T + m2 w w^T with w perpendicular to v.
    r.Metric[i] = { m1 * v.x * v.x + m2 * v.y * v.y, (m1 - m2) * v.x * v.y,
      m1 * v.y * v.y + m2 * v.x * v.x };
  }

  // Each triangle's estimated error: C max over its edges of e^T |H| e with
  // |H| the mean of its nodes', the worst field (relative to its scale).
  r.CellError.assign(triangles.size(), 0.0);
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    for (std::size_t f = 0; f < curvature.size(); ++f)
    {
      Sym2 absH{ 0.0, 0.0, 0.0 };
      for (std::int32_t v : tri)
      {
        double l1, l2;
        Vec2 e1;
        eigenSym2(hessians[f][v], l1, l2, e1);
        const double a1 = std::fabs(l1), a2 = std::fabs(l2);
        absH[0] += (a1 * e1.x * e1.x + a2 * e1.y * e1.y) / 3.0;
        absH[1] += (a1 - a2) * e1.x * e1.y / 3.0;
        absH[2] += (a1 * e1.y * e1.y + a2 * e1.x * e1.x) / 3.0;
      }
      double worstEdge = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const Vec2 e = points[tri[(k + 1) % 3]] - points[tri[k]];
        worstEdge = std::max(worstEdge, absH[0] * e.x * e.x + 2.0 * absH[1] * e.x * e.y + absH[2] * e.y * e.y);
      }
      r.CellError[t] = std::max(r.CellError[t], InterpolationConstant * worstEdge / scaleOf(f) * scaleOf(0));
    }
  }
  r.Ok = true;
  return r;
}

// The smallest factor in [from, 1e9] at which `reaches(factor)` holds, within
// 1%, for a property that reaches more the larger it is; 0 when even 1e9 does
// not. Doubling, then bisection in log space.
double smallestReaching(double from, const std::function<bool(double)>& reaches)
{
  double lo = from, hi = from;
  while (!reaches(hi))
  {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e9)
    {
      return 0.0;
    }
  }
  while (hi > lo * 1.01)
  {
    const double mid = std::sqrt(lo * hi);
    (reaches(mid) ? hi : lo) = mid;
  }
  return hi;
}

// x to two significant digits, rounded up or down (to stay on the side that
// reaches the target): a value a user can type.
std::string twoDigits(double x, bool up)
{
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 1.0);
  std::ostringstream out;
  out.precision(12);
  out << (up ? std::ceil(x / unit - 1e-9) : std::floor(x / unit + 1e-9)) * unit;
  return out.str();
}

// The warning for a count the limits cannot reach: what the mesh will have,
// the property that stops it and the value that reaches the target.
std::string countAdvice(double target, bool byPoints, bool above, double closest,
  const SizeLimits& limits, bool maximumSizeSet,
  const std::function<double(const SizeLimits&)>& countWith)
{
  const char* what = byPoints ? " points" : " cells";
  std::ostringstream msg;
  msg << "the target of " << std::llround(target) << what << " is "
      << (above ? "above" : "below") << " what the limits allow in one step; the mesh has about "
      << std::llround(closest) << what << ". ";
  auto reach = [&](SizeLimits lim) {
    return above ? countWith(lim) >= target : countWith(lim) <= target;
  };
  if (above)
  {
    const double r = smallestReaching(limits.Refinement, [&](double f) {
      SizeLimits lim = limits;
      lim.Refinement = f;
      return reach(lim);
    });
    if (r > 0.0)
    {
      msg << "Maximum Refinement (now " << limits.Refinement << ") of " << twoDigits(r, true)
          << " or more reaches it";
      return msg.str();
    }
    if (limits.HMin > 0.0)
    {
      const double f = smallestReaching(1.0, [&](double shrink) {
        SizeLimits lim = limits;
        lim.Refinement = 1e9;
        lim.HMin = limits.HMin / shrink;
        return reach(lim);
      });
      if (f > 0.0)
      {
        msg << "Minimum Size (now " << limits.HMin << ") must be at most "
            << twoDigits(limits.HMin / f, false) << ", with a larger Maximum Refinement";
        return msg.str();
      }
    }
    msg << "the gradation limits the count: raise Gradation or refine in several steps";
    return msg.str();
  }
  const double c = smallestReaching(limits.Coarsening, [&](double f) {
    SizeLimits lim = limits;
    lim.Coarsening = f;
    return reach(lim);
  });
  if (c > 0.0)
  {
    msg << "Maximum Coarsening (now " << limits.Coarsening << ") of " << twoDigits(c, true)
        << " or more reaches it";
    return msg.str();
  }
  if (maximumSizeSet)
  {
    const double f = smallestReaching(1.0, [&](double grow) {
      SizeLimits lim = limits;
      lim.Coarsening = 1e9;
      lim.HMax = limits.HMax * grow;
      return reach(lim);
    });
    if (f > 0.0)
    {
      msg << "Maximum Size (now " << limits.HMax << ") must be at least "
          << twoDigits(limits.HMax * f, true) << ", with a larger Maximum Coarsening";
      return msg.str();
    }
  }
  msg << "the domain's extent bounds the sizes: no mesh of the domain has fewer";
  return msg.str();
}
} // namespace

SizeFromSolutionResult sizeFromSolution(const std::vector<Vec2>& points,
  const std::vector<std::array<std::int32_t, 3>>& triangles,
  const std::vector<std::vector<double>>& fields, const SizeFromSolutionOptions& options)
{
  const std::size_t n = points.size();
  if (triangles.empty() || n < 3)
  {
    return fail("the mesh has no triangles");
  }
  if (fields.empty())
  {
    return fail("no solution field was given");
  }
  for (const auto& t : triangles)
  {
    for (std::int32_t v : t)
    {
      if (v < 0 || static_cast<std::size_t>(v) >= n)
      {
        return fail("a triangle refers to a point that does not exist");
      }
    }
  }
  auto positiveOrZero = [](double x) { return x >= 0.0 && std::isfinite(x); };
  if (!positiveOrZero(options.MinimumSize) || !positiveOrZero(options.MaximumSize))
  {
    return fail("the minimum and maximum sizes must be finite and not negative");
  }
  if (!(options.MaximumRefinement >= 1.0) || !(options.MaximumCoarsening >= 1.0) ||
    !std::isfinite(options.MaximumRefinement) || !std::isfinite(options.MaximumCoarsening))
  {
    return fail("the maximum refinement and coarsening must be finite and at least 1");
  }
  if (!(options.Gradation > 1.0) || !std::isfinite(options.Gradation))
  {
    return fail("the gradation must be a finite number larger than 1");
  }
  const bool countAsked = options.TargetPoints > 0.0 || options.TargetCells > 0.0;
  if (!countAsked && !(options.TargetError > 0.0 && std::isfinite(options.TargetError)))
  {
    return fail("the target error must be a positive finite number");
  }
  if (!std::isfinite(options.TargetPoints) || !std::isfinite(options.TargetCells) ||
    options.TargetPoints < 0.0 || options.TargetCells < 0.0)
  {
    return fail("the target numbers of points and cells must be finite and not negative");
  }

  Vec2 lo = points[0], hi = points[0];
  for (const Vec2& p : points)
  {
    lo = { std::min(lo.x, p.x), std::min(lo.y, p.y) };
    hi = { std::max(hi.x, p.x), std::max(hi.y, p.y) };
  }
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double hMax = options.MaximumSize > 0.0 ? options.MaximumSize : extent;
  const double hMin = options.MinimumSize;
  if (hMin > hMax)
  {
    std::ostringstream msg;
    msg << "the minimum size " << hMin << " is larger than the maximum size " << hMax;
    return fail(msg.str());
  }

  const MeshNeighbours neighbours = meshNeighbours(n, triangles);
  // The current edge length at each node: the mean of its edges.
  std::vector<double> current(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int32_t count = neighbours.Offsets[i + 1] - neighbours.Offsets[i];
    for (std::int32_t o = neighbours.Offsets[i]; o < neighbours.Offsets[i + 1]; ++o)
    {
      current[i] += dist(points[i], points[neighbours.Ids[o]]);
    }
    current[i] = count > 0 ? current[i] / count : hMax;
  }

  std::vector<FieldCurvature> curvature(fields.size());
  std::vector<Sym2> metricSum(n, Sym2{ 0.0, 0.0, 0.0 });
  std::vector<std::vector<Sym2>> hessians(fields.size());
  for (std::size_t f = 0; f < fields.size(); ++f)
  {
    const auto& u = fields[f];
    if (u.size() != n)
    {
      std::ostringstream msg;
      msg << "solution field " << f << " has " << u.size() << " values for " << n << " points";
      return fail(msg.str());
    }
    double umin = HUGE_VAL, umax = -HUGE_VAL;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!std::isfinite(u[i]))
      {
        std::ostringstream msg;
        msg.precision(17);
        msg << "solution field " << f << " is " << u[i] << " at point " << i << " ("
            << points[i].x << ", " << points[i].y << ")";
        return fail(msg.str());
      }
      umin = std::min(umin, u[i]);
      umax = std::max(umax, u[i]);
    }
    curvature[f].Range = umax - umin;
    hessians[f] = recoverHessians(points, neighbours, u);
    curvature[f].Largest.resize(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      double l1, l2;
      Vec2 v;
      eigenSym2(hessians[f][i], l1, l2, v);
      curvature[f].Largest[i] = std::max(std::fabs(l1), std::fabs(l2));
    }
  }

  // Sizes for error level `level` (absolute for field 0; the others scaled by
  // their ranges when the error is relative).
  auto scaleOf = [&](std::size_t f) {
    if (!options.RelativeError)
    {
      return 1.0;
    }
    return curvature[f].Range > 0.0 ? curvature[f].Range : 1.0;
  };
  const SizeLimits limits{ options.MaximumRefinement, options.MaximumCoarsening, hMin, hMax };
  auto sizesWith = [&](double level, const SizeLimits& lim) {
    std::vector<double> h(n, lim.HMax);
    for (std::size_t f = 0; f < fields.size(); ++f)
    {
      const double eps = level * scaleOf(f);
      for (std::size_t i = 0; i < n; ++i)
      {
        const double L = curvature[f].Largest[i];
        if (L > 0.0)
        {
          h[i] = std::min(h[i], std::sqrt(eps / (InterpolationConstant * L)));
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      h[i] = std::min(h[i], current[i] * lim.Coarsening);
      h[i] = std::max(h[i], current[i] / lim.Refinement);
      h[i] = std::clamp(h[i], lim.HMin, lim.HMax);
      h[i] = std::max(h[i], 1e-12 * extent); // never zero
    }
    limitGradation(points, neighbours, options.Gradation, h);
    return h;
  };
  auto sizesFor = [&](double level) { return sizesWith(level, limits); };

  double level = options.TargetError;
  if (countAsked)
  {
    const bool byPoints = options.TargetPoints > 0.0;
    const double target = byPoints ? options.TargetPoints : options.TargetCells;
    auto countWith = [&](double lv, const SizeLimits& lim) {
      double p, c;
      predictCounts(points, triangles, sizesWith(lv, lim), p, c);
      return byPoints ? p : c;
    };
    auto count = [&](double lv) { return countWith(lv, limits); };
    // First, without clamps and gradation the count is K / level, K the
    // integral of the count's density at level 1: a guess from K, then steps
    // by the slope measured in log-log space settle in two or three counts.
    // The bracketed search below runs only where that does not settle.
    const double tolerance = 1e-3 * target;
    double K = 0.0;
    for (const auto& t : triangles)
    {
      const double area =
        0.5 * std::fabs(cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]));
      double density = 0.0; // mean over the corners of 1 / h^2 at level 1
      for (std::int32_t v : t)
      {
        double most = 0.0;
        for (std::size_t f = 0; f < fields.size(); ++f)
        {
          most = std::max(most, InterpolationConstant * curvature[f].Largest[v] / scaleOf(f));
        }
        density += most / 3.0;
      }
      K += area * density * (byPoints ? 2.0 : 4.0) / std::sqrt(3.0);
    }
    bool settled = false;
    if (K > 0.0 && std::isfinite(K))
    {
      double lv = K / target, previousLevel = 0.0, previousCount = 0.0;
      for (int step = 0; step < 6 && !settled; ++step)
      {
        const double c = count(lv);
        if (std::fabs(c - target) <= tolerance)
        {
          level = lv;
          settled = true;
          break;
        }
        double slope = 1.0; // -d log(count) / d log(level)
        if (previousLevel > 0.0 && c > 0.0 && previousCount > 0.0 && c != previousCount)
        {
          const double measured = -std::log(c / previousCount) / std::log(lv / previousLevel);
          slope = measured > 0.05 && measured < 3.0 ? measured : slope;
        }
        previousLevel = lv;
        previousCount = c;
        lv *= std::pow(c / target, 1.0 / slope);
        if (!(lv > 0.0) || !std::isfinite(lv))
        {
          break;
        }
      }
    }
    if (!settled)
    {
      // The count falls as the level rises; the bounds are where the clamps
      // (minimum size, maximum refinement) and (maximum size, coarsening) hold
      // everywhere.
      double largest = 0.0;
      for (std::size_t f = 0; f < fields.size(); ++f)
      {
        for (double L : curvature[f].Largest)
        {
          largest = std::max(largest, L * InterpolationConstant / scaleOf(f));
        }
      }
      if (largest <= 0.0)
      {
        largest = 1.0 / (extent * extent); // a linear field: every level gives hMax
      }
      double loLevel = 1e-30 * largest * extent * extent, hiLevel = 1e6 * largest * extent * extent;
      const double most = count(loLevel), fewest = count(hiLevel);
      if (target > most * 1.0000001 || target < fewest * 0.9999999)
      {
        // Out of reach: the closest sizes the limits allow, and the limit to
        // change with the value that reaches the target.
        const bool above = target > most;
        SizeFromSolutionResult r = finishSizes(points, triangles, hessians, curvature,
          sizesFor(above ? loLevel : hiLevel), above ? loLevel : hiLevel, limits, scaleOf);
        r.Warnings.add(above ? Notice::CountAboveLimits : Notice::CountBelowLimits,
          countAdvice(target, byPoints, above, above ? most : fewest, limits,
            options.MaximumSize > 0.0,
            [&](const SizeLimits& lim) { return countWith(above ? loLevel : hiLevel, lim); }));
        return r;
      }
      // Without clamps the count is proportional to 1 / level, so a secant step
      // in log-log space lands near the answer; bisection keeps the bracket.
      double loCount = most, hiCount = fewest;
      level = std::sqrt(loLevel * hiLevel);
      for (int it = 0; it < 100 && hiLevel > loLevel * (1.0 + 1e-12); ++it)
      {
        double guess = std::sqrt(loLevel * hiLevel);
        if (loCount > hiCount && it % 2 == 0)
        {
          const double t = std::log(loCount / target) / std::log(loCount / hiCount);
          const double secant = loLevel * std::pow(hiLevel / loLevel, t);
          if (secant > loLevel && secant < hiLevel)
          {
            guess = secant;
          }
        }
        const double c = count(guess);
        level = guess;
        if (std::fabs(c - target) <= tolerance)
        {
          break;
        }
        if (c > target)
        {
          loLevel = guess;
          loCount = c;
        }
        else
        {
          hiLevel = guess;
          hiCount = c;
        }
      }
    }
  }

  return finishSizes(points, triangles, hessians, curvature, sizesFor(level), level, limits, scaleOf);
}

} // namespace arm
