#!/usr/bin/python3
"""The HTML report (rmpcatch report --html) in a real browser: headless Chromium
loads the index and flight pages from disk (file://, no network) and the test
checks the DOM it rendered (no page errors, the flight table's rows, the plots'
series) and screenshots (the 3D view is not blank, and scrubbing changes it).

Also the report's bad input (one line, exit 2, nothing written). Registered in
ctest (CMakeLists.txt, test `browser_report`); skipped (exit 77) only when
chromium is not installed (scripts/setup.sh installs it).

usage: test_report_browser.py RMPCATCH_EXE SOURCE_DIR
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

EXE, SRC = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser_checks import check, chromium_or_skip, finish, run_browser  # noqa: E402


def rmp(*args, expect=0):
    r = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=120, cwd=SRC)
    if r.returncode != expect:
        print(r.stdout, r.stderr)
    check(r.returncode == expect, "rmpcatch " + " ".join(args) + " exits " + str(expect))
    return r


tmp = tempfile.mkdtemp(prefix="rmpcatch-browser-")
try:
    # --- the data: a small campaign (its report is written at its end), one run, one committed campaign.
    camp = os.path.join(tmp, "smoke")
    rmp("campaign", "config/campaigns/smoke.yaml", "--out", camp, "--jobs", "2", "--no-plots", "-q")
    check(os.path.isfile(os.path.join(camp, "report", "index.html")), "the campaign wrote report/index.html at its end")
    run = os.path.join(tmp, "run")
    rmp("run", "config/scenarios/catch_linear_2ms.yaml", "--set", "pilot.kind=interceptor", "--set",
        "detector.kind=analytic", "--set", "decoys.count=2", "--out", run, "-q")
    check(os.path.isfile(os.path.join(run, "replay.csv")), "the run wrote replay.csv beside log.csv")
    committed = os.path.join(SRC, "docs", "results", "thesis_catch")
    site = os.path.join(tmp, "site")
    # --replay-failures 0: the committed folder's failures are not flown again into docs/results (replays are tested below).
    r = rmp("report", camp, committed, run, "--html", site, "--replay-failures", "0")
    check(re.search(r"2 campaigns, 80 flights in the tables, 5 flight pages, 1 with a 3D replay", r.stdout) is not None,
          "report line counts campaigns, rows and pages: " + r.stdout.strip())
    check(os.path.isfile(os.path.join(site, "vendor", "three.min.js")) and
          os.path.isfile(os.path.join(site, "vendor", "three-LICENSE.txt")), "three.js and its licence beside the pages")
    # A second report replaces the first whole (it is ours), here named with a trailing slash.
    with open(os.path.join(site, "stale.txt"), "w") as f:
        f.write("from an earlier report")
    rmp("report", camp, committed, run, "--html", site + "/", "--replay-failures", "0")
    check(sorted(os.listdir(tmp)) == sorted(["smoke", "run", "site"]) and not os.path.exists(os.path.join(site, "stale.txt"))
          and os.path.isfile(os.path.join(site, "index.html")), "a second report replaces the first whole, nothing left beside it")

    # --- bad input: one line naming the file, exit 2, nothing written.
    r = rmp("report", os.path.join(SRC, "config"), "--html", os.path.join(tmp, "bad1"), expect=2)
    check(len(r.stderr.strip().splitlines()) == 1 and "not a campaign results folder" in r.stderr and
          not os.path.exists(os.path.join(tmp, "bad1")), "a folder that is neither: one line, nothing written")
    trunc = os.path.join(tmp, "trunc")
    shutil.copytree(run, trunc)
    with open(os.path.join(trunc, "log.csv"), "rb+") as f:
        f.truncate(os.path.getsize(os.path.join(trunc, "log.csv")) - 7)
    r = rmp("report", trunc, "--html", os.path.join(tmp, "bad2"), expect=2)
    check(len(r.stderr.strip().splitlines()) == 1 and "log.csv" in r.stderr and "truncated" in r.stderr and
          not os.path.exists(os.path.join(tmp, "bad2")), "a truncated log.csv: one line naming it")
    r = rmp("report", camp, "--html", camp, expect=2)
    check("not an HTML report folder" in r.stderr and os.path.isfile(os.path.join(camp, "results.csv")),
          "the report refuses to write into a folder that is not a report (the campaign folder)")

    # --- a campaign flight's replay: flown again, it reproduces its row; a row it does not is one line, no folder.
    r = rmp("replay", camp, "--flight", "random.1")
    check("row reproduced" in r.stdout and os.path.isfile(os.path.join(camp, "replays", "random.1", "log.csv")) and
          os.path.isfile(os.path.join(camp, "replays", "random.1", "replay.csv")), "rmpcatch replay: random.1 reproduced into DIR/replays")
    r = rmp("replay", camp, "--flight", "random.1")
    check("there already" in r.stdout, "a second replay of the same flight reuses it")
    bad = os.path.join(tmp, "smoke_changed")
    shutil.copytree(camp, bad, ignore=shutil.ignore_patterns("replays", "report", ".rmpcatch.lock"))
    with open(os.path.join(bad, "results.csv")) as f:
        lines = f.read().split("\n")
    hdr = lines[0].split(",")
    md = hdr.index("mean_distance_m")
    for i, l in enumerate(lines[1:], 1):
        fl = l.split(",")
        if len(fl) == len(hdr) and fl[0] == "linear" and fl[1] == "0":
            fl[md] = "1234.5"
            lines[i] = ",".join(fl)
    with open(os.path.join(bad, "results.csv"), "w") as f:
        f.write("\n".join(lines))
    r = rmp("replay", bad, "--flight", "linear.0", expect=1)
    check(len(r.stderr.strip().splitlines()) == 1 and "does not reproduce" in r.stderr and "mean_distance_m" in r.stderr and
          not os.path.exists(os.path.join(bad, "replays", "linear.0")), "a row the flight does not reproduce: one line, no replay folder")
    r = rmp("replay", camp, "--flight", "linear", expect=2)
    check(len(r.stderr.strip().splitlines()) == 1 and "CELL.INDEX" in r.stderr, "a flight id that is not CELL.INDEX: one line, exit 2")
    site2 = os.path.join(tmp, "site2")
    r = rmp("report", camp, "--html", site2, "--replay-successes", "1")
    check("2 with a 3D replay (1 flown again" in r.stdout, "report --replay-successes 1 flies one more flight: " + r.stdout.strip())
    r = rmp("config", "config/scenarios/hover.yaml", "--set", "replay.hidden_layers=[bogus]", expect=2)
    check(len(r.stderr.strip().splitlines()) == 1 and "replay.hidden_layers" in r.stderr and "allowed" in r.stderr,
          "replay.hidden_layers with an unknown layer: one line naming the key and what is allowed")
    # --- terrain and the target's attitude: a flight over the hill, a recorded target with quaternions.
    mtn = os.path.join(tmp, "mountain")
    rmp("run", "config/scenarios/mountain.yaml", "--set", "detector.kind=analytic", "--set", "scenario.duration_s=3", "--out", mtn, "-q")
    check(os.path.isfile(os.path.join(mtn, "terrain.json")), "a flight over terrain writes terrain.json")
    rec = os.path.join(tmp, "recorded")
    rmp("run", "config/scenarios/catch_stationary.yaml", "--set", "pilot.kind=interceptor", "--set", "target.path=recorded",
        "--set", "target.recorded.file=data/trajectories/uzh_fpv_indoor_forward_5.csv", "--set",
        "target.recorded.attitude_frame=rdf", "--set", "detector.kind=analytic", "--set", "scenario.duration_s=3", "--out", rec, "-q")
    with open(os.path.join(rec, "replay.csv")) as f:
        rrows = list(csv.DictReader(f))
    tilted = [r_ for r_ in rrows if abs(float(r_["target_qw"])) < 0.99]
    check(len(rrows) > 10 and len(tilted) > len(rrows) // 2, "replay.csv has the recorded target's attitude (%d of %d samples tilted)" % (len(tilted), len(rrows)))
    site3 = os.path.join(tmp, "site3")
    rmp("report", mtn, rec, "--html", site3)

    base = chromium_or_skip(tmp)

    def browse(url, *extra):
        return run_browser(base, url, *extra)

    SIZE = "--window-size=1400,1000"

    def dom(url, png=None):
        """The DOM after rendering (and a screenshot into png, in the same browser run)."""
        extra = ["--virtual-time-budget=2000", "--dump-dom", SIZE] + (["--screenshot=" + png] if png else [])
        d = browse(url, *extra).stdout
        check('data-ready="1"' in d, url + ": rendered (body data-ready)")
        m = re.search(r'<pre id="errors"[^>]*>(.*?)</pre>', d, re.S)
        check(m is not None and m.group(1).strip() == "", url + ": no page errors " + (m.group(1)[:300] if m else "(no errors element)"))
        return d

    def image(png):
        import matplotlib.image
        return matplotlib.image.imread(png)

    def table_attrs(d, cls, campaign):
        """The flight table's data-* attributes (shown, matching, page, pages) and its tbody."""
        m = re.search(r'<table class="%s" data-campaign="%s"([^>]*)>(.*?)</table>' % (cls, campaign), d, re.S)
        if not m:
            return {}, ""
        return dict(re.findall(r'data-([a-z]+)="([^"]*)"', m.group(1))), m.group(2).split("<tbody>", 1)[1]

    def table_rows(d, cls, campaign):
        a, body = table_attrs(d, cls, campaign)
        if "shown" not in a:
            return None, None
        return int(a["shown"]), body.count("<tr")

    # --- index: both campaigns, every flight in the tables, one speed curve per path with >= 2 speeds.
    index = "file://" + os.path.join(site, "index.html")
    d = dom(index)
    shown, rows = table_rows(d, "flights", "smoke")
    check(shown == 4 and rows == 4, "smoke: 4 flight rows (shown %s, rows %s)" % (shown, rows))
    with open(os.path.join(committed, "results.csv")) as f:
        n_committed = sum(1 for _ in f) - 1
    shown, rows = table_rows(d, "flights", "thesis_catch")
    check(shown == n_committed and rows == n_committed, "thesis_catch: %d flight rows (shown %s, rows %s)" % (n_committed, shown, rows))
    cj = json.load(open(os.path.join(committed, "campaign.json")))["campaign"]
    kp, ks = cj["key_columns"].index("target.path"), cj["key_columns"].index("target.speed_mps")
    speeds = {}
    for c in cj["cells"]:
        speeds.setdefault(c["key_values"][kp], set()).add(c["key_values"][ks])
    panels = sum(1 for s in speeds.values() if len(s) >= 2)
    curves = re.findall(r'<div class="plot speed-curve">(.*?)</svg>', d, re.S)
    check(len(curves) == panels and panels > 0, "thesis_catch: %d speed-curve panels (found %d)" % (panels, len(curves)))
    # One pilot (no pilot.kind column): one line and one dot per speed in each panel.
    for path, panel in zip([p for p, s in speeds.items() if len(s) >= 2], curves):
        check(panel.count('class="series"') == 1 and panel.count('class="series-point"') == len(speeds[path]),
              "speed curve %s: 1 series, %d points" % (path, len(speeds[path])))
    check('href="flight.html#c0/linear.0"' in d, "smoke's rows link to their flight pages")

    # --- the 4 000 flights of docs/results/interceptor: pages of 500 rows, every row reachable; sorting
    # and filtering act on all rows. (--replay-failures 0: nothing is flown into docs/results.)
    big = os.path.join(SRC, "docs", "results", "interceptor")
    site4 = os.path.join(tmp, "site4")
    rmp("report", big, "--html", site4, "--replay-failures", "0")
    with open(os.path.join(big, "results.csv")) as f:
        big_rows = list(csv.DictReader(f))
    idx4 = "file://" + os.path.join(site4, "index.html")
    d = dom(idx4)
    a, body = table_attrs(d, "flights", "interceptor")
    rm = re.search(r'data-render-ms="(\d+)"', d)
    print("interceptor index rendered in %s ms (data-render-ms)" % (rm.group(1) if rm else "?"))
    check(a.get("matching") == str(len(big_rows)) and a.get("shown") == "500" and body.count("<tr") == 500 and
          a.get("pages") == str((len(big_rows) + 499) // 500),
          "interceptor: all %d rows in the table, 500 drawn a page (%s)" % (len(big_rows), a))
    first = re.compile(r'<tr[^>]*><td class="l">(?:<a [^>]*>)?([^<]+)(?:</a>)?</td><td>([^<]+)</td>')

    def first_row(body):
        m_ = first.search(body)
        return (m_.group(1), m_.group(2)) if m_ else None
    d = dom(idx4 + "#flights-0&page=5")
    a, body = table_attrs(d, "flights", "interceptor")
    want = (big_rows[2000]["cell"], big_rows[2000]["index"])
    check(a.get("page") == "5" and first_row(body) == want,
          "page 5 starts at results.csv's row 2001 %s (found %s, %s)" % (want, first_row(body), a))
    d = dom(idx4 + "#flights-0&page=%d" % ((len(big_rows) + 499) // 500))
    a, body = table_attrs(d, "flights", "interceptor")
    last = (big_rows[-1]["cell"], big_rows[-1]["index"])
    check(("<td class=\"l\">%s</td><td>%s</td>" % last) in body and int(a.get("shown", 0)) == len(big_rows) - 500 * (int(a.get("pages", 1)) - 1),
          "the last page holds the last row %s" % (last,))
    by = {(r_["cell"], r_["index"]): float(r_["mean_distance_m"]) for r_ in big_rows if r_["mean_distance_m"] not in ("", "nan")}
    ranked = sorted(by.values())
    d = dom(idx4 + "#flights-0&sort=mean_distance_m&page=3")
    a, body = table_attrs(d, "flights", "interceptor")
    fr = first_row(body)
    check(fr in by and abs(by[fr] - ranked[1000]) < 1e-9,
          "sorted by mean_distance_m over all rows, page 3 starts with the 1001st smallest (%s: %s, want %s)" %
          (fr, by.get(fr), ranked[1000]))
    n_lost = sum(1 for r_ in big_rows if r_["outcome"] == "lost")
    d = dom(idx4 + "#flights-0&outcome=lost")
    a, body = table_attrs(d, "flights", "interceptor")
    check(n_lost > 0 and a.get("matching") == str(n_lost) and body.count("<tr") == min(500, n_lost),
          "filtered to outcome lost: %d rows over all pages (%s)" % (n_lost, a))

    # --- a campaign flight's page (series): four plots, each with its series.
    d = dom("file://" + os.path.join(site, "flight.html") + "#c0/linear.0")
    check(d.count('class="plot"') == 4 and d.count('class="series"') == 6, "series page: 4 plots, 6 series (found %d, %d)" %
          (d.count('class="plot"'), d.count('class="series"')))

    # --- the run's page: 3D replay and time plots; the canvas is not blank and scrubbing changes it.
    flight = "file://" + os.path.join(site, "flight.html")
    d = dom(flight + "#r0@1", os.path.join(tmp, "t1.png"))
    check("<canvas" in d, "flight page has the 3D canvas")
    check('data-frame="' in d, "flight page shows a frame")
    m = re.search(r'data-canvas-rect="(\d+),(\d+),(\d+),(\d+)"', d)
    check(m is not None, "flight page reports where its canvas is")
    if m:
        x, y, w, h = map(int, m.groups())
        browse(flight + "#r0@4.5", "--virtual-time-budget=2000", SIZE, "--screenshot=" + os.path.join(tmp, "t4.png"))
        a = image(os.path.join(tmp, "t1.png"))[y:y + h, x:x + w, :3]
        b = image(os.path.join(tmp, "t4.png"))[y:y + h, x:x + w, :3]
        var = float(a.var())
        check(a.shape[0] == h and a.shape[1] == w, "screenshot holds the canvas")
        check(var > 0.002, "3D view is not blank (pixel variance %.4f > 0.002)" % var)
        diff = float(abs(a - b).mean())
        check(diff > 0.002, "scrubbing from 1 s to 4.5 s changes the frame (mean difference %.4f)" % diff)

        # --- replay extras (replay.csv): every layer is drawn, and each one's pixels are its colour:
        # the same frame with the layer hidden differs where the layer was, and there the
        # shown frame has the layer's hue (frustum gold, plan violet, covariance green).
        lm = re.search(r'data-layers="([^"]*)"', d)
        layers = lm.group(1).split(",") if lm else []
        check(set(["trails", "estimate", "frustum", "plan", "covariance", "decoys"]) <= set(layers),
              "the replay draws trails, estimate, frustum, plan, covariance and decoys (%s)" % ",".join(layers))
        check("2 decoys" in d, "the layer list names the 2 decoys")
        # One more screenshot at 1 s with the three hidden; the pixels that change are the
        # layers', and each layer's share has its hue in the shown frame (t1.png).
        browse(flight + "#r0@1!hide=frustum,plan,covariance", "--virtual-time-budget=2000", SIZE,
               "--screenshot=" + os.path.join(tmp, "t1_bare.png"))
        c = image(os.path.join(tmp, "t1_bare.png"))[y:y + h, x:x + w, :3]
        changed = abs(a - c).max(axis=2) > 0.05
        px = a[changed]
        r_, g_, b_ = px[:, 0], px[:, 1], px[:, 2]
        counts = {"frustum (gold)": int(((r_ - b_ > 0.1) & (g_ - b_ > 0.05)).sum()),
                  "plan (violet)": int(((b_ - g_ > 0.3) & (r_ < b_)).sum())}
        least = {"frustum (gold)": 1000, "plan (violet)": 100}
        for k_, n_ in counts.items():
            check(n_ >= least[k_], "at 1 s the %s layer owns %d changed pixels (>= %d)" % (k_, n_, least[k_]))

        # The covariance ellipsoid, in the close-up on the estimate: the pixels it changes are where the
        # page projects it (the convex hull of its projected surface: data-cov-area, data-cov-bbox), as many
        # as that area, and green.
        dc = dom(flight + "#r0@1!hide=frustum,plan;view=estimate", os.path.join(tmp, "cov.png"))
        am = re.search(r'data-cov-area="([-\d.]+)"', dc)
        bm = re.search(r'data-cov-bbox="([-\d.,]+)"', dc)
        browse(flight + "#r0@1!hide=frustum,plan,covariance;view=estimate", "--virtual-time-budget=2000", SIZE,
               "--screenshot=" + os.path.join(tmp, "cov_bare.png"))
        check(am is not None and bm is not None, "the page reports where the covariance ellipsoid is")
        if am and bm:
            area = float(am.group(1))
            x0, y0, x1, y1 = map(float, bm.group(1).split(","))
            e = image(os.path.join(tmp, "cov.png"))[y:y + h, x:x + w, :3]
            f_ = image(os.path.join(tmp, "cov_bare.png"))[y:y + h, x:x + w, :3]
            ch = abs(e - f_).max(axis=2) > 0.03
            ys_, xs_ = ch.nonzero()
            n_ch = int(ch.sum())
            check(area >= 500, "the close-up shows the ellipsoid large (projected area %.0f px >= 500)" % area)
            check(0.75 * area <= n_ch <= 1.3 * area,
                  "the covariance layer changes %d pixels, its projected area is %.0f px (within 0.75-1.3x)" % (n_ch, area))
            if n_ch:
                inside = ((xs_ >= x0 - 3) & (xs_ <= x1 + 3) & (ys_ >= y0 - 3) & (ys_ <= y1 + 3)).mean()
                check(inside >= 0.97, "%.1f %% of them inside its projected box (%.0f,%.0f)-(%.0f,%.0f) (>= 97 %%)" % (100 * inside, x0, y0, x1, y1))
                spans = (xs_.min() - x0, xs_.max() - x1, ys_.min() - y0, ys_.max() - y1)
                check(max(abs(v) for v in spans) <= 4, "the changed pixels span the projected box to 4 px (%s)" % (spans,))
                px_ = e[ch]
                green = float(((px_[:, 1] > px_[:, 0]) & (px_[:, 1] >= px_[:, 2] - 0.02)).mean())
                check(green >= 0.9, "%.0f %% of them green (the ellipsoid's colour, >= 90 %%)" % (100 * green))

    # --- a campaign's flight table: every row reaches its replay (a link) or shows the command that makes it.
    d = dom("file://" + os.path.join(site2, "index.html"))
    links = re.findall(r'<a href="flight.html#c0/([^"]+)" class="replay-link">', d)
    cmds = re.findall(r'<code class="replay-command">([^<]*)</code>', d)
    check(sorted(links) == ["linear.0", "random.1"] and len(cmds) == 2 and all(re.match(r"rmpcatch replay \S+ --flight (linear|random)\.\d$", c_) for c_ in cmds),
          "smoke: 2 rows link to their 3D replay, 2 show their replay command (%s; %s)" % (links, cmds))
    d = dom("file://" + os.path.join(site, "index.html"))
    check(len(re.findall(r'<code class="replay-command">', d)) >= 1 and 'class="replay-command">rmpcatch replay docs/results/thesis_catch --flight ' in d,
          "the committed campaign's rows show the command that makes their replay")
    d = dom("file://" + os.path.join(site2, "flight.html") + "#c0/random.1@1")
    check("<canvas" in d and 'id="replay-note"' in d and "reproduces its results.csv row" in d,
          "a campaign flight's replay page: the 3D view and the note that it reproduces its row")
    # Terrain: drawn from terrain.json (the hill's 121 x 121 samples, 10 m peak), and its pixels are there.
    d = dom("file://" + os.path.join(site3, "flight.html") + "#r0@1.5", os.path.join(tmp, "mtn.png"))
    check('data-terrain="121x121,10.00"' in d, "the mountain flight's page draws its terrain (121 x 121, peak 10 m)")
    m3 = re.search(r'data-canvas-rect="(\d+),(\d+),(\d+),(\d+)"', d)
    if m3:
        x3, y3, w3, h3 = map(int, m3.groups())
        browse("file://" + os.path.join(site3, "flight.html") + "#r0@1.5!hide=terrain", "--virtual-time-budget=2000", SIZE,
               "--screenshot=" + os.path.join(tmp, "mtn_bare.png"))
        a3 = image(os.path.join(tmp, "mtn.png"))[y3:y3 + h3, x3:x3 + w3, :3]
        b3 = image(os.path.join(tmp, "mtn_bare.png"))[y3:y3 + h3, x3:x3 + w3, :3]
        ch3 = abs(a3 - b3).max(axis=2) > 0.05
        px3 = a3[ch3]
        brown = int(((px3[:, 0] > px3[:, 2] + 0.08) & (px3[:, 1] > px3[:, 2])).sum()) if len(px3) else 0
        check(brown > 0.1 * w3 * h3, "the terrain covers %d pixels of the view in its brown (> 10 %%)" % brown)
    # The target's attitude: the page turns the target by replay.csv's quaternion.
    d = dom("file://" + os.path.join(site3, "flight.html") + "#r1@2")
    qm = re.search(r'data-target-quat="([^"]+)"', d)
    check(qm is not None and abs(float(qm.group(1).split(",")[0])) < 0.99,
          "the recorded target is drawn with its attitude (q = %s)" % (qm.group(1) if qm else None))

    # --- an older run folder (no replay.csv): its page replays without the extra layers, no errors.
    old = os.path.join(tmp, "old_run")
    shutil.copytree(run, old)
    os.remove(os.path.join(old, "replay.csv"))
    rmp("report", old, "--html", os.path.join(tmp, "site_old"))
    d = dom("file://" + os.path.join(tmp, "site_old", "flight.html") + "#r0@1")
    lm = re.search(r'data-layers="([^"]*)"', d)
    check("<canvas" in d and lm is not None and "plan" not in lm.group(1).split(",") and "trails" in lm.group(1),
          "a folder without replay.csv replays without its layers (%s)" % (lm.group(1) if lm else None))
finally:
    shutil.rmtree(tmp, ignore_errors=True)

finish()
