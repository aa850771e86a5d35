#!/usr/bin/python3
"""mlpgrStudy: a convergence and cost study of an mlpgrFsi case template over particle spacings and
time steps.

  mlpgrStudy.py -template DIR -dx 0.1,0.05 -ratio 5,8 [-set file:key=value ...] [-jobs N]
                [-metric NAME] [-timeout S] [-bin DIR] -o study/

For every pair (dx, dx/dt) it copies the template to <o>/dx<dx>_r<ratio>/, sets dx in
system/seedParticlesDict and deltaT = dx / ratio in system/controlDict (writeInterval rounded to a
whole number of steps, at least one), applies the -set edits (the first entry named key in file,
appended when missing), runs seedParticles and mlpgrFsiFoam (N runs at once, each with
OMP_NUM_THREADS=1), measures the solver's wall and CPU time and peak memory (ru_maxrss of the process), and
computes the template's error measures (studyMetrics.py: damBreak, initialElevationRigidPlate,
solitaryWaveFlatBed, hydrostaticTank, elasticGate; -metric none for none). It writes

  <o>/study.csv  one row per run: dx [m], dt [s], ratio dx/dt [m/s], particles, steps, wall and CPU time [s],
                 us/particle-step, peak memory [MB], the error measures, status ok|failed and the
                 failure line of the log (rewritten after every run, so a stopped study keeps its rows)
  <o>/study.png  the primary error against the CPU time, log-log, each point labelled, the Pareto
                 front (no other run both cheaper and more accurate) marked

Progress (run i of n, ETA) goes to stdout. Exit status 1 for a bad option, template or program, and
when every run failed; 0 otherwise. Needs Debian's /usr/bin/python3 with numpy, matplotlib, vtk.
"""

import argparse
import concurrent.futures
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

RESERVED_KEYS = {("system/seedParticlesDict", "dx"), ("system/controlDict", "deltaT")}
BASE_COLUMNS = ["case", "dx", "dt", "ratio", "particles", "steps", "wallTime_s", "cpuTime_s",
                "us_per_particle_step", "peakMemory_MB"]
TAIL_COLUMNS = ["status", "failure", "note"]


class StudyError(Exception):
  """A bad option, template or program (message for the user)."""


# ---------------------------------------------------------------------------------------------- options

def numberList(text, name):
  try:
    values = [float(v) for v in text.split(",") if v.strip()]
  except ValueError:
    raise StudyError(f"-{name} {text}: expected comma-separated numbers, e.g. 0.1,0.05") from None
  if not values or any(not v > 0 for v in values):
    raise StudyError(f"-{name} {text}: expected positive numbers")
  return values


def parseEdit(text):
  """(file, key, value) of 'file:key=value'."""
  match = re.fullmatch(r"([^:=]+):([A-Za-z_][\w.]*)=(.*)", text)
  if not match:
    raise StudyError(f"-set {text}: expected file:key=value, e.g. system/controlDict:endTime=0.1")
  edit = (match.group(1).strip(), match.group(2), match.group(3).strip())
  if edit[:2] in RESERVED_KEYS:
    raise StudyError(f"-set {text}: {edit[1]} is set by -dx and -ratio")
  return edit


def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="mlpgrStudy.py", add_help=False, description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  parser.add_argument("-help", "-h", action="help", help="print this help and exit")
  parser.add_argument("-template", required=True, help="case template folder")
  parser.add_argument("-dx", required=True, help="particle spacings [m], comma-separated")
  parser.add_argument("-ratio", required=True, help="dx/dt values [m/s], comma-separated")
  parser.add_argument("-set", action="append", default=[], metavar="FILE:KEY=VALUE",
                      help="dictionary edit applied to every run (repeatable)")
  parser.add_argument("-jobs", type=int, default=1, help="runs at once (default 1)")
  parser.add_argument("-metric", help="error measure (default: the template's folder name; none: none)")
  parser.add_argument("-timeout", type=float, default=0, help="seconds per solver run (default: none)")
  parser.add_argument("-bin", help="folder of seedParticles and mlpgrFsiFoam (default: next to this "
                      "script, else PATH)")
  parser.add_argument("-o", required=True, help="output folder")
  args = parser.parse_args(argv)
  args.dxValues = numberList(args.dx, "dx")
  args.ratios = numberList(args.ratio, "ratio")
  args.edits = [parseEdit(e) for e in args.set]
  if args.jobs < 1:
    raise StudyError(f"-jobs {args.jobs}: expected at least 1")
  return args


def findPrograms(binDir):
  """{name: path} of seedParticles and mlpgrFsiFoam."""
  programs = {}
  for name in ("seedParticles", "mlpgrFsiFoam"):
    if binDir:
      path = os.path.join(binDir, name)
    else:
      local = os.path.join(os.path.dirname(os.path.abspath(__file__)), name)
      path = local if os.path.isfile(local) else shutil.which(name)
    if not path or not os.access(path, os.X_OK):
      where = f"in {binDir}" if binDir else "next to mlpgrStudy.py or on PATH"
      raise StudyError(f"cannot find the program {name} {where}; give its folder with -bin")
    programs[name] = os.path.abspath(path)
  return programs


def chooseMetric(args):
  import studyMetrics
  name = args.metric or os.path.basename(os.path.normpath(args.template))
  if name == "none":
    return name, None
  if name not in studyMetrics.METRICS:
    if args.metric:
      raise StudyError(f"-metric {name}: unknown; known: {', '.join(sorted(studyMetrics.METRICS))}, none")
    print(f"mlpgrStudy: no error measure for template '{name}' (known: "
          f"{', '.join(sorted(studyMetrics.METRICS))}); only the cost is measured")
    return "none", None
  return name, studyMetrics.METRICS[name]


def checkTemplate(template, edits):
  for file in ("system/controlDict", "system/seedParticlesDict"):
    if not os.path.isfile(os.path.join(template, file)):
      raise StudyError(f"{template} is not a case template: no {file}")
  for file, key, _ in edits:
    if not os.path.isfile(os.path.join(template, file)):
      raise StudyError(f"-set {file}:{key}=...: the template has no file {file}")


# ---------------------------------------------------------------------------------------------- cases

def entryPattern(key):
  return re.compile(r"(^|\n)([ \t]*)" + re.escape(key) + r"([ \t]+)([^;\n]*);")


def readEntry(path, key):
  with open(path) as stream:
    match = entryPattern(key).search(stream.read())
  return match.group(4).strip() if match else None


def setEntry(path, key, value):
  """Replaces the value of the first entry 'key' of a dictionary file, or appends the entry."""
  with open(path) as stream:
    text = stream.read()
  match = entryPattern(key).search(text)
  if match:
    text = text[:match.start(4)] + value + text[match.end(4):]
  else:
    text += f"\n{key} {value};\n"
  with open(path, "w") as stream:
    stream.write(text)


def number(value):
  return f"{value:.12g}"


def ignoreRunOutput(directory, names):
  """Time directories, postProcessing and logs of a template that was run in place."""
  ignored = []
  for name in names:
    try:
      float(name)  # a time directory (0 too: seedParticles writes it)
      ignored.append(name)
      continue
    except ValueError:
      pass
    if name == "postProcessing" or name.startswith("log.") or name.startswith("processor"):
      ignored.append(name)
  return ignored


class Run:
  """One (dx, ratio) pair: its folder, its settings and, once done, its results."""

  def __init__(self, index, dx, ratio, folder):
    self.index, self.dx, self.ratio = index, dx, ratio
    self.dt = dx / ratio
    self.folder = folder
    self.row = {"case": os.path.basename(folder), "dx": number(dx), "dt": number(self.dt),
                "ratio": number(ratio), "status": "pending", "failure": "", "note": ""}

  def label(self):
    return f"dx={self.dx:g}, dx/dt={self.ratio:g}"


def prepare(run, template, edits):
  """Copies the template and edits the copy."""
  if os.path.exists(run.folder):
    shutil.rmtree(run.folder)
  shutil.copytree(template, run.folder, ignore=ignoreRunOutput)
  for file, key, value in edits:
    setEntry(os.path.join(run.folder, file), key, value)
  setEntry(os.path.join(run.folder, "system/seedParticlesDict"), "dx", number(run.dx))
  control = os.path.join(run.folder, "system/controlDict")
  setEntry(control, "deltaT", number(run.dt))
  writeControl = readEntry(control, "writeControl") or "runTime"
  interval = readEntry(control, "writeInterval")
  if writeControl != "timeStep" and interval is not None:
    steps = max(1, round(float(interval) / run.dt))
    setEntry(control, "writeInterval", number(steps * run.dt))


# ---------------------------------------------------------------------------------------------- running

TIME_PROGRAM = "/usr/bin/time"  # GNU time (Debian's package 'time'): the peak memory of the program alone


def runProgram(program, folder, logName, timeout):
  """(exit status or None on timeout, wall time [s], CPU time [s], peak memory [MB]) of a program run
  in folder. The CPU time (user + system, of the program and its children) is the cost measure that
  other jobs on a shared machine do not inflate.
  The peak memory is the program's maximum resident set size as GNU time reports it; without
  /usr/bin/time it is ru_maxrss of the child process, which on Linux also counts the memory of this
  Python process at the fork (an upper bound)."""
  environment = dict(os.environ, OMP_NUM_THREADS="1")
  rssFile = os.path.join(folder, logName + ".maxrss")
  useTime = os.access(TIME_PROGRAM, os.X_OK)
  command = [TIME_PROGRAM, "-f", "%M", "-o", rssFile, program] if useTime else [program]
  with open(os.path.join(folder, logName), "w") as log:
    start = time.monotonic()
    process = subprocess.Popen(command, cwd=folder, stdout=log, stderr=subprocess.STDOUT,
                               stdin=subprocess.DEVNULL, env=environment, start_new_session=True)
    timedOut = threading.Event()

    def kill():
      timedOut.set()
      os.killpg(process.pid, 9)

    timer = threading.Timer(timeout, kill) if timeout > 0 else None
    if timer:
      timer.start()
    _, status, usage = os.wait4(process.pid, 0)
    wall = time.monotonic() - start
    if timer:
      timer.cancel()
    process.returncode = os.waitstatus_to_exitcode(status)
  peak = usage.ru_maxrss / 1024.0
  if useTime:
    peak = math.nan
    try:
      with open(rssFile) as stream:
        lines = [line.strip() for line in stream if line.strip()]
      peak = int(lines[-1]) / 1024.0
      os.remove(rssFile)
    except (OSError, ValueError, IndexError):
      pass
  code = None if timedOut.is_set() else process.returncode
  return code, wall, usage.ru_utime + usage.ru_stime, peak


def failureLine(logPath, code):
  """The error message of a log (the lines after the first '--> Error:' up to a blank line, at most
  three, joined), else its last line."""
  try:
    with open(logPath, errors="replace") as stream:
      lines = [line.strip() for line in stream]
  except OSError:
    return f"exit status {code}, no log"
  signal = -code if code is not None and code < 0 else (code - 128 if code is not None and code > 128 else 0)
  prefix = f"killed by signal {signal}: " if signal else ""
  for i, line in enumerate(lines):
    if line.startswith("--> Error"):
      message = []
      for following in lines[i + 1:i + 4]:
        if not following or following.startswith("-->"):
          break
        message.append(following)
      if message:
        return prefix + " ".join(message)
  content = [line for line in lines if line]
  return prefix + (content[-1] if content else f"exit status {code}, empty log")


def logFigures(folder):
  """(particles, steps, us/particle-step) from the seeding and solver logs (None where absent)."""
  particles = steps = micros = None
  try:
    with open(os.path.join(folder, "log.seedParticles")) as stream:
      totals = re.findall(r"^\s*total\s+(\d+)\s*$", stream.read(), re.M)
      particles = int(totals[-1]) if totals else None
    with open(os.path.join(folder, "log.mlpgrFsiFoam")) as stream:
      pattern = r"Run summary: (\d+) steps.*?(?:, ([0-9.eE+-]+) us/particle-step)?$"
      summary = re.findall(pattern, stream.read(), re.M)
    if summary:
      steps = int(summary[-1][0])
      micros = float(summary[-1][1]) if summary[-1][1] else None
  except OSError:
    pass
  return particles, steps, micros


def execute(run, programs, metric, timeout):
  """Seeds and runs one case and measures it; fills run.row."""
  row = run.row
  code, _, _, _ = runProgram(programs["seedParticles"], run.folder, "log.seedParticles", 0)
  if code != 0:
    row.update(status="failed", failure="seedParticles: " +
               failureLine(os.path.join(run.folder, "log.seedParticles"), code))
    return
  code, wall, cpu, peak = runProgram(programs["mlpgrFsiFoam"], run.folder, "log.mlpgrFsiFoam", timeout)
  particles, steps, micros = logFigures(run.folder)
  row.update(particles=particles, steps=steps, wallTime_s=f"{wall:.3f}", cpuTime_s=f"{cpu:.3f}",
             peakMemory_MB=f"{peak:.1f}")
  if micros is None and particles and steps:
    micros = 1e6 * wall / (particles * steps)
  row["us_per_particle_step"] = f"{micros:.4g}" if micros else ""
  if code != 0:
    reason = f"timed out after {timeout:g} s" if code is None else failureLine(
        os.path.join(run.folder, "log.mlpgrFsiFoam"), code)
    row.update(status="failed", failure=reason)
    return
  row["status"] = "ok"
  if metric is None:
    return
  import studyMetrics
  try:
    for name, value in metric(run.folder).items():
      row[name] = f"{value:.6g}" if isinstance(value, float) else value
  except studyMetrics.MetricError as error:
    row["note"] = f"error measure: {error}"


# ---------------------------------------------------------------------------------------------- output

def writeCsv(path, runs, metricColumns):
  columns = BASE_COLUMNS + metricColumns + TAIL_COLUMNS
  temporary = path + ".tmp"
  with open(temporary, "w", newline="") as stream:
    writer = csv.DictWriter(stream, fieldnames=columns, extrasaction="ignore")
    writer.writeheader()
    for run in runs:
      writer.writerow({c: ("" if run.row.get(c) is None else run.row.get(c, "")) for c in columns})
  os.replace(temporary, path)


def paretoFront(points):
  """Indices of the points (cost, error) that no other point beats in both, by increasing cost."""
  front, best = [], math.inf
  for i in sorted(range(len(points)), key=lambda k: (points[k][0], points[k][1])):
    if points[i][1] < best:
      front.append(i)
      best = points[i][1]
  return front


def plot(path, runs, primary, template):
  import matplotlib
  matplotlib.use("Agg")
  import matplotlib.pyplot as plt
  usable = [r for r in runs if r.row["status"] == "ok" and primary and
            _positive(r.row.get(primary)) and _positive(r.row.get("cpuTime_s"))]
  figure = plt.figure(figsize=(8, 6), dpi=100)
  axes = figure.add_subplot()
  name = os.path.basename(os.path.normpath(template))
  if usable:
    points = [(float(r.row["cpuTime_s"]), float(r.row[primary])) for r in usable]
    axes.loglog([p[0] for p in points], [p[1] for p in points], "o", color="tab:blue", label="runs")
    front = paretoFront(points)
    axes.loglog([points[i][0] for i in front], [points[i][1] for i in front], "-s", color="tab:red",
                mfc="none", ms=11, label="Pareto front (no run cheaper and more accurate)")
    for run, (x, y) in zip(usable, points):
      axes.annotate(run.label(), (x, y), textcoords="offset points", xytext=(6, 6), fontsize=8)
    axes.margins(0.15)
    axes.legend(loc="best")
  else:
    axes.text(0.5, 0.5, "no finished run with a positive error measure", ha="center", va="center",
              transform=axes.transAxes)
  left = len(runs) - len(usable)
  note = f" ({left} of {len(runs)} runs not shown: failed or without an error)" if left else ""
  axes.set_xlabel("CPU time of mlpgrFsiFoam [s] (OMP_NUM_THREADS=1)")
  axes.set_ylabel(primary or "error")
  axes.set_title(f"{name}: error against cost{note}", fontsize=10)
  axes.grid(True, which="both", alpha=0.3)
  figure.tight_layout()
  figure.savefig(path)
  plt.close(figure)


def _positive(text):
  try:
    return float(text) > 0
  except (TypeError, ValueError):
    return False


def clock(seconds):
  seconds = int(round(seconds))
  return f"{seconds // 3600:02d}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


# ---------------------------------------------------------------------------------------------- main

def study(args):
  template = os.path.abspath(args.template)
  checkTemplate(template, args.edits)
  programs = findPrograms(args.bin)
  metricName, metric = chooseMetric(args)
  output = os.path.abspath(args.o)
  os.makedirs(output, exist_ok=True)
  pairs = [(dx, ratio) for dx in args.dxValues for ratio in args.ratios]
  runs = [Run(i + 1, dx, ratio, os.path.join(output, f"dx{dx:g}_r{ratio:g}")) for i, (dx, ratio) in
          enumerate(pairs)]
  for run in runs:
    prepare(run, template, args.edits)
  print(f"mlpgrStudy: {len(runs)} runs of {template} in {output}, {args.jobs} at once, error measure "
        f"{metricName}", flush=True)
  import studyMetrics
  metricColumns, lock, done = list(studyMetrics.COLUMNS.get(metricName, [])), threading.Lock(), [0]
  start = time.monotonic()
  csvPath, pngPath = os.path.join(output, "study.csv"), os.path.join(output, "study.png")

  def one(run):
    with lock:
      print(f"run {run.index} of {len(runs)}: {run.label()} (dt = {run.dt:g} s) in {run.row['case']}",
            flush=True)
    try:
      execute(run, programs, metric, args.timeout)
    except Exception as error:  # a broken run must not stop the study
      run.row.update(status="failed", failure=f"mlpgrStudy: {type(error).__name__}: {error}")
    with lock:
      done[0] += 1
      for key in run.row:
        if key not in BASE_COLUMNS + TAIL_COLUMNS + metricColumns:
          metricColumns.append(key)
      writeCsv(csvPath, runs, metricColumns)
      elapsed = time.monotonic() - start
      eta = elapsed * (len(runs) - done[0]) / done[0]
      result = run.row["status"] + (f": {run.row['failure']}" if run.row["failure"] else "")
      wall = run.row.get("wallTime_s", "-")
      print(f"  done {done[0]} of {len(runs)}: {run.label()} {result}, wall {wall} s, "
            f"elapsed {clock(elapsed)}, "
            f"ETA {clock(eta)}", flush=True)

  with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
    list(pool.map(one, runs))
  writeCsv(csvPath, runs, metricColumns)
  plot(pngPath, runs, metricColumns[0] if metricColumns else None, template)
  failed = sum(r.row["status"] != "ok" for r in runs)
  print(f"mlpgrStudy: wrote {csvPath} and {pngPath}; {len(runs) - failed} ok, {failed} failed")
  return 1 if failed == len(runs) else 0


def main(argv):
  try:
    return study(parseArguments(argv))
  except StudyError as error:
    print(f"mlpgrStudy: error: {error}", file=sys.stderr)
    return 1


if __name__ == "__main__":
  sys.exit(main(sys.argv[1:]))
