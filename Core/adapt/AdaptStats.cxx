#include "adapt/AdaptStats.h"

#include <cstdio>
#include <sstream>

namespace metricalign
{

namespace
{
std::string quoted(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"' || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    }
    else
    {
      out += c;
    }
  }
  return out + "\"";
}
} // namespace

double AdaptStats::secondsOf(const std::string& stage) const
{
  double s = 0.0;
  for (const auto& p : stageSeconds)
  {
    if (p.first == stage)
    {
      s += p.second;
    }
  }
  return s;
}

std::string AdaptStats::toJson() const
{
  std::ostringstream o;
  o.precision(10);
  o << "{\"seconds\":{";
  for (std::size_t i = 0; i < stageSeconds.size(); ++i)
  {
    o << (i ? "," : "") << quoted(stageSeconds[i].first) << ":" << stageSeconds[i].second;
  }
  o << (stageSeconds.empty() ? "" : ",") << "\"total\":" << totalSeconds << "}";
  o << ",\"input_vertices\":" << inputVertices << ",\"input_tets\":" << inputTets
    << ",\"vertices\":" << vertices << ",\"tets\":" << tets << ",\"inserted\":" << inserted
    << ",\"placement_used\":" << quoted(placementUsed)
    << ",\"lattice_flood\":" << (pointLocalFlood ? "true" : "false")
    << ",\"lattice_refilled\":" << (latticeRefilled ? "true" : "false")
    << ",\"wall_traces\":" << wallTraces
    << ",\"input_points_kept\":" << (inputPointsKept ? "true" : "false")
    << ",\"input_edges_in_band\":" << inputEdgesInBand
    << ",\"input_quality_min\":" << inputMinQuality << ",\"input_aligned\":" << inputAligned
    << ",\"rejected_too_close\":" << rejectedTooClose << ",\"rejected_outside\":" << rejectedOutside
    << ",\"split\":" << split << ",\"collapsed\":" << collapsed << ",\"swapped\":" << swapped
    << ",\"smoothed\":" << smoothed << ",\"ridge_edges\":" << ridgeEdges
    << ",\"corners\":" << corners << ",\"iterations\":" << iterations
    << ",\"changes_per_iteration\":[";
  for (std::size_t i = 0; i < changesPerIteration.size(); ++i)
  {
    o << (i ? "," : "") << changesPerIteration[i];
  }
  o << "]"
    << ",\"predicted_tets\":" << predictedTets << ",\"edges_in_band\":" << edgesInBand
    << ",\"quality_min\":" << minQuality << ",\"quality_mean\":" << meanQuality
    << ",\"edge_length_min\":" << minEdgeLength << ",\"edge_length_max\":" << maxEdgeLength
    << ",\"targets_not_met\":[";
  for (std::size_t i = 0; i < targetsNotMet.size(); ++i)
  {
    o << (i ? "," : "") << quoted(targetsNotMet[i]);
  }
  o << "]}";
  return o.str();
}

} // namespace metricalign
