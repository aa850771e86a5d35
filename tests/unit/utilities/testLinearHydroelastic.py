#!/usr/bin/python3
"""Tests of utilities/linearHydroelastic, the linear potential-flow + Euler-Bernoulli reference of
initialElevationElasticPlate: its energy is conserved, a very stiff plate gives the closed-tank cosine
series of a rigid wall, the water volume follows the plate, its dry plate has the cantilever's
frequency, and the command line writes plotProbes-readable tables."""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
UTILITIES = os.path.join(HERE, "..", "..", "..", "utilities")
SCRIPT = os.path.join(UTILITIES, "linearHydroelastic", "linearHydroelastic.py")
sys.path.insert(0, os.path.dirname(SCRIPT))
sys.path.insert(0, os.path.join(UTILITIES, "plotCase"))

import linearHydroelastic as lh  # noqa: E402
import plotCase  # noqa: E402

# Fewer modes than the defaults keep each test to a few seconds; every property tested holds for any
# truncation (it is a property of the discrete system), except the rigid limit, whose reference uses
# the same number of surface modes.
SURFACE_MODES, DEPTH_MODES, ELEMENTS = 200, 100, 30


class LinearHydroelasticTests(unittest.TestCase):

  def test_energyIsConserved(self):
    # The trapezoidal rule conserves the quadratic energy of a linear system whose operator is
    # skew in the energy's inner product: only round-off remains (2000 steps of ~1e-13 each).
    model = lh.LinearHydroelastic(lh.Tank(), SURFACE_MODES, DEPTH_MODES, ELEMENTS)
    _, w, _, energy = model.run(2.0, 0.001, [1.5], [0.7], every=50)
    self.assertGreater(np.abs(w).max(), 0.1)  # the plate moves: energy is exchanged
    self.assertLess(np.abs(energy - energy[0]).max() / energy[0], 1e-8)

  def test_aStiffPlateGivesTheRigidWallSeries(self):
    # EI 1e7 times the template's: the plate's deflection is below 1e-7 m, so the gauge is the
    # closed tank's cosine series (plotCase.initialElevationExact). The tolerance 2e-4 m (0.4 % of the
    # hump) covers the trapezoidal rule's phase error at dt = 1 ms over 3 s.
    tank = lh.Tank(EI=98.1e7)
    model = lh.LinearHydroelastic(tank, SURFACE_MODES, DEPTH_MODES, ELEMENTS)
    times, w, eta, _ = model.run(3.0, 0.001, [1.5], [0.7, 3.0], every=10)
    self.assertLess(np.abs(w).max(), 1e-7)
    for column, x in enumerate([0.7, 3.0]):
      exact = 1.0 + plotCase.initialElevationExact(x, times, 9.81, modes=SURFACE_MODES)
      self.assertLess(np.abs(eta[:, column] - exact).max(), 2e-4, f"gauge x = {x} m")

  def test_theWaterVolumeFollowsThePlate(self):
    # Mean level E_0 times L plus the volume swept by the plate (w along -x in the output's sign) is the
    # hump's volume a d1 at every time (kinematic coupling, mode 0): to round-off.
    tank = lh.Tank()
    model = lh.LinearHydroelastic(tank, SURFACE_MODES, DEPTH_MODES, ELEMENTS)
    M, J = model.system()
    step = np.linalg.solve(M - 0.0005 * J, M + 0.0005 * J)
    _, E, q, _ = model.blocks()
    swept = model.H[:, 0]  # int_0^h N_j ds: the wetted plate's displaced area per unknown
    y = model.initialState()
    volume = tank.length * y[E][0]
    self.assertAlmostEqual(volume, tank.amplitude * tank.halfWidth, places=6)
    for _ in range(1500):
      y = step @ y
    self.assertGreater(abs(swept @ y[q]), 1e-3)  # the plate has moved water
    self.assertAlmostEqual(tank.length * y[E][0] - swept @ y[q], volume, places=10)

  def test_theAddedMassOfABendingIsTheAnalyticSeries(self):
    # w(s) = s^2 (clamped at the base: w = dw/ds = 0) is exact in the Hermite elements. Its added mass
    # rho (h/2) sum_m coth(mu_m L) / mu_m V_m^2, with the analytic coefficients
    # V_m = (2/h) int_0^h s^2 cos(mu_m s) ds = (2/h) (-1)^m (h^2 / mu_m - 2 / mu_m^3), checks the
    # quadrature and the assembly (to 1e-9: round-off and the 16-point Gauss rule).
    tank = lh.Tank(plateHeight=1.0)
    model = lh.LinearHydroelastic(tank, SURFACE_MODES, DEPTH_MODES, ELEMENTS)
    nodes = np.arange(1, ELEMENTS + 1) * model.plate.size
    bending = np.column_stack([nodes**2, 2 * nodes]).ravel()  # (w, dw/ds) at each node
    mu, h = model.mu, tank.depth
    sign = np.where(np.arange(mu.size) % 2 == 0, 1.0, -1.0)
    Vm = (2 / h) * sign * (h**2 / mu - 2 / mu**3)
    np.testing.assert_allclose(model.G @ bending, Vm, rtol=0, atol=1e-10)
    analytic = tank.rho * (h / 2) * np.sum(Vm**2 / (mu * np.tanh(mu * tank.length)))
    self.assertAlmostEqual(bending @ model.addedMass @ bending / analytic, 1.0, places=9)

  def test_theDryPlateHasTheCantileverFrequency(self):
    # Clamped-free beam: omega_1 = 1.8751^2 sqrt(EI / m) / l^2; 30 Hermite elements are converged to
    # better than 1e-6 (fourth order in the element size).
    tank = lh.Tank()
    plate = lh.Plate(tank, ELEMENTS)
    values = np.linalg.eigvals(np.linalg.solve(plate.mass, plate.stiffness)).real
    exact = 1.875104068711961**2 * math.sqrt(tank.EI / tank.mass) / tank.plateHeight**2
    self.assertAlmostEqual(math.sqrt(values.min()) / exact, 1.0, places=6)

  def test_theCommandLineWritesPlotProbesTables(self):
    folder = tempfile.mkdtemp(prefix="linearHydroelastic-")
    try:
      result = subprocess.run(["/usr/bin/python3", SCRIPT, "-endTime", "0.5", "-surfaceModes", "100",
                               "-depthModes", "50", "-elements", "20", "-o", folder],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
      self.assertEqual(result.returncode, 0, result.stderr)
      deflection = np.loadtxt(os.path.join(folder, "linearDeflection.dat"))
      gauges = np.loadtxt(os.path.join(folder, "linearGauges.dat"))
      self.assertEqual(deflection.shape, (51, 4))  # t = 0, 0.01, ..., 0.5 s; w at three positions
      self.assertAlmostEqual(gauges[0, 1], 1.05, places=3)  # the hump's crest at x = 0.7 m
      with open(os.path.join(folder, "linearDeflection.dat")) as stream:
        header = [line for line in stream if line.startswith("#")]
      self.assertEqual(header[-1].split(), ["#", "Time", "w0[m]", "w1[m]", "w2[m]"])
      bad = subprocess.run(["/usr/bin/python3", SCRIPT, "-positions", "2", "-o", folder],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
      self.assertNotEqual(bad.returncode, 0)
      self.assertIn("-positions", bad.stderr)
    finally:
      shutil.rmtree(folder)


if __name__ == "__main__":
  unittest.main()
