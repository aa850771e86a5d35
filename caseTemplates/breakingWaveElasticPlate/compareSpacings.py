#!/usr/bin/python3
"""Plate deflection at s = 0.3623 m and pressure 0.045 m above the plate base of several elastic runs
of breakingWaveElasticPlate, each against the time since its own first contact t0 (|Fx| > 1 N/m).

  compareSpacings.py [-t0 T] [-xlim A:B] OUTPUT.png CASE:LABEL [CASE:LABEL ...]

Reads postProcessing/{plateForce,plateDeflection,platePressure} of each case with plotProbes.readProbes
(all start-time directories of a restarted run). -t0 gives every run the same origin T [s] (for runs
restarted after their first contact); -xlim the window of t - t0 [s] plotted (default -0.1:1.6). Prints,
per run, the peak of p 0.045 m above the base and its impulse (the integral of p over the window)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "utilities", "plotProbes"))
import plotProbes  # noqa: E402


def probe(case, name, file):
    """Time in column 0, the probe columns after it."""
    try:
        table = plotProbes.readProbes(case, name, file)
    except plotProbes.ProbeError as error:
        sys.exit(f"Error: {error}")
    return np.column_stack([table.time, table.values])


def options(argv):
    """(t0 or None, (xmin, xmax), the remaining arguments)."""
    t0, window, rest = None, (-0.1, 1.6), []
    args = iter(argv)
    for a in args:
        value = next(args, None) if a in ("-t0", "-xlim") else None
        if a in ("-t0", "-xlim") and value is None:
            sys.exit(f"Error: {a} needs a value\n{__doc__}")
        try:
            if a == "-t0":
                t0 = float(value)
            elif a == "-xlim":
                window = tuple(float(v) for v in value.split(":"))
                if len(window) != 2 or window[0] >= window[1]:
                    raise ValueError
            else:
                rest.append(a)
        except ValueError:
            sys.exit(f"Error: {a} '{value}' is not {'a time [s]' if a == '-t0' else 'A:B with A < B [s]'}")
    return t0, window, rest


def main(argv):
    fixed_t0, window, argv = options(argv)
    if len(argv) < 2:
        sys.exit(__doc__)
    output, runs = argv[0], [a.split(":", 1) if ":" in a else (a, a) for a in argv[1:]]
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(11, 7), sharex=True)
    for case, label in runs:
        force = probe(case, "plateForce", "forces.dat")
        t0 = fixed_t0 if fixed_t0 is not None else force[np.argmax(np.abs(force[:, 1]) > 1.0), 0]
        deflection = probe(case, "plateDeflection", "deflection.dat")
        pressure = probe(case, "platePressure", "p.dat")
        top.plot(deflection[:, 0] - t0, -100 * deflection[:, 1], label=f"{label} (t0 = {t0:.3f} s)")
        bottom.plot(pressure[:, 0] - t0, np.nan_to_num(pressure[:, 1]) / 1000, label=label, lw=0.8)
        inside = (pressure[:, 0] - t0 >= window[0]) & (pressure[:, 0] - t0 <= window[1])
        p, t = np.nan_to_num(pressure[inside, 1]), pressure[inside, 0]
        if len(t) > 1:
            print(f"{label}: p(0.045 m) peak {p.max() / 1000:.2f} kPa at t - t0 = {t[np.argmax(p)] - t0:.4f} s, "
                  f"impulse {np.trapz(p, t):.1f} Pa s over t - t0 = {window[0]:g} to {window[1]:g} s")
    top.axhline(2.5, color="k", ls=":", lw=0.8, label="experiment, peak 2.5 cm at 0.43 s")
    top.set_ylabel("deflection at s = 0.3623 m [cm]\n(positive away from the water)")
    bottom.set_ylabel("p 0.045 m above the base [kPa]")
    bottom.set_xlabel("t - t0 [s]")
    bottom.set_xlim(*window)
    for axes in (top, bottom):
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(output, dpi=100)
    print(f"wrote {output}")


if __name__ == "__main__":
    main(sys.argv[1:])
