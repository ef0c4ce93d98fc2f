#include "ProgressPrinter.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"

#include <cstdio>

namespace metricalign
{
namespace cli
{

ProgressPrinter::ProgressPrinter(
  vtkAlgorithm* filter, const std::string& what, double quietSecondsAtMost)
  : Filter(filter)
  , What(what)
  , Callback(vtkSmartPointer<vtkCallbackCommand>::New())
  , Start(std::chrono::steady_clock::now())
  , QuietSecondsAtMost(quietSecondsAtMost)
{
  this->Callback->SetCallback(&ProgressPrinter::onProgress);
  this->Callback->SetClientData(this);
  this->Tag = filter->AddObserver(vtkCommand::ProgressEvent, this->Callback);
}

ProgressPrinter::~ProgressPrinter()
{
  this->Filter->RemoveObserver(this->Tag);
}

void ProgressPrinter::onProgress(vtkObject* caller, unsigned long, void* self, void* callData)
{
  auto* printer = static_cast<ProgressPrinter*>(self);
  const char* stage = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
  printer->print(*static_cast<double*>(callData), stage ? stage : "");
}

void ProgressPrinter::print(double fraction, const char* stage)
{
  const int tenth = static_cast<int>(fraction * 10.0);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  // A stage that moves slowly (a 10M-tet optimisation: 3.7 minutes between two tenths) still
  // gets a line every half minute in which it advanced.
  const bool overdue =
    seconds - this->LastSeconds >= this->QuietSecondsAtMost && fraction > this->LastFraction;
  // The executive's own start event has no stage yet.
  if (!*stage || (stage == this->LastStage && tenth == this->LastTenth && !overdue))
  {
    return;
  }
  this->LastStage = stage;
  this->LastTenth = tenth;
  this->LastSeconds = seconds;
  this->LastFraction = fraction;
  std::fprintf(stderr, "metricalign %s: [%7.1f s] %3d%% %s\n", this->What.c_str(), seconds,
    static_cast<int>(fraction * 100.0 + 0.5), stage);
  std::fflush(stderr);
}

} // namespace cli
} // namespace metricalign
