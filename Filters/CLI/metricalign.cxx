// metricalign: command line front end to MetricAlign, driving the same Core through the same
// VTK filters as the ParaView plugin. One sub-command per entry of kCommands.
#include "CliCommands.h"
#include "CliSupport.h"

#include "vtkLogger.h"
#include "vtkNew.h"

#include <iostream>
#include <string>

namespace
{
using namespace metricalign::cli;

const Command kCommands[] = {
  { "quality", "metricalign quality MESH [--metric ARRAY] [--json FILE]", runQualityCommand },
  { "adapt",
    "metricalign adapt IN [--metric ARRAY] -o OUT.vtu [--placement standard|aligned|orthogonal]\n"
    "            [--input-points auto|replace|keep] [--json FILE] [--feature-angle DEG]\n"
    "            [--keep-boundary] [--single-fill] [--no-wall-traces] [--gradation B]\n"
    "            [--max-iterations N] [--regions ARRAY] [--boundary-regions ARRAY]\n"
    "            [--allow-large] [--quality] [--repair] [--progress]",
    runAdaptCommand },
  { "analytic",
    "metricalign analytic IN --kind uniform|cube-linear|polar-1 [--h0 H0] [--h H] -o OUT.vtu",
    runAnalyticCommand },
  { "box", "metricalign box N -o OUT.vtu   (unit box, N^3 hexahedra split into 6 tetrahedra each)",
    runBoxCommand },
  { "convert",
    "metricalign convert IN OUT   (.vtu/.vtk <-> .mesh/.meshb, solution in .sol/.solb beside)\n"
    "            [--version 0-4] [--metric ARRAY] [--all-point-arrays] [--solution FILE]\n"
    "            [--no-solution] [--tets-only]",
    runConvertCommand },
  { "metric",
    "metricalign metric IN --field NAME (--complexity C | --vertices N) [--p P] [--hmin H]\n"
    "            [--hmax H] [--max-anisotropy A] [--gradation B] [--component K]\n"
    "            [--fields \"A,B:1\"] [--fit-degree 2|3] [--allow-large] -o OUT.vtu",
    runMetricCommand },
};

void printUsage(std::ostream& out)
{
  out << "usage:\n";
  for (const Command& c : kCommands)
  {
    out << "  " << c.usage << "\n";
  }
  out << "MESH/IN: .vtu, .pvtu (all pieces), .vtm (zones and boundary patches as one domain) "
         "or legacy .vtk unstructured grid. Exit status 0 on success, 1 on bad "
         "input.\n";
}
} // namespace

int main(int argc, char** argv)
{
  // Errors reach the user as one line; VTK's own logger would print each one with a banner.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<CollectingOutputWindow> log;
  vtkOutputWindow::SetInstance(log);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
  {
    printUsage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 1 : 0;
  }
  const std::string name = argv[1];
  for (const Command& command : kCommands)
  {
    if (name != command.name)
    {
      continue;
    }
    try
    {
      return command.run(parseArguments(argc, argv, 2), log);
    }
    catch (const std::exception& e)
    {
      std::cerr << "metricalign " << name << ": " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "metricalign: unknown command '" << name << "'\n";
  printUsage(std::cerr);
  return 1;
}
