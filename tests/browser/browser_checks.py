"""What the browser tests share (tests/browser/test_report_*.py): the check
tally and the headless Chromium command line. Debian's /usr/bin/python3."""
import os
import re
import shutil
import subprocess
import sys

FAILURES = []


def check(ok, what):
    """Prints ok/FAIL with what was checked and keeps the failures for the exit code."""
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        FAILURES.append(what)


def chromium_or_skip(tmp, *extra):
    """The headless Chromium command line (its profile under tmp, plus extra flags);
    exits 77 (ctest's skip) when chromium is not installed, or 1 when checks already failed."""
    chromium = shutil.which("chromium")
    if not chromium:
        print("SKIP: chromium is not installed (scripts/setup.sh installs the Debian package chromium); "
              "the browser checks did not run")
        sys.exit(1 if FAILURES else 77)
    return [chromium, "--headless", "--disable-gpu", "--no-sandbox", "--enable-unsafe-swiftshader",
            "--hide-scrollbars", "--no-first-run", "--user-data-dir=" + os.path.join(tmp, "profile"),
            "--enable-logging=stderr", "--v=0", *extra]


def run_browser(base, url, *extra, timeout=60):
    """Runs Chromium on url and checks its log for console errors."""
    r = subprocess.run(base + list(extra) + [url], capture_output=True, text=True, timeout=timeout)
    console = [l for l in r.stderr.splitlines() if "CONSOLE" in l and re.search(r"error|uncaught", l, re.I)]
    check(not console, url + ": no console errors " + " | ".join(console)[:500])
    return r


def finish():
    print("%d failures" % len(FAILURES))
    sys.exit(1 if FAILURES else 0)
