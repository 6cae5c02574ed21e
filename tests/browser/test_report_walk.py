#!/usr/bin/python3
"""The newcomer's walk through the HTML report (issue 25's done-when; README
"From a campaign to a failed flight's replay") in headless Chromium, from disk:

1. the default campaign command on config/campaigns/first_look.yaml (cells that
   fail) writes report/index.html and, by default, flies the first failed
   flight of each failing cell again (worst cell first, at most 5);
2. index.html: the worst cell computed from the page's own cell table (lowest
   successes/n, the first of equals) is the cell the page names under "Worst
   cell", which is also the worst of results.csv;
3. its link to the cell's failed flights (the flight table filtered to them)
   and its link to a failed flight's 3D replay;
4. the flight page: the 3D canvas is drawn (not blank), and the "why" box shows
   the outcome results.csv records for that flight, that it failed, and the
   outcome's rule.

Registered in ctest as `browser_walk`; skipped (exit 77) only when chromium is
not installed (scripts/setup.sh installs it). Debian's /usr/bin/python3.

usage: test_report_walk.py RMPCATCH_EXE SOURCE_DIR
"""
import csv
import html.parser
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


class Tables(html.parser.HTMLParser):
    """The rows (lists of cell texts) of every <table> of a DOM dump, by its class."""

    def __init__(self):
        super().__init__()
        self.tables, self.stack, self.cell = {}, [], None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.stack.append(self.tables.setdefault(a.get("class", ""), []))
        elif tag == "tr" and self.stack:
            self.stack[-1].append([])
        elif tag in ("td", "th") and self.stack:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag == "table" and self.stack:
            self.stack.pop()
        elif tag in ("td", "th") and self.stack and self.cell is not None:
            self.stack[-1][-1].append(self.cell.strip())
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def tables(d):
    p = Tables()
    p.feed(d)
    return p.tables


tmp = tempfile.mkdtemp(prefix="rmpcatch-walk-")
try:
    # --- 1. the campaign, as a newcomer types it (its own folder, two jobs).
    camp = os.path.join(tmp, "first_look")
    r = subprocess.run([EXE, "campaign", "config/campaigns/first_look.yaml", "--jobs", "2", "--out", camp],
                       capture_output=True, text=True, timeout=400, cwd=SRC)
    print(r.stdout)
    check(r.returncode == 0, "rmpcatch campaign config/campaigns/first_look.yaml exits 0 (%d: %s)" % (r.returncode, r.stderr[-300:]))
    index_html = os.path.join(camp, "report", "index.html")
    check(os.path.isfile(index_html), "the campaign wrote report/index.html")
    m = re.search(r"open (\S+)/index\.html in a browser; (\d+) flights flown again for their 3D replay", r.stdout)
    check(m is not None and m.group(1) == os.path.join(camp, "report"),
          "its last line says where the report is and how many flights it flew again")

    # What results.csv says: per cell k/n (errors left out), the worst cell, the failing cells.
    order = [c["name"] for c in json.load(open(os.path.join(camp, "campaign.json")))["campaign"]["cells"]]
    with open(os.path.join(camp, "results.csv")) as f:
        rows = [x for x in csv.DictReader(f) if x["outcome"] != "error"]
    stats = {c: [0, 0] for c in order}
    for x in rows:
        stats[x["cell"]][0] += x["success"] == "1"
        stats[x["cell"]][1] += 1
    rate = lambda c: stats[c][0] / stats[c][1] if stats[c][1] else 2.0
    worst = min(order, key=lambda c: (rate(c), order.index(c)))
    failing = [c for c in sorted(order, key=lambda c: (rate(c), order.index(c))) if stats[c][0] < stats[c][1]]
    check(len(failing) >= 1 and rate(worst) < 1, "first_look has failing cells (%s)" % ", ".join("%s %d/%d" % (c, *stats[c]) for c in failing))
    first_failed = {}
    for x in sorted(rows, key=lambda x: int(x["index"])):
        if x["success"] == "0":
            first_failed.setdefault(x["cell"], x["cell"] + "." + x["index"])
    expect = sorted(first_failed[c] for c in failing[:5])
    got = sorted(os.listdir(os.path.join(camp, "replays"))) if os.path.isdir(os.path.join(camp, "replays")) else []
    check(got == expect and m is not None and int(m.group(2)) == len(expect),
          "by default the end report flew the first failed flight of each failing cell, at most 5: %s (expected %s)" % (got, expect))

    base = chromium_or_skip(tmp, "--window-size=1400,1000", "--virtual-time-budget=2000")

    def dom(url, png=None):
        """The DOM after rendering (and a screenshot into png, in the same browser run)."""
        b = run_browser(base, url, "--dump-dom", *(["--screenshot=" + png] if png else []))
        d = b.stdout
        check('data-ready="1"' in d, url + ": rendered")
        e = re.search(r'<pre id="errors"[^>]*>(.*?)</pre>', d, re.S)
        check(e is not None and e.group(1).strip() == "", url + ": no page errors " + (e.group(1)[:300] if e else ""))
        return d

    # --- 2. index.html: the worst cell from the page's cell table, and the one it names.
    base_url = "file://" + os.path.join(camp, "report")
    d = dom(base_url + "/index.html")
    cells = tables(d).get("cells", [])
    hdr = cells[0] if cells else []
    page_cells = []
    if "n" in hdr and "successes" in hdr:
        for tr in cells[1:]:
            n, k = int(tr[hdr.index("n")]), int(tr[hdr.index("successes")])
            page_cells.append((k / n if n else 2.0, len(page_cells), tr[0]))
    page_worst = min(page_cells)[2] if page_cells else None
    check(len(page_cells) == len(order), "the page's cell table has every cell (%d of %d)" % (len(page_cells), len(order)))
    named = re.search(r'<div class="worst" id="worst-0" data-cell="([^"]+)">(.*?)</div>', d, re.S)
    check(named is not None and named.group(1) == page_worst == worst,
          "the page names the worst cell of its own table and of results.csv: %s (table %s, results.csv %s)" %
          (named.group(1) if named else None, page_worst, worst))
    box = named.group(2) if named else ""
    links = re.findall(r'<a href="flight\.html#c0/([^"@]+)@([\d.]+)" class="worst-replay">', box)
    check(len(links) >= 1 and all(f.rsplit(".", 1)[0] == worst for f, _ in links),
          "the worst cell's box links its failed flights' replays (%s)" % links)

    # --- 3. the cell's failed flights: the flight table the box's cell link opens.
    cl = re.search(r'<a href="(#flights-0&amp;cell=[^"]+)" class="worst-cell">', box)
    check(cl is not None, "the worst cell's name links the flight table filtered to it")
    if cl:
        d2 = dom(base_url + "/index.html" + cl.group(1).replace("&amp;", "&") + "&success=0")
        t = re.search(r'<table class="flights" data-campaign="first_look"([^>]*)>', d2)
        attrs = dict(re.findall(r'(data-[a-z]+)="([^"]*)"', t.group(1))) if t else {}
        n_failed = sum(1 for x in rows if x["cell"] == worst and x["success"] == "0")
        check(attrs.get("data-matching") == str(n_failed), "filtered to its failures: %s of them (%s)" % (n_failed, attrs))
        body = d2.split('<table class="flights"', 1)[1].split("</table>", 1)[0] if t else ""
        check(body.count('<tr class="fail">') == n_failed and 'class="replay-link">3D replay</a>' in body,
              "every row drawn is a failure, and the replayed one links its 3D replay")

    # --- 4. the failed flight's page: its 3D replay and why it failed.
    if links:
        fid, at = links[0]
        row = next(x for x in rows if x["cell"] + "." + x["index"] == fid)
        png = os.path.join(tmp, "flight.png")
        d3 = dom(base_url + "/flight.html#c0/%s@%s" % (fid, at), png)
        check("<canvas" in d3, "the flight page draws the 3D replay's canvas")
        oc = re.search(r'data-outcome="([^"]+)"', d3)
        check(oc is not None and oc.group(1) == row["outcome"] and row["success"] == "0",
              "the page's outcome is results.csv's for %s: %s" % (fid, row["outcome"]))
        why = re.search(r'<div class="why" id="why">(.*?)</div>', d3, re.S)
        text = re.sub(r"<[^>]+>", "", why.group(1)) if why else ""
        rules = {"lost": "no valid detection", "timeout": "time limit", "crashed": "touched the ground",
                 "collision": "touched the carrier", "diverged": "sane bounds", "escaped": "recording ended",
                 "bounced": "left it again", "released": "let it go"}
        check(("Failed: " + row["outcome"] + " after") in text and rules.get(row["outcome"], "\0") in text
              and "Closest approach" in text, "the why box: failed, its outcome and the rule (%s)" % text[:240])
        check("reproduces its results.csv row" in d3, "the page says the flight flown again reproduces its row")
        rc = re.search(r'data-canvas-rect="(\d+),(\d+),(\d+),(\d+)"', d3)
        if rc and os.path.isfile(png):
            import matplotlib.image
            x, y, w, h = map(int, rc.groups())
            a = matplotlib.image.imread(png)[y:y + h, x:x + w, :3]
            check(a.shape[0] == h and a.shape[1] == w and float(a.var()) > 0.002,
                  "the 3D view is not blank (pixel variance %.4f > 0.002)" % float(a.var()))
        else:
            check(False, "the flight page reports where its canvas is, and a screenshot was taken")
finally:
    shutil.rmtree(tmp, ignore_errors=True)

finish()
