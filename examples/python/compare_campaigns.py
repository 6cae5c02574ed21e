#!/usr/bin/env python3
"""Success rate per cell of two campaign folders, with Wilson 95 % intervals, as a bar chart.

Reads each folder's results.csv with rmpcatch.load_results. Flights that ended
in error (outcome "error") are left out, as summary.md does. Cells are matched
by name; a cell only one folder has gets one bar.

    PYTHONPATH=build/python python3 examples/python/compare_campaigns.py \\
        docs/results/thesis_catch docs/results/ours_catch --out renders/compare.png
"""

import argparse
import math
import os

import numpy as np

import rmpcatch

Z95 = 1.959963984540054


def wilson(k, n, z=Z95):
    """Wilson score interval (lo, hi) of k successes in n trials; (0, 1) for n = 0."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / d
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, centre - half), min(1.0, centre + half)


def cell_rates(folder):
    """{cell: (successes, flights, lo, hi)} in the order cells first appear in results.csv."""
    r = rmpcatch.load_results(folder)
    cells = np.asarray(r["cell"]).astype(str)
    ok = np.asarray(r["success"]) == 1
    flown = np.asarray(r["outcome"]).astype(str) != "error"
    rates = {}
    for cell in dict.fromkeys(cells.tolist()):
        m = (cells == cell) & flown
        k, n = int(ok[m].sum()), int(m.sum())
        rates[cell] = (k, n) + wilson(k, n)
    return rates


def plot(names, rates, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cells = list(dict.fromkeys(c for r in rates for c in r))
    x = np.arange(len(cells))
    width = 0.8 / len(rates)
    fig, ax = plt.subplots(figsize=(max(6.0, 0.6 * len(cells) + 2), 4.0))
    for j, (name, r) in enumerate(zip(names, rates)):
        xs, ys, lo, hi = [], [], [], []
        for i, c in enumerate(cells):
            if c not in r or r[c][1] == 0:
                continue
            k, n, a, b = r[c]
            xs.append(x[i] + (j - (len(rates) - 1) / 2) * width)
            ys.append(k / n)
            lo.append(k / n - a)
            hi.append(b - k / n)
        ax.bar(xs, ys, width, yerr=[lo, hi], capsize=3, label=name)
    ax.set_xticks(x)
    ax.set_xticklabels(cells, rotation=45, ha="right")
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (Wilson 95 %)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", help="campaign results folder")
    ap.add_argument("b", help="campaign results folder")
    ap.add_argument("--out", default="compare.png", help="the figure (PNG)")
    a = ap.parse_args(argv)
    names = [os.path.basename(os.path.normpath(p)) for p in (a.a, a.b)]
    rates = [cell_rates(a.a), cell_rates(a.b)]
    print(f"{'cell':24s} " + " ".join(f"{n:>24s}" for n in names))
    for c in dict.fromkeys(c for r in rates for c in r):
        cols = []
        for r in rates:
            if c in r:
                k, n, lo, hi = r[c]
                cols.append(f"{k}/{n} [{lo:.2f}, {hi:.2f}]")
            else:
                cols.append("-")
        print(f"{c:24s} " + " ".join(f"{s:>24s}" for s in cols))
    plot(names, rates, a.out)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
