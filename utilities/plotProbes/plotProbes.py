#!/usr/bin/python3
"""plotProbes: PNG plots of the probe files of an mlpgrFsi case (function objects' postProcessing).

Reads postProcessing/<name>/<startTime>/<file>.dat: whitespace-separated columns under a header of
lines starting with '#'; the last header line names the columns (the first one is the time), e.g.

  # waveGauges: free-surface elevation [m] at x [m]
  # x 10 20 30
  # Time eta_10 eta_20 eta_30
  0 1.0 1.0 1.0

Units come from the header: a column named 'name[unit]' carries its own unit; otherwise the first
'[unit]' of the description line ('# <name>: <quantity> [unit] ...') is the unit of every column but
the time, whose unit is s. A restarted run has several start-time directories: they are read in time
order, and each one replaces the rows of the earlier ones from its start time on.

Reference data (-reference FILE[:label], repeatable) are csv or whitespace-separated files with one
header line naming the columns (the first column is the time); lines starting with '#' are comments
(the last one names the columns when the file has no other header line).

Drawn with matplotlib (Agg, no display needed). Needs Debian's /usr/bin/python3 with python3-numpy and
python3-matplotlib. Exits with status 1 and a message naming what exists when the probe directory, the
file or a column does not.
"""

import argparse
import os
import re
import sys

import numpy as np

TIME_TOLERANCE = 1e-9  # relative: rows this close to a restart's start time belong to the restart
UNIT_PATTERN = re.compile(r"^(.*?)\s*\[([^\]]*)\]\s*$")


class ProbeError(Exception):
  """A probe or reference file, directory or column that is missing or malformed (message for the user)."""


# ---------------------------------------------------------------------------------------------- tables

class Table:
  """Columns of one probe series or reference file: time [s] (or the first column's unit), the named
  value columns (2D array, one column per name), their units, a description of the quantity and the
  source (for messages and legends)."""

  def __init__(self, source, timeName, timeUnit, names, units, time, values, quantity=""):
    self.source = source
    self.timeName = timeName
    self.timeUnit = timeUnit
    self.names = names
    self.units = units
    self.time = time
    self.values = values
    self.quantity = quantity

  def column(self, name):
    """Values of column 'name' (its name with or without the '[unit]'); ProbeError listing the columns
    when it does not exist."""
    if name in self.names:
      return self.values[:, self.names.index(name)]
    raise ProbeError(f"column '{name}' not found in {self.source}; available columns: "
                     f"{', '.join(self.names)}")

  def unit(self, name):
    return self.units[self.names.index(name)]


def splitUnit(token):
  """('eta', 'm') from 'eta[m]' or 'eta [m]'; (token, '') without a unit."""
  match = UNIT_PATTERN.match(token)
  if match and match.group(1):
    return match.group(1), match.group(2)
  return token, ""


def describedQuantity(headerLines):
  """(quantity with its unit, unit) of the description line '# <name>: <quantity> [unit] ...' or
  '# <type> '<name>': <quantity> [unit] ...' (the function objects' first line):
  ('free-surface elevation [m]', 'm'); ('', '') when there is none."""
  for line in headerLines:
    match = re.match(r"#\s*[\w.-]+(?:\s+'[^']*')?\s*:\s*(.*)$", line)
    if not match:
      continue
    text = match.group(1)
    unit = re.search(r"\[([^\]]*)\]", text)
    if unit:
      return text[:unit.end()].strip(), unit.group(1)
    return text.strip(), ""
  return "", ""


def columnNames(tokens, quantityUnit):
  """(time name, time unit, value names, value units) of a header line's tokens."""
  timeName, timeUnit = splitUnit(tokens[0])
  names, units = [], []
  for token in tokens[1:]:
    name, unit = splitUnit(token)
    names.append(name)
    units.append(unit or quantityUnit)
  return timeName, timeUnit or "s", names, units


def parseRows(lines, source, width, separator=None):
  """2D float array of the data lines, each with 'width' values."""
  rows = []
  for number, line in lines:
    fields = line.split(separator) if separator else line.split()
    try:
      row = [float(v) for v in fields]
    except ValueError:
      raise ProbeError(f"{source}:{number}: not a row of numbers: '{line.strip()}'") from None
    if len(row) != width:
      raise ProbeError(f"{source}:{number}: {len(row)} values for the {width} columns of the header")
    rows.append(row)
  return np.array(rows, dtype=float).reshape(len(rows), width)


def readProbeFile(path):
  """Table of one probe file (header lines starting with '#', the last one naming the columns)."""
  header, data = [], []
  with open(path) as stream:
    for number, line in enumerate(stream, 1):
      if not line.strip():
        continue
      if line.lstrip().startswith("#"):
        header.append(line.strip())
      else:
        data.append((number, line))
  if not header:
    raise ProbeError(f"{path}: no header line ('# Time <columns...>')")
  tokens = header[-1].lstrip("#").split()
  if len(tokens) < 2:
    raise ProbeError(f"{path}: the last header line '{header[-1]}' does not name a time and a column")
  quantity, quantityUnit = describedQuantity(header[:-1])
  timeName, timeUnit, names, units = columnNames(tokens, quantityUnit)
  rows = parseRows(data, path, len(tokens))
  return Table(path, timeName, timeUnit, names, units, rows[:, 0], rows[:, 1:], quantity)


def startTimeDirectories(directory):
  """Sorted [(start time, path)] of the numeric subdirectories of postProcessing/<name>."""
  entries = []
  for entry in os.listdir(directory):
    path = os.path.join(directory, entry)
    try:
      start = float(entry)
    except ValueError:
      continue
    if os.path.isdir(path):
      entries.append((start, path))
  return sorted(entries)


def probeFileName(directories, fileName, directory):
  """The file to read in each start-time directory: fileName, or the only .dat file there is."""
  if fileName:
    return fileName if fileName.endswith(".dat") or "." in fileName else fileName + ".dat"
  names = sorted({f for _, path in directories for f in os.listdir(path) if f.endswith(".dat")})
  if len(names) == 1:
    return names[0]
  if not names:
    raise ProbeError(f"no .dat files in the start-time directories of {directory}")
  raise ProbeError(f"several probe files in {directory}: {', '.join(names)}; choose one with -file")


def concatenate(tables, starts):
  """One table from the tables of successive start times: each table replaces the rows of the earlier
  ones from its start time on (the rows of a restarted run override those written before it)."""
  first = tables[0]
  time, values = first.time, first.values
  for table, start in zip(tables[1:], starts[1:]):
    if table.names != first.names:
      raise ProbeError(f"{table.source}: columns {', '.join(table.names)} differ from those of "
                       f"{first.source}: {', '.join(first.names)}")
    keep = time < start - TIME_TOLERANCE * max(1.0, abs(start))
    time = np.concatenate([time[keep], table.time])
    values = np.concatenate([values[keep], table.values])
  source = first.source if len(tables) == 1 else f"{first.source} (+{len(tables) - 1} restarts)"
  return Table(source, first.timeName, first.timeUnit, first.names, first.units, time, values,
               first.quantity)


def readProbes(case, name, fileName=None):
  """Table of the probe series 'name' of a case: postProcessing/<name>/<start>/<file> of every start
  time, concatenated in time order (later start times override earlier rows from their start on)."""
  root = os.path.join(case, "postProcessing")
  directory = os.path.join(root, name)
  if not os.path.isdir(directory):
    available = sorted(os.listdir(root)) if os.path.isdir(root) else []
    where = f"; available: {', '.join(available)}" if available else f" ({root} has no probe directories)"
    raise ProbeError(f"no probe directory {directory}{where}")
  directories = startTimeDirectories(directory)
  if not directories:
    raise ProbeError(f"no start-time directories (postProcessing/{name}/<time>/) in {directory}")
  fileName = probeFileName(directories, fileName, directory)
  present = [(start, os.path.join(path, fileName)) for start, path in directories
             if os.path.isfile(os.path.join(path, fileName))]
  if not present:
    raise ProbeError(f"no {fileName} in the start-time directories of {directory}")
  tables = [readProbeFile(path) for _, path in present]
  return concatenate(tables, [start for start, _ in present])


def referenceSeparator(line):
  return "," if "," in line else (";" if ";" in line else None)


def isNumeric(fields):
  try:
    [float(v) for v in fields]
  except ValueError:
    return False
  return True


def readReference(path):
  """Table of a csv or whitespace-separated reference file with one header line (or, failing that, the
  last '#' comment line) naming the columns; the first column is the time."""
  if not os.path.isfile(path):
    raise ProbeError(f"no reference file {path}")
  comments, lines = [], []
  with open(path) as stream:
    for number, line in enumerate(stream, 1):
      if not line.strip():
        continue
      if line.lstrip().startswith("#"):
        if not lines:
          comments.append(line.strip())
        continue
      lines.append((number, line))
  if not lines:
    raise ProbeError(f"{path}: no data")
  separator = referenceSeparator(lines[0][1])
  split = (lambda text: [v.strip() for v in text.split(separator)]) if separator else str.split
  first = split(lines[0][1])
  if not isNumeric(first):
    tokens, lines = first, lines[1:]
  elif comments:
    tokens = split(comments[-1].lstrip("#"))
  else:
    raise ProbeError(f"{path}: no header line naming the columns")
  quantity, quantityUnit = describedQuantity(comments)
  timeName, timeUnit, names, units = columnNames(tokens, quantityUnit)
  rows = parseRows(lines, path, len(tokens), separator)
  return Table(path, timeName, timeUnit, names, units, rows[:, 0], rows[:, 1:], quantity)


# ---------------------------------------------------------------------------------------------- series

class Series:
  """One curve: label, time, values, unit, the column name it came from and the subplot group it
  belongs to (the column, or 'name: column' with several -name; the same for every -case)."""

  def __init__(self, label, time, values, unit, column, reference=False, group=None):
    self.label = label
    self.group = group or column
    self.time = time
    self.values = values
    self.unit = unit
    self.column = column
    self.reference = reference


def splitList(text):
  return [v.strip() for v in text.split(",") if v.strip()] if text else []


def referenceSpec(spec):
  """(path, label) of '-reference FILE[:label]' (a FILE that exists as given wins over a split)."""
  if os.path.exists(spec) or ":" not in spec:
    return spec, None
  path, _, label = spec.rpartition(":")
  return path, label or None


def caseLabel(case):
  return os.path.basename(os.path.normpath(os.path.abspath(case)))


def probeSeries(args):
  """Series of the probe columns of every -case and -name, and the tables they came from."""
  series, tables = [], []
  wanted = splitList(args.columns)
  for case in args.case:
    for name in args.name:
      table = readProbes(case, name, args.file)
      tables.append(table)
      columns = wanted or table.names
      for column in columns:
        values = table.column(column)
        label = column if len(args.case) == 1 else f"{caseLabel(case)}: {column}"
        if len(args.name) > 1 and len(args.case) == 1:
          label = f"{name}: {column}"
        group = f"{name}: {column}" if len(args.name) > 1 else column
        series.append(Series(label, table.time, values, table.unit(column), column, group=group))
  return series, tables


def referenceSeries(args):
  series = []
  wanted = splitList(args.referenceColumns)
  for spec in args.reference or []:
    path, label = referenceSpec(spec)
    table = readReference(path)
    columns = wanted or table.names
    for column in columns:
      values = table.column(column)
      name = label or os.path.basename(path)
      curveLabel = name if len(columns) == 1 else f"{name}: {column}"
      series.append(Series(curveLabel, table.time + args.shift, values, table.unit(column), column, True))
  return series


# ---------------------------------------------------------------------------------------------- figure

def pixels(size):
  match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", size)
  if not match:
    raise ProbeError(f"-size '{size}' is not WIDTHxHEIGHT in pixels (e.g. 1200x500)")
  return int(match.group(1)), int(match.group(2))


def withUnit(text, unit):
  return f"{text} [{unit}]" if unit else text


def defaultYLabel(series, tables):
  units = {s.unit for s in series if not s.reference}
  quantities = {t.quantity for t in tables if t.quantity}
  if len(quantities) == 1 and len(units) <= 1:
    return quantities.pop()
  columns = [s for s in series if not s.reference]
  if len(columns) == 1:
    return withUnit(columns[0].column, columns[0].unit)
  return withUnit("value", units.pop()) if len(units) == 1 else "value"


def defaultXLabel(tables):
  table = tables[0]
  name = "t" if table.timeName.lower() == "time" else table.timeName
  return withUnit(name, table.timeUnit)


def drawSeries(axes, curves):
  for curve in curves:
    if curve.reference:
      axes.plot(curve.time, curve.values, "o", ms=3, mfc="none", label=curve.label)
    else:
      axes.plot(curve.time, curve.values, "-", lw=1.2, label=curve.label)
  axes.grid(alpha=0.3)
  axes.legend(fontsize="small")


def subplotGroups(probes, references):
  """[(title, curves)]: one group per probe column (the runs of several -case overlaid in it), with
  the reference columns of the same name, or else the reference column at the same position."""
  groups = []
  for probe in probes:
    matches = [g for g in groups if g[0] == probe.group]
    if matches:
      matches[0][1].append(probe)
    else:
      groups.append((probe.group, [probe]))
  for index, reference in enumerate(references):
    matches = [g for g in groups if g[1][0].column == reference.column]
    target = matches or ([groups[index % len(groups)]] if groups else [])
    for group in target:
      group[1].append(reference)
  return groups


def plot(args):
  import matplotlib

  matplotlib.use("Agg")
  import matplotlib.pyplot as plt

  width, height = pixels(args.size)
  probes, tables = probeSeries(args)
  references = referenceSeries(args)
  xlabel = args.xlabel or defaultXLabel(tables)
  ylabel = args.ylabel or defaultYLabel(probes, tables)
  title = args.title if args.title is not None else defaultTitle(args, tables)
  figure = plt.figure(figsize=(width / args.dpi, height / args.dpi), dpi=args.dpi, layout="constrained")
  if args.subplots:
    groups = subplotGroups(probes, references)
    axesList = figure.subplots(len(groups), 1, sharex=True, squeeze=False)[:, 0]
    for axes, (name, curves) in zip(axesList, groups):
      drawSeries(axes, curves)
      axes.set_ylabel(ylabel if args.ylabel else withUnit(name, curves[0].unit))
    axesList[-1].set_xlabel(xlabel)
    figure.suptitle(title)
  else:
    axes = figure.add_subplot()
    drawSeries(axes, probes + references)
    axes.set_xlabel(xlabel)
    axes.set_ylabel(ylabel)
    axes.set_title(title)
  output = args.o or f"{args.name[0]}.png"
  figure.savefig(output, dpi=args.dpi)
  plt.close(figure)
  print(f"wrote {output} ({len(probes)} probe columns, {len(references)} reference columns)")


def defaultTitle(args, tables):
  rows = sum(len(t.time) for t in tables)
  shift = f", references shifted by {args.shift:g} s" if args.shift and args.reference else ""
  return f"{', '.join(caseLabel(c) for c in args.case)}: {', '.join(args.name)} ({rows} rows{shift})"


# ---------------------------------------------------------------------------------------- command line

def parseArguments(argv):
  parser = argparse.ArgumentParser(prog="plotProbes.py", add_help=False, description=__doc__,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)
  parser.add_argument("-help", "-h", action="help", help="print this help and exit")
  parser.add_argument("-case", action="append", help="case folder (default .; repeat to compare runs)")
  parser.add_argument("-name", action="append", required=True,
                      help="probe function object: postProcessing/<name>/ (repeat for several)")
  parser.add_argument("-file", help="probe file in postProcessing/<name>/<time>/ (default: the only .dat)")
  parser.add_argument("-columns", help="comma-separated probe columns (default: all)")
  parser.add_argument("-reference", action="append", metavar="FILE[:label]",
                      help="reference csv/whitespace file with a header line (repeatable)")
  parser.add_argument("-referenceColumns", help="comma-separated reference columns (default: all)")
  parser.add_argument("-shift", type=float, default=0.0, metavar="VALUE",
                      help="add VALUE [s] to the time of the references (default 0)")
  parser.add_argument("-subplots", action="store_true", help="one subplot per probe column (several -case overlaid in it)")
  parser.add_argument("-list", action="store_true", help="print the columns and their units, then exit")
  parser.add_argument("-xlabel", help="x-axis label (default from the header: t [s])")
  parser.add_argument("-ylabel", help="y-axis label (default from the header)")
  parser.add_argument("-title", help="plot title")
  parser.add_argument("-o", metavar="FILE", help="output PNG (default <name>.png)")
  parser.add_argument("-size", default="1200x500", metavar="WxH", help="size in pixels (default 1200x500)")
  parser.add_argument("-dpi", type=int, default=100, help="dots per inch: sets the text size (default 100)")
  args = parser.parse_args(argv)
  args.case = args.case or ["."]
  return args


def listColumns(args):
  for case in args.case:
    for name in args.name:
      table = readProbes(case, name, args.file)
      print(f"{table.source}: {len(table.time)} rows, t = {table.time.min():g} .. {table.time.max():g} "
            f"{table.timeUnit}" if len(table.time) else f"{table.source}: no rows")
      for column, unit in zip(table.names, table.units):
        print(f"  {withUnit(column, unit)}")


def main(argv):
  args = parseArguments(argv)
  try:
    if args.list:
      listColumns(args)
    else:
      plot(args)
  except (ProbeError, OSError) as error:
    print(f"Error: {error}", file=sys.stderr)
    return 1
  return 0


if __name__ == "__main__":
  sys.exit(main(sys.argv[1:]))
