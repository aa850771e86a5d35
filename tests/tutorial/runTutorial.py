#!/usr/bin/python3
"""Runs the tutorial's commands the way a new user pastes them, and checks what they made.

  runTutorial.py -build DIR [-doc FILE] [-source DIR] [-keep]

The fenced ```bash blocks between '<!-- tutorial-begin -->' and '<!-- tutorial-end -->' of FILE
(default doc/tutorial.md of the source tree; see tutorialBlocks.py for the skip marker) run in order
in one 'bash -euo pipefail' shell, from a fresh temporary folder standing for the repository root:
it holds copies of etc/, caseTemplates/ and utilities/ of the source tree, and MLPGR_BUILD_DIR
points at the build DIR, so that 'source etc/bashrc' finds the programs as it finds build/ after
./Allrun. The environment is clean: a system PATH, no DISPLAY, a temporary HOME, no network use.

Checks: exit status 0; the programs came from DIR/bin; the gauge file of the case has the expected
header, columns and rows, starts from the seeded surface and shows the water sloshing; every PNG
named by an '-o FILE.png' option of the commands exists and is a real picture. Exit status 0 when
every check passes, 1 otherwise (each failed check is printed)."""

import argparse
import math
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
import tutorialBlocks  # noqa: E402

COPIED = ("etc", "caseTemplates", "utilities")  # what the commands use from the repository root
PROGRAMS = ("seedParticles", "checkCase", "mlpgrFsiFoam")
RUN_TIMEOUT = 240  # [s] for all the commands; they take 10-60 s on a shared 2-core machine

# What the tutorial's case is (doc/tutorial.md, steps 3 and 4): change these with the tutorial.
CASE = "run/myTank"
GAUGE_FILE = "postProcessing/gauges/0/surfaceElevation.dat"
GAUGE_COLUMNS = ["Time[s]", "gauge0[m]", "gauge1[m]", "gauge2[m]"]
GAUGE_X = (0.1, 1.5, 2.9)  # [m]
END_TIME, DELTA_T = 2.0, 0.01  # [s]; a row every step, t = 0 included
LEVEL, AMPLITUDE, WAVELENGTH = 0.6, 0.03, 6.0  # [m]: z = level + a cos(2 pi x / wavelength) at t = 0

# The gauge at t = 0 interpolates linearly between the top particles of the columns either side,
# which lie on the cosine (seedParticles puts the top particle on the surface); with columns 2 dx =
# 0.1 m apart the error is at most a k^2 (2 dx)^2 / 8 = 4e-5 m. 2e-4 m allows for the columns not
# being symmetric about the gauge; a wrong surface (other amplitude, phase or level) is off by cm.
INITIAL_TOLERANCE = 2e-4  # [m]
# Half a period after the start the left wall is near a trough and the right wall near a crest. The
# scheme damps this wave by about 14 % a period (caseTemplates/standingWave/README.md), so half the
# initial amplitude is a safe bound; a solver that does not move the water stays within mm of the
# start, one that blows up stops before the end.
SLOSH_FRACTION = 0.5
# Linear theory, T = 2 pi / sqrt(g k tanh(k h)), k = pi/3 1/m: T/2 = 1.31 s for the 0.6 m deep
# part, 1.56 s for 0.4 m over the shelf; the trough at the left wall comes between, with a margin.
TROUGH_TIME = (1.0, 1.9)  # [s]

# A blank (one-colour) image has a grey-level standard deviation of 0; a line plot or a particle
# snapshot on a white or black background has 15-60 grey levels and hundreds of colours.
MIN_GREY_STD = 8.0
MIN_COLOURS = 16


def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="runTutorial.py", description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  source = os.path.normpath(os.path.join(HERE, "..", ".."))
  parser.add_argument("-build", required=True, help="the build tree (programs in DIR/bin)")
  parser.add_argument("-source", default=source, help="the source tree (default: this script's)")
  parser.add_argument("-doc", help="the document (default: SOURCE/doc/tutorial.md)")
  parser.add_argument("-keep", action="store_true", help="keep the temporary folder and say where")
  args = parser.parse_args(argv)
  args.build = os.path.abspath(args.build)
  args.source = os.path.abspath(args.source)
  args.doc = os.path.abspath(args.doc or os.path.join(args.source, "doc", "tutorial.md"))
  return args


def prepareRoot(source, root):
  """The repository root as the tutorial sees it: copies, so that no command can change the source."""
  ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "build*")
  for name in COPIED:
    shutil.copytree(os.path.join(source, name), os.path.join(root, name), symlinks=True, ignore=ignore)


def cleanEnvironment(root, build):
  home = os.path.join(root, ".home")
  os.makedirs(home)
  env = {
      "PATH": "/usr/local/bin:/usr/bin:/bin",
      "HOME": home,
      "LANG": "C.UTF-8",
      "LC_ALL": "C.UTF-8",
      "TMPDIR": tempfile.gettempdir(),
      "MLPGR_BUILD_DIR": build,
      "MPLCONFIGDIR": os.path.join(home, "matplotlib"),
      "PYTHONDONTWRITEBYTECODE": "1",
  }
  if "OMP_NUM_THREADS" in os.environ:
    env["OMP_NUM_THREADS"] = os.environ["OMP_NUM_THREADS"]
  return env


def programsCheck(build):
  """The programs the commands need, built in the build tree: else the failures are confusing."""
  return [f"{os.path.join(build, 'bin', p)} is not built (cmake --build {build} --target {p})"
          for p in PROGRAMS if not os.access(os.path.join(build, "bin", p), os.X_OK)]


def epilogue(build):
  """Commands run after the tutorial's: the programs on PATH are the build's."""
  lines = []
  for p in PROGRAMS:
    expected = shlex.quote(os.path.join(build, "bin", p))
    lines.append(f'[ "$(command -v {p})" = {expected} ] || '
                 f'{{ echo "tutorial test: {p} on PATH is $(command -v {p}), not "{expected} >&2; '
                 'exit 3; }\n')
  return "echo '==> tutorial test: programs on PATH'\n" + "".join(lines)


def runCommands(text, root, env):
  """(exit status, output) of the script; the output goes to root/tutorial.log as well."""
  path = os.path.join(root, "tutorial.sh")
  with open(path, "w") as stream:
    stream.write(text)
  log = os.path.join(root, "tutorial.log")
  with open(log, "w") as stream:
    try:
      status = subprocess.run(["/bin/bash", "--noprofile", "--norc", "-euo", "pipefail", path], cwd=root,
                              env=env, stdin=subprocess.DEVNULL, stdout=stream, stderr=subprocess.STDOUT,
                              timeout=RUN_TIMEOUT).returncode
    except subprocess.TimeoutExpired:
      status = None
  with open(log) as stream:
    return status, stream.read()


def readGauges(path):
  """(column names, rows) of a gauge file: the last '#' line names the columns."""
  header, rows = [], []
  with open(path) as stream:
    for line in stream:
      if line.startswith("#"):
        header = line[1:].split()
      elif line.strip():
        rows.append([float(v) for v in line.split()])
  return header, rows


def gaugeChecks(root):
  path = os.path.join(root, CASE, GAUGE_FILE)
  if not os.path.isfile(path):
    return [f"no gauge file {CASE}/{GAUGE_FILE}"]
  header, rows = readGauges(path)
  if header != GAUGE_COLUMNS:
    return [f"{GAUGE_FILE}: columns {header}, expected {GAUGE_COLUMNS}"]
  if not rows or any(len(row) != len(GAUGE_COLUMNS) for row in rows):
    return [f"{GAUGE_FILE}: {len(rows)} rows, not all of {len(GAUGE_COLUMNS)} values"]
  data = np.array(rows)
  steps = round(END_TIME / DELTA_T)
  expectedTimes = DELTA_T * np.arange(steps + 1)
  if data.shape[0] != steps + 1:
    return [f"{GAUGE_FILE}: {data.shape[0]} rows, expected {steps + 1} (t = 0 to {END_TIME:g} s every "
            f"{DELTA_T:g} s)"]
  failures = []
  # The times are sums of deltaT, written with 6 significant digits: 1e-6 s.
  if np.max(np.abs(data[:, 0] - expectedTimes)) > 1e-6:
    failures.append(f"{GAUGE_FILE}: times are not 0, {DELTA_T:g}, ..., {END_TIME:g} s")
  if not np.all(np.isfinite(data[:, 1:])):
    failures.append(f"{GAUGE_FILE}: a gauge read nan (no water under it) or inf")
    return failures
  for g, x in enumerate(GAUGE_X):
    seeded = LEVEL + AMPLITUDE * math.cos(2 * math.pi * x / WAVELENGTH)
    if abs(data[0, 1 + g] - seeded) > INITIAL_TOLERANCE:
      failures.append(f"gauge{g} (x = {x:g} m) at t = 0: {data[0, 1 + g]:.6f} m, the seeded surface is "
                      f"{seeded:.6f} m (tolerance {INITIAL_TOLERANCE:g} m)")
  left, right = data[:, 1], data[:, len(GAUGE_X)]
  bound = SLOSH_FRACTION * AMPLITUDE
  if left.min() > LEVEL - bound or right.max() < LEVEL + bound:
    failures.append(f"no sloshing: the left gauge's lowest {left.min():.4f} m, the right gauge's highest "
                    f"{right.max():.4f} m; expected beyond {LEVEL:g} -+ {bound:g} m")
  trough = data[int(np.argmin(left)), 0]
  if not TROUGH_TIME[0] <= trough <= TROUGH_TIME[1]:
    failures.append(f"the left gauge's trough at t = {trough:g} s, expected between {TROUGH_TIME[0]:g} "
                    f"and {TROUGH_TIME[1]:g} s (half a period)")
  return failures


def namedPictures(found):
  """The files of the '-o FILE.png' options of the blocks that run, in order."""
  names = []
  for block in found:
    if block.run:
      names += re.findall(r"(?:^|\s)-o\s+[\"']?([^\s\"']+\.png)", block.code)
  return names


def pictureChecks(root, names):
  from PIL import Image  # python3-pil, as the utilities' own tests
  if len(names) < 2:
    return [f"the commands name {len(names)} PNG file(s) with -o, expected the gauge plot and a snapshot"]
  failures = []
  for name in names:
    path = os.path.join(root, name)
    if not os.path.isfile(path):
      failures.append(f"{name} was not written")
      continue
    try:
      with Image.open(path) as image:
        kind, (width, height) = image.format, image.size
        rgb = np.asarray(image.convert("RGB"))
    except OSError as error:
      failures.append(f"{name}: not an image ({error})")
      continue
    grey = rgb.astype(float).mean(axis=2)
    packed = (rgb[..., 0].astype(np.int64) << 16) | (rgb[..., 1].astype(np.int64) << 8) | rgb[..., 2]
    colours = len(np.unique(packed))
    if kind != "PNG" or width < 200 or height < 100:
      failures.append(f"{name}: {kind} {width}x{height}, expected a PNG of at least 200x100")
    elif grey.std() < MIN_GREY_STD or colours < MIN_COLOURS:
      failures.append(f"{name}: blank ({colours} colours, grey-level deviation {grey.std():.1f})")
  return failures


def main(argv):
  args = parseArguments(argv)
  with open(args.doc) as stream:
    text = stream.read()
  inSource = os.path.commonpath([args.doc, args.source]) == args.source
  shownName = os.path.relpath(args.doc, args.source) if inSource else args.doc
  try:
    found = tutorialBlocks.blocks(text, shownName)
  except tutorialBlocks.TutorialError as error:
    print(f"Error: {error}")
    return 1
  toRun = [b for b in found if b.run]
  print(f"{shownName}: {len(found)} code blocks in the tutorial, {len(toRun)} bash blocks to run "
        f"(lines {', '.join(str(b.line) for b in toRun)}), "
        f"{sum(1 for b in found if b.language == 'bash' and not b.run)} marked not run")
  failures = programsCheck(args.build)
  if not toRun:
    failures.append("no bash blocks to run")
  if failures:
    print("\n".join("FAILED: " + f for f in failures))
    return 1

  root = tempfile.mkdtemp(prefix="mlpgrTutorial.")
  try:
    prepareRoot(args.source, root)
    started = time.monotonic()
    status, output = runCommands(tutorialBlocks.script(found, shownName) + epilogue(args.build), root,
                                 cleanEnvironment(root, args.build))
    seconds = time.monotonic() - started
    print(output, end="" if output.endswith("\n") else "\n")
    print(f"--- the commands ran for {seconds:.1f} s, exit status {status}")
    if status != 0:
      why = f"timed out after {RUN_TIMEOUT} s" if status is None else f"exit status {status}"
      failures.append(f"the commands failed ({why}); the last '==> {shownName}:LINE' above is the block")
    else:
      failures += gaugeChecks(root)
      failures += pictureChecks(root, namedPictures(found))
  finally:
    if args.keep:
      print(f"kept {root}")
    else:
      shutil.rmtree(root, ignore_errors=True)
  for failure in failures:
    print("FAILED: " + failure)
  if not failures:
    print("tutorial OK: commands, gauge file and pictures")
  return 1 if failures else 0


if __name__ == "__main__":
  sys.exit(main(sys.argv[1:]))
