// The report's index: one section per campaign folder (overview, plots, flight
// table) and a table of single flights (rmpcatch run folders).
(function () {
  var t0 = performance.now(), D = window.RMP_INDEX, h = RMP.h, fmt = RMP.fmt, pct = RMP.pct;
  var app = document.getElementById('app');
  app.textContent = '';
  app.appendChild(h('h1', null, 'rmpcatch report'));
  app.appendChild(h('p', {class: 'muted'}, 'Generated ' + D.generated_utc + ' by rmpcatch report --html. Success rates are k/n with 95 % Wilson intervals; flights that ended in error are left out of n (docs/CAMPAIGNS.md).'));

  function ciBar(lo, hi, rate) {
    var svg = RMP.el('svg', {width: 120, height: 12});
    RMP.el('rect', {x: 0, y: 3, width: 120, height: 6, fill: '#eee'}, svg);
    RMP.el('rect', {x: 120 * lo, y: 3, width: Math.max(1, 120 * (hi - lo)), height: 6, fill: '#9cc3e6'}, svg);
    RMP.el('rect', {x: 120 * rate - 1, y: 0, width: 2, height: 12, fill: '#1f4e79'}, svg);
    return svg;
  }
  function td(text, cls) { return h('td', cls ? {class: cls} : null, text); }
  function ofFeasible(x) {
    return x.feasible === undefined ? '–' : x.k_feasible + '/' + x.feasible + (x.feasible ? ' [' + pct(x.lo_feasible) + ', ' + pct(x.hi_feasible) + ']' : '');
  }
  function outcomesText(o) { return Object.keys(o).map(function (k) { return k + ' ' + o[k]; }).join(', '); }

  // A table whose headers sort it (click again: reverse).
  // Every row is sorted (not only those drawn); empty values last. Returns
  // sortBy(i, dir), the same sort from code (the page's #...&sort=KEY).
  function sortable(table, rows, render) {
    var state = {col: -1, dir: 1};
    function sortBy(i, dir) {
      state.col = i; state.dir = dir;
      rows.sort(function (a, b) {
        var x = a.sort[i], y = b.sort[i];
        var nx = x === null || x === undefined || x === '', ny = y === null || y === undefined || y === '';
        if (nx || ny) return nx === ny ? 0 : (nx ? 1 : -1);
        return (x < y ? -1 : x > y ? 1 : 0) * state.dir;
      });
    }
    table.querySelectorAll('th').forEach(function (th, i) {
      th.addEventListener('click', function () { sortBy(i, state.col === i ? -state.dir : 1); render(true); });
    });
    return sortBy;
  }

  // The page's address may hold a flight table's state: index.html#flights-CI&page=P&sort=[-]COLUMN
  // &cell=REGEX&pilot=P&outcome=O&success=0|1 (the table CI opens so, and the page scrolls to it).
  function parseHash() {
    var parts = location.hash.slice(1).split('&'), o = {anchor: parts[0]};
    parts.slice(1).forEach(function (p) { var e = p.indexOf('='); if (e > 0) o[p.slice(0, e)] = decodeURIComponent(p.slice(e + 1)); });
    return o;
  }
  var HASH = parseHash();

  var hashTables = [];  // each campaign's applyHash: the address names a table's state
  window.addEventListener('hashchange', function () { hashTables.forEach(function (f) { f(); }); });

  D.campaigns.forEach(function (c, ci) {
    var sec = h('section', {id: 'campaign-' + ci, class: 'campaign'});
    app.appendChild(sec);
    sec.appendChild(h('h2', null, 'Campaign ' + c.name));
    if (c.description) sec.appendChild(h('p', null, c.description));
    var recorded = c.rows.length;
    sec.appendChild(h('p', {class: 'muted'}, c.dir + ': ' + recorded + ' of ' + c.expected_flights + ' flights recorded' +
      (c.truncated_results ? '; results.csv ends in a truncated line (dropped)' : '') + '. ' +
      c.runs.map(function (r) { return r.command + ' (commit ' + r.commit + ', ' + r.started_utc + ')'; }).join('; ')));

    var col = {}; c.columns.forEach(function (k, i) { col[k] = i; });
    var replays = {}; (c.replays || []).forEach(function (id) { replays[id] = true; });

    // Start here: the worst cell (lowest success rate, the first of equals) and its failed flights with a replay.
    var worst = null;
    c.cells.forEach(function (x) { if (x.n && x.k < x.n && (!worst || x.k / x.n < worst.k / worst.n)) worst = x; });
    var box = h('div', {class: 'worst', id: 'worst-' + ci});
    if (!worst) {
      box.appendChild(h('p', null, 'Every recorded flight succeeded: no failing cell.'));
    } else {
      box.setAttribute('data-cell', worst.name);
      var p1 = h('p');
      p1.appendChild(h('b', null, 'Worst cell: '));
      var wa = h('a', {href: '#flights-' + ci + '&cell=' + encodeURIComponent('^' + worst.name + '$'), class: 'worst-cell'}, worst.name);
      p1.appendChild(wa);
      p1.appendChild(document.createTextNode(' (pilot ' + worst.pilot + '): ' + worst.k + ' of ' + worst.n + ' succeeded (' + pct(worst.k / worst.n) +
        ', 95 % CI [' + pct(worst.lo) + ', ' + pct(worst.hi) + ']); outcomes ' + outcomesText(worst.outcomes) + '.'));
      box.appendChild(p1);
      var failed = c.rows.filter(function (r) { return r[col.cell] === worst.name && r[col.success] === 0; })
        .sort(function (a, b) { return a[col.index] - b[col.index]; });  // by flight index (rows are in the order flights finished)
      var withReplay = failed.filter(function (r) { return replays[r[col.cell] + '.' + r[col.index]]; });
      var p2 = h('p');
      if (withReplay.length) {
        p2.appendChild(document.createTextNode('Why its flights fail: '));
        withReplay.forEach(function (r, i) {
          var fid = r[col.cell] + '.' + r[col.index], te = col.sim_time_s !== undefined && r[col.sim_time_s] !== null ? Math.max(0, r[col.sim_time_s] - 2) : 0;
          if (i) p2.appendChild(document.createTextNode(', '));
          p2.appendChild(h('a', {href: 'flight.html#' + c.flight_prefix + fid + '@' + te.toFixed(1), class: 'worst-replay'}, fid + ' (' + r[col.outcome] + ')'));
        });
        p2.appendChild(document.createTextNode(': the 3D replay, opened 2 s before the flight ended, with the reason it ended so.'));
      } else {
        var first = failed.length ? failed[0][col.cell] + '.' + failed[0][col.index] : null;
        p2.appendChild(document.createTextNode('None of its failed flights has a 3D replay' + (first ? ': make one with ' : '.')));
        if (first) {
          p2.appendChild(h('code', {class: 'replay-command'}, c.replay_command + first));
          p2.appendChild(document.createTextNode(', then write the report again.'));
        }
      }
      box.appendChild(p2);
    }
    sec.appendChild(box);

    // Pilots.
    sec.appendChild(h('h3', null, 'Per pilot (all cells)'));
    var pt = h('table', {class: 'pilots'});
    pt.innerHTML = '<tr><th class="l">pilot</th><th>n</th><th>successes</th><th>rate</th><th>95 % CI</th><th class="l"></th><th>of feasible</th><th class="l">outcomes</th></tr>';
    c.pilots.forEach(function (p) {
      var tr = h('tr');
      var rate = p.n ? p.k / p.n : 0;
      [td(p.name, 'l'), td(p.n), td(p.k), td(p.n ? pct(rate) : '–'), td('[' + pct(p.lo) + ', ' + pct(p.hi) + ']')].forEach(function (x) { tr.appendChild(x); });
      var b = td('', 'l'); b.appendChild(ciBar(p.lo, p.hi, rate)); tr.appendChild(b);
      tr.appendChild(td(ofFeasible(p))); tr.appendChild(td(outcomesText(p.outcomes) + (p.errors ? ' (errors left out of n)' : ''), 'l'));
      pt.appendChild(tr);
    });
    sec.appendChild(pt);

    var plots = h('div', {class: 'plots'});
    sec.appendChild(plots);
    var names = c.pilots.map(function (p) { return p.name; });
    function pilotColor(n) { return RMP.COLORS[Math.max(0, names.indexOf(n)) % RMP.COLORS.length]; }
    // Success against target speed, one panel per path, one line per pilot.
    var paths = [];
    c.speed_curves.forEach(function (s) { if (paths.indexOf(s.path) < 0) paths.push(s.path); });
    paths.forEach(function (path) {
      var series = c.speed_curves.filter(function (s) { return s.path === path; }).map(function (s) {
        return {name: s.pilot, color: pilotColor(s.pilot), points: s.points.map(function (p) { return {x: p.speed, k: p.k, n: p.n, lo: p.lo, hi: p.hi, rate: p.n ? p.k / p.n : 0}; })};
      });
      var xs = []; series.forEach(function (s) { s.points.forEach(function (p) { xs.push(p.x); }); });
      var f = RMP.ciPoints(plots, series, {title: 'success against target speed' + (path ? ' (' + path + ')' : ''), xlabel: 'target speed [m/s]', ylabel: 'success rate',
        xmin: Math.min.apply(null, xs) - 0.3, xmax: Math.max.apply(null, xs) + 0.3, connect: true});
      f.box.classList.add('speed-curve');
    });
    // Outcomes per pilot.
    var okeys = [];
    c.pilots.forEach(function (p) { Object.keys(p.outcomes).forEach(function (k) { if (okeys.indexOf(k) < 0) okeys.push(k); }); });
    RMP.stacked(plots, c.pilots.map(function (p) { return {name: p.name, parts: p.outcomes}; }), okeys, {title: 'outcomes per pilot'});
    // Capture speed and miss distributions.
    function valuesOf(pilot, key) {
      if (col[key] === undefined) return [];
      return c.rows.filter(function (r) { return r[col.pilot] === pilot && r[col.outcome] === 'caught'; }).map(function (r) { return r[col[key]]; });
    }
    RMP.histograms(plots, names.map(function (n) { return {name: n, color: pilotColor(n), values: valuesOf(n, 'capture_relative_speed_mps')}; }),
      {title: 'capture relative speed (caught flights)', xlabel: 'm/s', xmin: 0});
    RMP.histograms(plots, names.map(function (n) { return {name: n, color: pilotColor(n), values: valuesOf(n, 'capture_horizontal_miss_m')}; }),
      {title: 'capture horizontal miss (caught flights; net radius ' + c.net_radius_m + ' m)', xlabel: 'm', xmin: 0});

    // Cells.
    sec.appendChild(h('h3', null, 'Per cell (click a header to sort; the worst cells first with "rate")'));
    var ct = h('table', {class: 'cells'});
    var hdr = ['cell', 'pilot'].concat(c.key_columns).concat(['criterion', 'n', 'successes', 'rate', '95 % CI', '', 'of feasible', 'capture speed median', 'outcomes', 'thesis']);
    var head = h('tr'); hdr.forEach(function (x, i) { head.appendChild(h('th', i < 2 ? {class: 'l'} : null, x)); });
    var cellRows = c.cells.map(function (x) {
      var rate = x.n ? x.k / x.n : null;
      return {x: x, rate: rate, sort: [x.name, x.pilot].concat(x.key_values).concat([x.success, x.n, x.k, rate, x.lo, rate, x.feasible ? x.k_feasible / x.feasible : null, x.median_capture_speed_mps, outcomesText(x.outcomes), x.thesis || ''])};
    });
    var ctb = h('tbody');
    function renderCells() {
      ctb.textContent = '';
      cellRows.forEach(function (r) {
        var x = r.x, tr = h('tr', worst && x.name === worst.name ? {class: 'worst-row'} : null);
        var a = h('a', {href: '#flights-' + ci}, x.name);
        a.addEventListener('click', function () { var f = document.getElementById('filter-' + ci); f.value = '^' + x.name + '$'; f.dispatchEvent(new Event('input')); });
        var tn = td('', 'l'); tn.appendChild(a); tr.appendChild(tn); tr.appendChild(td(x.pilot, 'l'));
        x.key_values.forEach(function (v) { tr.appendChild(td(v)); });
        [x.success, x.n, x.k, r.rate === null ? '–' : pct(r.rate), '[' + pct(x.lo) + ', ' + pct(x.hi) + ']'].forEach(function (v) { tr.appendChild(td(v)); });
        var b = td('', 'l'); b.appendChild(ciBar(x.lo, x.hi, r.rate || 0)); tr.appendChild(b);
        tr.appendChild(td(ofFeasible(x))); tr.appendChild(td(fmt(x.median_capture_speed_mps)));
        tr.appendChild(td(outcomesText(x.outcomes), 'l')); tr.appendChild(td(x.thesis || ''));
        ctb.appendChild(tr);
      });
    }
    var cth = h('thead'); cth.appendChild(head); ct.appendChild(cth); ct.appendChild(ctb);
    sortable(ct, cellRows, renderCells); renderCells();
    var cs = h('div', {class: 'scroll'}); cs.appendChild(ct); sec.appendChild(cs);

    // Flights.
    sec.appendChild(h('h3', {id: 'flights-' + ci}, 'Flights'));
    var fl = h('div', {class: 'filters'});
    var q = h('input', {id: 'filter-' + ci, placeholder: 'cell (regular expression)', size: 28});
    var ps = h('select'); ps.appendChild(h('option', {value: ''}, 'every pilot'));
    names.forEach(function (n) { ps.appendChild(h('option', {value: n}, n)); });
    var os = h('select'); os.appendChild(h('option', {value: ''}, 'every outcome'));
    okeys.forEach(function (n) { os.appendChild(h('option', {value: n}, n)); });
    var ss = h('select'); [['', 'success or not'], ['1', 'successes'], ['0', 'failures']].forEach(function (o) { ss.appendChild(h('option', {value: o[0]}, o[1])); });
    var count = h('span', {class: 'muted count'});
    [q, ps, os, ss, count].forEach(function (x) { fl.appendChild(x); });
    sec.appendChild(fl);
    // Replays: the flights flown again into DIR/replays (a link to the 3D replay), else the command that makes one.
    var rerr = c.replay_errors || {};
    var asked = c.replay_failures_asked === null || c.replay_failures_asked === undefined
      ? 'This report flew again by default one failed flight per failing cell, worst cell first, at most ' + c.replay_default_cap + ' (--replay-failures N asks for N, 0 for none). '
      : 'This report was asked for ' + c.replay_failures_asked + ' failed flights (--replay-failures). ';
    sec.appendChild(h('p', {class: 'muted'}, (c.replays || []).length + ' flights have a 3D replay (the "replay" column). ' + asked + 'A campaign keeps no per-flight log: ' +
      'the replay of any other flight is one command, "' + c.replay_command + 'CELL.INDEX" (it flies the flight again, alone, and checks that it reproduces its row), ' +
      'then the report again; or "rmpcatch report ' + c.dir + ' --html SITE --replay-failures N" flies N failed flights, worst cell first.' +
      (c.has_series ? '' : ' This folder has no series.csv: flights without a replay have no page.')));
    Object.keys(rerr).forEach(function (id) { sec.appendChild(h('p', {class: 'bad replay-error'}, 'no replay of ' + id + ': ' + rerr[id])); });
    // The table draws one page of PAGE rows; sorting and filtering act on every row.
    var PAGE = 500, page = 0;
    var pager = h('div', {class: 'pager', id: 'pager-' + ci});
    var bFirst = h('button', {class: 'first'}, '« first'), bPrev = h('button', {class: 'prev'}, '‹ previous');
    var pageIn = h('input', {type: 'number', min: 1, value: 1, class: 'page', style: 'width:5em'}), pageOf = h('span');
    var bNext = h('button', {class: 'next'}, 'next ›'), bLast = h('button', {class: 'last'}, 'last »');
    [bFirst, bPrev, h('span', null, ' page '), pageIn, pageOf, bNext, bLast].forEach(function (x) { pager.appendChild(x); });
    sec.appendChild(pager);
    var ft = h('table', {class: 'flights', 'data-campaign': c.name});
    var fth = h('thead'), fhr = h('tr');
    c.columns.forEach(function (k) { fhr.appendChild(h('th', k === 'cell' || k === 'outcome' || k === 'pilot' ? {class: 'l'} : null, k)); });
    fhr.appendChild(h('th', {class: 'l'}, 'replay'));
    fth.appendChild(fhr); ft.appendChild(fth);
    var ftb = h('tbody'); ft.appendChild(ftb);
    var frows = c.rows.map(function (r) { return {r: r, sort: r}; });
    var shown = frows;
    function filterFlights() {
      var re = null;
      try { re = q.value ? new RegExp(q.value) : null; q.classList.remove('bad'); } catch (e) { q.classList.add('bad'); }
      shown = frows.filter(function (x) {
        var r = x.r;
        return (!re || re.test(r[col.cell])) && (!ps.value || r[col.pilot] === ps.value) &&
               (!os.value || r[col.outcome] === os.value) && (ss.value === '' || String(r[col.success]) === ss.value);
      });
    }
    function drawPage() {
      var pages = Math.max(1, Math.ceil(shown.length / PAGE));
      page = Math.max(0, Math.min(pages - 1, page));
      var from = page * PAGE, to = Math.min(shown.length, from + PAGE);
      ftb.textContent = '';
      shown.slice(from, to).forEach(function (x) {
        var r = x.r, tr = h('tr', r[col.success] === 0 ? {class: 'fail'} : null);
        var fid = r[col.cell] + '.' + r[col.index], pg = 'flight.html#' + c.flight_prefix + fid;
        c.columns.forEach(function (k, i) {
          var v = r[i], cell;
          if (k === 'cell' && (c.has_series || replays[fid])) {
            cell = td('', 'l'); cell.appendChild(h('a', {href: pg}, v));
          } else {
            cell = td(fmt(v), k === 'cell' || k === 'outcome' || k === 'pilot' || k === 'error' ? 'l' : null);
          }
          tr.appendChild(cell);
        });
        var rc = td('', 'l replay');
        if (replays[fid]) rc.appendChild(h('a', {href: pg, class: 'replay-link'}, '3D replay'));
        else if (r[col.outcome] !== 'error') rc.appendChild(h('code', {class: 'replay-command'}, c.replay_command + fid));
        tr.appendChild(rc);
        ftb.appendChild(tr);
      });
      ft.setAttribute('data-shown', to - from);
      ft.setAttribute('data-matching', shown.length);
      ft.setAttribute('data-page', page + 1);
      ft.setAttribute('data-pages', pages);
      pageIn.value = page + 1; pageIn.max = pages; pageOf.textContent = ' of ' + pages + ' ';
      bFirst.disabled = bPrev.disabled = page === 0; bNext.disabled = bLast.disabled = page >= pages - 1;
      count.textContent = shown.length + ' of ' + frows.length + ' flights' + (shown.length ? ' (rows ' + (from + 1) + '–' + to + ' on this page)' : '');
    }
    function renderFlights() { filterFlights(); page = 0; drawPage(); }
    [q, ps, os, ss].forEach(function (x) { x.addEventListener('input', renderFlights); x.addEventListener('change', renderFlights); });
    bFirst.addEventListener('click', function () { page = 0; drawPage(); });
    bPrev.addEventListener('click', function () { page--; drawPage(); });
    bNext.addEventListener('click', function () { page++; drawPage(); });
    bLast.addEventListener('click', function () { page = 1e9; drawPage(); });
    pageIn.addEventListener('change', function () { page = (parseInt(pageIn.value, 10) || 1) - 1; drawPage(); });
    var sortFlights = sortable(ft, frows, function () { renderFlights(); });
    // The table's state from the page's address (#flights-CI&...), else every row, page 1.
    function applyHash() {
      var H = parseHash();
      if (H.anchor !== 'flights-' + ci) return false;
      if (H.sort) {
        var desc = H.sort.charAt(0) === '-', key = desc ? H.sort.slice(1) : H.sort, at = c.columns.indexOf(key);
        if (at >= 0) sortFlights(at, desc ? -1 : 1);
      }
      if (H.cell !== undefined) q.value = H.cell;
      if (H.pilot !== undefined) ps.value = H.pilot;
      if (H.outcome !== undefined) os.value = H.outcome;
      if (H.success !== undefined) ss.value = H.success;
      filterFlights();
      page = H.page ? (parseInt(H.page, 10) || 1) - 1 : 0;
      drawPage();
      var anchor = document.getElementById('flights-' + ci);
      if (anchor) anchor.scrollIntoView();
      return true;
    }
    hashTables.push(applyHash);
    if (!applyHash()) renderFlights();
    var fs = h('div', {class: 'scroll'}); fs.appendChild(ft); sec.appendChild(fs);
  });

  if (D.flights.length) {
    app.appendChild(h('h2', null, 'Single flights'));
    var t = h('table', {class: 'runs'});
    t.innerHTML = '<tr><th class="l">folder</th><th class="l">scenario</th><th>seed</th><th class="l">pilot</th><th class="l">outcome</th><th>sim time [s]</th><th class="l">page</th></tr>';
    D.flights.forEach(function (f) {
      var tr = h('tr');
      [td(f.dir, 'l'), td(f.scenario, 'l'), td(fmt(f.seed)), td(f.pilot, 'l'), td(f.outcome, 'l'), td(fmt(f.sim_time_s))].forEach(function (x) { tr.appendChild(x); });
      var l = td('', 'l'); l.appendChild(h('a', {href: 'flight.html#' + f.id}, f.has_log ? '3D replay and plots' : 'summary')); tr.appendChild(l);
      t.appendChild(tr);
    });
    app.appendChild(t);
  }
  // An address naming a section or a table's state (#flights-0&page=3): scroll to it once drawn.
  if (HASH.anchor) { var target = document.getElementById(HASH.anchor); if (target) target.scrollIntoView(); }
  document.body.setAttribute('data-render-ms', Math.round(performance.now() - t0));
  document.body.setAttribute('data-ready', '1');
})();
