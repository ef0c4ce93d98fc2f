/// \file ProgressPrinter.h
/// \brief `--progress`: a filter's progress as lines on stderr, for batch runs and logs.
#pragma once

#include "vtkSmartPointer.h"

#include <chrono>
#include <string>

class vtkAlgorithm;
class vtkCallbackCommand;
class vtkObject;

namespace metricalign
{
namespace cli
{

/// While alive, prints "metricalign adapt: [  12.3 s]  37% optimisation" to stderr when the
/// filter's stage (its progress text) changes, every 10% within a stage, and at least every
/// 30 s in which the progress advanced. A run of minutes is then visibly alive and says where
/// its time goes.
class ProgressPrinter
{
public:
  /// `quietSecondsAtMost`: the longest time without a line while the progress advances.
  ProgressPrinter(vtkAlgorithm* filter, const std::string& what, double quietSecondsAtMost = 30.0);
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

private:
  static void onProgress(vtkObject* caller, unsigned long, void* self, void* callData);
  void print(double fraction, const char* stage);

  vtkAlgorithm* Filter;
  std::string What;
  vtkSmartPointer<vtkCallbackCommand> Callback;
  unsigned long Tag = 0;
  std::chrono::steady_clock::time_point Start;
  std::string LastStage;
  int LastTenth = -1;
  double LastSeconds = 0.0;
  double LastFraction = 0.0;
  double QuietSecondsAtMost;
};

} // namespace cli
} // namespace metricalign
