#!/usr/bin/python3
"""Write a campaign over recorded flights with the development set's protocol.

The protocol of config/campaigns/recorded_ambush.yaml (issue 23; docs/CAMPAIGNS.md
"Your own recordings"): each recording is flown from a start every --every-s
seconds along it while at least --min-remaining-s of it remain, at every height
of --heights metres above the carrier, turned by the template's yaws, by the
template's pilots with the template's settings. This script keeps the
template's text down to its `cells:` (settings, axes, comments), sets its
`name` and `seed`, points its `scenario` at the same file from where the new
campaign is written, and writes one cell per recording, start and height:

    /usr/bin/python3 scripts/recorded_campaign.py --seed 31337 --out my_eval.yaml \\
        hall_a=/data/flights/a.csv /data/flights/b.csv
    build/rmpcatch campaign my_eval.yaml --jobs 2

A recording is LABEL=FILE or FILE (label: the file's name without .csv, as a
lower-case identifier). Its CSV needs a header with the time and position
columns (--columns; default the loader's timestamp,tx,ty,tz), in seconds and
metres. Bad input is a one-line error naming the file (and line) and exit 2;
an existing --out is never overwritten. Uses only Python's standard library
(Debian's /usr/bin/python3).
"""

import argparse
import csv
import math
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TEMPLATE = os.path.join(os.path.dirname(HERE), "config", "campaigns", "recorded_ambush.yaml")


class InputError(Exception):
    pass


def read_recording(path, columns):
    """(duration in s, mean speed in m/s) of a recording: time span and path length over it."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}")
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise InputError(f"{path}: empty file (a header with {','.join(columns)} is needed)")
        header = [h.strip() for h in header]
        missing = [c for c in columns if c not in header]
        if missing:
            raise InputError(f"{path}: line 1: missing column(s) {','.join(missing)} (header: {','.join(header)})")
        idx = [header.index(c) for c in columns]
        samples = []
        for line, row in enumerate(reader, start=2):
            if not row or all(not x.strip() for x in row):
                continue
            try:
                values = [float(row[i]) for i in idx]
            except (ValueError, IndexError):
                raise InputError(f"{path}: line {line}: {','.join(columns)} must be numbers")
            if not all(math.isfinite(v) for v in values):
                raise InputError(f"{path}: line {line}: a value is not finite")
            if samples and values[0] <= samples[-1][0]:
                raise InputError(f"{path}: line {line}: time {values[0]} does not increase")
            samples.append(values)
    if len(samples) < 2:
        raise InputError(f"{path}: {len(samples)} sample(s), at least 2 needed")
    duration = samples[-1][0] - samples[0][0]
    length = sum(math.dist(a[1:], b[1:]) for a, b in zip(samples, samples[1:]))
    return duration, length / duration


def starts(duration, every_s, min_remaining_s):
    """Start offsets 0, every_s, ... while at least min_remaining_s of the recording remain."""
    out, k = [], 0
    while duration - k * every_s >= min_remaining_s - 1e-9:
        out.append(k * every_s)
        k += 1
    return out


def number(x):
    """A YAML number as the committed campaigns write it: 6.0, 2.0, 5.6."""
    return repr(float(x))


def cells(recordings, every_s, min_remaining_s, heights):
    lines = []
    for label, path, duration, speed in recordings:
        offsets = starts(duration, every_s, min_remaining_s)
        if not offsets:
            raise InputError(f"{path}: {duration:.2f} s long, shorter than --min-remaining-s {min_remaining_s}")
        width = max(2, len(str(int(offsets[-1]))))
        for t in offsets:
            for h in heights:
                name = f"{label}_t{int(t):0{width}d}_h{h:g}"
                lines.append(
                    f"  - {{name: {name}, set: {{target.recorded.file: {path}, target.speed_mps: {number(round(speed, 1))}, "
                    f"target.recorded.time_offset_s: {number(t)}, target.distance_min_m: {number(h)}, "
                    f"target.distance_max_m: {number(h)}}}}}")
    return lines


def read_template(template):
    """The template's lines before its cells' entries (to `cells:`) and after them (its next top-level keys)."""
    try:
        lines = open(template).read().splitlines()
    except OSError as e:
        raise InputError(f"{template}: cannot read: {e.strerror}")
    try:
        end = lines.index("cells:")
    except ValueError:
        raise InputError(f"{template}: no top-level 'cells:' line (a campaign with explicit cells is needed)")
    tail = next((i for i in range(end + 1, len(lines)) if re.match(r"^[a-z_]+:", lines[i])), len(lines))
    while tail > end + 1 and lines[tail - 1].startswith("#"):
        tail -= 1  # the comments above the next key are its own
    return lines[: end + 1], lines[tail:]


def header_of(template, lines, name, seed, out_dir, command, description):
    """The template's head with name, seed, description and scenario set for a campaign written in `out_dir`."""
    out, seen = [f"# Written by: {command}", f"# (the protocol and settings of {os.path.basename(template)}; its comments follow)"], set()
    skipping = False
    for line in lines:
        key = line.split(":", 1)[0] if re.match(r"^[a-z_]+:", line) else None
        if skipping and key is None and (line.startswith(" ") or not line.strip()):
            continue  # the template's own description, folded over indented lines
        skipping = False
        if key == "description":
            line, skipping = f"description: >-\n  {description}", True
        elif key == "name":
            line = f"name: {name}"
        elif key == "seed":
            line = f"seed: {seed}"
        elif key == "scenario":
            rel = line.split(":", 1)[1].strip()
            scen = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(template)), rel))
            if not os.path.isfile(scen):
                raise InputError(f"{template}: scenario: {rel}: no such file")
            rel = os.path.relpath(scen, out_dir)
            line = f"scenario: {rel if not rel.startswith(os.path.join('..', '..', '..')) else scen}"
        seen.add(key)
        out.append(line)
    for key in ("name", "seed", "scenario"):
        if key not in seen:
            raise InputError(f"{template}: no top-level '{key}:' line")
    return out


def plots_for(tail, body):
    """The template's lines after its cells, its plot patterns' start and height made the first ones written.

    A pattern such as "*_t10_*_yaw0_*" or "*_t00_h6_yaw0_*" names a start and a
    height of the template's recordings, which other recordings may not have
    (and a pattern that matches no cell is a campaign error).
    """
    names = [re.match(r"  - \{name: ([a-z0-9_]+),", x).group(1) + "_" for x in body]
    first = re.match(r"[a-z0-9_]+?_(t\d+)_(h[0-9.]+)_", names[0])

    def fix(token, new):  # a start or height no cell has becomes the first one
        return token.group(0) if any(token.group(0) in n for n in names) else f"_{new}_"

    out = []
    for line in tail:
        line = re.sub(r"_t\d+_", lambda t: fix(t, first.group(1)), line)
        line = re.sub(r"_h[0-9.]+_", lambda t: fix(t, first.group(2)), line)
        lst = re.search(r"\[(.*)\]", line)
        if lst and lst.group(1).startswith('"'):
            items = list(dict.fromkeys(re.findall(r'"[^"]*"', lst.group(1))))
            line = line[: lst.start()] + "[" + ", ".join(items) + "]" + line[lst.end():]
        out.append(line)
    return out


def parse_recording(arg):
    label, sep, path = arg.partition("=")
    if not sep:
        path = arg
        label = re.sub(r"[^a-z0-9_]", "_", os.path.splitext(os.path.basename(arg))[0].lower())
    if not re.fullmatch(r"[a-z][a-z0-9_]*", label):
        raise InputError(f"{arg}: label '{label}' must be a lower-case identifier (letters, digits, _)")
    return label, path


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recordings", nargs="+", metavar="[LABEL=]FILE", help="recorded flights (CSV)")
    ap.add_argument("--seed", type=int, required=True, help="the campaign seed: choose a fresh one before flying")
    ap.add_argument("--out", required=True, help="the campaign file to write (never overwritten)")
    ap.add_argument("--name", default=None, help="campaign name (default: the output file's name)")
    ap.add_argument("--template", default=DEFAULT_TEMPLATE, help="campaign whose settings and axes to use")
    ap.add_argument("--columns", default="timestamp,tx,ty,tz", help="time and x, y, z column names")
    ap.add_argument("--every-s", type=float, default=2.0, help="spacing of the starts along a recording, s")
    ap.add_argument("--min-remaining-s", type=float, default=8.0, help="a start leaves at least this much, s")
    ap.add_argument("--heights", type=float, nargs="+", default=[6.0, 10.0], help="start heights above the carrier, m")
    a = ap.parse_args(argv)
    try:
        if not 0 <= a.seed < 2**64:
            raise InputError(f"--seed: must be in [0, 2^64), got {a.seed}")
        if not (a.every_s > 0 and math.isfinite(a.every_s)):
            raise InputError(f"--every-s: must be > 0, got {a.every_s}")
        if not (a.min_remaining_s > 0 and math.isfinite(a.min_remaining_s)):
            raise InputError(f"--min-remaining-s: must be > 0, got {a.min_remaining_s}")
        if any(not (0 <= h <= 100) for h in a.heights):
            raise InputError(f"--heights: each must be in [0, 100] m, got {a.heights}")
        columns = [c.strip() for c in a.columns.split(",")]
        if len(columns) != 4 or not all(columns):
            raise InputError(f"--columns: four names (time, x, y, z), got '{a.columns}'")
        if os.path.exists(a.out):
            raise InputError(f"{a.out}: exists; give a new file (an existing campaign is never overwritten)")
        name = a.name or re.sub(r"[^A-Za-z0-9_]", "_", os.path.splitext(os.path.basename(a.out))[0])
        recs, labels = [], set()
        for arg in a.recordings:
            label, path = parse_recording(arg)
            if label in labels:
                raise InputError(f"{arg}: label '{label}' given twice")
            labels.add(label)
            recs.append((label, path, *read_recording(path, columns)))
        out_dir = os.path.dirname(os.path.abspath(a.out))
        command = "/usr/bin/python3 scripts/recorded_campaign.py " + " ".join(argv)
        head, tail = read_template(a.template)
        description = (f"{os.path.basename(a.template)}'s pilots, yaws and settings on {len(recs)} recorded "
                       f"flight(s) ({', '.join(r[0] for r in recs)}), each started every {a.every_s:g} s along it "
                       f"while {a.min_remaining_s:g} s remain, at {' and '.join(f'{h:g}' for h in a.heights)} m "
                       f"above the carrier; success as there (written by scripts/recorded_campaign.py).")
        text = header_of(a.template, head, name, a.seed, out_dir, command, description)
        body = cells(recs, a.every_s, a.min_remaining_s, a.heights)
        text += body + plots_for(tail, body)
    except InputError as e:
        print(f"recorded_campaign: {e}", file=sys.stderr)
        return 2
    tmp = f"{a.out}.{os.getpid()}.part"
    with open(tmp, "w") as f:
        f.write("\n".join(text) + "\n")
    try:
        os.link(tmp, a.out)  # whole or not at all, and never over a file written meanwhile
    except FileExistsError:
        print(f"recorded_campaign: {a.out}: exists; give a new file (an existing campaign is never overwritten)",
              file=sys.stderr)
        return 2
    finally:
        os.unlink(tmp)
    print(f"{a.out}: {len(body)} cells from {len(recs)} recording(s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
