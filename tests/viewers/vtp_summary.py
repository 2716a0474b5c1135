"""Reads a .vtp with VTK (Debian python3-vtk9) and prints its points, cells and cell arrays as JSON.
Used by tests/viewers_test.cpp: the file must be what ParaView's own reader sees."""
import json
import sys

import vtk

reader = vtk.vtkXMLPolyDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
if reader.GetErrorCode() != 0:
    sys.exit("vtkXMLPolyDataReader error %d" % reader.GetErrorCode())
pd = reader.GetOutput()
points = pd.GetPoints()
out = {
    "points": pd.GetNumberOfPoints(),
    "cells": pd.GetNumberOfCells(),
    "polys": pd.GetNumberOfPolys(),
    "xyz": [list(points.GetPoint(i)) for i in range(pd.GetNumberOfPoints())],
    "triangles": [],
    "arrays": {},
}
ids = vtk.vtkIdList()
for c in range(pd.GetNumberOfCells()):
    pd.GetCellPoints(c, ids)
    out["triangles"].append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
cd = pd.GetCellData()
for a in range(cd.GetNumberOfArrays()):
    arr = cd.GetArray(a)
    n, k = arr.GetNumberOfTuples(), arr.GetNumberOfComponents()
    out["arrays"][arr.GetName()] = {
        "type": arr.GetDataTypeAsString(),
        "components": k,
        "values": [arr.GetComponent(i, j) for i in range(n) for j in range(k)],
    }
json.dump(out, sys.stdout)
