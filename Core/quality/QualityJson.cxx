#include "quality/QualityJson.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace metricalign
{

namespace
{

std::string number(double v)
{
  if (!std::isfinite(v))
  {
    return "null";
  }
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.15g", v);
  return buffer;
}

/// Writes `"key": value` pairs separated by commas.
class JsonObjectWriter
{
public:
  explicit JsonObjectWriter(std::ostringstream& out)
    : Out(out)
  {
  }
  void raw(const char* key, const std::string& value)
  {
    Out << (First ? "\n  \"" : ",\n  \"") << key << "\": " << value;
    First = false;
  }
  void real(const char* key, double v) { raw(key, number(v)); }
  void count(const char* key, std::size_t v) { raw(key, std::to_string(v)); }
  void statistic(const std::string& prefix, const Statistic& s)
  {
    const std::pair<const char*, double> fields[] = { { "_min", s.min }, { "_mean", s.mean },
      { "_max", s.max }, { "_p05", s.p05 }, { "_p25", s.p25 }, { "_p50", s.p50 },
      { "_p75", s.p75 }, { "_p95", s.p95 } };
    for (const auto& f : fields)
    {
      real((prefix + f.first).c_str(), f.second);
    }
    count((prefix + "_count").c_str(), s.count);
  }

private:
  std::ostringstream& Out;
  bool First = true;
};

template <class T, class F>
std::string array(const std::vector<T>& values, F format)
{
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    s += (i ? ", " : "") + format(values[i]);
  }
  return s + "]";
}

std::string histogramJson(const Histogram& h)
{
  std::string name;
  for (char c : h.name)
  {
    if (c == '"' || c == '\\')
    {
      name += '\\';
    }
    if (static_cast<unsigned char>(c) >= 0x20)
    {
      name += c;
    }
  }
  return "{\"name\": \"" + name + "\", \"bin_lower\": " + array(h.binLower, number) +
    ", \"bin_upper\": " + array(h.binUpper, number) + ", \"counts\": " +
    array(h.counts, [](std::int64_t c) { return std::to_string(c); }) + "}";
}

void writeSummary(JsonObjectWriter& w, const QualitySummary& s)
{
  w.count("vertices", s.vertices);
  w.count("tets", s.tets);
  w.count("edges", s.edges);
  w.real("edges_in_band", s.edgesInBand);
  w.real("aligned_edge_fraction", s.alignedEdgeFraction);
  w.real("aligned_angle_deg", s.alignedAngleDeg);
  w.real("complexity", s.complexity);
  w.real("tets_per_complexity", s.tetsPerComplexity);
  w.count("inverted_tets", s.invertedTets);
  w.real("quality_below_0.1", s.qualityBelow01Fraction);
  w.real("alignment_median_deg", s.alignment.p50);
  w.real("orthogonality_median_deg", s.orthogonality.p50);
  w.statistic("edge_length", s.edgeLength);
  w.statistic("quality", s.meanRatio);
  w.statistic("alignment", s.alignment);
  w.statistic("orthogonality", s.orthogonality);
  w.statistic("metric_volume", s.metricVolume);
}

} // namespace

std::string toJson(const QualitySummary& summary)
{
  std::ostringstream out;
  out << "{";
  JsonObjectWriter w(out);
  writeSummary(w, summary);
  out << "\n}\n";
  return out.str();
}

std::string toJson(const QualitySummary& summary, const std::vector<Histogram>& histograms)
{
  std::ostringstream out;
  out << "{";
  JsonObjectWriter w(out);
  writeSummary(w, summary);
  std::string list = "[";
  for (std::size_t i = 0; i < histograms.size(); ++i)
  {
    list += (i ? ",\n    " : "\n    ") + histogramJson(histograms[i]);
  }
  w.raw("histograms", list + (histograms.empty() ? "]" : "\n  ]"));
  out << "\n}\n";
  return out.str();
}

} // namespace metricalign
