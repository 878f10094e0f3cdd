// The seeded random draws behind the fuzz cases, shared by the valid domains
// (FuzzDomains.cxx) and the bad inputs (FuzzBadInputs.cxx): a case is the
// sequence of draws from its seed, so the same seed gives the same case.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace armfuzz
{

class Draw
{
public:
  explicit Draw(std::uint64_t seed)
    : Rng(seed * 0x9E3779B97F4A7C15ull + 12345)
  {
  }
  double u() { return std::uniform_real_distribution<double>(0.0, 1.0)(this->Rng); }
  double range(double lo, double hi) { return lo + (hi - lo) * this->u(); }
  double logRange(double lo, double hi) { return lo * std::pow(hi / lo, this->u()); }
  int pick(int n) { return static_cast<int>(this->Rng() % static_cast<std::uint64_t>(n)); }
  bool chance(double p) { return this->u() < p; }

private:
  std::mt19937_64 Rng;
};

} // namespace armfuzz
