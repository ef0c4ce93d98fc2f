#include "metric/MetricGradation.h"

namespace metricalign
{

GradationResult applyGradation(std::vector<Metric>& /*metrics*/, const std::vector<Vec3>& /*points*/,
  const std::vector<std::array<int, 2>>& /*edges*/, double /*beta*/, int /*maxIterations*/)
{
  return GradationResult();
}

} // namespace metricalign
