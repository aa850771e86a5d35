#!/usr/bin/python3
"""plotCase: figures of an mlpgrFsi case folder (the pictures the case-template READMEs show).

Reads the time directories <case>/<t>/particles.vtp written by mlpgrFsiFoam (VTK XML PolyData, points
(x, 0, z), point arrays U [m/s], p [Pa], kind (0 inner fluid, 1 free-surface fluid, 2 wall, 3 dummy,
4 paddle, 5 structure); field data 'spacing' [m]) and draws, with matplotlib (Agg):

  snapshot       particles of one time coloured by p [kPa], |U| [m/s] or kind
  damBreakFront  surge front Z = x_front/a against T = t sqrt(2g/a), with Martin & Moyce (1952)
  gauge          free-surface elevation at x against time, one or several cases, with the exact
                 linear solution of the initial-elevation tank or of the standing wave
  pressure       p against the hydrostatic rho g (h - z) at the last time (hydrostatic tank)

Run 'plotCase.py <command> -help' for the options of a command. Needs Debian's /usr/bin/python3 with
python3-vtk9, numpy and matplotlib. Units: SI (m, s, Pa) unless a label says otherwise.
"""

import argparse
import io
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402

FLUID_KINDS = (0, 1)
FREE_SURFACE_KIND = 1
KIND_NAMES = {0: "inner fluid", 1: "free surface", 2: "wall", 3: "dummy", 4: "paddle", 5: "structure"}
KIND_COLOURS = {0: "tab:blue", 1: "tab:cyan", 2: "0.45", 3: "0.75", 4: "tab:orange", 5: "tab:red"}
DEFAULT_GRAVITY = 9.81  # [m/s^2]
DEFAULT_DENSITY = 1000.0  # [kg/m^3]
GAUGE_WINDOW = 0.75  # half-width of the gauge window, in units of the particle spacing


# ---------------------------------------------------------------------------------------------- reading

class Particles:
  """The particles of one time directory: positions x, z [m], velocity ux, uz [m/s], pressure p [Pa],
  kind (int), spacing dx [m] and time t [s]."""

  def __init__(self, path, time):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0:
      raise IOError(f"no particles in {path}")
    points = vtk_to_numpy(data.GetPoints().GetData())
    self.x, self.z = points[:, 0].copy(), points[:, 2].copy()
    arrays = data.GetPointData()
    velocity = vtk_to_numpy(arrays.GetArray("U"))
    self.ux, self.uz = velocity[:, 0].copy(), velocity[:, 2].copy()
    self.p = vtk_to_numpy(arrays.GetArray("p")).astype(float)
    self.kind = vtk_to_numpy(arrays.GetArray("kind")).astype(int)
    self.dx = fieldScalar(data, "spacing", math.nan)
    self.time = time

  def fluid(self):
    """Mask of the fluid particles (inner and free surface)."""
    return np.isin(self.kind, FLUID_KINDS)


def fieldScalar(data, name, default):
  """First value of the field-data array 'name', or default when it is missing."""
  array = data.GetFieldData().GetAbstractArray(name)
  if array is None or array.GetNumberOfTuples() == 0:
    return default
  return float(array.GetVariantValue(0).ToDouble())


def timeDirectories(case):
  """Sorted list of (time [s], path of particles.vtp) of the case's time directories."""
  times = []
  for name in os.listdir(case):
    path = os.path.join(case, name, "particles.vtp")
    try:
      time = float(name)
    except ValueError:
      continue
    if os.path.isfile(path):
      times.append((time, path))
  if not times:
    raise SystemExit(f"Error: no time directories with particles.vtp in {case}")
  return sorted(times)


def readNearest(case, time):
  """Particles of the time directory nearest to 'time'."""
  nearest = min(timeDirectories(case), key=lambda entry: abs(entry[0] - time))
  return Particles(nearest[1], nearest[0])


def readLatest(case):
  time, path = timeDirectories(case)[-1]
  return Particles(path, time)


def readAll(case):
  """Particles of every time directory, in time order."""
  return [Particles(path, time) for time, path in timeDirectories(case)]


def dictionaryValue(case, file, key, default):
  """Value of a plain 'key value;' entry of a case dictionary as a string, or default."""
  path = os.path.join(case, file)
  if not os.path.isfile(path):
    return default
  with open(path) as stream:
    for line in stream:
      match = re.match(rf"\s*{re.escape(key)}\s+([^;]+);", line)
      if match:
        return match.group(1).strip()
  return default


def physicalProperties(case):
  """(rho [kg/m^3], g [m/s^2]) from constant/physicalProperties, defaulting to water on Earth."""
  rho = float(dictionaryValue(case, "constant/physicalProperties", "rho", DEFAULT_DENSITY))
  gravity = dictionaryValue(case, "constant/physicalProperties", "g", None)
  if gravity is None:
    return rho, DEFAULT_GRAVITY
  components = [float(v) for v in gravity.strip("()").split()]
  return rho, math.hypot(*components)


def endTime(case):
  return float(dictionaryValue(case, "system/controlDict", "endTime", "nan"))


def caseName(case):
  return os.path.basename(os.path.normpath(os.path.abspath(case)))


# ------------------------------------------------------------------------------------------- figures

def newFigure(size, dpi):
  width, height = (int(v) for v in size.lower().split("x"))
  return plt.figure(figsize=(width / dpi, height / dpi), dpi=dpi, layout="constrained")


def saveFigure(figure, output, dpi):
  """Write the figure as a 256-colour PNG (a third of the size of a full-colour one, same look)."""
  buffer = io.BytesIO()
  figure.savefig(buffer, dpi=dpi, format="png")
  plt.close(figure)
  image = Image.open(buffer).convert("RGB")
  image.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
      output, optimize=True)
  print(f"wrote {output} ({os.path.getsize(output) // 1024} KB)")


def markerSize(particles, axes, figure):
  """Scatter marker area [pt^2] so that a dot is about 0.8 particle spacings wide on screen."""
  x0, x1 = axes.get_xlim()
  widthPoints = axes.get_position().width * figure.get_figwidth() * 72.0
  diameter = 0.8 * particles.dx / (x1 - x0) * widthPoints if particles.dx > 0 else 3.0
  return max(diameter, 1.0) ** 2


def fieldValues(particles, field):
  """(values, colour-bar label, colour map) of the field drawn on the fluid particles."""
  if field == "p":
    return particles.p / 1000.0, "p [kPa]", "viridis"
  if field == "U":
    return np.hypot(particles.ux, particles.uz), "|U| [m/s]", "plasma"
  raise ValueError(field)


def snapshotLegend(axes):
  """Legend on one line just above the axes (the title is the figure's), with small markers."""
  legend = axes.legend(loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=6, fontsize="small",
                       frameon=False, borderaxespad=0.2)
  for handle in getattr(legend, "legend_handles", None) or legend.legendHandles:
    handle.set_sizes([30.0])


def drawKinds(axes, particles, size):
  for kind, name in KIND_NAMES.items():
    mask = particles.kind == kind
    if mask.any():
      axes.scatter(particles.x[mask], particles.z[mask], s=size, c=KIND_COLOURS[kind], label=name,
                   linewidths=0)
  snapshotLegend(axes)


def drawField(figure, axes, particles, field, size):
  values, label, colourMap = fieldValues(particles, field)
  fluid = particles.fluid()
  boundary = ~fluid
  surface = particles.kind == FREE_SURFACE_KIND
  axes.scatter(particles.x[boundary], particles.z[boundary], s=size, c="0.6", linewidths=0,
               label="boundary")
  dots = axes.scatter(particles.x[fluid], particles.z[fluid], s=size, c=values[fluid], cmap=colourMap,
                      linewidths=0, label="fluid")
  axes.scatter(particles.x[surface], particles.z[surface], s=size, facecolors="none",
               edgecolors="tab:red", linewidths=0.8, label="free surface")
  colourAxes = axes.inset_axes([1.015, 0.0, 0.015, 1.0])  # follows the equal-aspect box
  figure.colorbar(dots, cax=colourAxes, label=label)
  snapshotLegend(axes)


def snapshot(args):
  particles = readNearest(args.case, args.time)
  figure = newFigure(args.size, args.dpi)
  axes = figure.add_subplot()
  axes.set_aspect("equal")
  axes.set_xlim(args.xlim or (particles.x.min() - particles.dx, particles.x.max() + particles.dx))
  axes.set_ylim(args.zlim or (particles.z.min() - particles.dx, particles.z.max() + particles.dx))
  figure.canvas.draw()  # fixes the axes box, so the dot size can follow the spacing
  size = markerSize(particles, axes, figure)
  if args.field == "kind":
    drawKinds(axes, particles, size)
  else:
    drawField(figure, axes, particles, args.field, size)
  axes.text(0.02, 0.95, f"t = {particles.time:.3f} s", transform=axes.transAxes, va="top",
            bbox={"facecolor": "white", "edgecolor": "0.7"})
  axes.set_xlabel("x [m]")
  axes.set_ylabel("z [m]")
  figure.suptitle(f"{caseName(args.case)}: {len(particles.x)} particles, dx = {particles.dx:g} m, "
                  f"t = {particles.time:.3f} s")
  saveFigure(figure, args.o, args.dpi)


def readReference(path):
  """Columns of a csv with one header line; lines starting with '#' are comments."""
  with open(path) as stream:
    lines = [line for line in stream if line.strip() and not line.lstrip().startswith("#")]
  header = [name.strip() for name in lines[0].split(",")]
  rows = np.array([[float(v) for v in line.split(",")] for line in lines[1:]])
  return {name: rows[:, i] for i, name in enumerate(header)}


def surgeFront(case, width, heightFraction):
  """(t [s], x_front [m]): largest x of the fluid particles below z = heightFraction * width."""
  times, fronts = [], []
  for particles in readAll(case):
    low = particles.fluid() & (particles.z < heightFraction * width)
    if low.any():
      times.append(particles.time)
      fronts.append(particles.x[low].max())
  return np.array(times), np.array(fronts)


def damBreakFront(args):
  _, gravity = physicalProperties(args.case)
  times, fronts = surgeFront(args.case, args.a, args.zfraction)
  reference = readReference(args.reference)
  figure = newFigure(args.size, args.dpi)
  axes = figure.add_subplot()
  axes.plot(times * math.sqrt(2 * gravity / args.a), fronts / args.a, "-o", ms=3,
            label=f"mlpgrFsi, {caseName(args.case)}")
  axes.plot(reference["time"], reference["surge_front"], "ks", mfc="none",
            label="Martin & Moyce (1952), experiment")
  axes.set_xlabel(r"T = t $\sqrt{2g/a}$")
  axes.set_ylabel("Z = x$_{front}$ / a")
  axes.set_title(f"{caseName(args.case)}: surge front (a = {args.a:g} m, front = max x of fluid with "
                 f"z < {args.zfraction:g} a) vs Martin & Moyce (1952)")
  axes.grid(alpha=0.3)
  axes.legend()
  saveFigure(figure, args.o, args.dpi)


def gaugeElevation(case, x, level):
  """(t [s], eta [m]): highest fluid particle within 0.75 dx of x, minus the still level."""
  times, elevations = [], []
  for particles in readAll(case):
    near = particles.fluid() & (np.abs(particles.x - x) <= GAUGE_WINDOW * particles.dx)
    times.append(particles.time)
    elevations.append(particles.z[near].max() - level if near.any() else math.nan)
  return np.array(times), np.array(elevations)


def initialElevationExact(x, t, gravity, depth=1.0, length=10.0, amplitude=0.05, x0=0.7, halfWidth=0.5,
                          modes=400):
  """Linear closed-tank solution of the cosine hump released from rest: sum_n a_n cos(k_n x) cos(w_n t),
  k_n = n pi/L, w_n^2 = g k_n tanh(k_n h), a_n the cosine-series coefficients of the hump."""
  xi = np.linspace(x0 - halfWidth, x0 + halfWidth, 4001)
  hump = 0.5 * amplitude * (1 + np.cos(np.pi * (xi - x0) / halfWidth))
  n = np.arange(modes + 1)
  k = n * np.pi / length
  coefficients = np.trapz(hump[None, :] * np.cos(k[:, None] * xi[None, :]), xi, axis=1) * 2 / length
  coefficients[0] /= 2
  omega = np.sqrt(gravity * k * np.tanh(k * depth))
  return np.cos(np.outer(t, omega)) @ (coefficients * np.cos(k * x))


def standingWaveExact(x, t, gravity, depth=1.0, length=2.0, amplitude=0.01):
  """Linear standing wave a cos(k x) cos(w t), k = pi/L, w^2 = g k tanh(k h)."""
  k = math.pi / length
  omega = math.sqrt(gravity * k * math.tanh(k * depth))
  return amplitude * math.cos(k * x) * np.cos(omega * np.asarray(t))


EXACT_SOLUTIONS = {"initialElevation": (initialElevationExact, "exact linear (cosine series, 401 modes)"),
                   "standingWave": (standingWaveExact, "exact linear a cos(kx) cos(wt)")}


def stopNote(case, times):
  """' (stopped at t = ... s)' when the run ended before its endTime, else ''."""
  end = endTime(case)
  if not math.isnan(end) and times[-1] < end - 1e-9:
    return f" (stopped at t = {times[-1]:.3g} s)"
  return ""


def gauge(args):
  labels = args.label or []
  _, gravity = physicalProperties(args.case[0])
  figure = newFigure(args.size, args.dpi)
  axes = figure.add_subplot()
  tMax = 0.0
  for i, case in enumerate(args.case):
    times, eta = gaugeElevation(case, args.x, args.level)
    label = labels[i] if i < len(labels) else caseName(case)
    axes.plot(times, eta * 1000, lw=1.2, label=label + stopNote(case, times))
    tMax = max(tMax, times[-1])
  if args.exact:
    solution, name = EXACT_SOLUTIONS[args.exact]
    tExact = np.linspace(0, tMax, 2000)
    axes.plot(tExact, solution(args.x, tExact, gravity) * 1000, "k--", lw=1, label=name)
  if args.ylim:
    axes.set_ylim(args.ylim)
  axes.set_xlabel("t [s]")
  axes.set_ylabel(r"$\eta$ [mm]")
  reference = f" vs {EXACT_SOLUTIONS[args.exact][1]}" if args.exact else ""
  axes.set_title(f"{caseName(args.case[0])}: free-surface elevation at x = {args.x:g} m{reference}")
  axes.grid(alpha=0.3)
  axes.legend(fontsize="small")
  saveFigure(figure, args.o, args.dpi)


def pressure(args):
  rho, gravity = physicalProperties(args.case)
  particles = readLatest(args.case)
  fluid = particles.fluid()
  hydrostatic = rho * gravity * (args.level - particles.z)
  figure = newFigure(args.size, args.dpi)
  scatterAxes, histogramAxes = figure.subplots(1, 2)
  scatterAxes.scatter(hydrostatic[fluid] / 1000, particles.p[fluid] / 1000, s=6, label="fluid particles")
  line = np.array([0, rho * gravity * args.level]) / 1000
  scatterAxes.plot(line, line, "k--", lw=1, label=r"p = $\rho g (h - z)$")
  scatterAxes.set_xlabel(r"$\rho g (h - z)$ [kPa]")
  scatterAxes.set_ylabel("p [kPa]")
  scatterAxes.set_aspect("equal")
  scatterAxes.legend()
  scatterAxes.grid(alpha=0.3)
  error = particles.p[fluid] - hydrostatic[fluid]
  scale = rho * gravity * args.level / 100  # 1 % of the bed pressure [Pa]
  rms = np.sqrt(np.mean(error**2))
  histogramAxes.hist(error, bins=40)
  histogramAxes.set_xlabel(r"p - $\rho g (h - z)$ [Pa]")
  histogramAxes.set_ylabel("fluid particles")
  histogramAxes.set_title(f"error: mean {error.mean():.3g} Pa, RMS {rms:.3g} Pa ({rms / scale:.2g} % of "
                          rf"$\rho g h$), max |error| {np.abs(error).max():.3g} Pa", fontsize="medium")
  figure.suptitle(f"{caseName(args.case)}: pressure at t = {particles.time:g} s vs hydrostatic "
                  rf"$\rho g (h - z)$, h = {args.level:g} m")
  saveFigure(figure, args.o, args.dpi)


# ------------------------------------------------------------------------------------- command line

def commonOptions():
  common = argparse.ArgumentParser(add_help=False)
  common.add_argument("-help", "-h", action="help", help="print this help and exit")
  common.add_argument("-o", required=True, metavar="FILE", help="output PNG file")
  common.add_argument("-dpi", type=int, default=90, help="resolution [dots per inch] (default 90)")
  return common


def addSubcommand(commands, name, function, description, size):
  parser = commands.add_parser(name, parents=[commonOptions()], add_help=False, help=description,
                               description=description)
  parser.add_argument("-size", default=size, metavar="WxH", help=f"figure size in pixels (default {size})")
  parser.set_defaults(function=function)
  return parser


def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="plotCase.py", add_help=False, description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  parser.add_argument("-help", "-h", action="help", help="print this help and exit")
  commands = parser.add_subparsers(dest="command", required=True, metavar="command")

  shot = addSubcommand(commands, "snapshot", snapshot, "particles of one time coloured by a field",
                       "1200x600")
  shot.add_argument("-case", default=".", help="case folder (default .)")
  shot.add_argument("-time", type=float, required=True, help="time [s]; the nearest written one is used")
  shot.add_argument("-field", choices=("p", "U", "kind"), default="p", help="colour (default p)")
  shot.add_argument("-xlim", type=float, nargs=2, metavar=("A", "B"), help="x range [m]")
  shot.add_argument("-zlim", type=float, nargs=2, metavar=("A", "B"), help="z range [m]")

  front = addSubcommand(commands, "damBreakFront", damBreakFront,
                        "dam-break surge front against Martin & Moyce (1952)", "900x600")
  front.add_argument("-case", default=".", help="case folder (default .)")
  front.add_argument("-reference", required=True, help="csv 'time,surge_front' in T and Z units")
  front.add_argument("-a", type=float, default=0.5, help="initial column width a [m] (default 0.5)")
  front.add_argument("-zfraction", type=float, default=0.2,
                     help="front = max x of fluid with z < zfraction * a (default 0.2)")

  probe = addSubcommand(commands, "gauge", gauge, "free-surface elevation at x against time", "1200x500")
  probe.add_argument("-case", action="append", required=True, help="case folder (repeat to overlay)")
  probe.add_argument("-label", action="append", help="legend label of each -case, in order")
  probe.add_argument("-x", type=float, required=True, help="gauge position [m]")
  probe.add_argument("-level", type=float, default=1.0, help="still-water level h [m] (default 1)")
  probe.add_argument("-ylim", type=float, nargs=2, metavar=("A", "B"), help="elevation range [mm]")
  probe.add_argument("-exact", choices=sorted(EXACT_SOLUTIONS), help="overlay an exact linear solution")

  hydro = addSubcommand(commands, "pressure", pressure, "pressure against hydrostatic at the last time",
                        "1100x500")
  hydro.add_argument("-case", default=".", help="case folder (default .)")
  hydro.add_argument("-level", type=float, default=1.0, help="still-water level h [m] (default 1)")
  return parser.parse_args(argv)


def main(argv):
  args = parseArguments(argv)
  args.function(args)


if __name__ == "__main__":
  main(sys.argv[1:])
