#!/usr/bin/python3
"""plotTip.py: the gate's tip displacement (x and y) against the experiment of Antoci et al. (2007).

Reads, in the case folder given (default: this script's folder):
  log.mlpgrFsiFoam        the per-step lines "Time = t" and "plate 'gate' (corotational): tip displacement
                          (dx dz) m" (5 significant digits, every step);
  ../shared/validation/antoci2007/tipDisplacement{X,Y}.csv  (experiment, "t, d" rows, not copied here:
                          see SOURCE.md there; pass -reference DIR when the folder is elsewhere).
Writes figures/tipX.png and figures/tipY.png and prints the peaks of both curves. `-also DIR LABEL`
(repeatable) draws the tip of another run of the case beside it, e.g. a copy with another E;
`-label` names the first curve and `-suffix` is added to the file names (tipX<suffix>.png);
`-bound X Y LABEL` (repeatable) draws a static tip position as a dashed line.
Needs Debian's /usr/bin/python3 (matplotlib).
"""
import argparse
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def readLog(path):
  tips = {}
  time = None
  tip = re.compile(r"plate 'gate' \(corotational\): tip displacement \(([-+0-9.eE]+) ([-+0-9.eE]+)\) m")
  with open(path) as f:
    for line in f:
      if line.startswith("Time = "):
        time = float(line.split()[2])
        continue
      m = tip.search(line)
      if m and time is not None:
        tips[time] = (float(m.group(1)), float(m.group(2)))  # a restart repeats steps: the last wins
  times = sorted(tips)
  return times, [tips[t][0] for t in times], [tips[t][1] for t in times]


def readCsv(path):
  t, d = [], []
  with open(path) as f:
    for line in f:
      parts = [p for p in re.split(r"[,\s]+", line.strip()) if p]
      if len(parts) >= 2:
        t.append(float(parts[0]))
        d.append(float(parts[1]))
  return t, d


def peak(t, v):
  i = max(range(len(v)), key=lambda k: v[k])
  return v[i], t[i]


def main():
  here = os.path.dirname(os.path.abspath(__file__))
  parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
  parser.add_argument("case", nargs="?", default=here)
  parser.add_argument("-reference", default=None, help="folder of tipDisplacement{X,Y}.csv")
  parser.add_argument("-o", default=None, help="output folder (default: <case>/figures)")
  parser.add_argument("-label", default="mlpgrFsi (co-rotational beam)", help="legend of the case's curve")
  parser.add_argument("-also", nargs=2, action="append", default=[], metavar=("DIR", "LABEL"),
                      help="another run of the case to draw beside it")
  parser.add_argument("-suffix", default="", help="added to the figure names")
  parser.add_argument("-bound", nargs=3, action="append", default=[], metavar=("X", "Y", "LABEL"),
                      help="a static tip position (e.g. from beamModes -waterLevel) drawn as a dashed line")
  args = parser.parse_args()
  reference = args.reference or os.path.normpath(
      os.path.join(here, "..", "..", "..", "shared", "validation", "antoci2007"))
  out = args.o or os.path.join(args.case, "figures")
  os.makedirs(out, exist_ok=True)
  runs = []
  for case, legend in [(args.case, args.label)] + [tuple(a) for a in args.also]:
    t, x, y = readLog(os.path.join(case, "log.mlpgrFsiFoam"))
    if not t:
      raise SystemExit("plotTip: no co-rotational tip lines in %s/log.mlpgrFsiFoam" % case)
    runs.append((legend, t, {"X": x, "Y": y}))
  for name, label in (("X", "horizontal"), ("Y", "vertical")):
    plt.figure(figsize=(6.4, 4.0))
    for legend, t, values in runs:
      plt.plot(t, values[name], label=legend)
    for bound in args.bound:
      plt.axhline(float(bound[0 if name == "X" else 1]), linestyle="--", linewidth=1, color="grey",
                  label=bound[2])
    csv = os.path.join(reference, "tipDisplacement%s.csv" % name)
    if os.path.exists(csv):
      te, de = readCsv(csv)
      plt.plot(te, de, "o", markersize=3, label="experiment (Antoci et al. 2007)")
      p, tp = peak(te, de)
      print("experiment %s: peak %.4f m at %.3f s" % (name, p, tp))
    for legend, t, values in runs:
      p, tp = peak(t, values[name])
      print("mlpgrFsi   %s: peak %.4f m at %.4f s (%s)" % (name, p, tp, legend))
    plt.xlabel("t [s]")
    plt.ylabel("%s tip displacement [m]" % label)
    plt.xlim(0, max(max(t) for _, t, _ in runs))
    plt.grid(alpha=0.3)
    plt.legend()
    plt.tight_layout()
    plt.savefig(os.path.join(out, "tip%s%s.png" % (name, args.suffix)), dpi=110)
    plt.close()


if __name__ == "__main__":
  main()
