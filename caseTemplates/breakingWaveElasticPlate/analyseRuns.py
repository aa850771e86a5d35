#!/usr/bin/python3
"""Headline numbers of the breakingWaveElasticPlate runs: elastic and rigid cases in argv[1], argv[2].

With a third argument (a folder), also writes deflection.png (w at s = 0.3623 m) and pressure.png
(p 0.045 m above the plate base, elastic and rigid) there, times from the elastic run's t0."""
import os
import re
import sys

import numpy as np

elastic, rigid = sys.argv[1], sys.argv[2]


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compareSpacings import probe  # noqa: E402  (all start-time directories of a restarted run)


def contact_time(case):
    """First time the water loads the plate: |Fx| > 1 N/m."""
    f = probe(case, "plateForce", "forces.dat")
    i = np.argmax(np.abs(f[:, 1]) > 1.0)
    return f[i, 0], f


def coupling_total(case):
    tot = None
    with open(f"{case}/log.mlpgrFsiFoam") as fh:
        for line in fh:
            m = re.search(r"coupling \([\w-]+\): (\d+) iterations.*total (\d+)", line)
            if m:
                tot = int(m.group(2))
    return tot


def wall_time(case):
    s = probe(case, "runStatistics", "runStatistics.dat")
    return s[-1, 4], len(s), s[-1, 0]


out = {}
for label, case in (("elastic", elastic), ("rigid", rigid)):
    t0, force = contact_time(case)
    p = probe(case, "platePressure", "p.dat")
    p0 = np.nan_to_num(p[:, 1])
    ip = np.argmax(p0)
    wt, steps, tend = wall_time(case)
    out[label] = dict(t0=t0, p=p, pmax=p0[ip], tpmax=p[ip, 0], fmax=force[:, 1].max(),
                      tfmax=force[np.argmax(force[:, 1]), 0], wall=wt, steps=steps, tend=tend)
    print(f"{label}: contact t0 = {t0:.4f} s; p(0.045 m) peak {p0[ip]:.0f} Pa at t = {p[ip,0]:.4f} s "
          f"(t - t0 = {p[ip,0]-t0:.4f} s); Fx peak {force[:,1].max():.1f} N/m at "
          f"{force[np.argmax(force[:,1]),0]:.4f} s; {steps} steps to {tend} s, wall {wt:.0f} s")
    for k in range(2, p.shape[1]):
        pk = np.nan_to_num(p[:, k])
        print(f"   probe {k-1}: peak {pk.max():.0f} Pa at {p[np.argmax(pk),0]:.4f} s")

print(f"ratio rigid/elastic p peak = {out['rigid']['pmax']/out['elastic']['pmax']:.3f}")

d = probe(elastic, "plateDeflection", "deflection.dat")
t = d[:, 0]
w = -d[:, 1]  # positive: away from the water (+x)
t0 = out["elastic"]["t0"]
i = np.argmax(w)
print(f"deflection s=0.3623 m (+x away from water): peak {w[i]*100:.2f} cm at t = {t[i]:.4f} s, "
      f"t - t0 = {t[i]-t0:.4f} s; min {w.min()*100:.2f} cm at {t[np.argmin(w)]:.4f} s")
# local maxima after contact
after = t > t0
from itertools import compress
peaks = [j for j in range(1, len(w) - 1) if after[j] and w[j] > w[j - 1] and w[j] >= w[j + 1]
         and w[j] > 0.1 * w[i]]
print("local maxima (t - t0 [s], cm):", [(round(t[j] - t0, 3), round(w[j] * 100, 2)) for j in peaks[:20]])
# vibration after the peak: FFT of the detrended signal
seg = after & (t >= t[i])
ts, ws = t[seg], w[seg]
if len(ts) > 20:
    coeffs = np.polyfit(ts, ws, 2)
    r = ws - np.polyval(coeffs, ts)
    win = np.hanning(len(r))
    n = 8 * len(r)
    spec = np.abs(np.fft.rfft(r * win, n))
    freq = np.fft.rfftfreq(n, ts[1] - ts[0])
    band = freq > 1.0
    fpk = freq[band][np.argmax(spec[band])]
    print(f"FFT after the peak ({ts[0]:.3f}-{ts[-1]:.3f} s): dominant {fpk:.2f} Hz")
    # zero crossings of the detrended signal (upward)
    up = np.where((r[:-1] < 0) & (r[1:] >= 0))[0]
    tc = ts[up] - r[up] * (ts[up + 1] - ts[up]) / (r[up + 1] - r[up])
    if len(tc) > 1:
        print(f"upward zero crossings: {len(tc)}, mean period {np.diff(tc).mean():.4f} s -> "
              f"{1/np.diff(tc).mean():.2f} Hz; periods {np.round(np.diff(tc),3)}")
print(f"coupling iterations: {coupling_total(elastic)} over {out['elastic']['steps']} steps")

if len(sys.argv) > 3:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    folder = sys.argv[3]

    def save(fig, ax, name):
        ax.set_xlim(-0.1, t[-1] - t0)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(f"{folder}/{name}", dpi=110)

    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t - t0, w * 100, lw=1)
    ax.set_xlabel("t - t0 [s] (t0 = %.3f s: first load on the plate)" % t0)
    ax.set_ylabel("deflection at s = 0.3623 m [cm]")
    ax.axhline(2.5, color="k", ls=":", lw=0.8)
    ax.text(0.43, 2.55, "experiment 2.5 cm at 0.43 s", fontsize=8)
    save(fig, ax, "deflection.png")
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for label in ("elastic", "rigid"):
        p = out[label]["p"]
        ax.plot(p[:, 0] - t0, np.nan_to_num(p[:, 1]) / 1000, lw=1, label=label)
    ax.set_xlabel("t - t0 [s]")
    ax.set_ylabel("p 0.045 m above the base [kPa]")
    ax.legend()
    save(fig, ax, "pressure.png")
    print(f"wrote {folder}/deflection.png, {folder}/pressure.png")
