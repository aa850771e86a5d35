#!/usr/bin/python3
"""Writes a tiny mlpgrFsi-like case for the utility tests: a 1 m x 0.5 m water column in a 2 m x 1 m
tank, spacing 0.04 m (about 500 particles with walls and dummies), three written times (0, 0.1, 0.2 s)
as <time>/particles.vtp plus a cantilever structure <time>/structure_plate.vtp (a polyline), all listed
in <case>/<case>.pvd. Point arrays as mlpgrFsiFoam writes them: p [Pa] hydrostatic, U [m/s], kind
(0 inner, 1 free surface, 2 wall, 3 dummy), id; field data spacing [m] and time [s]."""

import os

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import VTK_ID_TYPE, vtkDoubleArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

SPACING = 0.04  # [m]
TIMES = (0.0, 0.1, 0.2)  # [s]
DEPTH = 0.5  # [m]
RHO_G = 1000.0 * 9.81  # [Pa/m]
STRUCTURE_X = 1.6  # [m], the plate's foot


def particleLayout(time):
  """(x, z, kind) of the tank: fluid column (top row kind 1), walls (kind 2), one dummy layer (kind 3)."""
  xs, zs, kinds = [], [], []
  for i in range(int(1.0 / SPACING)):
    for j in range(int(DEPTH / SPACING)):
      x = (i + 0.5) * SPACING + 0.5 * time * (j * SPACING)  # the column leans as time goes on
      xs.append(x)
      zs.append((j + 0.5) * SPACING)
      kinds.append(1 if j == int(DEPTH / SPACING) - 1 else 0)
  for layer, kind in ((0, 2), (1, 3)):
    offset = -layer * SPACING
    for i in range(int(2.0 / SPACING) + 1):
      xs.append(i * SPACING)
      zs.append(offset)
      kinds.append(kind)
    for j in range(1, int(1.0 / SPACING) + 1):
      for x in (offset, 2.0 - offset):
        xs.append(x)
        zs.append(j * SPACING)
        kinds.append(kind)
  return np.array(xs), np.array(zs), np.array(kinds, dtype=np.int64)


def vertices(count):
  cells = vtkCellArray()
  cells.SetData(numpy_to_vtk(np.arange(count + 1, dtype=np.int64), deep=True, array_type=VTK_ID_TYPE),
                numpy_to_vtk(np.arange(count, dtype=np.int64), deep=True, array_type=VTK_ID_TYPE))
  return cells


def polyData(x, z):
  points = vtkPoints()
  points.SetData(numpy_to_vtk(np.column_stack([x, np.zeros_like(x), z]), deep=True))
  data = vtkPolyData()
  data.SetPoints(points)
  return data


def addArray(data, name, values):
  array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
  array.SetName(name)
  data.GetPointData().AddArray(array)


def addFieldScalar(data, name, value):
  array = vtkDoubleArray()
  array.SetName(name)
  array.InsertNextValue(value)
  data.GetFieldData().AddArray(array)


def write(data, path):
  writer = vtkXMLPolyDataWriter()
  writer.SetFileName(path)
  writer.SetInputData(data)
  if not writer.Write():
    raise IOError(f"cannot write {path}")


def particleFile(time, path):
  x, z, kind = particleLayout(time)
  data = polyData(x, z)
  data.SetVerts(vertices(len(x)))
  addArray(data, "p", np.where(kind < 2, RHO_G * np.maximum(DEPTH - z, 0.0), 0.0))
  addArray(data, "U", np.column_stack([time * z, np.zeros_like(z), -time * x]))
  addArray(data, "kind", kind)
  addArray(data, "id", np.arange(len(x), dtype=np.int64))
  addFieldScalar(data, "spacing", SPACING)
  addFieldScalar(data, "time", time)
  write(data, path)
  return len(x)


def structureFile(time, path):
  """A 0.6 m cantilever standing at x = 1.6 m, its tip deflected by 0.1 t [m]."""
  s = np.linspace(0.0, 0.6, 13)
  deflection = 0.1 * time * (s / 0.6) ** 2
  data = polyData(STRUCTURE_X + deflection, s)
  line = vtkCellArray()
  line.InsertNextCell(len(s))
  for i in range(len(s)):
    line.InsertCellPoint(i)
  data.SetLines(line)
  addArray(data, "deflection", deflection)
  addArray(data, "velocity", np.full_like(s, 0.1))
  addArray(data, "bendingMoment", 100.0 * (0.6 - s))
  addArray(data, "load", np.full_like(s, 50.0))
  write(data, path)


def writeTinyCase(case):
  """Writes the case into the folder 'case'; returns the number of particles per time."""
  name = os.path.basename(os.path.normpath(case))
  entries, count = [], 0
  for time in TIMES:
    folder = os.path.join(case, f"{time:g}")
    os.makedirs(folder, exist_ok=True)
    count = particleFile(time, os.path.join(folder, "particles.vtp"))
    structureFile(time, os.path.join(folder, "structure_plate.vtp"))
    for file in ("particles.vtp", "structure_plate.vtp"):
      entries.append(f'    <DataSet timestep="{time:g}" group="" part="0" file="{time:g}/{file}"/>')
  with open(os.path.join(case, name + ".pvd"), "w") as stream:
    stream.write('<?xml version="1.0"?>\n'
                 '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
                 "  <Collection>\n" + "\n".join(entries) + "\n  </Collection>\n</VTKFile>\n")
  return count
