// A flight's page: flight.html#<id>[@t] loads data/flights/<id>.js on demand
// (a <script>, which works from file://). A campaign flight has its 10 Hz
// series; a `rmpcatch run` folder its log.csv: then a 3D replay (three.js) and
// time plots with a cursor that follows the replay. "@t" starts paused at t s.
(function () {
  var h = RMP.h, fmt = RMP.fmt, app = document.getElementById('app');
  // "!hide=plan,frustum" after the id (and time) starts with those replay layers off.
  // "!view=estimate" (or ";view=..." after a hide list) starts in that camera view.
  var hash = decodeURIComponent(location.hash.slice(1)), bang = hash.indexOf('!'), hidden = null, startView = null;
  if (bang >= 0) {
    hash.slice(bang + 1).split(';').forEach(function (opt) {
      if (opt.indexOf('hide=') === 0) hidden = opt.slice(5).split(',');
      if (opt.indexOf('view=') === 0) startView = opt.slice(5);
    });
    hash = hash.slice(0, bang);
  }
  var at = hash.indexOf('@');
  var id = at >= 0 ? hash.slice(0, at) : hash, startT = at >= 0 ? parseFloat(hash.slice(at + 1)) : null;
  if (!/^[A-Za-z0-9._+\/-]+$/.test(id) || id.indexOf('..') >= 0) { app.textContent = 'flight.html#<flight id>: no flight named'; document.body.setAttribute('data-ready', '1'); return; }
  var s = document.createElement('script');
  s.src = 'data/flights/' + id + '.js';
  s.onload = function () { render(window.RMP_FLIGHT); document.body.setAttribute('data-ready', '1'); };
  s.onerror = function () { window.onerror('no data for flight ' + id + ' (data/flights/' + id + '.js)', 'flight.js', 0); app.textContent = ''; document.body.setAttribute('data-ready', '1'); };
  document.head.appendChild(s);

  var cursors = [];
  function plot(parent, title, t, series, o) {
    var f = RMP.lines(parent, series.map(function (x) { return {name: x[0], x: t, y: x[1], color: x[2]}; }), Object.assign({title: title, xlabel: 't [s]', width: 400, height: 160}, o || {}));
    var c = RMP.el('line', {x1: 0, x2: 0, y1: 8, y2: f.H - 30, stroke: '#000', 'stroke-dasharray': '3 2', visibility: 'hidden'}, f.svg);
    cursors.push({f: f, line: c});
    return f;
  }
  function moveCursors(t) {
    cursors.forEach(function (c) { var x = c.f.x(t); c.line.setAttribute('x1', x); c.line.setAttribute('x2', x); c.line.setAttribute('visibility', 'visible'); });
  }
  function kv(parent, pairs) {
    var t = h('table');
    pairs.forEach(function (p) { var tr = h('tr'); tr.appendChild(h('th', {class: 'l'}, p[0])); tr.appendChild(h('td', {class: 'l'}, fmt(p[1]))); t.appendChild(tr); });
    parent.appendChild(t);
  }
  // A categorical mode as a step line of its index, names in the title.
  function modeSeries(modes, names) {
    var idx = {}, list = names ? names.slice() : [];
    list.forEach(function (n, i) { idx[n] = i; });
    var y = modes.map(function (m) {
      var k = typeof m === 'number' && names ? names[m] : String(m);
      if (idx[k] === undefined) { idx[k] = list.length; list.push(k); }
      return idx[k];
    });
    return {y: y, names: list};
  }

  function render(F) {
    app.textContent = '';
    app.appendChild(h('p', null)).appendChild(h('a', {href: 'index.html'}, '← report'));
    if (F.kind === 'series') return renderSeries(F);
    return renderLog(F);
  }

  function renderSeries(F) {
    app.appendChild(h('h1', null, F.campaign + ': ' + F.cell + ' #' + F.index + ' — ' + F.outcome));
    var pairs = F.columns.map(function (k, i) { return [k, F.row[i]]; });
    var S = F.series, plots = h('div', {class: 'plots'}); app.appendChild(plots);
    var seedAt = F.columns.indexOf('seed');
    var cmd = F.replay_command ? h('code', {class: 'replay-command', id: 'replay-command'}, F.replay_command) : null;
    var note = h('p', {class: 'muted'}, 'A campaign keeps the 10 Hz series of a flight, not its log. For its 3D replay, fly it again, alone (it must reproduce its results row bit for bit), then write the report again: ');
    if (cmd) note.appendChild(cmd);
    note.appendChild(document.createTextNode(' (seed ' + (seedAt >= 0 ? F.row[seedAt] : '?') + ', cell scenario ' + (F.scenario_file || '(embedded defaults)') + ').'));
    app.appendChild(note);
    kv(app, pairs);
    var t = S.t_s;
    plot(plots, 'distance to the target [m]', t, [['distance', S.distance_m], ['horizontal', S.horizontal_error_m]]);
    plot(plots, 'pixel error |u, v| [px]', t, [['pixel error', S.pixel_error_px]]);
    plot(plots, 'altitude above terrain [m]', t, [['carrier', S.altitude_m], ['target', S.target_clearance_m]]);
    var m = modeSeries(S.mode, null);
    plot(plots, 'mode: ' + m.names.map(function (n, i) { return i + ' ' + n; }).join(', '), t, [['mode', m.y]], {ymin: -0.5, ymax: m.names.length - 0.5});
  }

  function col(L, k) { return L[k] || null; }

  // Why the flight ended as it did: the outcome's rule (docs/METRICS.md), and
  // what the log shows of it (closest approach, the last valid detection, the
  // final mode), with buttons that take the replay there.
  var REASONS = {
    caught: 'the target entered the net and was caught (the catch rule)',
    landed: 'caught, carried home in the net and landed on the pad',
    released: 'caught, but too heavy to carry: the net let it go and the carrier landed on the pad alone',
    followed: 'the time limit passed in a follow-only flight, the target never lost',
    lost: 'no valid detection for outcome.lost_after_s ({lost} s): the target left the up camera\'s view (the gold frustum) and was not found again',
    crashed: 'a carrier geom touched the ground or the terrain',
    collision: 'the target touched the carrier\'s body, or passed the net ring faster than outcome.capture_speed_max_mps ({cap} m/s)',
    timeout: 'the time limit (scenario.duration_s, {dur} s) passed while catching: the target never came into the net',
    escaped: 'the recorded target\'s recording ended before it was caught',
    bounced: 'the target met the net and left it again (net physics)',
    diverged: 'the simulation left sane bounds (a MuJoCo warning, a non-finite state, or beyond outcome.max_distance_m / max_speed_mps)',
    error: 'the simulation itself failed (the row holds the message)'
  };
  function whyBox(F, S, L, CF, nav) {
    var cfg = S.config || {}, oc = cfg.outcome || {}, sc = cfg.scenario || {};
    var success = null;
    if (CF) { var si = CF.columns.indexOf('success'); if (si >= 0) success = CF.row[si] === 1; }
    if (success === null) success = ['caught', 'landed', 'followed'].indexOf(S.outcome) >= 0;
    var box = h('div', {class: 'why' + (success ? ' ok' : ''), id: 'why'});
    document.body.setAttribute('data-outcome', S.outcome);
    var reason = (REASONS[S.outcome] || 'outcome ' + S.outcome).replace('{lost}', fmt(oc.lost_after_s)).replace('{cap}', fmt(oc.capture_speed_max_mps)).replace('{dur}', fmt(sc.duration_s));
    var p = h('p');
    p.appendChild(h('b', null, (success ? 'Succeeded: ' : 'Failed: ') + S.outcome + ' after ' + fmt(S.sim_time_s) + ' s'));
    p.appendChild(document.createTextNode(' — ' + reason + '.'));
    box.appendChild(p);
    function jump(parent, label, tt, playIt) {
      var b = h('button', {class: 'jump'}, label);
      b.addEventListener('click', function () { if (nav.seek) nav.seek(tt, playIt); });
      parent.appendChild(b);
    }
    if (L && L.t_s && L.t_s.length) {
      var t = L.t_s, n = t.length, dmin = Infinity, imin = 0;
      for (var i = 0; i < n; i++) if (L.distance_m[i] !== null && L.distance_m[i] < dmin) { dmin = L.distance_m[i]; imin = i; }
      var facts = h('p');
      facts.appendChild(document.createTextNode('Closest approach ' + fmt(dmin) + ' m at ' + fmt(t[imin]) + ' s (net radius ' + fmt(F.net_radius_m) + ' m).'));
      jump(facts, 'show it', t[imin], false);
      if (L.det_valid) {
        var lastValid = -1;
        for (var j = n - 1; j >= 0; j--) if (L.det_valid[j] === 1) { lastValid = j; break; }
        facts.appendChild(document.createTextNode(lastValid < 0 ? ' No valid detection in the whole flight.' :
          ' Last valid detection at ' + fmt(t[lastValid]) + ' s' + (t[n - 1] - t[lastValid] > 0.2 ? ' (none for the last ' + fmt(t[n - 1] - t[lastValid]) + ' s).' : ' (detected to the end).')));
        if (lastValid >= 0) jump(facts, 'show it', t[lastValid], false);
      }
      if (S.modes && L.mode) { var mi = L.mode[n - 1]; facts.appendChild(document.createTextNode(' Final mode: ' + (typeof mi === 'number' ? S.modes[mi] : mi) + '.')); }
      box.appendChild(facts);
      var p3 = h('p');
      jump(p3, 'play the last 2 s', t[n - 1] - 2, true);
      jump(p3, 'play from the start', t[0], true);
      box.appendChild(p3);
    }
    if (S.collision) box.appendChild(h('p', null, 'Collision: relative speed ' + fmt(S.collision.relative_speed_mps) + ' m/s, ' + (S.collision.body_contact ? 'the target touched the carrier\'s body.' : 'a pass through the ring too fast.')));
    if (S.error) box.appendChild(h('p', {class: 'bad'}, S.error));
    app.appendChild(box);
  }

  function renderLog(F) {
    var S = F.summary, L = F.log;
    var CF = F.campaign_flight || null;
    if (CF) {
      app.appendChild(h('h1', null, CF.campaign + ': ' + CF.flight + ' (pilot ' + S.pilot + ', seed ' + S.seed + ') — ' + S.outcome + ' after ' + fmt(S.sim_time_s) + ' s'));
      app.appendChild(h('p', {class: 'replay-note', id: 'replay-note'}, 'Flown again from the campaign ' + CF.campaign_dir + ' by "' + CF.command +
        '": it reproduces its results.csv row (' + CF.columns_compared + ' columns, wall time aside). Replay folder ' + F.dir + '.'));
    } else {
      app.appendChild(h('h1', null, (S.scenario || 'flight') + ' (seed ' + S.seed + ', pilot ' + S.pilot + ') — ' + S.outcome + ' after ' + fmt(S.sim_time_s) + ' s'));
      app.appendChild(h('p', {class: 'muted'}, F.dir));
    }
    var nav = {seek: null};  // the replay's seek(t, play), once it is drawn
    whyBox(F, S, L, CF, nav);
    if (!L) { kv(app, [['outcome', S.outcome], ['sim_time_s', S.sim_time_s]]); app.appendChild(h('p', null, 'This folder has no log.csv (flown with --no-log): no replay.')); return; }
    var t = L.t_s, n = t.length;
    var cfg = S.config || {}, modes = S.modes || null;
    var side = h('div', {class: 'side'}); app.appendChild(side);
    var left = h('div'); side.appendChild(left);
    var view = h('div', {id: 'view3d'}); left.appendChild(view);
    var ctl = h('div', {class: 'controls'}); left.appendChild(ctl);
    var play = h('button', {id: 'play'}, 'pause');
    var scrub = h('input', {id: 'scrub', type: 'range', min: 0, max: n - 1, step: 1, value: 0});
    var speed = h('select', {id: 'speed'}); [0.25, 0.5, 1, 2, 4].forEach(function (v) { var o = h('option', {value: v}, v + 'x'); if (v === 1) o.selected = true; speed.appendChild(o); });
    var camSel = h('select', {id: 'camera'}); [['follow', 'follow the carrier'], ['orbit', 'orbit (drag, wheel)']].forEach(function (o) { camSel.appendChild(h('option', {value: o[0]}, o[1])); });
    var clock = h('span', {id: 'clock'});
    [play, scrub, speed, camSel, clock].forEach(function (x) { ctl.appendChild(x); });
    var layerBox = h('div', {class: 'controls', id: 'layers'}); left.appendChild(layerBox);
    var info = h('div', {class: 'muted', id: 'frame-info'}); left.appendChild(info);
    var facts = [['outcome', S.outcome], ['time to catch [s]', S.time_to_catch_s], ['detector', S.detector]];
    if (S.capture) facts.push(['capture relative speed [m/s]', S.capture.relative_speed_mps], ['capture horizontal miss [m]', S.capture.horizontal_miss_m]);
    if (S.feasibility) facts.push(['feasible (bound)', S.feasibility.feasible], ['earliest feasible [s]', S.feasibility.earliest_feasible_s]);
    facts.push(['mean distance [m]', S.mean_distance_m], ['min ground clearance [m]', S.min_ground_clearance_m]);
    kv(left, facts);
    if (CF) {
      var det = h('details'); det.appendChild(h('summary', null, 'its results.csv row'));
      kv(det, CF.columns.map(function (k, i) { return [k, CF.row[i]]; })); left.appendChild(det);
    }

    // Derived series.
    function norm3(a, b, c, i) { return a && a[i] !== null ? Math.sqrt(a[i] * a[i] + b[i] * b[i] + c[i] * c[i]) : null; }
    var cs = t.map(function (_, i) { return norm3(L.vx_mps, L.vy_mps, L.vz_mps, i); });
    var tvx = [], tvy = [], tvz = [];
    for (var i = 0; i < n; i++) {
      var a = Math.max(0, i - 1), b = Math.min(n - 1, i + 1), dt = t[b] - t[a];
      tvx.push(dt > 0 ? (L.target_x_m[b] - L.target_x_m[a]) / dt : 0);
      tvy.push(dt > 0 ? (L.target_y_m[b] - L.target_y_m[a]) / dt : 0);
      tvz.push(dt > 0 ? (L.target_z_m[b] - L.target_z_m[a]) / dt : 0);
    }
    var ts = t.map(function (_, i) { return Math.sqrt(tvx[i] * tvx[i] + tvy[i] * tvy[i] + tvz[i] * tvz[i]); });
    var rs = L.vx_mps ? t.map(function (_, i) { var x = tvx[i] - L.vx_mps[i], y = tvy[i] - L.vy_mps[i], z = tvz[i] - L.vz_mps[i]; return Math.sqrt(x * x + y * y + z * z); }) : null;
    var pix = L.det_u_px ? t.map(function (_, i) { return L.det_valid[i] ? Math.hypot(L.det_u_px[i], L.det_v_px[i]) : null; }) : null;
    var plots = h('div', {class: 'plots'}); side.appendChild(plots);
    plot(plots, 'distance to the target [m]', t, [['distance', L.distance_m]]);
    var sp = [['carrier', cs], ['target', ts]]; if (rs) sp.push(['relative', rs]);
    plot(plots, 'speeds [m/s] (target: differenced positions)', t, sp);
    var m = modeSeries(L.mode, modes);
    plot(plots, 'mode: ' + m.names.map(function (x, i) { return i + ' ' + x; }).join(', '), t, [['mode', m.y]], {ymin: -0.5, ymax: m.names.length - 0.5});
    if (pix) plot(plots, 'pixel error of valid detections |u, v| [px]', t, [['pixel error', pix]]);
    if (L.tilt_deg) {
      var maxTilt = cfg.controller && cfg.controller.thrust ? cfg.controller.thrust.max_tilt_deg : null;
      var ser = [['tilt', L.tilt_deg]]; if (maxTilt) ser.push(['tilt limit', t.map(function () { return maxTilt; }), '#999']);
      plot(plots, 'tilt [deg]', t, ser, {ymin: 0});
    }
    if (L.thrust0_n) {
      var tot = t.map(function (_, i) { var s = 0; for (var r = 0; r < 6; r++) { var v = L['thrust' + r + '_n']; if (v && v[i] !== null) s += v[i]; } return s; });
      plot(plots, 'total rotor thrust [N]', t, [['thrust', tot]], {ymin: 0});
    }
    replay(view, F, {nav: nav, t: t, n: n, play: play, scrub: scrub, speed: speed, camSel: camSel, clock: clock, info: info, layers: layerBox, names: m.names, modeIdx: m.y});
  }

  function replay(view, F, U) {
    var L = F.log, S = F.summary, t = U.t, n = U.n;
    var T3 = window.THREE;
    var renderer = null, scene, camera, controls, carrier, target, trailC, trailT, estimate = null;
    var R = F.replay || null, planLine = null, planDots = [], covMesh = null, decoys = [], trailLines = [];
    var drawn = [];  // the layers drawn, for the page (and the browser test)
    // The replay's settings (the flight's replay: section, summary.json config; older folders: these defaults).
    var RS = Object.assign({trail_s: 0, frustum_depth_m: 4, follow_min_distance_m: 2.5, follow_max_distance_m: 25, hidden_layers: []}, (S.config || {}).replay || {});
    var hideNow = hidden !== null ? hidden : (RS.hidden_layers || []);  // the page's "!hide=" wins over the flight's replay.hidden_layers
    function layer(key, label, objs) {
      var on = hideNow.indexOf(key) < 0;
      objs.forEach(function (o) { o.visible = on; });
      var cb = h('input', {type: 'checkbox', id: 'layer-' + key}); cb.checked = on;
      cb.addEventListener('change', function () { objs.forEach(function (o) { o.visible = cb.checked; }); show(k); });
      var lab = h('label'); lab.appendChild(cb); lab.appendChild(document.createTextNode(' ' + label + ' ')); U.layers.appendChild(lab);
      drawn.push(key); document.body.setAttribute('data-layers', drawn.join(','));
    }
    function findCamera(c) {
      var cand = [c.camera, c.perception && c.perception.camera];
      for (var i = 0; i < cand.length; i++) { var x = cand[i]; if (x && x.width_px && x.fx_px) return x; }
      return null;
    }
    function rIndex(tt) { if (!R) return -1; var rt = R.t_s, lo = 0, hi = rt.length - 1; if (hi < 0 || rt[0] > tt + 1e-9) return -1; while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (rt[mid] <= tt + 1e-9) lo = mid; else hi = mid - 1; } return lo; }
    var cfg = S.config || {};
    var ringR = F.net_radius_m;  // the model's net_rim geoms (experiments::kNetRadiusM)
    if (!T3) {
      view.appendChild(h('p', {class: 'bad'}, 'three.js was not found when the report was written (Debian libjs-three: scripts/setup.sh): no 3D view; the plots still follow the scrub bar.'));
    } else {
      renderer = new T3.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
      renderer.setSize(640, 480);
      renderer.setClearColor(0xcfe3f5);
      view.appendChild(renderer.domElement);
      var rc = renderer.domElement.getBoundingClientRect();  // where the 3D view is (the browser test crops its screenshot)
      document.body.setAttribute('data-canvas-rect', [rc.left, rc.top, rc.width, rc.height].map(Math.round).join(','));
      scene = new T3.Scene();
      camera = new T3.PerspectiveCamera(50, 640 / 480, 0.05, 2000);
      camera.up.set(0, 0, 1);
      scene.add(new T3.HemisphereLight(0xffffff, 0x667755, 0.9));
      var sun = new T3.DirectionalLight(0xffffff, 0.6); sun.position.set(20, -30, 50); scene.add(sun);
      // Ground (z = 0) with a 1 m grid around the flight.
      var xs = L.x_m.concat(L.target_x_m), ys = L.y_m.concat(L.target_y_m);
      var cx = (Math.min.apply(null, xs) + Math.max.apply(null, xs)) / 2, cy = (Math.min.apply(null, ys) + Math.max.apply(null, ys)) / 2;
      var span = Math.max(20, Math.ceil(Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs), Math.max.apply(null, ys) - Math.min.apply(null, ys)) / 10) * 10 + 20);
      var ground = new T3.Mesh(new T3.PlaneGeometry(span * 3, span * 3), new T3.MeshLambertMaterial({color: 0x9db58a}));
      ground.position.set(cx, cy, 0); scene.add(ground);
      // The terrain the flight flew over (terrain.json: the height field's samples, MuJoCo's layout:
      // row i at y = -h + 2h i/(n-1), column j at x likewise), drawn as its triangles.
      var terrainMesh = null;
      if (F.terrain && F.terrain.n >= 2 && F.terrain.heights_m && F.terrain.heights_m.length === F.terrain.n * F.terrain.n) {
        var TN = F.terrain.n, TH = F.terrain.half_size_m, tg = new (T3.PlaneBufferGeometry || T3.PlaneGeometry)(2 * TH, 2 * TH, TN - 1, TN - 1), tp = tg.attributes.position;
        // PlaneGeometry's vertices run row by row from +y to -y, x from -h to +h.
        for (var vi = 0; vi < tp.count; vi++) { var row = TN - 1 - Math.floor(vi / TN), colj = vi % TN; tp.setZ(vi, F.terrain.heights_m[row * TN + colj] + 0.02); }
        tg.computeVertexNormals();
        terrainMesh = new T3.Mesh(tg, new T3.MeshLambertMaterial({color: 0x8a7a5c}));
        scene.add(terrainMesh);
        var maxH = Math.max.apply(null, F.terrain.heights_m);
        document.body.setAttribute('data-terrain', TN + 'x' + TN + ',' + maxH.toFixed(2));
        layer('terrain', 'terrain (' + F.terrain.type + ', peak ' + maxH.toFixed(1) + ' m)', [terrainMesh]);
      }
      var grid = new T3.GridHelper(span, span, 0x556644, 0x7f9470); grid.rotation.x = Math.PI / 2; grid.position.set(Math.round(cx), Math.round(cy), 0.01); scene.add(grid);
      // Carrier: hexagonal body, six arms with rotors, the net ring (radius from the configuration) and the up camera.
      carrier = new T3.Group();
      var body = new T3.Mesh(new T3.CylinderGeometry(0.12, 0.12, 0.06, 6), new T3.MeshLambertMaterial({color: 0x333333}));
      body.rotation.x = Math.PI / 2; carrier.add(body);
      for (var r = 0; r < 6; r++) {
        var ang = r * Math.PI / 3;
        var arm = new T3.Mesh(new T3.BoxGeometry(0.22, 0.02, 0.02), new T3.MeshLambertMaterial({color: r < 2 ? 0xd62728 : 0x555555}));
        arm.position.set(0.15 * Math.cos(ang), 0.15 * Math.sin(ang), 0); arm.rotation.z = ang; carrier.add(arm);
        var rotor = new T3.Mesh(new T3.CylinderGeometry(0.1, 0.1, 0.005, 16), new T3.MeshLambertMaterial({color: 0x888888, transparent: true, opacity: 0.6}));
        rotor.rotation.x = Math.PI / 2; rotor.position.set(0.26 * Math.cos(ang), 0.26 * Math.sin(ang), 0.03); carrier.add(rotor);
      }
      var ring = new T3.Mesh(new T3.TorusGeometry(ringR, 0.012, 8, 48), new T3.MeshLambertMaterial({color: 0xff8800}));
      ring.position.z = 0.12; carrier.add(ring);
      var net = new T3.Mesh(new T3.CircleGeometry(ringR, 32), new T3.MeshBasicMaterial({color: 0xffaa44, transparent: true, opacity: 0.25, side: T3.DoubleSide}));
      net.position.z = 0.12; carrier.add(net);
      var cam = new T3.Mesh(new T3.ConeGeometry(0.04, 0.08, 12), new T3.MeshLambertMaterial({color: 0x1f77b4}));
      cam.rotation.x = Math.PI / 2; cam.position.z = 0.06; carrier.add(cam);
      scene.add(carrier);
      // Target: a small quadcopter-sized box with a red marker (the log has its position, not its attitude).
      // Target: a small quadcopter-sized box with a red marker and a yellow nose on its body +x, so its
      // attitude shows (replay.csv's target_q*: a recorded flight's quaternions; upright otherwise).
      target = new T3.Group();
      target.add(new T3.Mesh(new T3.BoxGeometry(0.3, 0.3, 0.08), new T3.MeshLambertMaterial({color: 0xc00000})));
      target.add(new T3.Mesh(new T3.SphereGeometry(0.08, 12, 8), new T3.MeshLambertMaterial({color: 0xff4444})));
      var nose = new T3.Mesh(new T3.BoxGeometry(0.16, 0.06, 0.06), new T3.MeshLambertMaterial({color: 0xffe000}));
      nose.position.x = 0.22; target.add(nose);
      scene.add(target);
      var targetAttitude = !!(R && R.target_qw);
      if (L.est_x_m) {
        estimate = new T3.Mesh(new T3.SphereGeometry(0.15, 12, 8), new T3.MeshBasicMaterial({color: 0x2ca02c, wireframe: true}));
        scene.add(estimate);
      }
      function trail(xa, ya, za, color) {
        var pos = new Float32Array(n * 3);
        for (var i = 0; i < n; i++) { pos[3 * i] = xa[i]; pos[3 * i + 1] = ya[i]; pos[3 * i + 2] = za[i]; }
        var g = new T3.BufferGeometry(); g.setAttribute('position', new T3.BufferAttribute(pos, 3));
        var l = new T3.Line(g, new T3.LineBasicMaterial({color: color})); scene.add(l); trailLines.push(l); return g;
      }
      trailC = trail(L.x_m, L.y_m, L.z_m, 0x1f4e79);
      trailT = trail(L.target_x_m, L.target_y_m, L.target_z_m, 0xc00000);
      layer('trails', 'trails', [trailLines[0], trailLines[1]]);
      if (estimate) layer('estimate', 'estimate', [estimate]);
      // The up camera's frustum: it looks along body +z, image right = body +x,
      // image down = body +y (models/hexacopter.xml up_camera); nominal mount
      // (the flight's random mounting tilt is not drawn), 4 m deep.
      var camCfg = findCamera(cfg);
      if (camCfg) {
        var tx = camCfg.width_px / (2 * camCfg.fx_px), ty = camCfg.height_px / (2 * camCfg.fy_px), D = RS.frustum_depth_m;
        var fr = new T3.Group();
        var apex = new T3.Vector3(0, 0, 0.06), cs4 = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(function (c) { return new T3.Vector3(c[0] * tx * D, c[1] * ty * D, 0.06 + D); });
        var ep = [];
        cs4.forEach(function (c, i) { var d = cs4[(i + 1) % 4]; ep.push(apex.x, apex.y, apex.z, c.x, c.y, c.z, c.x, c.y, c.z, d.x, d.y, d.z); });
        var eg = new T3.BufferGeometry(); eg.setAttribute('position', new T3.BufferAttribute(new Float32Array(ep), 3));
        fr.add(new T3.LineSegments(eg, new T3.LineBasicMaterial({color: 0xffd000})));
        var fp = [];
        cs4.forEach(function (c, i) { var d = cs4[(i + 1) % 4]; fp.push(apex.x, apex.y, apex.z, c.x, c.y, c.z, d.x, d.y, d.z); });
        var fg = new T3.BufferGeometry(); fg.setAttribute('position', new T3.BufferAttribute(new Float32Array(fp), 3));
        fr.add(new T3.Mesh(fg, new T3.MeshBasicMaterial({color: 0xffd000, transparent: true, opacity: 0.18, side: T3.DoubleSide, depthWrite: false})));
        carrier.add(fr);
        layer('frustum', 'camera frustum', [fr]);
      }
      if (R) {
        // The active plan (replay.csv: the controller's trajectory sampled ahead of now).
        var planN = 0; while (R['plan' + planN + '_x_m']) planN++;
        if (planN >= 2) {
          var pp = new Float32Array(planN * 3), pg = new T3.BufferGeometry(); pg.setAttribute('position', new T3.BufferAttribute(pp, 3));
          planLine = new T3.Line(pg, new T3.LineBasicMaterial({color: 0x8000ff}));
          var planGroup = new T3.Group(); planGroup.add(planLine);
          for (var q = 0; q < planN; q++) { var dot = new T3.Mesh(new T3.SphereGeometry(0.05, 8, 6), new T3.MeshBasicMaterial({color: 0x8000ff})); planDots.push(dot); planGroup.add(dot); }
          scene.add(planGroup); planLine.userData.n = planN;
          layer('plan', 'active plan', [planGroup]);
        }
        // The estimate's position covariance: an ellipsoid on its 1-sigma principal axes.
        if (R.est_axis0_x_m) {
          covMesh = new T3.Mesh(new T3.SphereGeometry(1, 16, 12), new T3.MeshBasicMaterial({color: 0x00c060, transparent: true, opacity: 0.35, depthWrite: false}));
          covMesh.matrixAutoUpdate = false; scene.add(covMesh);
          layer('covariance', 'estimate 1-sigma ellipsoid', [covMesh]);
          U.camSel.appendChild(h('option', {value: 'estimate'}, 'close-up on the estimate'));
        }
        var nd = 0; while (R['decoy' + nd + '_x_m']) nd++;
        if (nd) {
          var dg = new T3.Group();
          for (var j = 0; j < nd; j++) { var dm = new T3.Mesh(new T3.SphereGeometry(0.15, 12, 8), new T3.MeshLambertMaterial({color: 0x00a0ff})); decoys.push(dm); dg.add(dm); }
          scene.add(dg);
          layer('decoys', nd + ' decoys', [dg]);
        }
      }
      controls = new T3.OrbitControls(camera, renderer.domElement);
      camera.position.set(L.x_m[0] - 4, L.y_m[0] - 5, L.z_m[0] + 2.5);
      controls.target.set(L.x_m[0], L.y_m[0], L.z_m[0]);
      controls.update();
    }
    var shown = false, k = 0, playing = startT === null, time = t[0], last = null;
    function index(tt) { var lo = 0, hi = n - 1; while (lo < hi) { var mid = (lo + hi + 1) >> 1; if (t[mid] <= tt) lo = mid; else hi = mid - 1; } return lo; }
    function show(i) {
      k = i; U.scrub.value = i;
      U.clock.textContent = ' t = ' + t[i].toFixed(2) + ' / ' + t[n - 1].toFixed(2) + ' s';
      U.info.textContent = 'mode ' + U.names[U.modeIdx[i]] + ', distance ' + fmt(L.distance_m[i]) + ' m, carrier (' + fmt(L.x_m[i]) + ', ' + fmt(L.y_m[i]) + ', ' + fmt(L.z_m[i]) + ') m';
      document.body.setAttribute('data-frame', i);
      moveCursors(t[i]);
      if (!renderer) return;
      var prev = shown ? new T3.Vector3().copy(carrier.position) : null;
      shown = true;
      carrier.position.set(L.x_m[i], L.y_m[i], L.z_m[i]);
      carrier.quaternion.set(L.qx[i], L.qy[i], L.qz[i], L.qw[i]).normalize();
      target.position.set(L.target_x_m[i], L.target_y_m[i], L.target_z_m[i]);
      var rq = rIndex(t[i]);
      if (targetAttitude && rq >= 0 && R.target_qw[rq] !== null) {
        target.quaternion.set(R.target_qx[rq], R.target_qy[rq], R.target_qz[rq], R.target_qw[rq]).normalize();
        document.body.setAttribute('data-target-quat', [R.target_qw[rq], R.target_qx[rq], R.target_qy[rq], R.target_qz[rq]].join(','));
      }
      if (estimate) { var ok = L.est_x_m[i] !== null; estimate.visible = ok && document.getElementById('layer-estimate').checked; if (ok) estimate.position.set(L.est_x_m[i], L.est_y_m[i], L.est_z_m[i]); }
      var t0i = RS.trail_s > 0 ? index(t[i] - RS.trail_s) : 0;
      trailC.setDrawRange(t0i, i + 1 - t0i); trailT.setDrawRange(t0i, i + 1 - t0i);
      var ri = rIndex(t[i]);
      if (planLine) {
        var pa = planLine.geometry.attributes.position, cnt = 0;
        for (var q = 0; q < planLine.userData.n; q++) {
          var px = ri >= 0 ? R['plan' + q + '_x_m'][ri] : null;
          planDots[q].visible = px !== null;
          if (px === null) continue;
          var py = R['plan' + q + '_y_m'][ri], pz = R['plan' + q + '_z_m'][ri];
          pa.setXYZ(cnt++, px, py, pz); planDots[q].position.set(px, py, pz);
        }
        pa.needsUpdate = true; planLine.geometry.setDrawRange(0, cnt);
      }
      if (covMesh) {
        var ok2 = ri >= 0 && R.est_valid[ri] === 1 && R.est_axis0_x_m[ri] !== null;
        covMesh.userData.ok = ok2;
        covMesh.visible = ok2 && document.getElementById('layer-covariance').checked;
        if (ok2) {
          var A = [0, 1, 2].map(function (a) { return ['x', 'y', 'z'].map(function (c) { return R['est_axis' + a + '_' + c + '_m'][ri] || 0; }); });
          // A degenerate axis (a known direction) is drawn 1 mm thick, not flat.
          A = A.map(function (v) { var l = Math.hypot(v[0], v[1], v[2]); return l > 1e-3 ? v : [v[0] + 1e-3, v[1], v[2]]; });
          covMesh.matrix.set(A[0][0], A[1][0], A[2][0], R.est_x_m[ri], A[0][1], A[1][1], A[2][1], R.est_y_m[ri], A[0][2], A[1][2], A[2][2], R.est_z_m[ri], 0, 0, 0, 1);
        }
      }
      decoys.forEach(function (dm, j) { var x = ri >= 0 ? R['decoy' + j + '_x_m'][ri] : null; if (x !== null) dm.position.set(x, R['decoy' + j + '_y_m'][ri], R['decoy' + j + '_z_m'][ri]); });
      if (U.camSel.value === 'estimate' && covMesh && covMesh.userData.ok) {
        // Side-on to the ellipsoid's largest axis, near enough that it fills about half the view.
        var ax = new T3.Vector3(R.est_axis0_x_m[ri] || 0, R.est_axis0_y_m[ri] || 0, R.est_axis0_z_m[ri] || 0), l0 = Math.max(ax.length(), 0.05);
        var side = new T3.Vector3().crossVectors(ax, new T3.Vector3(0, 0, 1));
        if (side.length() < 1e-6 * l0) side.set(1, 0, 0);
        side.normalize();
        var ep = new T3.Vector3(R.est_x_m[ri], R.est_y_m[ri], R.est_z_m[ri]);
        camera.position.copy(ep).addScaledVector(side, Math.max(0.4, 2.2 * l0 / Math.tan(25 * Math.PI / 180)));
        controls.target.copy(ep);
      } else if (U.camSel.value === 'follow' || U.camSel.value === 'estimate') {
        // Behind and above the carrier, looking at the pair; closer as they close.
        var mid = new T3.Vector3().addVectors(carrier.position, target.position).multiplyScalar(0.5);
        var d = Math.max(RS.follow_min_distance_m, Math.min(RS.follow_max_distance_m, 1.6 * L.distance_m[i] + 2));
        var vx = L.vx_mps ? L.vx_mps[i] : 0, vy = L.vy_mps ? L.vy_mps[i] : 0, vn = Math.hypot(vx, vy);
        var bx = vn > 0.3 ? -vx / vn : -1, by = vn > 0.3 ? -vy / vn : 0;
        camera.position.set(carrier.position.x + bx * d, carrier.position.y + by * d, carrier.position.z + 0.25 * d);
        controls.target.copy(mid);
      } else {
        // Orbit: the view moves with the carrier, the user's angle and zoom stay.
        if (prev) {
          var delta = new T3.Vector3().subVectors(carrier.position, prev);
          camera.position.add(delta); controls.target.add(delta);
        }
      }
      controls.update();
      renderer.render(scene, camera);
      if (covMesh) covGeometry();
    }
    // Where the covariance ellipsoid is on the canvas: the convex hull of its
    // projected surface (area in px) and its bounding box (the browser test
    // checks the drawn pixels against both).
    function covGeometry() {
      if (!covMesh.visible) { document.body.setAttribute('data-cov-area', '0'); return; }
      camera.updateMatrixWorld(); covMesh.updateMatrixWorld(true);
      var W = renderer.domElement.width, H = renderer.domElement.height, pts = [];
      for (var a = 0; a <= 24; a++) for (var b = 0; b <= 12; b++) {
        var th = a / 24 * 2 * Math.PI, ph = b / 12 * Math.PI;
        var v = new T3.Vector3(Math.sin(ph) * Math.cos(th), Math.sin(ph) * Math.sin(th), Math.cos(ph)).applyMatrix4(covMesh.matrixWorld).project(camera);
        if (v.z < -1 || v.z > 1) return document.body.setAttribute('data-cov-area', '-1');  // not wholly in view depth
        pts.push([(v.x + 1) / 2 * W, (1 - v.y) / 2 * H]);
      }
      pts.sort(function (p, q) { return p[0] - q[0] || p[1] - q[1]; });
      function cross(o, p, q) { return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]); }
      var lo = [], hi = [];
      pts.forEach(function (p) { while (lo.length >= 2 && cross(lo[lo.length - 2], lo[lo.length - 1], p) <= 0) lo.pop(); lo.push(p); });
      for (var i = pts.length - 1; i >= 0; i--) { var p = pts[i]; while (hi.length >= 2 && cross(hi[hi.length - 2], hi[hi.length - 1], p) <= 0) hi.pop(); hi.push(p); }
      var hull = lo.slice(0, -1).concat(hi.slice(0, -1)), area = 0;
      for (var j = 0; j < hull.length; j++) { var A = hull[j], B = hull[(j + 1) % hull.length]; area += A[0] * B[1] - B[0] * A[1]; }
      var xs = hull.map(function (p) { return p[0]; }), ys = hull.map(function (p) { return p[1]; });
      document.body.setAttribute('data-cov-area', Math.abs(area / 2).toFixed(1));
      document.body.setAttribute('data-cov-bbox', [Math.min.apply(null, xs), Math.min.apply(null, ys), Math.max.apply(null, xs), Math.max.apply(null, ys)].map(function (x) { return x.toFixed(1); }).join(','));
    }
    function setPlaying(p) { playing = p; U.play.textContent = p ? 'pause' : 'play'; last = null; }
    U.play.addEventListener('click', function () { if (!playing && k >= n - 1) { time = t[0]; } setPlaying(!playing); });
    U.scrub.addEventListener('input', function () { setPlaying(false); time = t[+U.scrub.value]; show(+U.scrub.value); });
    U.camSel.addEventListener('change', function () { show(k); });
    if (controls) controls.addEventListener('change', function () { if (!playing) renderer.render(scene, camera); });
    function tick(now) {
      if (playing) {
        if (last !== null) time += (now - last) / 1000 * parseFloat(U.speed.value);
        last = now;
        if (time >= t[n - 1]) { time = t[n - 1]; setPlaying(false); }
        var i = index(time); if (i !== k || !renderer) show(i);
      }
      requestAnimationFrame(tick);
    }
    if (startView && [].some.call(U.camSel.options, function (o) { return o.value === startView; })) U.camSel.value = startView;
    U.nav.seek = function (tt, playIt) { time = Math.max(t[0], Math.min(t[n - 1], tt)); setPlaying(!!playIt); show(index(time)); };
    if (startT !== null) { time = startT; setPlaying(false); }
    show(index(time));
    requestAnimationFrame(tick);
  }
})();
