#!/usr/bin/python3
"""Linear hydroelastic reference for a closed tank whose wall at x = 0 is an elastic cantilever plate
(initialElevationElasticPlate, Sriram & Ma 2012 Sec. 5.4). It is the model of He et al. (2009), whom
the paper compares with: potential flow for the water, expanded in eigenfunctions, and a linear
Euler-Bernoulli plate. Units: m, s, kg, Pa.

Water: 0 < x < L, -h < z < 0, linearised free surface, rigid bed and far wall, the plate's velocity
V(z) = dw/dt as the normal velocity at x = 0 (w along +x, into the water). The potential is split as
  phi = sum_n A_n cos(k_n x) cosh(k_n (z + h)) / cosh(k_n h)            k_n = n pi / L
      + sum_m B_m cosh(mu_m (x - L)) cos(mu_m (z + h))                   mu_m = (m + 1/2) pi / h,
the first part carrying the surface potential (A_n its cosine coefficients), the second vanishing at
the surface and carrying the plate's velocity: B_m = -V_m / (mu_m sinh(mu_m L)), V_m the coefficients
of V in cos(mu_m (z + h)). With eta = sum_n E_n cos(k_n x):
  dA_n/dt = -g E_n                                                        (dynamic surface condition)
  dE_n/dt = k_n tanh(k_n h) A_n + (eps_n / L) sum_j H_jn dq_j/dt          (kinematic; eps_0 = 1, else 2)
  (M_s + M_a) d2q/dt2 + K q = -rho g H E                                  (plate, dynamic pressure)
with q the plate's Hermite finite-element unknowns (consistent mass M_s of rho_s t, stiffness K of EI,
clamped at the bed, free at the top), the added mass M_a = rho (h/2) sum_m coth(mu_m L)/mu_m G_m G_m^T
(G_mj = (2/h) int N_j cos(mu_m (z + h)) dz over the wetted part) and H_jn = int N_j cosh(k_n (z + h)) /
cosh(k_n h) dz. The plate's term of dE_n/dt follows from Green's theorem with the harmonic
cos(k_n x) cosh(k_n (z + h)) (exact, where the B_m series converges slowly at the corner); with it the
coupling is skew in the energy norm. The water starts at rest with the hump eta_0(x); the system is
integrated by the trapezoidal rule (Crank-Nicolson), which conserves the energy of this linear system.

The output uses the solver's conventions: the deflection w is positive away from the water (-x),
and the gauges give the surface height z = h + eta above the bed.
"""

import argparse
import math
import os
import sys

import numpy as np

GAUSS_POINTS, GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(16)


class Tank:
  """Geometry and properties of the tank, the plate and the initial hump."""

  def __init__(self, length=10.0, depth=1.0, plateHeight=1.5, EI=98.1, mass=100.0, rho=1000.0, gravity=9.81,
               amplitude=0.05, x0=0.7, halfWidth=0.5):
    self.length, self.depth, self.plateHeight = length, depth, plateHeight
    self.EI, self.mass, self.rho, self.gravity = EI, mass, rho, gravity
    self.amplitude, self.x0, self.halfWidth = amplitude, x0, halfWidth

  def hump(self, x):
    """Initial elevation eta_0(x) [m]: a/2 (1 + cos(pi (x - x0) / d1)) for |x - x0| <= d1."""
    x = np.asarray(x, dtype=float)
    inside = np.abs(x - self.x0) <= self.halfWidth
    return np.where(inside, 0.5 * self.amplitude * (1 + np.cos(np.pi * (x - self.x0) / self.halfWidth)), 0.0)


def hermiteShape(xi, size):
  """Hermite cubic shape functions of a beam element of length `size` at xi in [0, 1]: (w1, theta1,
  w2, theta2) in rows, one column per xi."""
  xi = np.asarray(xi, dtype=float)
  return np.array([1 - 3 * xi**2 + 2 * xi**3, size * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3,
                   size * (-xi**2 + xi**3)])


class Plate:
  """Hermite beam elements along s = z + h in [0, plateHeight], clamped at s = 0 (its two unknowns
  removed). Unknowns: (w, dw/ds) at the nodes 1..elements."""

  def __init__(self, tank, elements):
    self.elements = elements
    self.size = tank.plateHeight / elements
    self.unknowns = 2 * elements
    full = 2 * (elements + 1)
    mass, stiffness = np.zeros((full, full)), np.zeros((full, full))
    a = self.size
    ke = tank.EI / a**3 * np.array([[12, 6 * a, -12, 6 * a], [6 * a, 4 * a * a, -6 * a, 2 * a * a],
                                    [-12, -6 * a, 12, -6 * a], [6 * a, 2 * a * a, -6 * a, 4 * a * a]])
    me = tank.mass * a / 420 * np.array([[156, 22 * a, 54, -13 * a], [22 * a, 4 * a * a, 13 * a, -3 * a * a],
                                         [54, 13 * a, 156, -22 * a], [-13 * a, -3 * a * a, -22 * a, 4 * a * a]])
    for e in range(elements):
      dofs = slice(2 * e, 2 * e + 4)
      mass[dofs, dofs] += me
      stiffness[dofs, dofs] += ke
    self.mass, self.stiffness = mass[2:, 2:], stiffness[2:, 2:]

  def project(self, function, top):
    """int_0^top N_j(s) f(s) ds for every unknown j (f vectorised over s, returning rows of values,
    one row per function), by 16-point Gauss quadrature on every element below `top` (to about 1e-7
    for the highest depth mode over an element)."""
    result = None
    for e in range(self.elements):
      s0 = e * self.size
      if s0 >= top - 1e-12:
        break
      s1 = min(s0 + self.size, top)
      xi = (s0 + 0.5 * (s1 - s0) * (GAUSS_POINTS + 1) - s0) / self.size
      s = s0 + xi * self.size
      values = np.atleast_2d(function(s))  # (functions, points)
      shape = hermiteShape(xi, self.size)  # (4, points)
      local = values @ (shape * GAUSS_WEIGHTS).T * 0.5 * (s1 - s0)  # (functions, 4)
      if result is None:
        result = np.zeros((values.shape[0], 2 * (self.elements + 1)))
      result[:, 2 * e:2 * e + 4] += local
    return result[:, 2:]

  def deflectionAt(self, s):
    """Row vector giving w(s) from the unknowns (s at or between nodes)."""
    row = np.zeros(2 * (self.elements + 1))
    e = min(int(s / self.size), self.elements - 1)
    row[2 * e:2 * e + 4] = hermiteShape((s - e * self.size) / self.size, self.size)
    return row[2:]


class LinearHydroelastic:
  """The coupled linear system M dy/dt = J y, y = (A, E, q, v), and its trapezoidal-rule steps."""

  def __init__(self, tank, surfaceModes=400, depthModes=200, elements=60):
    self.tank = tank
    self.plate = Plate(tank, elements)
    L, h = tank.length, tank.depth
    n = np.arange(surfaceModes + 1)
    self.k = n * math.pi / L
    self.eps = np.where(n == 0, 1.0, 2.0)
    self.mu = (np.arange(depthModes) + 0.5) * math.pi / h
    k, mu = self.k, self.mu
    wet = min(h, tank.plateHeight)
    # G_mj = (2/h) int N_j cos(mu_m s) ds, H_jn = int N_j cosh(k_n s) / cosh(k_n h) ds (s = z + h)
    self.G = (2 / h) * self.plate.project(lambda s: np.cos(np.outer(mu, s)), wet)
    self.H = self.plate.project(lambda s: np.exp(np.outer(k, s - h)) * (1 + np.exp(-2 * np.outer(k, s)))
                                / (1 + np.exp(-2 * k * h))[:, None], wet).T
    cothMuL = 1 / np.tanh(mu * L)
    self.addedMass = tank.rho * (h / 2) * (self.G.T * (cothMuL / mu)) @ self.G
    self.surfaceStiffness = k * np.tanh(k * h)
    # dE_n/dt from the plate velocity: by Green's theorem with the harmonic cos(k_n x) cosh(k_n (z + h)),
    # int cos(k_n x) dphi/dz(x, 0) dx = int V cosh(k_n (z + h)) / cosh(k_n h) dz, so C = (eps / L) H^T
    # exactly (the series of the second part of phi converges slowly at the corner x = z = 0).
    self.C = (self.eps / L)[:, None] * self.H.T
    self.surface = surfaceModes + 1
    self.unknowns = self.plate.unknowns

  def blocks(self):
    """Slices of A, E, q, v in the state vector."""
    ns, nq = self.surface, self.unknowns
    return slice(0, ns), slice(ns, 2 * ns), slice(2 * ns, 2 * ns + nq), slice(2 * ns + nq, 2 * ns + 2 * nq)

  def system(self):
    """The mass matrix M and the operator J of M dy/dt = J y."""
    A, E, q, v = self.blocks()
    size = 2 * self.surface + 2 * self.unknowns
    M, J = np.eye(size), np.zeros((size, size))
    M[v, v] = self.plate.mass + self.addedMass
    J[A, E] = -self.tank.gravity * np.eye(self.surface)
    J[E, A] = np.diag(self.surfaceStiffness)
    J[E, v] = self.C
    J[q, v] = np.eye(self.unknowns)
    J[v, q] = -self.plate.stiffness
    J[v, E] = -self.tank.rho * self.tank.gravity * self.H
    return M, J

  def initialState(self):
    """Water at rest with the hump, the plate undeformed."""
    A, E, q, v = self.blocks()
    y = np.zeros(2 * self.surface + 2 * self.unknowns)
    x = np.linspace(0.0, self.tank.length, 200001)
    y[E] = np.trapz(self.tank.hump(x)[None, :] * np.cos(np.outer(self.k, x)), x, axis=1) * self.eps / self.tank.length
    return y

  def energy(self, y):
    """Total energy per unit width [J/m]: the water's kinetic (1/2 rho on the boundary of phi dphi/dn)
    and potential energy, the plate's kinetic and strain energy."""
    A, E, q, v = (y[s] for s in self.blocks())
    L, rho = self.tank.length, self.tank.rho
    dEdt = self.surfaceStiffness * A + self.C @ v
    waterKinetic = 0.5 * rho * (np.sum(A * dEdt * L / self.eps) - v @ self.H @ A) + 0.5 * v @ self.addedMass @ v
    waterPotential = 0.5 * rho * self.tank.gravity * np.sum(E**2 * L / self.eps)
    plate = 0.5 * v @ self.plate.mass @ v + 0.5 * q @ self.plate.stiffness @ q
    return waterKinetic + waterPotential + plate

  def run(self, endTime, dt, positions, gauges, every=1):
    """Integrate to endTime; returns (times, deflections (solver sign), surface heights, energies)."""
    M, J = self.system()
    step = np.linalg.solve(M - 0.5 * dt * J, M + 0.5 * dt * J)
    _, E, q, _ = self.blocks()
    deflection = -np.array([self.plate.deflectionAt(s) for s in positions])  # + away from the water
    gaugeRows = np.cos(np.outer(gauges, self.k))
    y = self.initialState()
    steps = int(round(endTime / dt))
    times, w, eta, energy = [], [], [], []
    for i in range(steps + 1):
      if i % every == 0:
        times.append(i * dt)
        w.append(deflection @ y[q])
        eta.append(self.tank.depth + gaugeRows @ y[E])
        energy.append(self.energy(y))
      y = step @ y
    return np.array(times), np.array(w), np.array(eta), np.array(energy)


def writeTable(path, header, times, columns):
  """Whitespace table with '#' comment lines, the last naming the columns (plotProbes -reference)."""
  tmp = path + ".tmp"
  with open(tmp, "w") as stream:
    for line in header:
      stream.write("# " + line + "\n")
    for t, row in zip(times, columns):
      stream.write(f"{t:.6g} " + " ".join(f"{value:.8g}" for value in np.atleast_1d(row)) + "\n")
  os.replace(tmp, path)


def parseArguments(argv):
  parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                   formatter_class=argparse.RawDescriptionHelpFormatter, add_help=False)
  add = parser.add_argument
  add("-help", "-h", "--help", action="help", help="show this help and exit")
  add("-length", type=float, default=10.0, help="tank length L [m] (default 10)")
  add("-depth", type=float, default=1.0, help="still-water depth h [m] (default 1)")
  add("-plateHeight", type=float, default=1.5, help="plate length from the bed [m] (default 1.5)")
  add("-EI", type=float, default=98.1, help="plate bending stiffness [N m] (default 98.1: EI/(rho g h^4) = 0.01)")
  add("-mass", type=float, default=100.0, help="plate mass rho_s t [kg/m^2] (default 100: 0.1 rho h)")
  add("-rho", type=float, default=1000.0, help="water density [kg/m^3]")
  add("-gravity", type=float, default=9.81, help="[m/s^2]")
  add("-amplitude", type=float, default=0.05, help="hump height a [m]")
  add("-x0", type=float, default=0.7, help="hump centre [m]")
  add("-halfWidth", type=float, default=0.5, help="hump half width d1 [m]")
  add("-endTime", type=float, default=5.0, help="[s]")
  add("-dt", type=float, default=0.001, help="time step of the trapezoidal rule [s]")
  add("-every", type=int, default=10, help="write every this many steps")
  add("-surfaceModes", type=int, default=400, help="cosine modes of the surface")
  add("-depthModes", type=int, default=200, help="depth modes of the plate's radiation potential")
  add("-elements", type=int, default=60, help="Hermite elements along the plate")
  add("-positions", default="0.5,1,1.5", help="deflection probes along the plate [m from the bed]")
  add("-gauges", default="0.7", help="gauge positions x [m]")
  add("-o", dest="output", default=".", help="output folder (linearDeflection.dat, linearGauges.dat)")
  args = parser.parse_args(argv)
  for name in ("length", "depth", "plateHeight", "EI", "mass", "rho", "gravity", "endTime", "dt", "halfWidth"):
    if not getattr(args, name) > 0:
      parser.error(f"-{name} must be positive, got {getattr(args, name)}")
  for name in ("every", "surfaceModes", "depthModes", "elements"):
    if getattr(args, name) < 1:
      parser.error(f"-{name} must be at least 1, got {getattr(args, name)}")
  for name in ("positions", "gauges"):
    try:
      setattr(args, name, [float(v) for v in getattr(args, name).split(",")])
    except ValueError:
      parser.error(f"-{name} expects comma-separated numbers [m], e.g. 0.5,1; got '{getattr(args, name)}'")
  if any(not 0 < s <= args.plateHeight for s in args.positions):
    parser.error(f"-positions must lie in (0, {args.plateHeight}] m, got {args.positions}")
  if any(not 0 <= x <= args.length for x in args.gauges):
    parser.error(f"-gauges must lie in [0, {args.length}] m, got {args.gauges}")
  return args


def main(argv):
  args = parseArguments(argv)
  tank = Tank(args.length, args.depth, args.plateHeight, args.EI, args.mass, args.rho, args.gravity, args.amplitude,
              args.x0, args.halfWidth)
  model = LinearHydroelastic(tank, args.surfaceModes, args.depthModes, args.elements)
  times, w, eta, energy = model.run(args.endTime, args.dt, args.positions, args.gauges, args.every)
  os.makedirs(args.output, exist_ok=True)
  source = (f"linearHydroelastic.py: potential flow + Euler-Bernoulli plate, L {args.length} m, h {args.depth} m, "
            f"plate {args.plateHeight} m, EI {args.EI} N m, rho_s t {args.mass} kg/m^2, dt {args.dt} s")
  writeTable(os.path.join(args.output, "linearDeflection.dat"),
             [source, "deflection w [m], positive away from the water",
              "Time " + " ".join(f"w{i}[m]" for i in range(len(args.positions)))], times, w)
  writeTable(os.path.join(args.output, "linearGauges.dat"),
             [source, "surface height above the bed [m]",
              "Time " + " ".join(f"gauge{i}[m]" for i in range(len(args.gauges)))], times, eta)
  drift = (energy.max() - energy.min()) / energy[0]
  for i, s in enumerate(args.positions):
    peak = int(np.argmax(w[:, i]))
    print(f"w(s = {s:g} m): peak {w[peak, i]:.5g} m at {times[peak]:.4g} s, minimum {w[:, i].min():.5g} m")
  print(f"energy {energy[0]:.6g} J/m, relative drift {drift:.2e}; written to {args.output}")
  return 0


if __name__ == "__main__":
  sys.exit(main(sys.argv[1:]))
