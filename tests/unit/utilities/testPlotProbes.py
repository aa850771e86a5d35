#!/usr/bin/python3
"""Tests of utilities/plotProbes: the reading function (header units, restart concatenation, reference
files) and the command line on a synthetic probe file holding a known sine."""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
SCRIPT = os.path.join(HERE, "..", "..", "..", "utilities", "plotProbes", "plotProbes.py")
sys.path.insert(0, os.path.dirname(SCRIPT))

import imageChecks  # noqa: E402
import plotProbes  # noqa: E402

HEADER = "# waveGauges: free-surface elevation [m] at x [m]\n# x 10 20 30\n# Time eta_10 eta_20 eta_30\n"
PERIOD = 1.25  # [s] of the synthetic gauge signal
AMPLITUDE = 0.05  # [m]


def writeProbeFile(case, start, times, rows, header=HEADER, name="waveGauges"):
  folder = os.path.join(case, "postProcessing", name, f"{start:g}")
  os.makedirs(folder, exist_ok=True)
  with open(os.path.join(folder, name + ".dat"), "w") as stream:
    stream.write(header)
    for time, row in zip(times, rows):
      stream.write(f"{time:.12g} " + " ".join(f"{v:.12g}" for v in row) + "\n")


def sineRows(times):
  """eta_10 = a sin(2 pi t / T), eta_20 = a cos(2 pi t / T), eta_30 = 0 [m]."""
  phase = 2 * math.pi * np.asarray(times) / PERIOD
  return np.column_stack([AMPLITUDE * np.sin(phase), AMPLITUDE * np.cos(phase), 0 * phase])


def plot(*arguments):
  return subprocess.run(["/usr/bin/python3", SCRIPT, *arguments], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True)


class ProbeTest(unittest.TestCase):

  def setUp(self):
    self.folder = tempfile.mkdtemp(prefix="plotProbesTest-")
    self.case = os.path.join(self.folder, "case")

  def tearDown(self):
    shutil.rmtree(self.folder)

  def test_readsColumnsAndUnits(self):
    times = np.arange(0, 2.0001, 0.01)
    writeProbeFile(self.case, 0, times, sineRows(times))
    table = plotProbes.readProbes(self.case, "waveGauges")
    self.assertEqual(table.names, ["eta_10", "eta_20", "eta_30"])
    self.assertEqual(table.units, ["m", "m", "m"])
    self.assertEqual(table.quantity, "free-surface elevation [m]")
    self.assertEqual((table.timeName, table.timeUnit), ("Time", "s"))
    # values written with 12 digits are read back to that precision
    np.testing.assert_allclose(table.column("eta_10"), sineRows(times)[:, 0], atol=1e-12)

  def test_unitsInColumnNames(self):
    header = "# runStatistics: one row per time step\n# time[s]  deltaT[s]  CourantMax[-]\n"
    writeProbeFile(self.case, 0, [0.1, 0.2], [[0.1, 0.3], [0.1, 0.4]], header, name="runStatistics")
    table = plotProbes.readProbes(self.case, "runStatistics")
    self.assertEqual(table.names, ["deltaT", "CourantMax"])
    self.assertEqual(table.units, ["s", "-"])

  def test_restartLaterDirectoryOverridesFromItsStartTime(self):
    # Run 1 wrote 0..2 s (value 1); the restart from 1.5 s wrote 1.5..3 s (value 2); a second restart
    # from 2.5 s wrote 2.5..2.8 s (value 3). Expected: 1 for t < 1.5, 2 for 1.5 <= t < 2.5, 3 after.
    step = 0.01
    for start, end, value in ((0.0, 2.0, 1.0), (1.5, 3.0, 2.0), (2.5, 2.8, 3.0)):
      times = np.round(np.arange(start, end + step / 2, step), 10)
      writeProbeFile(self.case, start, times, np.full((len(times), 3), value))
    table = plotProbes.readProbes(self.case, "waveGauges")
    expectedTimes = np.round(np.arange(0.0, 2.8 + step / 2, step), 10)
    np.testing.assert_allclose(table.time, expectedTimes, atol=1e-12)
    expected = np.where(expectedTimes < 1.5 - 1e-9, 1.0, np.where(expectedTimes < 2.5 - 1e-9, 2.0, 3.0))
    np.testing.assert_array_equal(table.column("eta_20"), expected)

  def test_restartDirectoriesSortNumerically(self):
    # '10' sorts before '9' as text; the start times are ordered as numbers.
    writeProbeFile(self.case, 9, [9, 10, 11], [[1, 1, 1]] * 3)
    writeProbeFile(self.case, 10, [10, 11], [[2, 2, 2]] * 2)
    table = plotProbes.readProbes(self.case, "waveGauges")
    np.testing.assert_array_equal(table.time, [9, 10, 11])
    np.testing.assert_array_equal(table.column("eta_10"), [1, 2, 2])

  def test_restartWithOtherColumnsIsAnError(self):
    writeProbeFile(self.case, 0, [0, 1], [[1, 1, 1]] * 2)
    writeProbeFile(self.case, 1, [1], [[2, 2]], "# Time eta_10 eta_40\n")
    with self.assertRaisesRegex(plotProbes.ProbeError, "columns eta_10, eta_40 differ"):
      plotProbes.readProbes(self.case, "waveGauges")

  def test_referenceCsvWithHeader(self):
    path = os.path.join(self.folder, "reference.csv")
    with open(path, "w") as stream:
      stream.write("# measured\ntime [s], eta_10 [m]\n0, 0.5\n0.1, 0.25\n")
    table = plotProbes.readReference(path)
    self.assertEqual((table.names, table.units), (["eta_10"], ["m"]))
    np.testing.assert_array_equal(table.column("eta_10"), [0.5, 0.25])

  def test_plotSinePng(self):
    times = np.arange(0, 5.0001, 0.01)
    writeProbeFile(self.case, 0, times, sineRows(times))
    reference = os.path.join(self.folder, "reference.dat")
    with open(reference, "w") as stream:
      stream.write("t eta_10\n" + "".join(f"{t:g} {AMPLITUDE * math.sin(2 * math.pi * t / PERIOD):g}\n"
                                          for t in np.arange(0, 5, 0.1)))
    for extra in ([], ["-subplots"]):
      output = os.path.join(self.folder, f"gauges{len(extra)}.png")
      result = plot("-case", self.case, "-name", "waveGauges", "-columns", "eta_10,eta_20", "-reference",
                    reference + ":exact", "-referenceColumns", "eta_10", "-o", output, "-size", "700x400",
                    *extra)
      self.assertEqual(result.returncode, 0, result.stderr)
      self.assertEqual(imageChecks.size(output), (700, 400))
      imageChecks.assertNotBlank(self, output)

  def test_subplotsOverlayTheCasesOfOneColumn(self):
    # Two runs of the same probes: one subplot per column, each holding that column of both runs
    # (and the reference of the same name); labels keep the case names apart.
    times = np.arange(0, 1.0001, 0.1)
    other = os.path.join(self.folder, "finer")
    for case in (self.case, other):
      writeProbeFile(case, 0, times, sineRows(times))
    args = plotProbes.parseArguments(["-case", self.case, "-case", other, "-name", "waveGauges",
                                      "-columns", "eta_10,eta_20", "-subplots"])
    probes, _ = plotProbes.probeSeries(args)
    reference = plotProbes.Series("exact", times, 0 * times, "m", "eta_20", reference=True)
    groups = plotProbes.subplotGroups(probes, [reference])
    self.assertEqual([title for title, _ in groups], ["eta_10", "eta_20"])
    self.assertEqual([c.label for c in groups[0][1]], ["case: eta_10", "finer: eta_10"])
    self.assertEqual([c.label for c in groups[1][1]], ["case: eta_20", "finer: eta_20", "exact"])

  def test_missingColumnListsColumns(self):
    writeProbeFile(self.case, 0, [0, 1], sineRows([0, 1]))
    result = plot("-case", self.case, "-name", "waveGauges", "-columns", "eta_10,eta_99",
                  "-o", os.path.join(self.folder, "none.png"))
    self.assertEqual(result.returncode, 1)
    self.assertIn("column 'eta_99' not found", result.stderr)
    self.assertIn("available columns: eta_10, eta_20, eta_30", result.stderr)
    self.assertFalse(os.path.exists(os.path.join(self.folder, "none.png")))

  def test_missingDirectoryListsProbes(self):
    writeProbeFile(self.case, 0, [0, 1], sineRows([0, 1]))
    result = plot("-case", self.case, "-name", "pressureProbes")
    self.assertEqual(result.returncode, 1)
    self.assertIn("no probe directory", result.stderr)
    self.assertIn("available: waveGauges", result.stderr)


if __name__ == "__main__":
  unittest.main()
