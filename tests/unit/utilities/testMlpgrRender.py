#!/usr/bin/python3
"""Tests of utilities/mlpgrRender on the tiny case of tinyCase.py (three times, ~500 particles and a
structure polyline). Run: testMlpgrRender.py [unittest names]; a backend that cannot render on this
machine (VTK without X or Xvfb, ffmpeg missing) is reported as skipped."""

import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
SCRIPT = os.path.join(HERE, "..", "..", "..", "utilities", "mlpgrRender", "mlpgrRender.py")
sys.path.insert(0, os.path.dirname(SCRIPT))

import imageChecks  # noqa: E402
import mlpgrRender  # noqa: E402
import tinyCase  # noqa: E402

VIRIDIS_LOW = (68, 1, 84)  # viridis(0): p = 0 at the free surface and on the walls
VIRIDIS_HIGH = (253, 231, 37)  # viridis(1): the hydrostatic pressure at the bottom of the column
DUMMY_GREY = (191, 191, 191)  # the colour of kind 3 (dummy) in -field kind
COLOUR_TOLERANCE = 40.0  # [0..255 units]: anti-aliased dot edges blend towards white


def render(*arguments):
  return subprocess.run(["/usr/bin/python3", SCRIPT, *arguments], stdout=subprocess.PIPE,
                        stderr=subprocess.PIPE, text=True)


class RenderTest(unittest.TestCase):

  @classmethod
  def setUpClass(cls):
    cls.folder = tempfile.mkdtemp(prefix="mlpgrRenderTest-")
    cls.case = os.path.join(cls.folder, "tiny")
    cls.particles = tinyCase.writeTinyCase(cls.case)

  @classmethod
  def tearDownClass(cls):
    shutil.rmtree(cls.folder)

  def requireVtk(self):
    how, reason = mlpgrRender.vtkAvailability()
    if how is None:
      self.skipTest(f"VTK cannot render here: {reason}")

  def snapshot(self, backend, name, *options):
    output = os.path.join(self.folder, name)
    result = render("-case", self.case, "-backend", backend, "-o", output, *options)
    self.assertEqual(result.returncode, 0, result.stderr)
    self.assertTrue(os.path.isfile(output), result.stdout)
    return output, result

  def checkPressureSnapshot(self, backend):
    output, result = self.snapshot(backend, f"p-{backend}.png", "-time", "0.2", "-size", "640x320")
    self.assertIn(f"backend {backend}", result.stdout)
    self.assertEqual(imageChecks.size(output), (640, 320))
    imageChecks.assertNotBlank(self, output)
    # The colour map is used end to end: dots at p = 0 and at the largest p are both there.
    rgb = imageChecks.pixels(output)
    self.assertGreater(imageChecks.pixelsNear(rgb, VIRIDIS_LOW, COLOUR_TOLERANCE), 100)
    self.assertGreater(imageChecks.pixelsNear(rgb, VIRIDIS_HIGH, COLOUR_TOLERANCE), 100)

  def checkDummiesHidden(self, backend):
    hidden, _ = self.snapshot(backend, f"kind-hidden-{backend}.png", "-field", "kind", "-size", "640x320")
    shown, _ = self.snapshot(backend, f"kind-shown-{backend}.png", "-field", "kind", "-size", "640x320",
                             "-hideKinds", "none")
    countHidden = imageChecks.pixelsNear(imageChecks.pixels(hidden), DUMMY_GREY, 12.0)
    countShown = imageChecks.pixelsNear(imageChecks.pixels(shown), DUMMY_GREY, 12.0)
    # ~150 dummy dots of several pixels each against a few anti-aliased text pixels of that grey.
    self.assertGreater(countShown, 5 * countHidden + 200, (countShown, countHidden))

  def test_matplotlibSnapshot(self):
    self.checkPressureSnapshot("matplotlib")

  def test_matplotlibDummiesHidden(self):
    self.checkDummiesHidden("matplotlib")

  def test_vtkSnapshot(self):
    self.requireVtk()
    self.checkPressureSnapshot("vtk")

  def test_vtkDummiesHidden(self):
    self.requireVtk()
    self.checkDummiesHidden("vtk")

  def test_nearestTimeAndPattern(self):
    pattern = os.path.join(self.folder, "near", "U_{time}.png")
    result = render("-case", self.case, "-backend", "matplotlib", "-field", "U", "-time", "0.13,0.01",
                    "-o", pattern, "-size", "320x200")
    self.assertEqual(result.returncode, 0, result.stderr)
    self.assertEqual(sorted(os.listdir(os.path.join(self.folder, "near"))), ["U_0.1.png", "U_0.png"])
    self.assertIn("frame 2 of 2", result.stdout)

  def test_unknownFieldListsArrays(self):
    result = render("-case", self.case, "-backend", "matplotlib", "-field", "temperature",
                    "-o", os.path.join(self.folder, "none.png"))
    self.assertEqual(result.returncode, 1)
    self.assertIn("no point array 'temperature'", result.stderr)
    self.assertIn("available: p, U, kind, id", result.stderr)

  def test_missingCase(self):
    result = render("-case", os.path.join(self.folder, "absent"), "-backend", "matplotlib")
    self.assertEqual(result.returncode, 1)
    self.assertIn("no case folder", result.stderr)

  def test_movie(self):
    if not shutil.which("ffmpeg") or not shutil.which("ffprobe"):
      self.skipTest("ffmpeg is not installed")
    movie = os.path.join(self.folder, "tiny.mp4")
    result = render("-case", self.case, "-movie", movie, "-fps", "4", "-size", "321x201")
    self.assertEqual(result.returncode, 0, result.stderr)
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                            "-show_entries", "stream=nb_read_frames,width,height", "-of", "csv=p=0", movie],
                           stdout=subprocess.PIPE, text=True, check=True)
    # one frame per written time; odd sizes are padded to even ones for the yuv420p encoder
    self.assertEqual(probe.stdout.strip(), f"322,202,{len(tinyCase.TIMES)}")


if __name__ == "__main__":
  unittest.main()
