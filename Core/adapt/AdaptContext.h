/// \file AdaptContext.h
/// \brief Shared state of one adaptation run (mesh, boundary, metric field, options, stats)
/// and the local measures every operator uses.
///
/// The output is judged by the UGAWG mean ratio:
///   Q = (V sqrt(det M_max) / V_eq)^(2/3) / ((1/6) sum_e v_e^T M_max v_e),
/// M_max the vertex metric of largest determinant, V_eq = 1/(6 sqrt 2); 0 when the tet is not
/// certainly positive (robust orientation). The operators score a tet by the worst of that
/// ratio over the metrics of its vertices whose sqrt(det) is within kTiedSqrtDetRatio of the
/// largest (see there); the run's summary reports the UGAWG value itself (ugawgQuality).
/// Edge length is the UGAWG formula.
#pragma once

#include "adapt/AdaptOptions.h"
#include "adapt/AdaptStats.h"
#include "adapt/BoundaryModel.h"
#include "adapt/MutableTetMesh.h"
#include "common/Progress.h"
#include "metric/MetricField.h"

#include <algorithm>

namespace metricalign
{

/// Vertices whose sqrt(det M) is at least this share of a tet's largest count as tied for
/// the UGAWG choice of metric, and the operators score the tet in the worst of their metrics.
/// The UGAWG value jumps where that choice flips: in an anisotropic layer whose frame turns
/// (polar-1 at r = 0.5, 100:1, the frames of a tet's vertices some 3 degrees apart) tets
/// scored 0.5-0.67 in the metric the mesher interpolated measured 0.09-0.13 once the analytic
/// metric, a few percent away, chose another vertex. Polar-1 h0=0.001 through the CLI, fifth
/// pass: standard 96.4 -> 98.1% in band, min Q 0.081 -> 0.153, mean 0.698 -> 0.686;
/// orthogonal 88.4 -> 90.9%, min Q 0.052 -> 0.275, lengths 0.250-2.624 -> 0.404-2.118;
/// cube-linear unchanged within its pass-to-pass spread. The price, where the metric turns
/// everywhere (the Hessian metric on the twisted box, scored in its own metric): UGAWG mean
/// 0.829 -> 0.818, min 0.233 -> 0.095 (0.136 with a relaxed last repair, 0.205 with MeshAdapter's
/// mending of poor tets now), while
/// the tets below 0.4 by this score fell 752 -> 313.
/// A window of 0.9 left the fifth passes less stable (orthogonal min Q 0.25 then 0.11); the
/// metric errors of an interpolated field reach 10-17% in size, about 30% in sqrt(det).
constexpr double kTiedSqrtDetRatio = 0.7;

class AdaptContext
{
public:
  AdaptContext(MutableTetMesh& m, BoundaryModel& b, const MetricField& f, const AdaptOptions& o,
    AdaptStats& s, ProgressObserver& p)
    : mesh(m)
    , boundary(b)
    , field(f)
    , options(o)
    , stats(s)
    , progress(p)
  {
  }

  MutableTetMesh& mesh;
  BoundaryModel& boundary;
  const MetricField& field;
  const AdaptOptions& options;
  AdaptStats& stats;
  ProgressObserver& progress;
  const char* stage = "";
  /// The overall fraction range of the current stage (set by the stage timer), so that a
  /// long stage can report how far it got (reportStageShare).
  double stageFrom = 0.0;
  double stageTo = 0.0;
  double lastStageReport = 0.0;
  /// Cap on the live vertices (a metric the operators cannot follow must not run away).
  std::size_t maxVertices = 0;
  /// True (and noted in the stats) when no vertex may be added: maxVertices are live, or
  /// fewer than 1% of them are left. Removed vertices keep their ids, so ids are compared
  /// with a limit re-derived from a count of the live vertices whenever they reach it and
  /// the mesh changed since the last count (a cap on ids let a split / collapse churn of
  /// 10^5 use up a 10^4:1 slab's budget: its second fill placed nothing, 5k vertices for
  /// 17k). At the cap, a recount waits for 1% of maxVertices changes: each is O(vertices).
  bool atVertexCap()
  {
    if (mesh.points.size() >= vertexIdLimit &&
      (mesh.points.size() != idsAtLastCount ||
        (mesh.changeClock - clockAtLastCount) * 100 > maxVertices))
    {
      countVertexBudget();
    }
    const bool at = mesh.points.size() >= vertexIdLimit;
    if (at && stats.vertexCapStage.empty())
    {
      stats.vertexCapStage = stage;
    }
    return at;
  }
  /// Vertices that may still be added (from a fresh count).
  std::size_t verticesLeft()
  {
    countVertexBudget();
    return vertexIdLimit - mesh.points.size();
  }
  /// Input interior points are removed after placement: they do not block candidates.
  std::size_t inputVertexCount = 0;
  bool transient(int v) const
  {
    return static_cast<std::size_t>(v) < inputVertexCount && mesh.kind[v] == VertexKind::Interior;
  }

  /// Vertex weights (metric units squared) of the weighted (power) Delaunay cavity test; the
  /// orthogonal placement gives alternate lattice points a small weight so that each lattice
  /// cell splits into four right-corner tets and one regular tet. Missing entries are 0.
  std::vector<double> weight;
  double weightOf(int v) const
  {
    return static_cast<std::size_t>(v) < weight.size() ? weight[v] : 0.0;
  }

  /// Set while lattice nodes are inserted: their cavities shrink by one offending tet per
  /// round for longer before removing all of them at once (CavityInsertion.cxx), because a
  /// cavity shrunk by many tets at once leaves lattice cells without their right angles.
  bool latticeCavities = false;
  /// Seed points of the first lattice (one per connected component): a second fill grows from
  /// them, so that its rows meet the walls at the traces the first fill put surface points on.
  std::vector<Vec3> latticeSeeds;

  /// Work-queue marks of the optimisation: mesh.changeClock when each sweep last collected
  /// its candidates (0: never, so the first sweep visits everything). A later sweep only
  /// revisits candidates with a vertex changed since then: the rest would fail again.
  struct SweepMarks
  {
    std::uint64_t edges = 0;        ///< split / collapse candidate lists
    std::uint64_t reconnection = 0; ///< swaps
    std::uint64_t smoothing = 0;
  };
  SweepMarks sweeps;

  Metric metricAt(const Vec3& p) { return field.evaluate(p, &hint); }

  /// Reports `share` (clamped to [0, 1]) of the current stage as done; never goes back.
  void reportStageShare(double share)
  {
    const double f = stageFrom + (stageTo - stageFrom) * std::min(1.0, std::max(0.0, share));
    if (f > lastStageReport)
    {
      lastStageReport = f;
      progress.progress(f, stage);
    }
  }

  /// A placement's progress from its count of inserted points (the 10M-tet run's placement
  /// ran 95 s without a report): every 256th point reports its share of the points the
  /// predicted tet count implies (about one per 6 tets), at most 95% of the stage, since a
  /// lattice may place more. The share is an estimate, not a promise.
  void reportPlacedPoints(std::size_t placed)
  {
    constexpr std::size_t pointsPerReport = 256; // a power of two
    constexpr double predictedTetsPerPlacedPoint = 6.0;
    if (placed > 0 && (placed & (pointsPerReport - 1)) == 0)
    {
      const double expected = stats.predictedTets / predictedTetsPerPlacedPoint;
      reportStageShare(std::min(0.95, static_cast<double>(placed) / std::max(1.0, expected)));
    }
  }

  /// Throws AbortedError when the observer asks to stop (checked every 64 calls).
  void poll()
  {
    if ((++pollCount & 63u) == 0 && progress.shouldAbort())
    {
      throw AbortedError{ stage };
    }
  }

  /// Cached mean ratio of live tet t.
  double tetQuality(int t)
  {
    double& q = mesh.qualityCache[t];
    if (q < 0.0)
    {
      q = quality(mesh.tets[t]);
    }
    return q;
  }
  /// The operators' score of the tet with vertex ids v (file comment; 0 if not certainly
  /// positive).
  double quality(const std::array<int, 4>& v) const;
  /// The UGAWG mean ratio of the tet with vertex ids v (the largest determinant's metric only).
  double ugawgQuality(const std::array<int, 4>& v) const;
  /// Q^3 (no cube root): a monotone surrogate where only comparisons matter.
  double qualityCubed(const std::array<int, 4>& v) const;
  /// Same, with vertex `moved` at position p with metric m (for trial moves).
  double quality(
    const std::array<int, 4>& v, int moved, const Vec3& p, const Metric& m, double sqrtDetM) const;
  double qualityCubed(
    const std::array<int, 4>& v, int moved, const Vec3& p, const Metric& m, double sqrtDetM) const;
  /// Mean ratio from explicit positions/metrics.
  static double quality(const std::array<const Vec3*, 4>& p, const std::array<const Metric*, 4>& m,
    const std::array<double, 4>& sqrtDet);
  /// UGAWG metric length of edge (a, b).
  double edgeLength(int a, int b) const;
  /// Metric length between a point with metric m and vertex b.
  double distance(const Vec3& p, const Metric& m, int b) const;

  /// Scratch list for operators (not state between calls).
  std::vector<int> scratchVertices;
  /// Scratch of one cavity insertion (CavityInsertion.cxx): whether each cavity boundary face
  /// (tet, local face) with the new point in place of its opposite vertex makes a sound tet,
  /// valid where faceSoundStamp[tet] == faceSoundCall (not state between calls).
  std::vector<std::uint32_t> faceSoundStamp;
  std::vector<std::array<signed char, 4>> faceSound;
  std::uint32_t faceSoundCall = 0;

  /// Tag of a boundary vertex (from a tagged face of its ball), -1 if none.
  int surfaceTag(int v);

private:
  /// Re-counts the live vertices (O(vertices)) and sets vertexIdLimit.
  void countVertexBudget();
  std::size_t vertexIdLimit = 0;
  std::size_t idsAtLastCount = static_cast<std::size_t>(-1);
  std::uint64_t clockAtLastCount = 0;
  int hint = -1;
  unsigned pollCount = 0;
  std::vector<int> scratch;
};

} // namespace metricalign
