/// \file MetricAlignArrayNames.h
/// \brief Names of every array MetricAlign's filters read or write (listed in the README).
#pragma once

namespace metricalign
{
namespace names
{
// Point data
constexpr const char* Metric = "Metric";         ///< SPD metric, 6 components XX,YY,ZZ,XY,YZ,XZ
constexpr const char* SizeTensor = "SizeTensor"; ///< M^(-1/2), 9 components: Tensor Glyph draws the unit ball

// Cell data (Metric Mesh Quality and, optionally, the mesher's output)
constexpr const char* Quality = "MetricQuality"; ///< UGAWG mean ratio in the metric
constexpr const char* EdgeLengthMin = "MetricEdgeLengthMin";
constexpr const char* EdgeLengthMax = "MetricEdgeLengthMax";
constexpr const char* Volume = "MetricVolume";
constexpr const char* AlignmentMean = "AlignmentAngleMean"; ///< degrees
constexpr const char* AlignmentMax = "AlignmentAngleMax";   ///< degrees
constexpr const char* Orthogonality = "OrthogonalityDeviation"; ///< degrees
constexpr const char* AlignedEdges = "AlignedEdgeCount";

// Cell data of the mesher's outputs (and its default input region arrays)
constexpr const char* RegionId = "RegionId";             ///< output 0: the tets' region
constexpr const char* BoundaryRegion = "BoundaryRegion"; ///< output 1: the boundary triangles' id

// Cell and point data of Gamma meshes (.mesh/.meshb) read or written
constexpr const char* GammaReference =
  "Ref"; ///< Gamma references: tets, triangles, edges, vertices

// Field data
constexpr const char* SummaryJson = "MetricQualitySummaryJSON";
constexpr const char* EdgesInBand = "EdgesInBandFraction";
constexpr const char* AlignedEdgeFraction = "AlignedEdgeFraction";
constexpr const char* Complexity = "MetricComplexity";
constexpr const char* AdaptSummaryJson = "MetricAlignedMesherSummaryJSON";
} // namespace names
} // namespace metricalign
