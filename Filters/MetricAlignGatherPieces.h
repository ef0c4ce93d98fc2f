/// \file MetricAlignGatherPieces.h
/// \brief The whole domain for the filters that need all of it at once (the mesher remeshes
/// the domain, the field transfer interpolates from all of its source).
///
/// Under MPI with several ranks (pvbatch, pvserver) each rank holds one piece of a distributed
/// input, such as a parallel solver's .pvtu. Meshing the pieces apart would keep their shared
/// faces as boundary. Each rank's piece, without its ghost (duplicate) cells, is sent to rank 0
/// (or to every rank) and the pieces are appended there with their shared points merged.
#pragma once

#include "vtkSmartPointer.h"

class vtkUnstructuredGrid;

namespace metricalign
{

enum class GatherTo
{
  FirstRank, ///< the whole grid on rank 0, nothing on the others
  EveryRank  ///< the whole grid on every rank
};

/// Collective: every rank of the global controller must call it. Returns the whole grid where
/// `to` places it and nullptr elsewhere; with a single process (or no controller) it returns
/// `piece` itself, untouched.
vtkSmartPointer<vtkUnstructuredGrid> gatherPieces(vtkUnstructuredGrid* piece, GatherTo to);

} // namespace metricalign
