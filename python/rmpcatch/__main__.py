"""``python3 -m rmpcatch run|campaign ...``: the CLI's two flying commands inside Python.

The route for scenarios and campaigns with ``pilot.kind: python`` (a pilot
given by its import path, ``pilot.python: module:Class``), which the rmpcatch
executable refuses because it hosts no Python interpreter (docs/PYTHON.md
"Python pilots in campaigns"). The options are the CLI's own subset; the work is
rmpcatch.run / rmpcatch.campaign, so the folders are the same as the CLI's.
"""

import argparse
import sys

import rmpcatch
from rmpcatch import _core


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m rmpcatch",
                                description="rmpcatch run / campaign inside Python (Python pilots: docs/PYTHON.md)")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="Fly one scenario (as rmpcatch run)")
    r.add_argument("scenario", nargs="?", default=None, help="Scenario YAML (default: the embedded demo)")
    r.add_argument("--seed", type=int, default=None, help="Flight seed (default scenario.seed)")
    r.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="Override a key (repeatable)")
    r.add_argument("--out", default=None, help="Folder for summary.json and log.csv (default: write nothing)")
    r.add_argument("-q", "--quiet", action="store_true", help="Print nothing on success")
    c = sub.add_parser("campaign", help="Fly a campaign (as rmpcatch campaign)")
    c.add_argument("campaign", help="Campaign YAML")
    c.add_argument("--out", default=None, help="Results folder (default renders/campaign-<name>/)")
    c.add_argument("-j", "--jobs", type=int, default=1, help="Worker processes (forks of this interpreter)")
    c.add_argument("--resume", action="store_true", help="Continue a results folder")
    c.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                   help="Override a key in every cell (repeatable)")
    c.add_argument("-q", "--quiet", action="store_true", help="No final line")
    c.add_argument("--no-plots", action="store_true", help="Do not run scripts/plots.py at the end")
    return p


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        if args.command == "run":
            sets = list(args.sets)
            if args.seed is not None:
                sets.append(f"scenario.seed={_core.seed(args.seed, '--seed')}")
            summary, _ = _core.run(args.scenario, sets, args.out, None)
            if not args.quiet:
                print(f"{summary['scenario']}: {summary['outcome']} after {summary['sim_time_s']:.2f} s"
                      + (f" -> {args.out}" if args.out else ""))
            return 0
        if not 1 <= args.jobs <= 256:
            raise rmpcatch.ConfigError(f"--jobs: must be in [1, 256], got {args.jobs}")
        r = _core.campaign(args.campaign, args.out, args.jobs, list(args.sets), args.resume, None,
                           not args.no_plots, 0.5)
    except (rmpcatch.ConfigError, RuntimeError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if not args.quiet:
        print(f"campaign {r['name']}: {r['done']} flights flown, {r['successes']} successes, {r['failed']} in error"
              f" -> {r['out']}")
    if r["failed"]:
        print(f"error: {r['failed']} flights ended in error (first: {r['first_error']}); --resume flies them again",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
