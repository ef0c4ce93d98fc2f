"""Validity of one geometry-sweep output (Testing/Python/mesher_checks.py): positive,
conforming tets, boundary points on the input surface, input ridges covered and corners kept.
The volume is not compared: on a curved (faceted) input, boundary collapses cut chords.

Usage: pvpython check_output.py INPUT.vtu OUTPUT.vtu   (prints VALID or INVALID: reasons)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Python"))
import mesher_checks as checks  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader  # noqa: E402


def read(name):
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(name)
    reader.Update()
    return reader.GetOutput()


source, output = read(sys.argv[1]), read(sys.argv[2])
tets, message = checks.tets_of(source)
volume = 0.0 if message else float(np.abs(checks.signed_volumes(checks.points_of(source), tets)).sum())
failures = checks.validate(output, checks.Reference(source, volume), check_summary=False, check_volume=False)
print("VALID" if not failures else "INVALID: " + "; ".join(failures[:3]))
