#include "metric/MultiscaleMetric.h"

#include "mesh/MeshEdges.h"
#include "metric/MetricBounds.h"
#include "metric/MetricGradation.h"
#include "metric/MetricIntersection.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

namespace metricalign
{

double metricComplexity(const TetMesh& mesh, const std::vector<Metric>& metrics)
{
  double c = 0.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const auto& tet = mesh.tets[t];
    double s = 0.0;
    for (int i : tet)
    {
      s += std::sqrt(std::max(metrics[static_cast<std::size_t>(i)].determinant(), 0.0));
    }
    c += std::abs(signedVolume(mesh, static_cast<int>(t))) * 0.25 * s;
  }
  return c;
}

namespace
{

struct PointEigen
{
  Vec3 mu; ///< |lambda_i|
  Mat3 R;
};

struct Field
{
  std::vector<PointEigen> eigen;
  double noise = 0.0; ///< |lambda| at or below this counts as zero
  double scale = 1.0; ///< D_k: this field alone meets the target
};

struct FloorCounts
{
  std::size_t floored = 0;
  std::size_t zero = 0;
};

/// Eigenvalues of D det(|H|)^-a |H| with the floor by h_max (see the header).
Vec3 lpEigenvalues(
  const Vec3& mu, double logD, double a, double eMin, double noise, FloorCounts& counts)
{
  bool inF[3];
  int nF = 0;
  for (int i = 0; i < 3; ++i)
  {
    inF[i] = !(mu[i] > noise);
    nF += inF[i] ? 1 : 0;
  }
  const double logEMin = std::log(eMin);
  Vec3 e;
  for (int pass = 0; pass < 4; ++pass)
  {
    double logP = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      logP += inF[i] ? 0.0 : std::log(mu[i]);
    }
    const double logT = nF > 0 ? (logEMin - (logD - a * logP)) / (1.0 - a * nF) : 0.0;
    const double logG = logD - a * (logP + nF * logT);
    bool changed = false;
    for (int i = 0; i < 3; ++i)
    {
      if (inF[i])
      {
        e[i] = eMin;
        continue;
      }
      const double logE = logG + std::log(mu[i]);
      e[i] = std::exp(logE);
      if (logE < logEMin)
      {
        inF[i] = true;
        ++nF;
        changed = true;
      }
    }
    if (!changed)
    {
      break;
    }
  }
  counts.floored += nF > 0 ? 1 : 0;
  counts.zero += nF == 3 ? 1 : 0;
  return e;
}

struct Evaluation
{
  double complexity = 0.0;
  FloorCounts counts;
};

struct Problem
{
  const TetMesh& mesh;
  std::vector<double> pointVolume; ///< sum over incident tets of |V| / 4
  std::vector<std::array<int, 2>> edges;
  double a = 1.0 / 7.0;
  double eMin = 0.0;
  MetricBounds bounds;
  double gradation = 0.0;

  double complexity(const std::vector<Metric>& metrics) const
  {
    double c = 0.0;
    for (std::size_t i = 0; i < metrics.size(); ++i)
    {
      c += pointVolume[i] * std::sqrt(std::max(metrics[i].determinant(), 0.0));
    }
    return c;
  }

  Evaluation evaluate(const std::vector<const Field*>& fields, double logD, bool grade,
    std::vector<Metric>& out) const
  {
    Evaluation ev;
    out.resize(mesh.points.size());
    for (std::size_t i = 0; i < out.size(); ++i)
    {
      Metric m;
      for (std::size_t k = 0; k < fields.size(); ++k)
      {
        const Field& f = *fields[k];
        const PointEigen& pe = f.eigen[i];
        // Points of no tet (a quadratic cell's mid-edge nodes, orphans) are not counted as
        // floored or zero-Hessian points: they are no part of the mesh the sizes are for.
        FloorCounts notCounted;
        const Vec3 e = lpEigenvalues(pe.mu, logD + std::log(f.scale), a, eMin, f.noise,
          pointVolume[i] > 0.0 ? ev.counts : notCounted);
        const Metric mk = Metric::fromEigen(e, pe.R);
        m = k == 0 ? mk : intersect(m, mk);
      }
      out[i] = applyBounds(m, bounds);
    }
    if (grade && gradation > 0.0)
    {
      applyGradation(out, mesh.points, edges, gradation);
    }
    ev.complexity = complexity(out);
    return ev;
  }
};

struct ScaleSolution
{
  double logD = 0.0;
  double complexity = 0.0;
  int iterations = 0;
  bool reached = false;
  FloorCounts counts;
};

/// Safeguarded secant on y(x) = log C(e^x) - log target, C non-decreasing.
ScaleSolution solveScale(const std::function<Evaluation(double)>& eval, double target, double x0,
  double tolerance, int maxIterations)
{
  const double logTarget = std::log(target);
  ScaleSolution s;
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  double xPrev = 0.0;
  double yPrev = 0.0;
  bool havePrev = false;
  double x = x0;
  for (int it = 0; it < maxIterations; ++it)
  {
    const Evaluation ev = eval(x);
    s.iterations = it + 1;
    s.logD = x;
    s.complexity = ev.complexity;
    s.counts = ev.counts;
    if (!(ev.complexity > 0.0))
    {
      return s;
    }
    const double y = std::log(ev.complexity) - logTarget;
    if (std::abs(std::expm1(y)) <= tolerance)
    {
      s.reached = true;
      return s;
    }
    (y < 0 ? lo : hi) = x;
    double slope = 1.5; // C ~ D^(3/2) without bounds
    if (havePrev && x != xPrev)
    {
      const double secant = (y - yPrev) / (x - xPrev);
      if (secant > 1e-3)
      {
        slope = std::min(secant, 10.0);
      }
    }
    double next = x - y / slope;
    if (std::isfinite(lo) && std::isfinite(hi) && !(next > lo && next < hi))
    {
      next = 0.5 * (lo + hi);
    }
    // Far from the bracket, never jump more than a factor e^8 in D at once.
    next = std::min(std::max(next, x - 8.0), x + 8.0);
    xPrev = x;
    yPrev = y;
    havePrev = true;
    x = next;
  }
  return s;
}

std::string formatNumber(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

} // namespace

MultiscaleResult computeMultiscaleMetric(const TetMesh& mesh,
  const std::vector<std::vector<SymmetricTensor>>& hessians, const std::vector<double>& fieldRanges,
  const MultiscaleOptions& options, ProgressObserver* progress)
{
  MultiscaleResult result;
  result.targetComplexity = options.targetComplexity;
  auto fail = [&result](const std::string& message)
  {
    result.ok = false;
    result.reached = false;
    result.message = message;
    result.metrics.clear();
    return result;
  };
  const std::size_t n = mesh.points.size();
  if (n < 4 || mesh.tets.empty())
  {
    return fail("the multiscale metric needs a 3D mesh with at least 4 points and one tetrahedron");
  }
  if (hessians.empty())
  {
    return fail("no field was given");
  }
  for (const auto& h : hessians)
  {
    if (h.size() != n)
    {
      return fail("a Hessian field does not have one tensor per point");
    }
  }
  if (!(options.p >= 1.0 && options.p <= 1e3))
  {
    return fail("p must be in [1, 1000] (got " + formatNumber(options.p) + ")");
  }
  const double target = options.targetComplexity;
  if (!(target > 0.0) || !std::isfinite(target))
  {
    return fail(
      "the target complexity must be a positive number (got " + formatNumber(target) + ")");
  }
  if (kTetsPerComplexity * target > options.maxPredictedTets && !options.allowLarge)
  {
    return fail("the target complexity " + formatNumber(target) + " predicts about " +
      formatNumber(kVerticesPerComplexity * target) + " vertices (" +
      formatNumber(kTetsPerComplexity * target) + " tetrahedra), more than the limit of " +
      formatNumber(options.maxPredictedTets) +
      " tetrahedra; lower the target or allow large output");
  }
  if (options.hMin < 0.0 || options.hMax < 0.0 ||
    !(options.hMin <= options.hMax || options.hMax == 0.0))
  {
    return fail("need 0 <= h_min <= h_max (got h_min " + formatNumber(options.hMin) + ", h_max " +
      formatNumber(options.hMax) + ")");
  }
  if (options.maxAnisotropy != 0.0 && !(options.maxAnisotropy >= 1.0))
  {
    return fail("the maximum anisotropy must be >= 1 or 0 for none");
  }
  if (options.gradation != 0.0 && !(options.gradation > 1.0 && std::isfinite(options.gradation)))
  {
    return fail(
      "the gradation must be > 1 or 0 for none (got " + formatNumber(options.gradation) + ")");
  }

  Problem problem{ mesh, {}, {}, 1.0 / (2.0 * options.p + 3.0), 0.0, {}, options.gradation };
  Vec3 lo = mesh.points[0];
  Vec3 hi = mesh.points[0];
  for (const Vec3& x : mesh.points)
  {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double diagonal = (hi - lo).norm();
  problem.pointVolume.assign(n, 0.0);
  double volume = 0.0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
  {
    const double v = std::abs(signedVolume(mesh, static_cast<int>(t)));
    volume += v;
    for (int i : mesh.tets[t])
    {
      problem.pointVolume[static_cast<std::size_t>(i)] += 0.25 * v;
    }
  }
  if (!(volume > 0.0))
  {
    return fail("the mesh has no volume");
  }
  const bool autoHMax = options.hMax == 0.0;
  const double hMax = autoHMax ? diagonal : options.hMax;
  result.hMaxUsed = hMax;
  problem.eMin = 1.0 / (hMax * hMax);
  problem.bounds.hMin = options.hMin;
  problem.bounds.hMax = hMax;
  if (options.maxAnisotropy >= 1.0)
  {
    problem.bounds.maxAnisotropy = options.maxAnisotropy;
  }
  if (options.gradation > 0.0)
  {
    problem.edges = extractEdges(mesh.tets, n).edges;
  }

  // Eigen-decompositions of the absolute Hessians; flat fields are set aside.
  std::vector<Field> fields(hessians.size());
  std::vector<const Field*> active;
  for (std::size_t k = 0; k < hessians.size(); ++k)
  {
    Field& f = fields[k];
    f.eigen.resize(n);
    double largest = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const SymmetricTensor& h = hessians[k][i];
      Mat3 m;
      m << h[0], h[3], h[5], h[3], h[1], h[4], h[5], h[4], h[2];
      if (!m.allFinite())
      {
        return fail("point " + std::to_string(i) + ": the Hessian is not finite");
      }
      const Eigen::SelfAdjointEigenSolver<Mat3> es(m);
      f.eigen[i].mu = es.eigenvalues().cwiseAbs();
      f.eigen[i].R = es.eigenvectors();
      largest = std::max(largest, f.eigen[i].mu.maxCoeff());
    }
    const double range = k < fieldRanges.size() ? fieldRanges[k] : -1.0;
    const bool flat =
      !(largest > 0.0) || (range >= 0.0 && largest * diagonal * diagonal <= 1e-8 * range);
    if (flat)
    {
      ++result.flatFields;
      continue;
    }
    f.noise = 1e-10 * largest;
    active.push_back(&f);
  }
  if (progress)
  {
    progress->progress(0.2, "multiscale metric");
  }

  if (active.empty())
  {
    // Nothing to adapt to: a uniform metric (h_max, or the target's size when h_max is automatic).
    const double h = autoHMax ? std::cbrt(volume / target) : hMax;
    result.metrics.assign(n, applyBounds(Metric::isotropic(h), problem.bounds));
    result.zeroHessianPoints = n * hessians.size();
    result.complexity = problem.complexity(result.metrics);
    result.predictedVertices = kVerticesPerComplexity * result.complexity;
    result.reached = std::abs(result.complexity / target - 1.0) <= 0.02;
    std::ostringstream os;
    os << "the Hessian is zero everywhere (constant or linear field"
       << (hessians.size() > 1 ? "s" : "") << "): the metric is uniform with size "
       << formatNumber(h) << (autoHMax ? " (chosen to meet the target complexity)" : " (h_max)");
    if (!result.reached)
    {
      os << "; complexity " << formatNumber(result.complexity) << " instead of the target "
         << formatNumber(target);
    }
    result.message = os.str();
    return result;
  }

  // Reachability with the bounds: every size within [h_min, h_max].
  const double cMin = volume / (hMax * hMax * hMax);
  const double cMax = options.hMin > 0.0 ? volume / (options.hMin * options.hMin * options.hMin)
                                         : std::numeric_limits<double>::infinity();
  std::vector<Metric> metrics;
  const int maxIt = std::max(options.maxIterations, 1);
  const double tol = std::min(std::max(options.tolerance, 1e-12), 0.02);
  for (Field& f : fields)
  {
    if (std::find(active.begin(), active.end(), &f) == active.end())
    {
      continue;
    }
    const std::vector<const Field*> one{ &f };
    const auto evalOne = [&](double x) { return problem.evaluate(one, x, false, metrics); };
    f.scale = std::exp(solveScale(evalOne, target, 0.0, tol, maxIt).logD);
  }
  if (progress)
  {
    progress->progress(0.5, "multiscale metric");
    if (progress->shouldAbort())
    {
      throw AbortedError{ "multiscale metric" };
    }
  }
  bool grade = false;
  const auto evalAll = [&](double x) { return problem.evaluate(active, x, grade, metrics); };
  ScaleSolution s = solveScale(evalAll, target, 0.0, tol, maxIt);
  if (options.gradation > 0.0)
  {
    // Gradation is the costly step: start from the ungraded scale and stop at a looser (still
    // well within 2%) tolerance; each step costs one gradation pass.
    grade = true;
    const int before = s.iterations;
    s = solveScale(evalAll, target, s.logD, std::max(tol, 0.005), maxIt);
    s.iterations += before;
  }
  // `metrics` holds the last evaluation, the one at s.logD.
  const Evaluation last{ s.complexity, s.counts };
  result.metrics = std::move(metrics);
  result.complexity = last.complexity;
  result.scale = std::exp(s.logD);
  result.iterations = s.iterations;
  result.flooredPoints = last.counts.floored;
  result.zeroHessianPoints = last.counts.zero;
  result.predictedVertices = kVerticesPerComplexity * result.complexity;
  result.reached = std::abs(result.complexity / target - 1.0) <= std::max(tol, 0.02);
  std::ostringstream os;
  if (!result.reached)
  {
    os << "the target complexity " << formatNumber(target) << " is not reachable with the bounds";
    if (target < cMin)
    {
      os << " (h_max = " << formatNumber(hMax) << " gives at least " << formatNumber(cMin) << ")";
    }
    else if (target > cMax)
    {
      os << " (h_min = " << formatNumber(options.hMin) << " gives at most " << formatNumber(cMax)
         << ")";
    }
    os << ": achieved " << formatNumber(result.complexity);
  }
  if (result.flatFields > 0)
  {
    os << (os.tellp() > 0 ? "; " : "") << result.flatFields
       << " field(s) with a zero Hessian everywhere were ignored";
  }
  if (result.zeroHessianPoints > 0)
  {
    os << (os.tellp() > 0 ? "; " : "") << result.zeroHessianPoints
       << " point(s) have a zero Hessian and get the size h_max = " << formatNumber(hMax);
  }
  result.message = os.str();
  if (progress)
  {
    progress->progress(1.0, "multiscale metric");
  }
  return result;
}

} // namespace metricalign
