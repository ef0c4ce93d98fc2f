/// \file MetricQualityArrays.h
/// \brief Writes Core quality results as VTK arrays (shared by Metric Mesh Quality and the mesher).
#pragma once

#include "quality/MeshQuality.h"

#include "vtkType.h"

#include <vector>

class vtkDataSet;
class vtkFieldData;
class vtkTable;

namespace metricalign
{

/// Adds the per-cell measures; tetCell[t] is the output cell of measured tet t, other cells get
/// NaN (and -1 aligned edges).
void addQualityArrays(vtkDataSet* output, const MeshQualityResult& result,
  const std::vector<vtkIdType>& tetCell, vtkIdType numCells);

/// Adds the summary statistics, fractions, complexity and the JSON summary to field data.
void addQualitySummary(vtkFieldData* fieldData, const QualitySummary& summary);

/// One row per bin; each histogram contributes `<name>_bin` (centre) and `<name>_count` columns.
void fillHistogramTable(vtkTable* table, const std::vector<Histogram>& histograms);

} // namespace metricalign
