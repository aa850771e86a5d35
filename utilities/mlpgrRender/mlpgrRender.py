#!/usr/bin/python3
"""mlpgrRender: PNG snapshots and movies of an mlpgrFsi case's .pvd series, without a display.

Reads <case>/<case>.pvd (or -pvd FILE; without one, the time directories <case>/<t>/*.vtp). At each
time the particle file (VTK XML PolyData particles.vtp: points (x, 0, z), point arrays p [Pa],
U [m/s], kind (0 inner, 1 free surface, 2 wall, 3 dummy, 4 paddle, 5 structure), id, patch, ...)
is drawn coloured by a field (-field, default p; the magnitude of a vector; 'kind' in fixed colours),
dummy particles hidden unless -hideKinds says otherwise; the structure files of the same time
(polylines structure_<name>.vtp) are drawn on top as thick black lines. Each image has the
time and a colour bar.

Backends (-backend):
  vtk         VTK offscreen rendering (python3-vtk9). Debian's vtk9 renders through X only, so with no
              DISPLAY the script starts its own virtual X server (Xvfb, Debian package xvfb) for the
              run and stops it at the end.
  matplotlib  matplotlib (Agg) scatter plots, the marker size from the particle spacing; always works.
  auto        (default) vtk when it can render here (a DISPLAY, Xvfb, or a VTK built for EGL/OSMesa),
              else matplotlib, saying why.

Movies (-movie out.mp4) need ffmpeg. Units: SI (m, s, Pa, m/s).
"""

import argparse
import ctypes
import ctypes.util
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ElementTree

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

KIND_NAMES = {0: "inner", 1: "free surface", 2: "wall", 3: "dummy", 4: "paddle", 5: "structure"}
KIND_COLOURS = {0: (0.12, 0.47, 0.71), 1: (0.09, 0.75, 0.81), 2: (0.45, 0.45, 0.45), 3: (0.75, 0.75, 0.75),
                4: (1.0, 0.5, 0.05), 5: (0.84, 0.15, 0.16)}
FIELD_UNITS = {"p": "Pa", "U": "m/s", "normal": "-", "deflection": "m", "velocity": "m/s",
               "bendingMoment": "N m/m", "load": "N/m"}
STRUCTURE_COLOUR = (0.05, 0.05, 0.05)
RANGE_PERCENTILES = (0.5, 99.5)  # default colour range: isolated pressure spikes do not wash it out
BAR_FRACTION = 0.11  # share of the image width taken by the colour bar
KIND_BAR_FRACTION = 0.16  # the same for the kind names
VTK_FILL = 0.92  # share of the scene viewport the domain fills (room for the labels)


class RenderError(Exception):
  """A missing case, time, field or tool (message for the user)."""


# ---------------------------------------------------------------------------------------------- series

class Frame:
  """One written time: time [s], the particle file and the structure files (paths)."""

  def __init__(self, time, particleFile, structureFiles):
    self.time = time
    self.particleFile = particleFile
    self.structureFiles = structureFiles


def readPolyData(path):
  if not os.path.isfile(path):
    raise RenderError(f"no file {path}")
  reader = vtkXMLPolyDataReader()
  reader.SetFileName(path)
  reader.Update()
  data = reader.GetOutput()
  if data is None or data.GetNumberOfPoints() == 0:
    raise RenderError(f"no points in {path} (not a VTK XML PolyData file?)")
  return data


def isStructureFile(path):
  """Structures are polylines: by name structure_<name>.vtp."""
  return os.path.basename(path).startswith("structure")


def groupFrames(entries):
  """[Frame] in time order from [(time, path)]; several particle files at one time are an error."""
  byTime = {}
  for time, path in entries:
    byTime.setdefault(time, []).append(path)
  frames = []
  for time in sorted(byTime):
    paths = byTime[time]
    particles = [p for p in paths if not isStructureFile(p)]
    structures = sorted(p for p in paths if isStructureFile(p))
    if len(particles) > 1:
      raise RenderError(f"several particle files at t = {time:g}: {', '.join(particles)}")
    frames.append(Frame(time, particles[0] if particles else None, structures))
  frames = [f for f in frames if f.particleFile]
  if not frames:
    raise RenderError("no particle files in the series")
  return frames


def readPvd(path):
  """[(time, path)] of the DataSets of a .pvd collection (paths relative to the .pvd's folder)."""
  try:
    root = ElementTree.parse(path).getroot()
  except ElementTree.ParseError as error:
    raise RenderError(f"{path}: not a .pvd collection ({error})") from None
  folder = os.path.dirname(os.path.abspath(path))
  entries = []
  for dataSet in root.iter("DataSet"):
    entries.append((float(dataSet.get("timestep", "0")), os.path.join(folder, dataSet.get("file"))))
  if not entries:
    raise RenderError(f"{path}: no DataSet entries")
  return entries


def scanTimeDirectories(case):
  """[(time, path)] of the .vtp files in the numeric time directories of the case."""
  entries = []
  for name in os.listdir(case):
    try:
      time = float(name)
    except ValueError:
      continue
    folder = os.path.join(case, name)
    if os.path.isdir(folder):
      entries += [(time, os.path.join(folder, f)) for f in sorted(os.listdir(folder)) if f.endswith(".vtp")]
  return entries


def caseFrames(case, pvd=None):
  """Frames of the case: its .pvd series (-pvd, <case>/<case>.pvd or the only .pvd), else its time
  directories."""
  if not os.path.isdir(case):
    raise RenderError(f"no case folder {case}")
  if pvd is None:
    name = os.path.basename(os.path.normpath(os.path.abspath(case)))
    candidates = [os.path.join(case, name + ".pvd")]
    candidates += sorted(os.path.join(case, f) for f in os.listdir(case) if f.endswith(".pvd"))
    pvd = next((c for c in candidates if os.path.isfile(c)), None)
  if pvd is not None:
    return groupFrames(readPvd(pvd))
  entries = scanTimeDirectories(case)
  if not entries:
    raise RenderError(f"no .pvd file and no time directories with .vtp files in {case}")
  return groupFrames(entries)


def selectFrames(frames, args):
  """The frames asked for: -allTimes, -latestTime, -time list (nearest written time, each once)."""
  if args.allTimes or (args.movie and not args.time and not args.latestTime):
    return frames
  if args.time:
    chosen = []
    for text in args.time.split(","):
      try:
        wanted = float(text)
      except ValueError:
        raise RenderError(f"-time: '{text}' is not a number") from None
      nearest = min(frames, key=lambda f: abs(f.time - wanted))
      if nearest not in chosen:
        chosen.append(nearest)
    return chosen
  return [frames[-1]]


# ---------------------------------------------------------------------------------------------- fields

class Particles:
  """Particles of one frame: x, z [m], kind, the drawn field values (magnitude for vectors), the
  spacing [m] (field data 'spacing', NaN when missing) and the structures as [(x, z)] polylines."""

  def __init__(self, frame, field, hiddenKinds):
    data = readPolyData(frame.particleFile)
    points = vtk_to_numpy(data.GetPoints().GetData())
    arrays = data.GetPointData()
    kind = arrays.GetArray("kind")
    self.kind = vtk_to_numpy(kind).astype(int) if kind is not None else np.zeros(len(points), int)
    visible = ~np.isin(self.kind, list(hiddenKinds))
    self.x, self.z, self.kind = points[visible, 0], points[visible, 2], self.kind[visible]
    self.values = fieldValues(data, field, frame.particleFile)[visible]
    self.spacing = fieldScalar(data, "spacing")
    self.time = frame.time
    self.structures = [line for path in frame.structureFiles for line in structureLines(readPolyData(path))]


def fieldValues(data, field, source):
  """Values of point array 'field' (the magnitude of a vector); RenderError listing the arrays."""
  if field == "kind" and data.GetPointData().GetArray("kind") is None:
    raise RenderError(f"{source} has no 'kind' array")
  array = data.GetPointData().GetArray(field)
  if array is None:
    names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
    raise RenderError(f"no point array '{field}' in {source}; available: {', '.join(names)}")
  values = vtk_to_numpy(array).astype(float)
  return np.linalg.norm(values, axis=1) if values.ndim == 2 else values


def fieldScalar(data, name):
  array = data.GetFieldData().GetAbstractArray(name)
  if array is None or array.GetNumberOfTuples() == 0:
    return math.nan
  return float(array.GetVariantValue(0).ToDouble())


def structureLines(data):
  """[(x, z) arrays] of the polylines of a PolyData (all its points in order when it has no lines)."""
  points = vtk_to_numpy(data.GetPoints().GetData())
  lines = data.GetLines()
  if lines is None or lines.GetNumberOfCells() == 0:
    return [(points[:, 0], points[:, 2])]
  connectivity = vtk_to_numpy(lines.GetConnectivityArray())
  offsets = vtk_to_numpy(lines.GetOffsetsArray())
  lineIds = [connectivity[a:b] for a, b in zip(offsets[:-1], offsets[1:])]
  return [(points[ids, 0], points[ids, 2]) for ids in lineIds]


def fieldLabel(field):
  unit = FIELD_UNITS.get(field)
  name = f"|{field}|" if field in ("U", "velocity") else field
  return f"{name} [{unit}]" if unit else name


class View:
  """What stays fixed over the frames: field, colour range, domain bounds [m], spacing [m]."""

  def __init__(self, field, valueRange, bounds, spacing, colourMap):
    self.field = field
    self.range = valueRange
    self.bounds = bounds  # (xmin, xmax, zmin, zmax)
    self.spacing = spacing
    self.colourMap = colourMap


def parseRange(text, option):
  match = re.fullmatch(r"\s*([-+0-9.eE]+)\s*:\s*([-+0-9.eE]+)\s*", text)
  try:
    low, high = float(match.group(1)), float(match.group(2))
  except (AttributeError, ValueError):
    raise RenderError(f"{option} '{text}' is not MIN:MAX") from None
  if not high > low:
    raise RenderError(f"{option} '{text}': MAX must be above MIN")
  return low, high


def surveyView(frames, args):
  """The View: -range/-xlim/-zlim when given, else measured over the frames to draw (colour range
  between the 0.5 and 99.5 percentiles of the visible values; bounds of the visible particles and the
  structures, padded by one spacing)."""
  userRange = parseRange(args.range, "-range") if args.range else None
  xlim = parseRange(args.xlim, "-xlim") if args.xlim else None
  zlim = parseRange(args.zlim, "-zlim") if args.zlim else None
  if args.field == "kind":
    userRange = (-0.5, 5.5)
  values, low, high, spacing = [], np.full(2, np.inf), np.full(2, -np.inf), math.nan
  needSurvey = userRange is None or xlim is None or zlim is None
  for frame in frames if needSurvey else frames[:1]:
    particles = Particles(frame, args.field, args.hiddenKinds)
    spacing = particles.spacing if math.isnan(spacing) else spacing
    xs = [particles.x] + [x for x, _ in particles.structures]
    zs = [particles.z] + [z for _, z in particles.structures]
    low = np.minimum(low, [min(a.min() for a in xs if a.size), min(a.min() for a in zs if a.size)])
    high = np.maximum(high, [max(a.max() for a in xs if a.size), max(a.max() for a in zs if a.size)])
    if userRange is None and particles.values.size:
      values.append(particles.values)
  if userRange is None:
    allValues = np.concatenate(values) if values else np.zeros(1)
    lowValue, highValue = np.percentile(allValues, RANGE_PERCENTILES)
    if not highValue > lowValue:
      lowValue, highValue = lowValue - 0.5, lowValue + 0.5
    userRange = (float(lowValue), float(highValue))
  if math.isnan(spacing):
    spacing = 0.005 * max(high[0] - low[0], high[1] - low[1])
  pad = spacing
  bounds = (*(xlim or (low[0] - pad, high[0] + pad)), *(zlim or (low[1] - pad, high[1] + pad)))
  return View(args.field, userRange, bounds, spacing, args.colourMap)


def checkColourMap(name):
  from matplotlib import colormaps

  if name not in colormaps:
    raise RenderError(f"-colourMap: unknown matplotlib colour map '{name}' (e.g. viridis, plasma, coolwarm)")


def colourTable(name, count=256):
  """count x 3 RGB table of a matplotlib colour map."""
  from matplotlib import colormaps

  return colormaps[name](np.linspace(0.0, 1.0, count))[:, :3]


# ------------------------------------------------------------------------------------- matplotlib backend

class MatplotlibRenderer:
  """Frames drawn as matplotlib scatter plots (Agg), one dot about 0.9 spacings wide."""

  name = "matplotlib"

  def __init__(self, view, width, height, dpi=100):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    self.plt = plt
    self.view = view
    self.width, self.height, self.dpi = width, height, dpi

  def render(self, particles, output, title):
    plt, view = self.plt, self.view
    figure = plt.figure(figsize=(self.width / self.dpi, self.height / self.dpi), dpi=self.dpi,
                        layout="constrained")
    axes = figure.add_subplot()
    axes.set_xlim(view.bounds[0], view.bounds[1])
    axes.set_ylim(view.bounds[2], view.bounds[3])
    axes.set_aspect("equal")
    axes.set_xlabel("x [m]")
    axes.set_ylabel("z [m]")
    axes.set_title(title, fontsize="medium")
    if view.field != "kind":
      from matplotlib.cm import ScalarMappable
      from matplotlib.colors import ListedColormap, Normalize

      mappable = ScalarMappable(Normalize(*view.range), ListedColormap(colourTable(view.colourMap)))
      colourAxes = axes.inset_axes([1.015, 0.0, 0.015, 1.0])  # follows the equal-aspect box
      figure.colorbar(mappable, cax=colourAxes, label=fieldLabel(view.field))
    figure.canvas.draw()  # fixes the axes box, so the dot size can follow the spacing
    size = self.markerArea(axes)
    if view.field == "kind":
      self.drawKinds(axes, particles, size)
    else:
      axes.scatter(particles.x, particles.z, s=size, c=particles.values, cmap=mappable.get_cmap(),
                   norm=mappable.norm, linewidths=0)
    for x, z in particles.structures:
      axes.plot(x, z, "-", color=STRUCTURE_COLOUR, lw=3.0, solid_capstyle="round")
    axes.text(0.01, 0.98, f"t = {particles.time:.4g} s", transform=axes.transAxes, va="top",
              bbox={"facecolor": "white", "edgecolor": "0.7"})
    figure.savefig(output, dpi=self.dpi)
    plt.close(figure)

  def markerArea(self, axes):
    box = axes.get_window_extent()
    pixelsPerMetre = box.width / (self.view.bounds[1] - self.view.bounds[0])
    diameterPoints = 0.9 * self.view.spacing * pixelsPerMetre * 72.0 / self.dpi
    return max(diameterPoints, 0.8) ** 2

  def drawKinds(self, axes, particles, size):
    for kind, name in KIND_NAMES.items():
      mask = particles.kind == kind
      if mask.any():
        axes.scatter(particles.x[mask], particles.z[mask], s=size, color=KIND_COLOURS[kind], label=name,
                     linewidths=0)
    legend = axes.legend(loc="upper right", fontsize="small", framealpha=0.85)
    for handle in getattr(legend, "legend_handles", None) or legend.legendHandles:
      handle.set_sizes([30.0])

  def close(self):
    pass


# -------------------------------------------------------------------------------------------- VTK backend

def xDisplayWorks():
  """True when DISPLAY names an X server that accepts a connection (VTK aborts the process otherwise)."""
  if not os.environ.get("DISPLAY"):
    return False
  library = ctypes.util.find_library("X11")
  if not library:
    return False
  x11 = ctypes.CDLL(library)
  x11.XOpenDisplay.restype = ctypes.c_void_p
  x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
  display = x11.XOpenDisplay(None)
  if not display:
    return False
  x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
  x11.XCloseDisplay(display)
  return True


def vtkWindowClass():
  from vtkmodules.vtkRenderingCore import vtkRenderWindow
  import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL window class)

  return vtkRenderWindow().GetClassName()


def vtkAvailability():
  """(how, reason): how VTK can render here ('native', 'display', 'xvfb' or None) and why not."""
  try:
    windowClass = vtkWindowClass()
  except ImportError as error:
    return None, f"VTK rendering modules are missing ({error})"
  if windowClass != "vtkXOpenGLRenderWindow":
    return "native", f"{windowClass} renders offscreen without X"
  if xDisplayWorks():
    return "display", f"X display {os.environ['DISPLAY']}"
  if shutil.which("Xvfb"):
    return "xvfb", "no X display: a private Xvfb server"
  return None, ("this VTK (Debian's vtk9) renders through X only, there is no X display and Xvfb is not "
                "installed (apt-get install xvfb, or ./Allrun -render)")


def stopWithParent():
  """In the Xvfb child: ask Linux to send it SIGTERM when this process dies, even by a crash."""
  libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
  libc.prctl(1, 15)  # PR_SET_PDEATHSIG, SIGTERM


class VirtualDisplay:
  """A private Xvfb server for this process (started with -displayfd, so no display-number races)."""

  def __init__(self, width, height):
    readEnd, writeEnd = os.pipe()
    self.process = subprocess.Popen(
        ["Xvfb", "-displayfd", str(writeEnd), "-screen", "0",
         f"{max(width, 640) + 16}x{max(height, 480) + 16}x24", "-nolisten", "tcp"],
        pass_fds=(writeEnd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        preexec_fn=stopWithParent)
    os.close(writeEnd)
    with os.fdopen(readEnd) as stream:
      number = stream.readline().strip()
    if not number:
      self.process.kill()
      raise RenderError("Xvfb did not start")
    self.previous = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = f":{number}"

  def close(self):
    self.process.terminate()
    self.process.wait()
    if self.previous is None:
      os.environ.pop("DISPLAY", None)
    else:
      os.environ["DISPLAY"] = self.previous


class VtkRenderer:
  """Frames rendered by VTK offscreen: particles as round points one spacing wide, structures as thick
  lines, a text actor for the time and a scalar bar in a viewport of its own on the right."""

  name = "vtk"

  def __init__(self, view, width, height, how):
    self.display = VirtualDisplay(width, height) if how == "xvfb" else None
    import vtkmodules.vtkRenderingFreeType  # noqa: F401 (registers the text renderer)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (registers the OpenGL window class)
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer

    self.view = view
    self.width, self.height = width, height
    self.barFraction = KIND_BAR_FRACTION if view.field == "kind" else BAR_FRACTION
    self.window = vtkRenderWindow()
    self.window.SetOffScreenRendering(1)
    self.window.SetSize(width, height)
    self.window.SetMultiSamples(0)
    self.scene = vtkRenderer()
    self.scene.SetViewport(0.0, 0.0, 1.0 - self.barFraction, 1.0)
    self.barPanel = vtkRenderer()
    self.barPanel.SetViewport(1.0 - self.barFraction, 0.0, 1.0, 1.0)
    for renderer in (self.scene, self.barPanel):
      renderer.SetBackground(1.0, 1.0, 1.0)
      self.window.AddRenderer(renderer)
    self.lookupTable = self.makeLookupTable()
    self.particleActor = self.makeParticleActor()
    self.scene.AddActor(self.particleActor)
    self.structureActors = []
    self.timeLabel = self.makeText(0.012, 0.97, 18)
    self.scene.AddViewProp(self.timeLabel)
    self.titleLabel = self.makeText(0.99, 0.97, 14, right=True)
    self.scene.AddViewProp(self.titleLabel)
    self.barPanel.AddViewProp(self.makeScalarBar())
    self.placeCamera()

  def makeLookupTable(self):
    from vtkmodules.vtkCommonCore import vtkLookupTable

    table = vtkLookupTable()
    if self.view.field == "kind":
      table.SetNumberOfTableValues(len(KIND_NAMES))
      table.IndexedLookupOn()
      for index, (kind, name) in enumerate(KIND_NAMES.items()):
        table.SetTableValue(index, *KIND_COLOURS[kind], 1.0)
        table.SetAnnotation(kind, name)
    else:
      colours = colourTable(self.view.colourMap)
      table.SetNumberOfTableValues(len(colours))
      for index, colour in enumerate(colours):
        table.SetTableValue(index, *colour, 1.0)
      table.SetRange(*self.view.range)
    table.Build()
    return table

  def pixelsPerMetre(self):
    xmin, xmax, zmin, zmax = self.view.bounds
    sceneWidth = self.width * (1.0 - self.barFraction)
    return VTK_FILL * min(sceneWidth / (xmax - xmin), self.height / (zmax - zmin))

  def makeParticleActor(self):
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

    self.mapper = vtkPolyDataMapper()
    self.mapper.SetLookupTable(self.lookupTable)
    self.mapper.SetScalarRange(*self.view.range)
    self.mapper.SetScalarModeToUsePointData()
    self.mapper.ScalarVisibilityOn()
    if self.view.field == "kind":
      self.mapper.SetColorModeToMapScalars()
    actor = vtkActor()
    actor.SetMapper(self.mapper)
    actor.GetProperty().SetPointSize(max(1.0, 0.9 * self.view.spacing * self.pixelsPerMetre()))
    actor.GetProperty().SetRenderPointsAsSpheres(True)
    actor.GetProperty().LightingOff()
    return actor

  def makeText(self, x, y, fontSize, right=False):
    from vtkmodules.vtkRenderingCore import vtkTextActor

    text = vtkTextActor()
    text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    text.SetPosition(x, y)
    prop = text.GetTextProperty()
    prop.SetFontSize(fontSize)
    prop.SetColor(0.0, 0.0, 0.0)
    prop.SetVerticalJustificationToTop()
    if right:
      prop.SetJustificationToRight()
    return text

  def makeScalarBar(self):
    from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor

    bar = vtkScalarBarActor()
    bar.SetLookupTable(self.lookupTable)
    bar.SetTitle(fieldLabel(self.view.field))
    bar.SetNumberOfLabels(5)
    bar.SetLabelFormat("%.3g")
    bar.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    bar.SetPosition(0.05, 0.05)
    bar.SetWidth(0.9)
    bar.SetHeight(0.8)
    bar.SetVerticalTitleSeparation(8)
    bar.SetBarRatio(0.25)
    bar.UnconstrainedFontSizeOn()
    if self.view.field == "kind":
      bar.SetTextPositionToPrecedeScalarBar()  # the kind names on the right of the swatches
      bar.SetPosition(0.0, 0.05)
      bar.SetWidth(0.3)
    for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty(), bar.GetAnnotationTextProperty()):
      prop.SetColor(0.0, 0.0, 0.0)
      prop.SetFontSize(14)
      prop.ShadowOff()
      prop.ItalicOff()
    return bar

  def placeCamera(self):
    xmin, xmax, zmin, zmax = self.view.bounds
    camera = self.scene.GetActiveCamera()
    camera.ParallelProjectionOn()
    centre = (0.5 * (xmin + xmax), 0.0, 0.5 * (zmin + zmax))
    distance = 10.0 * max(xmax - xmin, zmax - zmin)
    camera.SetFocalPoint(*centre)
    camera.SetPosition(centre[0], -distance, centre[2])  # looking along +y: x right, z up
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.SetParallelScale(0.5 * self.height / self.pixelsPerMetre())
    camera.SetClippingRange(0.5 * distance, 1.5 * distance)

  def particlePolyData(self, particles):
    from vtkmodules.vtkCommonCore import VTK_ID_TYPE, vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    points = np.column_stack([particles.x, np.zeros_like(particles.x), particles.z])
    data = vtkPolyData()
    vtkPointsArray = vtkPoints()
    vtkPointsArray.SetData(numpy_to_vtk(points, deep=True))
    data.SetPoints(vtkPointsArray)
    cells = vtkCellArray()
    offsets = numpy_to_vtk(np.arange(len(points) + 1, dtype=np.int64), deep=True, array_type=VTK_ID_TYPE)
    connectivity = numpy_to_vtk(np.arange(len(points), dtype=np.int64), deep=True, array_type=VTK_ID_TYPE)
    cells.SetData(offsets, connectivity)  # one vertex per particle
    data.SetVerts(cells)
    values = particles.kind.astype(float) if self.view.field == "kind" else particles.values
    scalars = numpy_to_vtk(np.ascontiguousarray(values, dtype=float), deep=True)
    scalars.SetName(self.view.field)
    data.GetPointData().SetScalars(scalars)
    return data

  def structureActor(self, x, z):
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData, vtkPolyLine, vtkCellArray
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

    points = vtkPoints()
    line = vtkPolyLine()
    line.GetPointIds().SetNumberOfIds(len(x))
    for i, (xi, zi) in enumerate(zip(x, z)):
      points.InsertNextPoint(xi, -0.01 * self.view.spacing, zi)  # in front of the particles
      line.GetPointIds().SetId(i, i)
    cells = vtkCellArray()
    cells.InsertNextCell(line)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(cells)
    mapper = vtkPolyDataMapper()
    mapper.SetInputData(data)
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*STRUCTURE_COLOUR)
    prop.SetLineWidth(max(3.0, 0.6 * self.view.spacing * self.pixelsPerMetre()))
    prop.SetRenderLinesAsTubes(True)
    prop.LightingOff()
    return actor

  def render(self, particles, output, title):
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    self.mapper.SetInputData(self.particlePolyData(particles))
    for actor in self.structureActors:
      self.scene.RemoveActor(actor)
    self.structureActors = [self.structureActor(x, z) for x, z in particles.structures]
    for actor in self.structureActors:
      self.scene.AddActor(actor)
    self.timeLabel.SetInput(f"t = {particles.time:.4g} s")
    self.titleLabel.SetInput(title)
    self.window.Render()
    capture = vtkWindowToImageFilter()
    capture.SetInput(self.window)
    capture.ReadFrontBufferOff()
    capture.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(output)
    writer.SetInputConnection(capture.GetOutputPort())
    writer.Write()

  def close(self):
    self.window.Finalize()
    if self.display:
      self.display.close()


# -------------------------------------------------------------------------------------------- driver

def pixels(size):
  match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", size)
  if not match or int(match.group(1)) < 16 or int(match.group(2)) < 16:
    raise RenderError(f"-size '{size}' is not WIDTHxHEIGHT in pixels (e.g. 1600x600)")
  return int(match.group(1)), int(match.group(2))


def chooseBackend(requested):
  """(backend name, how VTK renders or None, message)."""
  if requested == "matplotlib":
    return "matplotlib", None, "matplotlib (asked for)"
  how, reason = vtkAvailability()
  if how:
    return "vtk", how, f"vtk ({reason})"
  if requested == "vtk":
    raise RenderError(f"-backend vtk cannot render here: {reason}")
  return "matplotlib", None, f"matplotlib, since VTK cannot render here: {reason}"


def makeRenderer(backend, how, view, width, height):
  if backend == "vtk":
    return VtkRenderer(view, width, height, how)
  return MatplotlibRenderer(view, width, height)


def timeName(time):
  return f"{time:.6g}"


def snapshotPath(pattern, field, time, count):
  """Output file of one snapshot: {time} and {field} in the pattern are replaced; several times without
  {time} get _<time> before the extension."""
  path = pattern.replace("{time}", timeName(time)).replace("{field}", field)
  if count > 1 and "{time}" not in pattern:
    root, extension = os.path.splitext(path)
    path = f"{root}_{timeName(time)}{extension or '.png'}"
  return path


def progress(index, count, frame, output):
  print(f"frame {index} of {count}: t = {frame.time:g} s -> {output}", flush=True)


def renderFrames(frames, args, view, outputs):
  width, height = pixels(args.size)
  backend, how, message = chooseBackend(args.backend)
  print(f"mlpgrRender: backend {message}; {len(frames)} frame(s), field {args.field}, colour range "
        f"{view.range[0]:.4g} .. {view.range[1]:.4g}", flush=True)
  renderer = makeRenderer(backend, how, view, width, height)
  caseName = os.path.basename(os.path.normpath(os.path.abspath(args.case)))
  try:
    for index, (frame, output) in enumerate(zip(frames, outputs), 1):
      particles = Particles(frame, args.field, args.hiddenKinds)
      title = args.title if args.title is not None else f"{caseName}: {fieldLabel(args.field)}"
      renderer.render(particles, output, title)
      progress(index, len(frames), frame, output)
  finally:
    renderer.close()


def encodeMovie(frameDirectory, output, fps):
  """ffmpeg: frame_%06d.png -> output (H.264 when the encoder is there, else MPEG-4 part 2)."""
  base = ["ffmpeg", "-y", "-loglevel", "error", "-framerate", str(fps), "-i",
          os.path.join(frameDirectory, "frame_%06d.png"), "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"]
  for codec in (["-c:v", "libx264", "-pix_fmt", "yuv420p"], ["-c:v", "mpeg4", "-q:v", "3"]):
    result = subprocess.run(base + codec + [output], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True)
    if result.returncode == 0:
      return
  raise RenderError(f"ffmpeg failed to write {output}: {result.stderr.strip()}")


def makeMovie(frames, args, view):
  if not shutil.which("ffmpeg"):
    raise RenderError("-movie needs ffmpeg (apt-get install ffmpeg, or ./Allrun -render)")
  if args.fps <= 0:
    raise RenderError("-fps must be positive")
  os.makedirs(os.path.dirname(os.path.abspath(args.movie)), exist_ok=True)
  with tempfile.TemporaryDirectory(prefix="mlpgrRender-") as folder:
    outputs = [os.path.join(folder, f"frame_{i:06d}.png") for i in range(len(frames))]
    renderFrames(frames, args, view, outputs)
    encodeMovie(folder, args.movie, args.fps)
  print(f"wrote {args.movie} ({len(frames)} frames at {args.fps:g} frames/s)")


def hiddenKinds(text):
  if text.strip().lower() in ("", "none"):
    return set()
  try:
    return {int(v) for v in text.split(",")}
  except ValueError:
    raise RenderError(f"-hideKinds '{text}' is not a comma-separated list of kinds (0..5) or 'none'") \
        from None


def joinNegativeValues(argv, options=("-range", "-xlim", "-zlim")):
  """'-range -5000:2e4' as '-range=-5000:2e4' (argparse takes a value starting with '-' for an option)."""
  joined, i = [], 0
  while i < len(argv):
    if argv[i] in options and i + 1 < len(argv) and re.match(r"-[0-9.]", argv[i + 1]):
      joined.append(f"{argv[i]}={argv[i + 1]}")
      i += 2
    else:
      joined.append(argv[i])
      i += 1
  return joined


def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="mlpgrRender.py", add_help=False, description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  parser.add_argument("-help", "-h", action="help", help="print this help and exit")
  parser.add_argument("-case", default=".", help="case folder (default .)")
  parser.add_argument("-pvd", help="series file (default <case>/<case>.pvd, else the time directories)")
  parser.add_argument("-field", default="p", help="point array to colour by: p, U, kind, ... (default p)")
  times = parser.add_mutually_exclusive_group()
  times.add_argument("-time", metavar="T1,T2,..", help="times [s]: the nearest written ones")
  times.add_argument("-latestTime", action="store_true", help="the last written time (the default)")
  times.add_argument("-allTimes", action="store_true", help="every written time")
  parser.add_argument("-o", metavar="FILE",
                      help="snapshot PNG; {time} and {field} are replaced (default "
                           "<case>/postProcessing/mlpgrRender/{field}_{time}.png)")
  parser.add_argument("-movie", metavar="FILE.mp4", help="a movie of every written time (needs ffmpeg)")
  parser.add_argument("-fps", type=float, default=10.0, help="movie frame rate [frames/s] (default 10)")
  parser.add_argument("-size", default="1600x600", metavar="WxH",
                      help="image size in pixels (default 1600x600)")
  parser.add_argument("-range", metavar="MIN:MAX",
                      help="colour range of the field (default: 0.5..99.5 percentiles over the frames)")
  parser.add_argument("-xlim", metavar="MIN:MAX", help="x range [m] (default: the particles' extent)")
  parser.add_argument("-zlim", metavar="MIN:MAX", help="z range [m] (default: the particles' extent)")
  parser.add_argument("-hideKinds", default="3", help="kinds not drawn, comma-separated, or 'none' "
                                                      "(default 3: dummy particles)")
  parser.add_argument("-colourMap", default="viridis", help="matplotlib colour map name (default viridis)")
  parser.add_argument("-title", help="title (default '<case>: <field> [unit]')")
  parser.add_argument("-backend", choices=("auto", "vtk", "matplotlib"), default="auto",
                      help="renderer (default auto: vtk when it can render here, else matplotlib)")
  return parser.parse_args(joinNegativeValues(argv))


def run(args):
  args.hiddenKinds = hiddenKinds(args.hideKinds)
  pixels(args.size)
  checkColourMap(args.colourMap)
  frames = selectFrames(caseFrames(args.case, args.pvd), args)
  if args.movie:
    allFrames = caseFrames(args.case, args.pvd) if (args.time or args.latestTime) else frames
    makeMovie(allFrames, args, surveyView(allFrames, args))
    if not (args.time or args.latestTime or args.allTimes):
      return  # -movie alone: no snapshots
  view = surveyView(frames, args)
  pattern = args.o or os.path.join(args.case, "postProcessing", "mlpgrRender", "{field}_{time}.png")
  outputs = [snapshotPath(pattern, args.field, f.time, len(frames)) for f in frames]
  for output in outputs:
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
  renderFrames(frames, args, view, outputs)


def main(argv):
  args = parseArguments(argv)
  try:
    run(args)
  except (RenderError, OSError) as error:
    print(f"Error: {error}", file=sys.stderr)
    return 1
  return 0


if __name__ == "__main__":
  sys.exit(main(sys.argv[1:]))
