"""Curved test domains for the geometry sweep: the unit-box grid of `metricalign box N` mapped
onto a quarter annulus, a twisted and bent box, or a hexahedral grid with two regions; an
optional analytic field `u` (a curved shear layer plus a wall layer) for `metricalign metric`.

Usage: pvpython make_domain.py BOX.vtu KIND OUT.vtu [--field]
  KIND: annulus | twist | hex-regions (hex-regions ignores BOX.vtu's cells and builds 8^3 hexes)
"""
import math
import sys

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIntArray
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader, vtkXMLUnstructuredGridWriter


def annulus(x, y, z):
    """Quarter annulus r in [0.3, 0.9], t in [0, pi/2]: polar-1's layer r = 0.5 runs along it."""
    r, t = 0.3 + 0.6 * x, 0.5 * math.pi * y
    return r * math.cos(t), r * math.sin(t), z


def twist(x, y, z):
    """Box twisted by 60 degrees about its axis and bent: curved faces and helical ridges."""
    t, cx, cy = math.radians(60.0) * z, x - 0.5, y - 0.5
    return (0.5 + cx * math.cos(t) - cy * math.sin(t), 0.5 + cx * math.sin(t) + cy * math.cos(t),
            z + 0.15 * math.sin(math.pi * x))


def field(x, y, z):
    """A shear layer on the cylinder of radius 0.6 about (0.1, 0.2) and a wall layer at z = 0."""
    r = math.hypot(x - 0.1, y - 0.2)
    return math.tanh(30.0 * (r - 0.6)) + 0.5 * (1.0 - math.exp(-z / 0.03)) + 0.05 * math.sin(6 * x) * math.cos(5 * y)


def hex_regions(n=8):
    """n^3 hexahedra of the unit box; RegionId 1 where x > 0.5 and z > 0.3, else 0."""
    image = vtkImageData()
    image.SetDimensions(n + 1, n + 1, n + 1)
    image.SetSpacing(1.0 / n, 1.0 / n, 1.0 / n)
    append = vtkAppendFilter()
    append.AddInputData(image)
    append.Update()
    grid = append.GetOutput()
    region = vtkIntArray()
    region.SetName("RegionId")
    region.SetNumberOfTuples(grid.GetNumberOfCells())
    for c in range(grid.GetNumberOfCells()):
        b = grid.GetCell(c).GetBounds()
        region.SetValue(c, 1 if (b[0] + b[1]) / 2 > 0.5 and (b[4] + b[5]) / 2 > 0.3 else 0)
    grid.GetCellData().AddArray(region)
    return grid


def main():
    source, kind, target = sys.argv[1], sys.argv[2], sys.argv[3]
    if kind == "hex-regions":
        grid = hex_regions()
    else:
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(source)
        reader.Update()
        grid = reader.GetOutput()
        mapping = {"annulus": annulus, "twist": twist}[kind]
        points = grid.GetPoints()
        for i in range(points.GetNumberOfPoints()):
            points.SetPoint(i, *mapping(*points.GetPoint(i)))
    if "--field" in sys.argv[4:]:
        u = vtkDoubleArray()
        u.SetName("u")
        u.SetNumberOfTuples(grid.GetNumberOfPoints())
        for i in range(grid.GetNumberOfPoints()):
            u.SetValue(i, field(*grid.GetPoint(i)))
        grid.GetPointData().AddArray(u)
    writer = vtkXMLUnstructuredGridWriter()
    writer.SetFileName(target)
    writer.SetInputData(grid)
    writer.SetDataModeToBinary()
    writer.Write()


main()
