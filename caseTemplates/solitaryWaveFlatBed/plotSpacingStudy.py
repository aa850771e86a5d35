#!/usr/bin/env python3
"""Crest heights against x for the spacing study (reference/spacingStudy.csv): densityWeight 0 and 0.2
at dx = 0.05 and 0.03 m, the dx -> 0 Richardson extrapolation of the densityWeight 0 pair (first order,
the order the pair itself shows), and the FNPT crest heights (reference/crestHeights.csv).
Writes figures/spacingStudy.png and prints the extrapolation. Run with /usr/bin/python3 (matplotlib)."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
gauges = np.array([10.0, 20.0, 30.0])
study = np.loadtxt(os.path.join(here, "reference", "spacingStudy.csv"), comments="#")
# crestHeights.csv: "Time[s],crest[m]" rows with the elevation z = h + crest (h = 1 m), one per gauge.
with open(os.path.join(here, "reference", "crestHeights.csv")) as f:
    rows = [line.split(",") for line in f if line.strip() and line[0].isdigit()]
fnpt = np.column_stack([gauges, [float(r[1]) - 1.0 for r in rows]])


def crests(weight, dx):
    row = study[(study[:, 0] == weight) & (np.isclose(study[:, 1], dx))][0]
    return row[2:5]


coarse, fine = crests(0.0, 0.05), crests(0.0, 0.03)
order = np.log(np.abs((coarse - fnpt[:, 1]) / (fine - fnpt[:, 1]))) / np.log(0.05 / 0.03)
extrapolated = fine + (fine - coarse) * 0.03 / (0.05 - 0.03)  # first order: e ~ dx
for x, p, e, f in zip(gauges, order, extrapolated, fnpt[:, 1]):
    print("x = %2.0f m: observed order %.2f, extrapolated crest %.4f m, FNPT %.3f m (%+.1f %%)"
          % (x, p, e, f, 100.0 * (e - f) / f))

fig, ax = plt.subplots(figsize=(7, 4.2))
ax.plot(fnpt[:, 0], fnpt[:, 1], "ks-", lw=2, label="FNPT (paper Sec. 5.1)")
for weight, style in ((0.2, "--"), (0.0, "-")):
    for dx, colour in ((0.05, "tab:blue"), (0.03, "tab:red")):
        ax.plot(gauges, crests(weight, dx), style, color=colour, marker="o",
                label="densityWeight %g, dx = %g m" % (weight, dx))
ax.plot(gauges, extrapolated, ":", color="tab:green", marker="D", lw=2,
        label="densityWeight 0, extrapolated to dx -> 0")
ax.set_xlabel("gauge position x [m]")
ax.set_ylabel("crest height above still water [m]")
ax.set_title("solitaryWaveFlatBed: crest height against spacing (dx/dt = 5 m/s)")
ax.grid(alpha=0.3)
ax.legend(fontsize=8, loc="upper left")
fig.tight_layout()
out = os.path.join(here, "figures", "spacingStudy.png")
fig.savefig(out, dpi=110)
print("wrote", out)
