/// \file Progress.h
/// \brief Progress and cancellation observer passed into long-running Core operations.
///
/// Core never owns global state: the caller hands an observer to each call. Operations
/// report a fraction in [0, 1] and a short stage name, and poll `shouldAbort()` at least
/// every few milliseconds of work so that an abort is honoured within a second.
#pragma once

#include <string>

namespace metricalign
{

class ProgressObserver
{
public:
  virtual ~ProgressObserver() = default;
  /// Called with the overall fraction done in [0, 1] and the current stage name.
  virtual void progress(double /*fraction*/, const char* /*stage*/) {}
  /// Return true to ask the running operation to stop as soon as possible.
  virtual bool shouldAbort() { return false; }
};

/// Observer that ignores progress and never aborts.
class NullProgress final : public ProgressObserver
{
};

/// Maps a sub-range [begin, end] of the overall fraction onto a nested operation.
class ProgressRange final : public ProgressObserver
{
public:
  ProgressRange(ProgressObserver& parent, double begin, double end)
    : Parent(parent)
    , Begin(begin)
    , End(end)
  {
  }
  void progress(double fraction, const char* stage) override
  {
    Parent.progress(Begin + (End - Begin) * fraction, stage);
  }
  bool shouldAbort() override { return Parent.shouldAbort(); }

private:
  ProgressObserver& Parent;
  double Begin;
  double End;
};

/// Thrown by Core operations when the observer asked to abort.
struct AbortedError
{
  std::string stage;
};

} // namespace metricalign
