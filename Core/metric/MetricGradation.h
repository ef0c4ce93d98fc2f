/// \file MetricGradation.h
/// \brief Size-gradation control of an anisotropic metric field (placeholder, see .cxx).
#pragma once

#include "metric/Metric.h"

#include <array>
#include <cstddef>
#include <vector>

namespace metricalign
{

struct GradationResult
{
  int iterations = 0;
  std::size_t modifiedPoints = 0;
  bool converged = false;
};

GradationResult applyGradation(std::vector<Metric>& metrics, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 2>>& edges, double beta, int maxIterations = 100);

} // namespace metricalign
