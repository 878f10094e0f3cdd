// What a Core call tells its caller besides its data: an outcome code that
// control flow may test, the user's message, and warnings as codes with their
// text. Callers decide by the codes; the text is only ever shown.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace arm
{

/// How a call ended.
enum class Outcome
{
  Ok,
  /// The progress callback asked to stop.
  Aborted,
  /// The input is wrong (the message says what and where).
  BadInput,
  /// The mesh asked for cannot fit in the memory available.
  TooLarge,
  /// The front stopped at FrontOptions::MaxTriangles, as asked.
  TriangleLimit,
  /// The front could not close.
  FrontFailed,
  /// A patch or an old mesh's boundary meets itself at a single vertex.
  MeetsItself,
  /// A broken invariant (a bug).
  Internal,
};

/// What a warning is about.
enum class Notice
{
  /// Kept edges longer than the sizes at their ends made the mesh coarser.
  KeptEdgeFloor,
  /// A gap too narrow to resolve holds thin triangles.
  UnresolvedGap,
  /// Triangles below the angle bar.
  AngleBar,
  /// The mesh was made on one thread where several were asked.
  OneThread,
  /// A point or cell count beyond what the size limits allow.
  CountAboveLimits,
  CountBelowLimits,
  Other,
};

struct Warning
{
  Notice Code = Notice::Other;
  std::string Text;
};

/// Warnings in the order they were given.
class WarningList
{
public:
  /// Adds a warning; an empty text adds nothing.
  void add(Notice code, std::string text)
  {
    if (!text.empty())
    {
      this->Items.push_back({ code, std::move(text) });
    }
  }
  /// Adds the other list's warnings whose text this list does not hold yet.
  void merge(const WarningList& other)
  {
    for (const Warning& w : other.Items)
    {
      if (!this->holdsText(w.Text))
      {
        this->Items.push_back(w);
      }
    }
  }
  bool has(Notice code) const
  {
    for (const Warning& w : this->Items)
    {
      if (w.Code == code)
      {
        return true;
      }
    }
    return false;
  }
  void remove(Notice code)
  {
    std::vector<Warning> kept;
    for (Warning& w : this->Items)
    {
      if (w.Code != code)
      {
        kept.push_back(std::move(w));
      }
    }
    this->Items = std::move(kept);
  }
  bool empty() const { return this->Items.empty(); }
  const std::vector<Warning>& items() const { return this->Items; }
  /// The texts joined by "; ", for the user.
  std::string text() const
  {
    std::string all;
    for (const Warning& w : this->Items)
    {
      all += (all.empty() ? "" : "; ") + w.Text;
    }
    return all;
  }

private:
  bool holdsText(const std::string& text) const
  {
    for (const Warning& w : this->Items)
    {
      if (w.Text == text)
      {
        return true;
      }
    }
    return false;
  }
  std::vector<Warning> Items;
};

/// The message of Outcome::Aborted, the same wherever meshing stops.
inline const char* abortedMessage()
{
  return "meshing was aborted";
}

/// Marks a result (anything with Ok, Code and Error) as aborted.
template <class Result>
void markAborted(Result& result)
{
  result.Ok = false;
  result.Code = Outcome::Aborted;
  result.Error = abortedMessage();
}

} // namespace arm
