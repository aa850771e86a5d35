#!/usr/bin/python3
"""gaugeStats: numbers measured from the free-surface gauge of an mlpgrFsi run (uses plotCase.py).

  period  -case DIR -x X   mean period from the zero crossings of eta(t), and the amplitude decay per
                           period from the extremes of the first and last complete half-periods
  rms     -case DIR -x X -exact initialElevation|standingWave [-tmax 4] [-a 0.05]
                           RMS of eta - eta_exact over 0..tmax, in % of the amplitude a

Both print the run's end (its last time directory, and the error of its log when it broke down) and
its wall time (the last 'Run summary' or 'ExecutionTime' of log or log.mlpgrFsiFoam). Times in s,
elevations in m.
"""

import argparse
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plotCase  # noqa: E402


def zeroCrossings(times, eta):
  """Times [s] where eta changes sign, by linear interpolation between samples."""
  crossings = []
  for i in range(len(eta) - 1):
    if eta[i] == 0 or eta[i] * eta[i + 1] < 0:
      crossings.append(times[i] - eta[i] * (times[i + 1] - times[i]) / (eta[i + 1] - eta[i]))
  return np.array(crossings)


def extremeBetween(times, eta, start, end):
  """Largest |eta| [m] of the samples in (start, end), refined by a parabola through its neighbours."""
  inside = np.flatnonzero((times > start) & (times < end))
  i = inside[np.argmax(np.abs(eta[inside]))]
  if 0 < i < len(eta) - 1:
    left, centre, right = eta[i - 1], eta[i], eta[i + 1]
    curvature = left - 2 * centre + right
    if curvature != 0:
      return abs(centre - 0.125 * (right - left) ** 2 / curvature)
  return abs(eta[i])


def logFile(case):
  for name in ("log", "log.mlpgrFsiFoam"):
    if os.path.isfile(os.path.join(case, name)):
      return os.path.join(case, name)
  return None


def runEnd(case, times):
  """One line: the last time written, and the error of the log when the run stopped early."""
  note = f"last time written {times[-1]:g} s (endTime {plotCase.endTime(case):g} s)"
  path = logFile(case)
  if path is None:
    return note
  with open(path) as stream:
    text = stream.read()
  failure = re.search(r"numerical failure at time ([0-9.eE+-]+)", text)
  if failure:
    note += f"; broke down at t = {float(failure.group(1)):g} s"
  summary = re.findall(r"wall time ([0-9.]+) s", text)
  execution = re.findall(r"ExecutionTime = ([0-9.]+) s", text)
  wall = summary[-1] if summary else (execution[-1] if execution else "?")
  return note + f"; wall time {wall} s"


def period(args):
  times, eta = plotCase.gaugeElevation(args.case, args.x, args.level)
  valid = ~np.isnan(eta)
  times, eta = times[valid], eta[valid]
  crossings = zeroCrossings(times, eta)
  print(f"{plotCase.caseName(args.case)} ({args.case}), gauge x = {args.x:g} m")
  print("  " + runEnd(args.case, times))
  if len(crossings) < 3:
    print("  fewer than 3 zero crossings: no period")
    return
  meanPeriod = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)
  first = extremeBetween(times, eta, crossings[0], crossings[1])
  last = extremeBetween(times, eta, crossings[-2], crossings[-1])
  periods = (crossings[-1] + crossings[-2] - crossings[1] - crossings[0]) / 2 / meanPeriod
  decay = 1 - (last / first) ** (1 / periods)
  print(f"  {len(crossings)} zero crossings, mean period {meanPeriod:.4f} s")
  print(f"  first half-period extreme {first * 1000:.3f} mm, last {last * 1000:.3f} mm, "
        f"{periods:.2f} periods apart: amplitude decay {decay * 100:.2f} % per period")


def rms(args):
  _, gravity = plotCase.physicalProperties(args.case)
  times, eta = plotCase.gaugeElevation(args.case, args.x, args.level)
  window = (times <= args.tmax + 1e-9) & ~np.isnan(eta)
  solution, _ = plotCase.EXACT_SOLUTIONS[args.exact]
  difference = eta[window] - solution(args.x, times[window], gravity)
  value = math.sqrt(np.mean(difference ** 2))
  print(f"{plotCase.caseName(args.case)} ({args.case}), gauge x = {args.x:g} m")
  print("  " + runEnd(args.case, times))
  print(f"  RMS(eta - exact) over 0..{min(args.tmax, times[window][-1]):g} s = {value * 1000:.3f} mm "
        f"= {value / args.a * 100:.2f} % of a = {args.a:g} m")


def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="gaugeStats.py", add_help=False, description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  parser.add_argument("-help", "-h", action="help", help="print this help and exit")
  commands = parser.add_subparsers(dest="command", required=True, metavar="command")
  for name, function in (("period", period), ("rms", rms)):
    command = commands.add_parser(name, add_help=False, help=function.__name__)
    command.add_argument("-help", "-h", action="help", help="print this help and exit")
    command.add_argument("-case", default=".", help="case folder (default .)")
    command.add_argument("-x", type=float, required=True, help="gauge position [m]")
    command.add_argument("-level", type=float, default=1.0, help="still-water level h [m] (default 1)")
    command.set_defaults(function=function)
    if name == "rms":
      command.add_argument("-exact", choices=sorted(plotCase.EXACT_SOLUTIONS), required=True)
      command.add_argument("-tmax", type=float, default=4.0, help="end of the window [s] (default 4)")
      command.add_argument("-a", type=float, default=0.05, help="amplitude a [m] (default 0.05)")
  return parser.parse_args(argv)


if __name__ == "__main__":
  arguments = parseArguments(sys.argv[1:])
  arguments.function(arguments)
