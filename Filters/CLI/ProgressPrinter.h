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
/// filter's stage (its progress text) changes and every 10% within a stage. A run of minutes is
/// then visibly alive and says where its time goes.
class ProgressPrinter
{
public:
  ProgressPrinter(vtkAlgorithm* filter, const std::string& what);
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
};

} // namespace cli
} // namespace metricalign
