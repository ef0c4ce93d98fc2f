// Tests of the CLI's `--progress` printer (Filters/CLI/ProgressPrinter.h) on a real filter's
// progress events.
#include "ProgressPrinter.h"

#include "vtkAnalyticMetric.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <string>

namespace
{
std::size_t countLines(const std::string& text, const std::string& needle)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
  {
    ++n;
  }
  return n;
}

/// stderr of three reports of one stage within one tenth (41%, 42%, 43%).
std::string printedForSlowStage(double quietSecondsAtMost)
{
  vtkNew<vtkAnalyticMetric> filter;
  testing::internal::CaptureStderr();
  {
    metricalign::cli::ProgressPrinter printer(filter, "adapt", quietSecondsAtMost);
    filter->SetProgressText("optimisation");
    for (double f : { 0.41, 0.42, 0.43 })
    {
      filter->UpdateProgress(f);
    }
  }
  return testing::internal::GetCapturedStderr();
}
} // namespace

TEST(ProgressPrinter, OneLinePerTenthWhileTheStageMovesQuickly)
{
  const std::string out = printedForSlowStage(30.0);
  EXPECT_EQ(countLines(out, "optimisation"), 1u) << out;
  EXPECT_NE(out.find("41% optimisation"), std::string::npos) << out;
}

TEST(ProgressPrinter, ALineWheneverTheQuietIntervalPassedAndTheStageAdvanced)
{
  // A quiet interval of 0 s stands for a stage that takes minutes per tenth (a 10M-tet
  // optimisation): every advance is then overdue and printed.
  const std::string out = printedForSlowStage(0.0);
  EXPECT_EQ(countLines(out, "optimisation"), 3u) << out;
  EXPECT_NE(out.find("43% optimisation"), std::string::npos) << out;
}
