"""studyMetrics: the error measures of mlpgrStudy, one small function per case template.

A metric takes the path of a finished case folder and returns an ordered dict {column: value}; the
first entry is the primary error (plotted against the cost in study.png, smaller is better). It
raises MetricError with a message for the user when the run does not hold what it needs. Units: the
column names say them (_m: metres, Rel: relative, a fraction).

  damBreak                    RMS relative error of the surge front Z = x_front / a against Martin &
                              Moyce (1952) (caseTemplates/damBreak/reference/surgeFront.csv) at
                              T = t sqrt(2 g / a) in [0.5, 2] (the points the run covers), as
                              tests/cases/DamBreakTest.cpp measures it; a = 0.5 m.
  initialElevationRigidPlate  RMS of the surface at x = 0.7 m minus the linear closed-tank cosine series
                              (tests/cases/InitialElevationTest.cpp) over 0-4 s, relative to a = 0.05 m.
  solitaryWaveFlatBed         crest heights (max eta - h) at the gauges of postProcessing/gauges against
                              0.300, 0.295, 0.290 m; RMS relative error.
  hydrostaticTank             RMS of p - rho g (h - z) over the fluid at the last time, relative to
                              rho g h.
  elasticGate                 gate tip x displacement (postProcessing/gateTip, probe 0 at s = L) against
                              the experiment of Antoci et al. (2007), ../shared/validation/antoci2007/
                              tipDisplacementX.csv (read there, not copied; MLPGR_VALIDATION names another
                              validation folder): RMS over the experimental points the run covers and
                              the peak, both relative to the measured peak 0.0464 m, and the peak time
                              minus the measured 0.16 s.

The readers come from utilities/plotCase/plotCase.py (particles.vtp, the exact solutions) and
utilities/plotProbes/plotProbes.py (postProcessing files), found next to this file (installed) or in
the source tree.
"""

import math
import os
import sys

import numpy as np

_HERE = os.path.dirname(os.path.abspath(__file__))
for _folder in (_HERE, os.path.join(_HERE, "..", "plotCase"), os.path.join(_HERE, "..", "plotProbes")):
  if os.path.isdir(_folder) and _folder not in sys.path:
    sys.path.append(_folder)

import plotCase  # noqa: E402
import plotProbes  # noqa: E402


class MetricError(Exception):
  """The run lacks what the metric needs (message for the user)."""


def _timeDirectories(case):
  try:
    return plotCase.timeDirectories(case)
  except SystemExit as error:  # plotCase exits on a case without time directories
    raise MetricError(str(error).replace("Error: ", "")) from None


def damBreak(case, referenceFile=None):
  a = 0.5  # initial column width [m]
  referenceFile = referenceFile or os.path.join(case, "reference", "surgeFront.csv")
  if not os.path.isfile(referenceFile):
    raise MetricError(f"no reference file {referenceFile}")
  reference = plotCase.readReference(referenceFile)
  _timeDirectories(case)
  _, gravity = plotCase.physicalProperties(case)
  times, fronts = plotCase.surgeFront(case, a, 0.2)
  if len(times) < 2:
    raise MetricError("fewer than two time directories with fluid near the floor")
  scaledTime, front = times * math.sqrt(2 * gravity / a), fronts / a
  window = (reference["time"] >= 0.5) & (reference["time"] <= 2.0)
  window &= (reference["time"] >= scaledTime[0]) & (reference["time"] <= scaledTime[-1])
  if not window.any():
    raise MetricError(f"the run (T up to {scaledTime[-1]:.3g}) covers no reference point of T in [0.5, 2]")
  expected = reference["surge_front"][window]
  measured = np.interp(reference["time"][window], scaledTime, front)
  relative = (measured - expected) / expected
  return {"surgeFrontRmsRel": math.sqrt(np.mean(relative ** 2)), "surgeFrontPoints": int(window.sum())}


def initialElevationRigidPlate(case):
  gauge, amplitude, tmax = 0.7, 0.05, 4.0
  _timeDirectories(case)
  _, gravity = plotCase.physicalProperties(case)
  level = float(plotCase.dictionaryValue(case, "system/seedParticlesDict", "level", 1.0))
  times, eta = plotCase.gaugeElevation(case, gauge, level)
  window = (times <= tmax + 1e-9) & ~np.isnan(eta)
  if window.sum() < 2:
    raise MetricError(f"fewer than two time directories with fluid at x = {gauge} m up to {tmax} s")
  exact = plotCase.initialElevationExact(gauge, times[window], gravity)
  rms = math.sqrt(np.mean((eta[window] - exact) ** 2))
  return {"gaugeRmsRel": rms / amplitude, "gaugeRms_m": rms}


def solitaryWaveFlatBed(case):
  expected = (0.300, 0.295, 0.290)  # crest heights at the gauges x = 10, 20, 30 m [m]
  level = float(plotCase.dictionaryValue(case, "system/seedParticlesDict", "level", 1.0))
  try:
    table = plotProbes.readProbes(case, "gauges", "surfaceElevation.dat")
  except plotProbes.ProbeError as error:
    raise MetricError(str(error)) from None
  if table.values.shape[1] < len(expected):
    raise MetricError(f"{table.source}: {table.values.shape[1]} gauges, expected {len(expected)}")
  crests = [float(np.nanmax(table.values[:, g])) - level for g in range(len(expected))]
  relative = [(c - e) / e for c, e in zip(crests, expected)]
  result = {"crestRmsRel": math.sqrt(sum(r * r for r in relative) / len(relative))}
  for g, crest in enumerate(crests):
    result[f"crest{g}_m"] = crest
  return result


def hydrostaticTank(case):
  rho, gravity = plotCase.physicalProperties(case)
  level = float(plotCase.dictionaryValue(case, "system/seedParticlesDict", "level", 1.0))
  _timeDirectories(case)
  particles = plotCase.readLatest(case)
  fluid = particles.fluid()
  if not fluid.any():
    raise MetricError("no fluid particles at the last time")
  exact = rho * gravity * (level - particles.z[fluid])
  rms = math.sqrt(np.mean((particles.p[fluid] - exact) ** 2))
  return {"pressureRmsRel": rms / (rho * gravity * level), "pressureRms_Pa": rms}


def _validationFile(*parts):
  root = os.environ.get("MLPGR_VALIDATION") or os.path.join(_HERE, "..", "..", "..", "shared", "validation")
  path = os.path.normpath(os.path.join(root, *parts))
  if not os.path.isfile(path):
    raise MetricError(f"no reference file {path} (set MLPGR_VALIDATION to the validation folder)")
  return path


def elasticGate(case):
  peakMeasured, peakTimeMeasured = 0.0464, 0.16  # Antoci et al. (2007) tip x [m], its time [s]
  reference = np.loadtxt(_validationFile("antoci2007", "tipDisplacementX.csv"), delimiter=",", ndmin=2)
  try:
    table = plotProbes.readProbes(case, "gateTip", "displacement.dat")
    tipX = table.values[:, 0]
  except plotProbes.ProbeError:
    try:  # runs written before displacement.dat: the lateral deflection of the vertical gate is x
      table = plotProbes.readProbes(case, "gateTip", "deflection.dat")
      tipX = table.values[:, 0]
    except plotProbes.ProbeError as error:
      raise MetricError(str(error)) from None
  covered = reference[:, 0] <= table.time[-1] + 1e-12
  if covered.sum() < 2:
    raise MetricError(f"the run (to {table.time[-1]:.3g} s) covers fewer than two experimental points")
  simulated = np.interp(reference[covered, 0], table.time, tipX)
  rms = math.sqrt(np.mean((simulated - reference[covered, 1]) ** 2))
  peakIndex = int(np.nanargmax(tipX))
  return {"tipXRmsRel": rms / peakMeasured,
          "tipXPeakRel": (float(tipX[peakIndex]) - peakMeasured) / peakMeasured,
          "tipXPeakTimeError_s": float(table.time[peakIndex]) - peakTimeMeasured,
          "tipXPeak_m": float(tipX[peakIndex])}


METRICS = {
    "damBreak": damBreak,
    "initialElevationRigidPlate": initialElevationRigidPlate,
    "solitaryWaveFlatBed": solitaryWaveFlatBed,
    "hydrostaticTank": hydrostaticTank,
    "elasticGate": elasticGate,
}

# The columns each metric returns, the primary error first (study.csv has them even when every run failed).
COLUMNS = {
    "damBreak": ["surgeFrontRmsRel", "surgeFrontPoints"],
    "initialElevationRigidPlate": ["gaugeRmsRel", "gaugeRms_m"],
    "solitaryWaveFlatBed": ["crestRmsRel", "crest0_m", "crest1_m", "crest2_m"],
    "hydrostaticTank": ["pressureRmsRel", "pressureRms_Pa"],
    "elasticGate": ["tipXRmsRel", "tipXPeakRel", "tipXPeakTimeError_s", "tipXPeak_m"],
}
