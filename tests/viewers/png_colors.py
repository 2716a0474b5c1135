"""Reads a PNG with VTK and prints its size and, for each reference color given as R,G,B, how many
pixels have that hue: the direction of the pixel's RGB vector within a small angle of the
reference's (lighting scales brightness, so the direction is what a shaded surface keeps).
Exactly white pixels are the background and counted apart; "yellowish" counts pixels whose red
and green both exceed blue by 40 (yellow seen through a half-transparent grey surface).
Used by tests/viewers_test.cpp."""
import json
import math
import sys

import vtk

reader = vtk.vtkPNGReader()
reader.SetFileName(sys.argv[1])
reader.Update()
img = reader.GetOutput()
w, h, _ = img.GetDimensions()
scalars = img.GetPointData().GetScalars()
comps = scalars.GetNumberOfComponents()
refs = [tuple(int(v) for v in arg.split(",")) for arg in sys.argv[2:]]


def unit(c):
    n = math.sqrt(sum(x * x for x in c))
    return tuple(x / n for x in c)


units = [unit(r) for r in refs]
counts = [0] * len(refs)
background = 0
yellowish = 0
distinct = set()
for i in range(w * h):
    p = tuple(int(scalars.GetComponent(i, k)) for k in range(3))
    distinct.add(p)
    if p == (255, 255, 255):
        background += 1
        continue
    if min(p[0], p[1]) - p[2] > 40:
        yellowish += 1
    if sum(p) < 60:
        continue  # too dark to have a hue (labels, outlines)
    u = unit(p)
    best = max(range(len(refs)), key=lambda r: sum(a * b for a, b in zip(u, units[r])))
    if sum(a * b for a, b in zip(u, units[best])) > 0.995:
        counts[best] += 1
json.dump({"width": w, "height": h, "components": comps, "background": background,
           "distinct": len(distinct), "yellowish": yellowish, "counts": counts}, sys.stdout)
