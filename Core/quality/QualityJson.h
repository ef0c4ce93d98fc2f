/// \file QualityJson.h
/// \brief JSON serialisation of a QualitySummary (and optionally its histograms).
///
/// One flat object of snake_case keys: vertices, tets, edges, edges_in_band,
/// aligned_edge_fraction, aligned_angle_deg, complexity, tets_per_complexity, inverted_tets,
/// quality_below_0.1, and for each statistic <prefix>_{min,mean,max,p05,p25,p50,p75,p95,count}
/// with prefixes edge_length, quality, alignment (plus alignment_median_deg),
/// orthogonality (plus orthogonality_median_deg), metric_volume. Numbers are printed with 15
/// significant digits; NaN / inf become null, so the output is always valid JSON.
/// With histograms: an extra key "histograms": [{"name", "bin_lower", "bin_upper", "counts"}].
#pragma once

#include "quality/Histogram.h"
#include "quality/QualitySummary.h"

#include <string>
#include <vector>

namespace metricalign
{

std::string toJson(const QualitySummary& summary);
std::string toJson(const QualitySummary& summary, const std::vector<Histogram>& histograms);

} // namespace metricalign
