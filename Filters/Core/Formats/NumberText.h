// Numbers appended to a file's text in their shortest exact form (a real
// reads back to the same double), for the Medit and Gmsh writers.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

namespace arm
{
namespace formats
{
inline void appendReal(std::string& text, double v)
{
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  text.append(buffer, r.ptr);
}

inline void appendInteger(std::string& text, std::int64_t v)
{
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  text.append(buffer, r.ptr);
}
} // namespace formats
} // namespace arm
