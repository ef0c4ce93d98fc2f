"""Metric Aligned Mesher through the CLI on a domain with a curved hole: the box [-1, 1]^3
minus the sphere r = 0.3, as six cube-sphere blocks of hexahedra (the sphere's quads are not
flat), with a spherical shock u = tanh(20 (r - 0.5)) and its Hessian metric.

On this input (bit for bit: the adaptation's path depends on the last digits) a surface
collapse on the sphere once pinched the next surface point into two fans that shared no face
(EdgeCollapse.cxx); a later move saw one fan and inverted 2 tets of the other, which the
orthogonal run wrote out with only a warning. With the pinch refused, an edge swap there made a
ring diagonal that already existed: 3 faces shared by 3 tets (LocalReconnection.cxx). Both
placements must give positive, conforming tets with the boundary on the input surface and the
box corners kept.

The surface check allows the quads' warp (up to 8e-4 here): the mesher and VTK's triangle
filter may split a warped quad along different diagonals, and either is the input surface.
"""
import json
import os
import subprocess

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter

import mesher_checks as C
import metricalign_testing as T

CLI = os.environ.get("METRICALIGN_CLI")
T.check(CLI and os.path.exists(CLI), "METRICALIGN_CLI is not set to the built CLI")
SPHERE_RADIUS = 0.3


def block_points(axis, sign, n, layers):
    """Points of the block between the sphere and the box face x[axis] = sign: the face's
    (n+1)^2 grid mapped onto the sphere by equal angles, joined by straight radial lines."""
    s = np.linspace(-1.0, 1.0, n + 1)
    a, b = np.meshgrid(s, s, indexing="ij")
    others = [d for d in range(3) if d != axis]
    face = np.zeros((n + 1, n + 1, 3))
    face[..., axis] = sign
    face[..., others[0]], face[..., others[1]] = a, b
    on_sphere = np.zeros_like(face)
    on_sphere[..., axis] = sign
    on_sphere[..., others[0]] = np.tan(np.pi / 4 * a)
    on_sphere[..., others[1]] = np.tan(np.pi / 4 * b)
    on_sphere = SPHERE_RADIUS * on_sphere / np.linalg.norm(on_sphere, axis=-1, keepdims=True)
    t = np.linspace(0.0, 1.0, layers + 1)
    return (on_sphere[:, :, None, :] * (1 - t)[None, None, :, None] +
            face[:, :, None, :] * t[None, None, :, None]).reshape(-1, 3)


def sphere_in_box(n=20, layers=44):
    """The hexahedral grid, shared points merged, every hex ordered to positive volume."""
    points, hexes = [], []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            base = sum(len(p) for p in points)
            points.append(block_points(axis, sign, n, layers))
            pid = lambda i, j, k: base + (i * (n + 1) + j) * (layers + 1) + k
            for i in range(n):
                for j in range(n):
                    for k in range(layers):
                        hexes.append([pid(i, j, k), pid(i + 1, j, k), pid(i + 1, j + 1, k),
                                      pid(i, j + 1, k), pid(i, j, k + 1), pid(i + 1, j, k + 1),
                                      pid(i + 1, j + 1, k + 1), pid(i, j + 1, k + 1)])
    P = np.vstack(points)
    keys = np.round(P / 1e-9).astype(np.int64)
    _, first, ids = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    P, H = P[first], ids.reshape(-1)[np.array(hexes)]
    # A hex whose corner tet (0, 1, 3, 4) is negative is mirrored: bottom and top swapped.
    v = C.signed_volumes(P, H[:, [0, 1, 3, 4]])
    H[v < 0] = H[v < 0][:, [4, 5, 6, 7, 0, 1, 2, 3]]
    grid = vtkUnstructuredGrid()
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(P, deep=1))
    grid.SetPoints(vtk_points)
    for h in H.tolist():
        grid.InsertNextCell(VTK_HEXAHEDRON, 8, h)
    u = numpy_to_vtk(np.tanh(20.0 * (np.linalg.norm(P, axis=1) - 0.5)), deep=1)
    u.SetName("u")
    grid.GetPointData().AddArray(u)
    return grid


def write(grid, name):
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(name)
    writer.SetInputData(grid)
    writer.Write()


def read(name):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(name)
    reader.Update()
    return reader.GetOutput()


def cli(*arguments):
    done = subprocess.run([CLI] + list(arguments), capture_output=True, text=True)
    T.check(done.returncode == 0, "metricalign %s failed: %s" % (arguments[0], done.stderr))


grid = sphere_in_box()
write(grid, "sphere_in_box.vtu")
cli("metric", "sphere_in_box.vtu", "--field", "u", "--complexity", "10000", "-o", "metric.vtu")
source = read("metric.vtu")
reference = C.Reference(source, 0.0)
T.check(len(reference.corners) == 8, "reference: expected the 8 box corners, got %d" %
        len(reference.corners))
failures = []
for placement in ["orthogonal", "standard"]:
    out, summary = "out_%s.vtu" % placement, "out_%s.json" % placement
    cli("adapt", "metric.vtu", "--metric", "Metric", "-o", out, "--placement", placement,
        "--json", summary)
    mesh = read(out)
    found = C.validate(mesh, reference, placement, check_summary=False, check_volume=False)
    failures += [f for f in found if "off the input surface" not in f]
    P = C.points_of(mesh)
    faces, _ = C.boundary_faces(C.tets_of(mesh)[0])
    d = reference.distance_to_surface(P[np.unique(faces)])
    if d.max() > 1e-3:
        failures.append("%s: boundary points up to %.3g off the input surface" % (placement, d.max()))
    inverted = json.load(open(summary))["inverted_tets"]
    if inverted != 0:
        failures.append("%s: the summary counts %d inverted tets" % (placement, inverted))
    print("%-10s %7d tets, %d failures" % (placement, mesh.GetNumberOfCells(), len(failures)))
C.report(failures, T.fail)
