/// \file SizeTensor.h
/// \brief Size tensor S = M^(-1/2) of a metric, for display.
///
/// S = R diag(h) R^T with h_i = lambda_i^(-1/2): the image of the unit sphere under S is the
/// unit ball of M, so ParaView's Tensor Glyph of S (eigenvalue scaling) draws the metric's
/// ellipsoid with semi-axes equal to the sizes. VTK order, like Metric.
#pragma once

#include "metric/Metric.h"

namespace metricalign
{

Metric sizeTensor(const Metric& m);

} // namespace metricalign
