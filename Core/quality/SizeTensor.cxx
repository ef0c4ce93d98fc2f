#include "quality/SizeTensor.h"

#include <algorithm>
#include <cmath>

namespace metricalign
{

Metric sizeTensor(const Metric& m)
{
  const MetricEigen e = decompose(m);
  Vec3 h;
  for (int i = 0; i < 3; ++i)
  {
    // A non-positive eigenvalue has no finite size; clamp so the glyph stays drawable.
    h[i] = 1.0 / std::sqrt(std::max(e.lambda[i], 1e-300));
  }
  return Metric::fromEigen(h, e.R);
}

} // namespace metricalign
