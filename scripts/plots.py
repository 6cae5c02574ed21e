#!/usr/bin/python3
"""Plots of a campaign results folder (thesis Figs. 4.4-4.12 and 5.1).

Usage: /usr/bin/python3 scripts/plots.py [-q] DIR

Reads DIR/campaign.json (cells, groups, which figure shows which cells),
DIR/results.csv (one row per flight) and DIR/series.csv (10 Hz samples) and
writes DIR/plots/*.png:

  errors_<group>.png    mean +- std of pixel error and horizontal error over time,
                        one line per cell of the group, successful flights
                        (Figs. 4.4-4.7; figures "pixel_error", "horizontal_error")
  distance.png          mean +- std of the carrier-target distance per group,
                        all flights (Fig. 4.8; "distance")
  successes.png         successes per cell with 95 % Wilson intervals and the
                        thesis's figure (Fig. 4.9; "successes")
  image_heatmap.png     where the target was on the image, successful flights,
                        with the 5 x 5 mode grid (Fig. 5.1; "image_heatmap")
  altitude_modes.png    altitude over time coloured by mode (Fig. 4.10)
  recover_u.png         u over time coloured by mode + horizontal distance (Fig. 4.11)
  recover_distance.png  distance over time coloured by mode (Fig. 4.12)
  success_by_group.png  success rate per group (x) and label (one bar each, e.g.
                        a disturbance level by pilot), 95 % Wilson intervals
                        ("success_by_group"; ours, issue 10)
  success_surface.png   with three or more axes: one heatmap per value of the
                        last axis (rows, e.g. the pilot) and of the axes before
                        the last three (columns), the two axes before the last
                        as y and x, each square its success k/n and rate
                        ("success_surface"; ours, issue 23)

Image positions are the zero-roll/pitch projection of the true target (the
planner's frame), not the tilted camera's. Exit codes: 0 ok, 2 bad input,
3 numpy/matplotlib missing (use Debian's /usr/bin/python3).
"""
import csv
import json
import math
import os
import re
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection
    from matplotlib.lines import Line2D
except ImportError as e:  # pragma: no cover - environment dependent
    sys.stderr.write("plots.py: needs numpy and matplotlib (%s); try /usr/bin/python3\n" % e)
    sys.exit(3)

MODES = ["follow", "catch", "recover", "prevent_ground_crash", "recover_distance"]
MODE_COLOURS = {
    "follow": "0.35",
    "catch": "tab:green",
    "recover": "tab:red",
    "prevent_ground_crash": "tab:orange",
    "recover_distance": "tab:blue",
}
DT = 0.1  # series rate (10 Hz)


def fail(msg):
    sys.stderr.write("plots.py: %s\n" % msg)
    sys.exit(2)


def read_csv(path):
    """Rows as dicts; a truncated last line (interrupted write) is dropped."""
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        text = text[: text.rfind("\n") + 1]
    return list(csv.DictReader(text.splitlines()))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return math.nan


def wilson(k, n, z=1.959963984540054):
    if n == 0:
        return 0.0, 1.0
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z / d * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, c - h), min(1.0, c + h)


def thesis_rate(text):
    """'15/15' -> (1.0, '='), '>=12/15' -> (0.8, '>='), '<15/15' -> (1.0, '<'); None if no k/n."""
    m = re.search(r"(≥|>=|>|≤|<=|<)?\s*(\d+)\s*/\s*(\d+)", text or "")
    if not m:
        return None
    rel = {"≥": ">=", ">=": ">=", ">": ">=", "≤": "<", "<=": "<", "<": "<"}.get(m.group(1), "=")
    return int(m.group(2)) / int(m.group(3)), rel


class Data:
    def __init__(self, d):
        self.dir = d
        try:
            with open(os.path.join(d, "campaign.json")) as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            fail("%s: not a campaign results folder (%s)" % (d, e))
        self.campaign = doc["campaign"]
        self.cells = self.campaign["cells"]
        self.cell_by_name = {c["name"]: c for c in self.cells}
        self.plots = self.campaign.get("plots", {})
        self.results = read_csv(os.path.join(d, "results.csv"))
        self.success = {}
        for r in self.results:
            self.success[(r["cell"], int(r["index"]))] = r["success"] == "1"
        # series: (cell, index) -> dict of numpy arrays
        rows = {}
        for r in read_csv(os.path.join(d, "series.csv")):
            key = (r["cell"], int(r["index"]))
            if key not in self.success:
                continue  # not recorded (interrupted between series and result)
            rows.setdefault(key, []).append(r)
        self.series = {}
        for key, rs in rows.items():
            s = {"mode": [r["mode"] for r in rs]}
            for col in ("t_s", "pixel_error_px", "horizontal_error_m", "distance_m", "altitude_m", "u_px", "v_px"):
                s[col] = np.array([num(r[col]) for r in rs])
            self.series[key] = s

    def cells_for(self, figure):
        names = self.plots.get(figure, [])
        return [self.cell_by_name[n] for n in names if n in self.cell_by_name]

    def flights(self, cell, successful_only=False):
        out = []
        for (c, i), s in sorted(self.series.items()):
            if c == cell and (not successful_only or self.success.get((c, i))):
                out.append(s)
        return out


def mean_std(flights, col):
    """Mean and std over the flights still flying at each 10 Hz sample."""
    if not flights:
        return None
    n = max(len(f[col]) for f in flights)
    m = np.full((len(flights), n), np.nan)
    for i, f in enumerate(flights):
        m[i, : len(f[col])] = f[col]
    count = np.sum(np.isfinite(m), axis=0)
    with np.errstate(invalid="ignore"):
        mean = np.where(count > 0, np.nansum(m, axis=0) / np.maximum(count, 1), np.nan)
        var = np.where(count > 0, np.nansum((m - mean) ** 2, axis=0) / np.maximum(count, 1), np.nan)
    t = np.arange(n) * DT
    return t, mean, np.sqrt(var)


def groups_of(cells):
    out = {}
    for c in cells:
        out.setdefault(c.get("group", ""), []).append(c)
    return out


def safe(name):
    return re.sub(r"[^A-Za-z0-9._+-]", "_", name) or "all"


def save(fig, data, name, quiet):
    os.makedirs(os.path.join(data.dir, "plots"), exist_ok=True)
    path = os.path.join(data.dir, "plots", name)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    if not quiet:
        print("plots.py: wrote %s" % path)


def plot_errors(data, quiet):
    rows = [(fig, col, ylabel) for fig, col, ylabel in
            (("pixel_error", "pixel_error_px", "pixel error [px]"),
             ("horizontal_error", "horizontal_error_m", "horizontal error [m]"))
            if data.cells_for(fig)]
    if not rows:
        return
    wanted = {}
    for fig, _, _ in rows:
        for c in data.cells_for(fig):
            wanted[c["name"]] = c
    for group, cells in groups_of(wanted.values()).items():
        fig, axes = plt.subplots(len(rows), 1, figsize=(8, 3.2 * len(rows)), sharex=True, squeeze=False)
        for ax, (figname, col, ylabel) in zip(axes[:, 0], rows):
            shown = {c["name"] for c in data.cells_for(figname)}
            for k, c in enumerate(x for x in cells if x["name"] in shown):
                fl = data.flights(c["name"], successful_only=True)
                ms = mean_std(fl, col)
                colour = "C%d" % k
                if ms is None:
                    ax.plot([], [], color=colour, label="%s (no successful flight)" % c["label"])
                    continue
                t, m, s = ms
                ax.plot(t, m, color=colour, label="%s (n=%d)" % (c["label"], len(fl)))
                ax.fill_between(t, m - s, m + s, color=colour, alpha=0.2, linewidth=0)
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        axes[-1, 0].set_xlabel("time [s]")
        axes[0, 0].set_title("%s: mean ± std of successful flights" % (group or data.campaign["name"]))
        fig.tight_layout()
        save(fig, data, "errors_%s.png" % safe(group), quiet)


def plot_distance(data, quiet):
    cells = data.cells_for("distance")
    if not cells:
        return
    groups = groups_of(cells)
    # One line per group (all flights of its cells pooled, Fig. 4.8); with a
    # single group, one line per cell.
    lines = ([(c["label"], [c]) for c in cells] if len(groups) == 1 else list(groups.items()))
    fig, ax = plt.subplots(figsize=(8, 4))
    for k, (label, cs) in enumerate(lines):
        fl = [f for c in cs for f in data.flights(c["name"])]
        ms = mean_std(fl, "distance_m")
        if ms is None:
            continue
        t, m, s = ms
        ax.plot(t, m, color="C%d" % k, label="%s (n=%d)" % (label or "all", len(fl)))
        ax.fill_between(t, m - s, m + s, color="C%d" % k, alpha=0.15, linewidth=0)
    ax.axhline(5.0, color="k", linestyle=":", linewidth=1, label="d_goal 5 m")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("distance carrier-target [m]")
    ax.set_title("%s: distance, mean ± std of all flights" % data.campaign["name"])
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, data, "distance.png", quiet)


def plot_successes(data, quiet):
    cells = data.cells_for("successes")
    if not cells:
        return
    names, rates, lo, hi, labels, thesis = [], [], [], [], [], []
    for c in cells:
        # Flights that ended in error have no result: left out, as in summary.md.
        rs = [r for r in data.results if r["cell"] == c["name"] and r.get("outcome") != "error"]
        k = sum(r["success"] == "1" for r in rs)
        n = len(rs)
        names.append(c["name"])
        rates.append(100.0 * k / n if n else math.nan)
        a, b = wilson(k, n)
        lo.append(100.0 * a)
        hi.append(100.0 * b)
        labels.append("%d/%d" % (k, n))
        thesis.append(thesis_rate(c.get("thesis", {}).get("success", "")))
    x = np.arange(len(names))
    fig, ax = plt.subplots(figsize=(max(6, 0.7 * len(names) + 2), 4.5))
    r = np.array(rates)
    ax.bar(x, r, color="tab:blue", alpha=0.7, label="ours")
    ax.errorbar(x, r, yerr=[np.maximum(r - np.array(lo), 0), np.maximum(np.array(hi) - r, 0)], fmt="none",
                ecolor="k", capsize=3, linewidth=1, label="95 % Wilson")
    for xi, ri, lab in zip(x, r, labels):
        ax.text(xi, (ri if np.isfinite(ri) else 0) + 2, lab, ha="center", va="bottom", fontsize=7)
    marks = {"=": "o", ">=": "^", "<": "v"}
    shown = set()
    for xi, th in zip(x, thesis):
        if th is None:
            continue
        rate, rel = th
        ax.plot(xi, 100 * rate, marks[rel], color="tab:red", markersize=7,
                label=None if rel in shown else "thesis (%s)" % {"=": "exact", ">=": "at least", "<": "below"}[rel])
        shown.add(rel)
    ax.set_xticks(x)
    ax.set_xticklabels(names, rotation=45, ha="right", fontsize=8)
    ax.set_ylim(0, 112)
    ax.set_ylabel("successful flights [%]")
    crit = sorted({c["success"] for c in cells})
    ax.set_title("%s: success (%s)" % (data.campaign["name"], ", ".join(crit)))
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    save(fig, data, "successes.png", quiet)


def plot_success_by_group(data, quiet):
    cells = data.cells_for("success_by_group")
    if not cells:
        return
    groups, labels = [], []
    for c in cells:
        g, l = c.get("group", ""), c.get("label", c["name"])
        if g not in groups:
            groups.append(g)
        if l not in labels:
            labels.append(l)
    stats = {}
    for c in cells:
        rs = [r for r in data.results if r["cell"] == c["name"] and r.get("outcome") != "error"]
        k = sum(r["success"] == "1" for r in rs)
        stats[(c.get("group", ""), c.get("label", c["name"]))] = (k, len(rs))
    width = 0.8 / max(len(labels), 1)
    fig, ax = plt.subplots(figsize=(max(7, 0.25 * len(groups) * max(len(labels), 1) + 2), 5))
    x = np.arange(len(groups))
    for j, lab in enumerate(labels):
        rate, lo, hi = [], [], []
        for g in groups:
            k, n = stats.get((g, lab), (0, 0))
            a, b = wilson(k, n)
            r = 100.0 * k / n if n else math.nan
            rate.append(r)
            lo.append(max(r - 100.0 * a, 0) if n else 0)
            hi.append(max(100.0 * b - r, 0) if n else 0)
        xs = x - 0.4 + width * (j + 0.5)
        ax.bar(xs, rate, width, label=lab, alpha=0.8)
        ax.errorbar(xs, rate, yerr=[lo, hi], fmt="none", ecolor="k", capsize=2, linewidth=0.8)
    ax.set_xticks(x)
    ax.set_xticklabels(groups, rotation=40, ha="right", fontsize=8)
    ax.set_ylim(0, 105)
    ax.set_ylabel("successful flights [%] (95 % Wilson)")
    ax.set_title("%s: success by condition" % data.campaign["name"])
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    save(fig, data, "success_by_group.png", quiet)


def plot_success_surface(data, quiet):
    cells = data.cells_for("success_surface")
    keys = data.campaign.get("key_columns", [])
    if not cells or len(keys) < 3:
        return
    ky, kx = len(keys) - 3, len(keys) - 2  # y, x: the two axes before the last
    def ordered(i):
        out = []
        for c in cells:
            v = c["key_values"][i]
            if v not in out:
                out.append(v)
        return out
    def as_number(v):
        try:
            return float(v)
        except ValueError:
            return None
    rows = ordered(len(keys) - 1)
    row_label = {c["key_values"][-1]: c.get("label", c["key_values"][-1]) for c in cells}
    cols = sorted({tuple(c["key_values"][:ky]) for c in cells}, key=lambda t: [ordered(i).index(t[i]) for i in range(ky)])
    ys, xs = ordered(ky), ordered(kx)
    stats = {}
    for c in cells:
        rs = [r for r in data.results if r["cell"] == c["name"] and r.get("outcome") != "error"]
        stats[tuple(c["key_values"])] = (sum(r["success"] == "1" for r in rs), len(rs))
    fig, axes = plt.subplots(len(rows), len(cols), figsize=(2.2 + 0.55 * len(xs) * len(cols), 0.9 + 0.5 * len(ys) * len(rows)),
                             squeeze=False)
    image = None
    for i, row in enumerate(rows):
        for j, col in enumerate(cols):
            ax = axes[i][j]
            rate = np.full((len(ys), len(xs)), np.nan)
            for a, y in enumerate(ys):
                for b, x in enumerate(xs):
                    k, n = stats.get(col + (y, x, row), (0, 0))
                    if n:
                        rate[a, b] = 100.0 * k / n
                        ax.text(b, a, "%d" % k, ha="center", va="center", fontsize=6,
                                color="k" if rate[a, b] >= 50 else "w")
            image = ax.imshow(rate, origin="lower", vmin=0, vmax=100, cmap="viridis", aspect="auto")
            ax.set_xticks(range(len(xs)))
            ax.set_yticks(range(len(ys)))
            ax.set_xticklabels([x if as_number(x) is None else "%g" % as_number(x) for x in xs], fontsize=6)
            ax.set_yticklabels([y if as_number(y) is None else "%g" % as_number(y) for y in ys], fontsize=6)
            if i == 0:
                ax.set_title(" ".join(col) if col else "", fontsize=8)
            if j == 0:
                ax.set_ylabel("%s\n%s" % (row_label[row], keys[ky].split(".")[-1]), fontsize=7)
            if i == len(rows) - 1:
                ax.set_xlabel(keys[kx].split(".")[-1], fontsize=7)
    n_max = max((n for _, n in stats.values()), default=0)
    fig.suptitle("%s: successes of %d a square (numbers: k)" % (data.campaign["name"], n_max), fontsize=9)
    fig.colorbar(image, ax=axes, shrink=0.6, label="success [%]")
    save(fig, data, "success_surface.png", quiet)


def plot_heatmap(data, quiet):
    cells = data.cells_for("image_heatmap")
    if not cells:
        return
    us, vs = [], []
    for c in cells:
        for f in data.flights(c["name"], successful_only=True):
            ok = np.isfinite(f["u_px"]) & np.isfinite(f["v_px"])
            us.append(f["u_px"][ok])
            vs.append(f["v_px"][ok])
    if not us or sum(len(u) for u in us) == 0:
        return
    u, v = np.concatenate(us), np.concatenate(vs)
    w, h = cells[0].get("image_width_px", 2048), cells[0].get("image_height_px", 1536)
    fig, ax = plt.subplots(figsize=(7, 5.6))
    hist, xe, ye = np.histogram2d(u, v, bins=[64, 48], range=[[-w / 2, w / 2], [-h / 2, h / 2]])
    frac = hist.T / max(1, len(u))
    im = ax.imshow(frac, extent=[-w / 2, w / 2, h / 2, -h / 2], cmap="Greys", aspect="equal",
                   interpolation="nearest")
    fig.colorbar(im, ax=ax, label="fraction of samples")
    # The 5 x 5 grid of the mode switches (SPEC): inner fifth, inner three fifths.
    for f, style in ((0.1, "-"), (0.3, "--")):
        ax.add_patch(plt.Rectangle((-f * w, -f * h), 2 * f * w, 2 * f * h, fill=False, edgecolor="tab:red",
                                   linestyle=style, linewidth=1))
    ax.set_xlim(-w / 2, w / 2)
    ax.set_ylim(h / 2, -h / 2)  # image rows grow downwards
    ax.set_xlabel("u [px] (body +x)")
    ax.set_ylabel("v [px] (body +y)")
    ax.set_title("%s: target on the image (zero tilt)\n%d samples = %.0f min of successful flights"
                 % (data.campaign["name"], len(u), len(u) * DT / 60), fontsize=10)
    fig.tight_layout()
    save(fig, data, "image_heatmap.png", quiet)


def mode_lines(ax, t, y, modes):
    pts = np.column_stack([t, y])
    segs = np.stack([pts[:-1], pts[1:]], axis=1)
    colours = [MODE_COLOURS.get(m, "k") for m in modes[:-1]]
    ok = np.isfinite(segs).all(axis=(1, 2))
    ax.add_collection(LineCollection(segs[ok], colors=[c for c, k in zip(colours, ok) if k], linewidths=1.2))
    ax.autoscale_view()


def mode_legend(ax, used):
    ax.legend(handles=[Line2D([0], [0], color=MODE_COLOURS[m], label=m) for m in MODES if m in used], fontsize=7,
              loc="best")


def plot_modes(data, figure, name, panels, quiet):
    """One column of panels per listed cell; every flight of the cell drawn with mode colours."""
    cells = data.cells_for(figure)
    if not cells:
        return
    fig, axes = plt.subplots(len(panels), len(cells), figsize=(5.5 * len(cells), 3.0 * len(panels) + 0.5),
                             squeeze=False, sharex="col")
    for j, c in enumerate(cells):
        flights = data.flights(c["name"])
        used = set()
        for i, (col, ylabel) in enumerate(panels):
            ax = axes[i, j]
            for f in flights:
                mode_lines(ax, f["t_s"], f[col], f["mode"])
                used.update(f["mode"])
            ax.set_ylabel(ylabel)
            ax.grid(alpha=0.3)
        axes[0, j].set_title("%s (%d flights)" % (c["name"], len(flights)))
        axes[-1, j].set_xlabel("time [s]")
        mode_legend(axes[0, j], used)
    fig.tight_layout()
    save(fig, data, name, quiet)


def main(argv):
    args = [a for a in argv[1:] if a not in ("-q", "--quiet")]
    quiet = len(args) != len(argv) - 1
    if len(args) != 1 or args[0] in ("-h", "--help"):
        sys.stderr.write(__doc__)
        return 2
    data = Data(args[0])
    if not data.results:
        fail("%s: results.csv has no flights" % args[0])
    plot_errors(data, quiet)
    plot_distance(data, quiet)
    plot_successes(data, quiet)
    plot_heatmap(data, quiet)
    plot_success_by_group(data, quiet)
    plot_success_surface(data, quiet)
    plot_modes(data, "altitude_modes", "altitude_modes.png", [("altitude_m", "altitude above terrain [m]")], quiet)
    plot_modes(data, "recover_u", "recover_u.png",
               [("u_px", "u [px] (zero tilt)"), ("horizontal_error_m", "horizontal distance [m]")], quiet)
    plot_modes(data, "recover_distance", "recover_distance.png", [("distance_m", "distance [m]")], quiet)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
