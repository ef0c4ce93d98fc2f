#include "quality/MeshQuality.h"

#include "quality/ChunkedParallel.h"
#include "quality/EdgeAlignment.h"
#include "quality/HugePages.h"
#include "quality/Prefetch.h"
#include "quality/Statistic.h"
#include "quality/SymmetricSpectrum.h"
#include "quality/TetQuality.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <thread>

namespace metricalign
{

namespace
{

constexpr std::size_t kChunk = 4096;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Everything a tet or edge reads from a point, computed once and packed into two cache
/// lines so that the random gathers of the edge and cell passes touch one record per vertex.
struct alignas(64) PointRecord
{
  Vec3 position;
  double sqrtDet;
  Metric metric;
  Metric logMetric;
};

int threadCount(const MeshQualityOptions& options)
{
  if (options.threads > 0)
  {
    return options.threads;
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void validate(const std::vector<Vec3>& points, const std::vector<Metric>& metrics,
  const MeshQualityOptions& options)
{
  if (points.size() != metrics.size())
  {
    throw std::invalid_argument("computeMeshQuality: one metric per point is required");
  }
  if (!(options.eigenvalueTieRatio >= 1.0) || !(options.alignedAngleDeg > 0.0))
  {
    throw std::invalid_argument("computeMeshQuality: eigenvalueTieRatio must be >= 1 and alignedAngleDeg > 0");
  }
}

std::vector<PointRecord> computePointRecords(const std::vector<Vec3>& points,
  const std::vector<Metric>& metrics, int threads, ProgressObserver& progress)
{
  std::vector<PointRecord> records;
  resizeLarge(records, points.size());
  parallelChunks(points.size(), kChunk, threads, { progress, 0.0, 0.1, "point metrics" },
    [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i)
      {
        PointRecord& r = records[i];
        r.position = points[i];
        r.metric = metrics[i];
        r.logMetric = logOf(metrics[i]);
        r.sqrtDet = std::sqrt(std::max(0.0, metrics[i].determinant()));
      }
    });
  return records;
}

EdgeMeasures computeEdgeMeasures(const std::vector<PointRecord>& pts, const MeshEdges& topology,
  const MeshQualityOptions& options, int threads, ProgressObserver& progress)
{
  const std::size_t n = topology.edges.size();
  EdgeMeasures m;
  resizeLarge(m.length, n);
  resizeLarge(m.alignmentDeg, n);
  const double logTie = std::log(options.eigenvalueTieRatio);
  parallelChunks(n, kChunk, threads, { progress, 0.2, 0.6, "edge measures" },
    [&](std::size_t first, std::size_t last) {
      // Edges in small groups: the spectra (a long chain of dependent divisions and square
      // roots each) of a group are independent, so the CPU overlaps them.
      constexpr std::size_t kGroup = kSpectrumBatch;
      for (std::size_t e0 = first; e0 < last; e0 += kGroup)
      {
        const std::size_t count = std::min(kGroup, last - e0);
        Metric meanLog[kGroup];
        Vec3 v[kGroup];
        for (std::size_t k = 0; k < count; ++k)
        {
          const std::size_t e = e0 + k;
          const PointRecord& a = pts[topology.edges[e][0]];
          const PointRecord& b = pts[topology.edges[e][1]];
          v[k] = b.position - a.position;
          m.length[e] = edgeLengthFromEnds(std::sqrt(std::max(0.0, quadraticForm(a.metric, v[k]))),
            std::sqrt(std::max(0.0, quadraticForm(b.metric, v[k]))));
          for (int i = 0; i < 6; ++i)
          {
            meanLog[k][i] = 0.5 * (a.logMetric[i] + b.logMetric[i]);
          }
        }
        ShiftedSpectrum spectra[kGroup];
        shiftedSpectra(meanLog, static_cast<int>(count), spectra);
        for (std::size_t k = 0; k < count; ++k)
        {
          m.alignmentDeg[e0 + k] = alignmentAngleDegFromSpectrum(spectra[k], v[k], logTie);
        }
      }
    });
  return m;
}

/// What a cell needs from its 4 vertices: edge vectors, volume and the metrics.
struct CellGeometry
{
  std::array<Vec3, 6> d;
  double volume;
  double sqrtDetSum;
  const PointRecord* largest;
};

/// Geometry of the tet and the mean log of its 4 vertex metrics.
void gatherCell(const std::vector<PointRecord>& pts, const std::array<int, 4>& tet,
  CellGeometry& g, Metric& meanLog)
{
  const PointRecord* r[4] = { &pts[tet[0]], &pts[tet[1]], &pts[tet[2]], &pts[tet[3]] };
  const std::array<Vec3, 4> p{ { r[0]->position, r[1]->position, r[2]->position, r[3]->position } };
  g.d = tetEdgeVectors(p);
  // Same arithmetic as tetVolume(): (p1 - p0) . ((p2 - p0) x (p3 - p0)) / 6.
  g.volume = g.d[0].dot(g.d[1].cross(g.d[2])) / 6.0;
  int largest = 0;
  double sqrtDetSum = r[0]->sqrtDet;
  meanLog = r[0]->logMetric;
  for (int i = 1; i < 4; ++i)
  {
    const double sd = r[i]->sqrtDet;
    largest = sd > r[largest]->sqrtDet ? i : largest;
    sqrtDetSum += sd;
    for (int k = 0; k < 6; ++k)
    {
      meanLog[k] += r[i]->logMetric[k];
    }
  }
  g.largest = r[largest];
  g.sqrtDetSum = sqrtDetSum;
  for (int k = 0; k < 6; ++k)
  {
    meanLog[k] *= 0.25;
  }
}

/// The cell's measures from its geometry and its 6 edges' measures.
void finishCell(std::size_t t, const CellGeometry& g, const ShiftedSpectrum& meanSpectrum,
  const std::array<int, 6>& edgeIds, const EdgeMeasures& em, double alignedAngleDeg, CellQuality& c)
{
  std::array<double, 6> lm;
  for (int e = 0; e < 6; ++e)
  {
    lm[e] = quadraticForm(g.largest->metric, g.d[e]);
  }
  c.meanRatio[t] = meanRatio(g.volume, g.largest->sqrtDet, lm);
  // Angles are scale-free: exp(B) of the shifted mean log stands for the cell-mean metric.
  const Metric cellMetric = expOfShifted(expQuadraticForm(meanSpectrum));
  std::array<double, 6> l2;
  for (int e = 0; e < 6; ++e)
  {
    l2[e] = quadraticForm(cellMetric, g.d[e]);
  }
  c.orthogonalityDeviationDeg[t] = orthogonalityDeviationDeg(l2);
  c.metricVolume[t] = g.volume * 0.25 * g.sqrtDetSum;

  double lmin = std::numeric_limits<double>::infinity();
  double lmax = -lmin;
  double angleSum = 0.0;
  double angleMax = -std::numeric_limits<double>::infinity();
  int aligned = 0;
  for (int id : edgeIds)
  {
    const double l = em.length[id];
    const double angle = em.alignmentDeg[id];
    lmin = std::min(lmin, l);
    lmax = std::max(lmax, l);
    angleSum += angle;
    // A NaN angle (zero-length edge) must propagate to the max, so no std::max here.
    if (std::isnan(angle) || angle > angleMax)
    {
      angleMax = std::isnan(angleMax) ? angleMax : angle;
    }
    aligned += angle < alignedAngleDeg ? 1 : 0;
  }
  c.edgeLengthMin[t] = lmin;
  c.edgeLengthMax[t] = lmax;
  c.alignmentMeanDeg[t] = angleSum / 6.0;
  c.alignmentMaxDeg[t] = angleMax;
  c.alignedEdgeCount[t] = aligned;
}

CellQuality computeCells(const std::vector<PointRecord>& pts,
  const std::vector<std::array<int, 4>>& tets, const MeshEdges& topology,
  const EdgeMeasures& em, const MeshQualityOptions& options, int threads, ProgressObserver& progress)
{
  const std::size_t n = tets.size();
  CellQuality c;
  for (auto* a : { &c.meanRatio, &c.edgeLengthMin, &c.edgeLengthMax, &c.metricVolume,
         &c.alignmentMeanDeg, &c.alignmentMaxDeg, &c.orthogonalityDeviationDeg })
  {
    resizeLarge(*a, n);
  }
  resizeLarge(c.alignedEdgeCount, n);
  parallelChunks(n, kChunk, threads, { progress, 0.6, 0.9, "cell measures" },
    [&](std::size_t first, std::size_t last) {
      // Cells in small groups: the gathers (cache misses) and spectra (dependent divisions)
      // of a group are independent, so the CPU overlaps them.
      constexpr std::size_t kGroup = kSpectrumBatch;
      CellGeometry g[kGroup];
      Metric meanLog[kGroup];
      ShiftedSpectrum spectra[kGroup];
      for (std::size_t t0 = first; t0 < last; t0 += kGroup)
      {
        const std::size_t count = std::min(kGroup, last - t0);
        // The next group's point records and this group's edge measures are gathers from far
        // apart (edges are numbered by their smaller vertex): start their misses now, so they
        // overlap this group's arithmetic.
        for (std::size_t t = t0 + kGroup; t < std::min(last, t0 + 2 * kGroup); ++t)
        {
          for (int v : tets[t])
          {
            prefetchLine(&pts[v]);
            prefetchLine(&pts[v].logMetric);
          }
        }
        for (std::size_t k = 0; k < count; ++k)
        {
          for (int id : topology.tetEdges[t0 + k])
          {
            prefetchLine(&em.length[id]);
            prefetchLine(&em.alignmentDeg[id]);
          }
        }
        for (std::size_t k = 0; k < count; ++k)
        {
          gatherCell(pts, tets[t0 + k], g[k], meanLog[k]);
        }
        shiftedSpectra(meanLog, static_cast<int>(count), spectra);
        for (std::size_t k = 0; k < count; ++k)
        {
          finishCell(t0 + k, g[k], spectra[k], topology.tetEdges[t0 + k], em,
            options.alignedAngleDeg, c);
        }
      }
    });
  return c;
}

double fraction(std::size_t part, std::size_t whole)
{
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : kNaN;
}

QualitySummary summarise(const MeshQualityResult& r, std::size_t numPoints,
  const MeshQualityOptions& options, int threads, ProgressObserver& progress)
{
  QualitySummary s;
  s.vertices = numPoints;
  s.tets = r.cells.meanRatio.size();
  s.edges = r.edges.length.size();
  s.alignedAngleDeg = options.alignedAngleDeg;
  std::size_t inBand = 0;
  std::size_t aligned = 0;
  const double lo = 1.0 / std::sqrt(2.0);
  const double hi = std::sqrt(2.0);
  for (std::size_t e = 0; e < s.edges; ++e)
  {
    const double l = r.edges.length[e];
    inBand += (l >= lo && l <= hi) ? 1 : 0;
    aligned += r.edges.alignmentDeg[e] < options.alignedAngleDeg ? 1 : 0;
  }
  std::size_t below = 0;
  for (std::size_t t = 0; t < s.tets; ++t)
  {
    s.complexity += std::abs(r.cells.metricVolume[t]);
    below += r.cells.meanRatio[t] < 0.1 ? 1 : 0;
    // Metric volume has the sign of V (the metrics are SPD).
    s.invertedTets += r.cells.metricVolume[t] > 0.0 ? 0 : 1;
  }
  s.edgesInBand = fraction(inBand, s.edges);
  s.alignedEdgeFraction = fraction(aligned, s.edges);
  s.qualityBelow01Fraction = fraction(below, s.tets);
  s.tetsPerComplexity = s.complexity > 0.0 ? static_cast<double>(s.tets) / s.complexity : kNaN;
  // Five independent statistics: one task each (any thread computes the same values).
  const std::pair<Statistic*, const std::vector<double>*> tasks[] = { { &s.edgeLength, &r.edges.length },
    { &s.alignment, &r.edges.alignmentDeg }, { &s.meanRatio, &r.cells.meanRatio },
    { &s.orthogonality, &r.cells.orthogonalityDeviationDeg },
    { &s.metricVolume, &r.cells.metricVolume } };
  parallelChunks(5, 1, threads, { progress, 0.9, 0.98, "statistics" },
    [&](std::size_t first, std::size_t last) {
      for (std::size_t i = first; i < last; ++i)
      {
        *tasks[i].first = computeStatistic(*tasks[i].second);
      }
    });
  return s;
}

std::vector<Histogram> makeHistograms(const MeshQualityResult& r, int bins)
{
  return { makeHistogram("metric edge length", r.edges.length, 0.0, 2.0 * std::sqrt(2.0), bins),
    makeHistogram("mean ratio quality", r.cells.meanRatio, 0.0, 1.0, bins),
    makeHistogram("alignment angle", r.edges.alignmentDeg, 0.0,
      std::acos(1.0 / std::sqrt(3.0)) * 57.29577951308232, bins),
    makeHistogram("orthogonality deviation", r.cells.orthogonalityDeviationDeg, 0.0, 90.0, bins) };
}

} // namespace

MeshQualityResult computeMeshQuality(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 4>>& tets, const std::vector<Metric>& pointMetrics,
  const MeshQualityOptions& options, ProgressObserver& progress)
{
  validate(points, pointMetrics, options);
  const int threads = threadCount(options);
  MeshQualityResult r;
  auto start = Clock::now();
  const std::vector<PointRecord> pts = computePointRecords(points, pointMetrics, threads, progress);
  r.timings.points = secondsSince(start);

  start = Clock::now();
  r.topology = extractEdges(tets, points.size());
  r.timings.edgeExtraction = secondsSince(start);
  if (progress.shouldAbort())
  {
    throw AbortedError{ "edge extraction" };
  }
  progress.progress(0.2, "edge extraction");

  start = Clock::now();
  r.edges = computeEdgeMeasures(pts, r.topology, options, threads, progress);
  r.timings.edges = secondsSince(start);

  start = Clock::now();
  r.cells = computeCells(pts, tets, r.topology, r.edges, options, threads, progress);
  r.timings.cells = secondsSince(start);

  start = Clock::now();
  r.summary = summarise(r, points.size(), options, threads, progress);
  r.histograms = makeHistograms(r, options.histogramBins);
  r.timings.summary = secondsSince(start);
  progress.progress(1.0, "quality summary");
  return r;
}

} // namespace metricalign
