"""Metric Mesh Quality on a lattice built in the metric's principal frame: every measure is
known by construction (Kuhn tetrahedra of a cubic lattice in metric space)."""
import json
import math

from paraview import simple
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkFloatArray

import metricalign_testing as T

T.load_plugin()

N = 4
SPACING = 0.9  # metric units: axis 0.9, face diagonal 1.27 (in band), body diagonal 1.56 (out)
SIZES = (0.02, 0.3, 1.5)
R = T.rotation((1.0, 2.0, 0.5), 0.7)

KUHN_QUALITY = 2.0 ** (1.0 / 3.0) / (10.0 / 6.0)
BODY_ANGLE = math.degrees(math.acos(1.0 / math.sqrt(3.0)))
axis_edges = 3 * N * (N + 1) ** 2
face_edges = 3 * N * N * (N + 1)
body_edges = N ** 3
all_edges = axis_edges + face_edges + body_edges


def measure(components, array_type):
    grid = T.structured_metric_grid(N, SPACING, SIZES, R, components, array_type)
    quality = simple.MetricMeshQuality(Input=T.producer(grid))
    quality.UpdatePipeline()
    return simple.servermanager.Fetch(quality), simple.servermanager.Fetch(quality, idx=1)


for components, array_type, tol in [(6, vtkDoubleArray, 1e-9), (9, vtkDoubleArray, 1e-9),
                                    (6, vtkFloatArray, 2e-5)]:
    what = "%d components, %s" % (components, array_type.__name__)
    angle_tol = max(1e-3, 500 * tol)  # float32 tensors perturb the eigenvectors
    mesh, table = measure(components, array_type)
    T.check(mesh.GetNumberOfCells() == 6 * N ** 3, what + ": cell count changed")
    for q in T.cell_values(mesh, "MetricQuality"):
        T.check_close(q, KUHN_QUALITY, 1e3 * tol, what + ": Kuhn tet mean ratio")
    for v in T.cell_values(mesh, "MetricEdgeLengthMin"):
        T.check_close(v, SPACING, 1e3 * tol, what + ": min edge length")
    for v in T.cell_values(mesh, "MetricEdgeLengthMax"):
        T.check_close(v, SPACING * math.sqrt(3.0), 1e3 * tol, what + ": max edge length")
    for v in T.cell_values(mesh, "MetricVolume"):
        T.check_close(v, SPACING ** 3 / 6.0, 1e3 * tol, what + ": metric volume")
    for v in T.cell_values(mesh, "AlignmentAngleMax"):
        T.check_close(v, BODY_ANGLE, angle_tol, what + ": max alignment angle")
    for v in T.cell_values(mesh, "AlignmentAngleMean"):
        T.check_close(v, (2 * 45.0 + BODY_ANGLE) / 6.0, angle_tol, what + ": mean alignment angle")
    for v in T.cell_values(mesh, "AlignedEdgeCount"):
        T.check(v == 3, what + ": aligned edges per Kuhn tet should be 3, got %s" % v)
    for v in T.cell_values(mesh, "OrthogonalityDeviation"):
        T.check_close(v, 45.0, angle_tol, what + ": orthogonality deviation of a Kuhn tet")

    T.check_close(T.field_value(mesh, "EdgesInBandFraction"),
                  (axis_edges + face_edges) / all_edges, 1e-12, what + ": edges in band")
    T.check_close(T.field_value(mesh, "AlignedEdgeFraction"), axis_edges / all_edges, 1e-12,
                  what + ": aligned edge fraction")
    T.check_close(T.field_value(mesh, "MetricComplexity"), (N * SPACING) ** 3, 1e3 * tol,
                  what + ": complexity")
    summary = json.loads(mesh.GetFieldData().GetAbstractArray("MetricQualitySummaryJSON").GetValue(0))
    for key in ["vertices", "tets", "edges_in_band", "edge_length_min", "edge_length_max",
                "quality_mean", "quality_min", "aligned_edge_fraction", "alignment_median_deg",
                "complexity"]:
        T.check(key in summary, what + ": JSON key %s missing" % key)
    T.check(summary["tets"] == 6 * N ** 3, what + ": JSON tets")
    T.check(summary["vertices"] == (N + 1) ** 3, what + ": JSON vertices")
    T.check_close(summary["alignment_median_deg"], 45.0, angle_tol, what + ": median alignment")
    T.check_close(summary["edge_length_max"], SPACING * math.sqrt(3.0), 1e3 * tol, what + ": JSON max length")

    sizes = mesh.GetPointData().GetArray("SizeTensor")
    T.check(sizes is not None and sizes.GetNumberOfComponents() == 9, what + ": SizeTensor")
    # M^(-1/2) applied to the first principal direction scales it by h0.
    S = [[sizes.GetComponent(0, 3 * r + c) for c in range(3)] for r in range(3)]
    e0 = [R[i][0] for i in range(3)]
    Se0 = T.matvec(S, e0)
    T.check_close(math.sqrt(sum(x * x for x in Se0)), SIZES[0], 1e3 * tol, what + ": size tensor")

    # Histograms: one table, counts of each histogram add up to its population.
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    count_columns = [n for n in names if n.endswith("_count")]
    T.check(len(count_columns) >= 3, what + ": expected 3 histograms, got columns %s" % names)
    for name in count_columns:
        column = table.GetColumnByName(name)
        total = sum(column.GetValue(i) for i in range(column.GetNumberOfTuples()))
        expected = all_edges if ("length" in name or "alignment" in name) else 6 * N ** 3
        T.check(int(round(total)) == expected,
                what + ": histogram %s sums to %s, expected %s" % (name, total, expected))

print("test_quality_known: OK")
