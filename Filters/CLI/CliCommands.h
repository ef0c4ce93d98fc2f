/// \file CliCommands.h
/// \brief The `metricalign` sub-commands, one function each (see metricalign.cxx for the table).
#pragma once

#include "CliSupport.h"

namespace metricalign
{
namespace cli
{
int runQualityCommand(const Arguments& args, CollectingOutputWindow* log);
int runAnalyticCommand(const Arguments& args, CollectingOutputWindow* log);
int runBoxCommand(const Arguments& args, CollectingOutputWindow* log);
int runAdaptCommand(const Arguments& args, CollectingOutputWindow* log);
int runConvertCommand(const Arguments& args, CollectingOutputWindow* log);
int runMetricCommand(const Arguments& args, CollectingOutputWindow* log);
} // namespace cli
} // namespace metricalign
