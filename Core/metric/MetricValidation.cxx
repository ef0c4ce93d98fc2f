#include "metric/MetricValidation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace metricalign
{

namespace
{

const char* const kNames6[6] = { "XX", "YY", "ZZ", "XY", "YZ", "XZ" };
const char* const kNames9[9] = { "XX", "XY", "XZ", "YX", "YY", "YZ", "ZX", "ZY", "ZZ" };
constexpr double kTinyEigenvalue = 1e-300;
constexpr double kRelativeFloor = 1e-12;

std::string pointPrefix(std::size_t id)
{
  return "point " + std::to_string(id) + ": ";
}

/// Empty if all finite, else "non-finite value in component XY = nan, ZZ = inf".
std::string nonFiniteMessage(const double* t, int numComponents)
{
  std::ostringstream s;
  const char* const* names = numComponents == 6 ? kNames6 : kNames9;
  bool first = true;
  for (int k = 0; k < numComponents; ++k)
  {
    if (!std::isfinite(t[k]))
    {
      s << (first ? "non-finite value in component " : ", ") << names[k] << " = " << t[k];
      first = false;
    }
  }
  return s.str();
}

/// Reads a 9-component tensor; fills `m` (symmetrised) or returns the asymmetry error.
std::string readNine(const double* t, double tolerance, Metric& m, bool& symmetrised)
{
  double largest = 0.0;
  for (int k = 0; k < 9; ++k)
  {
    largest = std::max(largest, std::abs(t[k]));
  }
  const double tol = tolerance * largest;
  // Off-diagonal pairs (i,j)/(j,i) in row-major order, with the Metric slot they fill.
  const int upper[3] = { 1, 5, 2 }; // XY, YZ, XZ
  const int lower[3] = { 3, 7, 6 }; // YX, ZY, ZX
  symmetrised = false;
  for (int p = 0; p < 3; ++p)
  {
    const double diff = std::abs(t[upper[p]] - t[lower[p]]);
    if (diff > tol)
    {
      std::ostringstream s;
      s << "tensor is not symmetric (|" << kNames9[upper[p]] << "-" << kNames9[lower[p]]
        << "| = " << diff << " > " << tol << ")";
      return s.str();
    }
    symmetrised |= diff > 0.0;
  }
  m = Metric(t[0], t[4], t[8], 0.5 * (t[1] + t[3]), 0.5 * (t[5] + t[7]), 0.5 * (t[2] + t[6]));
  return std::string();
}

std::string eigenvalueList(const Vec3& lambda)
{
  std::ostringstream s;
  s << "(" << lambda[0] << ", " << lambda[1] << ", " << lambda[2] << ")";
  return s.str();
}

/// Checks positive definiteness, repairing if allowed. Returns an error message or "".
std::string checkDefinite(Metric& m, const MetricValidationOptions& options, bool& repaired)
{
  repaired = false;
  const MetricEigen e = decompose(m);
  const bool definite = e.lambda[2] > 0.0;
  if (options.repair == MetricRepair::Fail)
  {
    return definite ? std::string()
                    : "metric is not positive definite, eigenvalues " + eigenvalueList(e.lambda);
  }
  if (!(e.lambda[0] > 0.0) && !(options.minEigenvalue > 0.0))
  {
    return "metric has no positive eigenvalue and cannot be repaired (set a minimum eigenvalue), "
           "eigenvalues " +
      eigenvalueList(e.lambda);
  }
  const double floor =
    std::max({ options.minEigenvalue, kRelativeFloor * e.lambda[0], kTinyEigenvalue });
  if (e.lambda[2] >= floor)
  {
    return std::string();
  }
  m = Metric::fromEigen(e.lambda.cwiseMax(floor), e.R);
  repaired = true;
  return std::string();
}

} // namespace

MetricValidationResult convertMetrics(const double* values, std::size_t numPoints,
  int numComponents, const MetricValidationOptions& options, std::vector<Metric>& out)
{
  MetricValidationResult result;
  out.clear();
  auto fail = [&](const std::string& message)
  {
    result.ok = false;
    result.message = message;
    out.clear();
    return result;
  };
  if (numComponents != 6 && numComponents != 9)
  {
    return fail("metric array must have 6 or 9 components, got " + std::to_string(numComponents));
  }
  if (numPoints == 0)
  {
    return result;
  }
  if (values == nullptr)
  {
    return fail("metric array has no values for " + std::to_string(numPoints) + " points");
  }
  out.resize(numPoints);
  for (std::size_t i = 0; i < numPoints; ++i)
  {
    const double* t = values + i * static_cast<std::size_t>(numComponents);
    const std::string bad = nonFiniteMessage(t, numComponents);
    if (!bad.empty())
    {
      return fail(pointPrefix(i) + bad);
    }
    Metric m(t[0], t[1], t[2], t[3], t[4], t[5]);
    if (numComponents == 9)
    {
      bool symmetrised = false;
      const std::string asym = readNine(t, options.symmetryTolerance, m, symmetrised);
      if (!asym.empty())
      {
        return fail(pointPrefix(i) + asym);
      }
      result.symmetrisedCount += symmetrised ? 1 : 0;
    }
    bool repaired = false;
    const std::string indefinite = checkDefinite(m, options, repaired);
    if (!indefinite.empty())
    {
      return fail(pointPrefix(i) + indefinite);
    }
    result.repairedCount += repaired ? 1 : 0;
    out[i] = m;
  }
  return result;
}

} // namespace metricalign
