// Small SVG plotting helpers shared by the report's pages (no library, no network).
var RMP = (function () {
  var NS = 'http://www.w3.org/2000/svg';
  var COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];
  function el(tag, attrs, parent) {
    var e = document.createElementNS(NS, tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function h(tag, attrs, text) {
    var e = document.createElement(tag);
    if (attrs) for (var k in attrs) { if (k === 'class') e.className = attrs[k]; else e.setAttribute(k, attrs[k]); }
    if (text !== undefined && text !== null) e.textContent = text;
    return e;
  }
  function fmt(v, d) {
    if (v === null || v === undefined || (typeof v === 'number' && !isFinite(v))) return '–';
    if (typeof v !== 'number') return String(v);
    if (d === undefined) d = Math.abs(v) >= 100 ? 1 : (Math.abs(v) >= 1 ? 2 : 3);
    return Number.isInteger(v) ? String(v) : v.toFixed(d);
  }
  function pct(x) { return (100 * x).toFixed(0) + ' %'; }
  function niceTicks(lo, hi, n) {
    if (!(hi > lo)) { hi = lo + 1; }
    var step = Math.pow(10, Math.floor(Math.log10((hi - lo) / n)));
    var err = (hi - lo) / n / step;
    if (err >= 7.5) step *= 10; else if (err >= 3.5) step *= 5; else if (err >= 1.5) step *= 2;
    var t = [], v = Math.ceil(lo / step) * step;
    for (; v <= hi + 1e-9 * step; v += step) t.push(Math.abs(v) < 1e-12 ? 0 : v);
    return t;
  }
  // A plot frame: returns {svg, x(v), y(v), g} with axes drawn.
  function frame(parent, o) {
    var W = o.width || 420, H = o.height || 220, L = 46, R = 10, T = 16, B = 30;
    var box = h('div', {class: 'plot'});
    if (o.title) box.appendChild(h('div', {class: 'title'}, o.title));
    var svg = el('svg', {width: W, height: H, viewBox: '0 0 ' + W + ' ' + H}, box);
    parent.appendChild(box);
    var x0 = o.xmin, x1 = o.xmax, y0 = o.ymin, y1 = o.ymax;
    if (!(x1 > x0)) x1 = x0 + 1;
    if (!(y1 > y0)) y1 = y0 + 1;
    var f = {svg: svg, box: box, W: W, H: H,
      x: function (v) { return L + (v - x0) / (x1 - x0) * (W - L - R); },
      y: function (v) { return H - B - (v - y0) / (y1 - y0) * (H - T - B); }};
    el('rect', {x: L, y: T, width: W - L - R, height: H - T - B, fill: '#fff', stroke: '#999'}, svg);
    if (!o.noXTicks) niceTicks(x0, x1, 6).forEach(function (t) {
      el('line', {x1: f.x(t), x2: f.x(t), y1: H - B, y2: H - B + 4, stroke: '#666'}, svg);
      el('text', {x: f.x(t), y: H - B + 15, 'text-anchor': 'middle'}, svg).textContent = String(parseFloat(t.toFixed(6)));
    });
    niceTicks(y0, y1, 5).forEach(function (t) {
      el('line', {x1: L, x2: W - R, y1: f.y(t), y2: f.y(t), stroke: '#eee'}, svg);
      el('text', {x: L - 4, y: f.y(t) + 4, 'text-anchor': 'end'}, svg).textContent = String(parseFloat(t.toFixed(6)));
    });
    if (o.xlabel) el('text', {x: (L + W - R) / 2, y: H - 3, 'text-anchor': 'middle'}, svg).textContent = o.xlabel;
    if (o.ylabel) el('text', {x: 4, y: 11, 'text-anchor': 'start', fill: '#444'}, svg).textContent = o.ylabel;
    return f;
  }
  function color(s, i) { return s && s.color ? s.color : COLORS[i % COLORS.length]; }
  function legend(parent, names, colors) {
    var d = h('div', {class: 'legend'});
    names.forEach(function (n, i) {
      var s = h('span'); var c = h('i'); c.style.background = colors ? colors[i] : COLORS[i % COLORS.length];
      s.appendChild(c); s.appendChild(document.createTextNode(n)); d.appendChild(s);
    });
    parent.appendChild(d);
  }
  // Line plot of series [{name, x:[], y:[]}]; null y values break the line.
  function lines(parent, series, o) {
    var xs = [], ys = [];
    series.forEach(function (s) { s.x.forEach(function (v, i) { if (s.y[i] !== null && isFinite(s.y[i])) { xs.push(v); ys.push(s.y[i]); } }); });
    var f = frame(parent, Object.assign({xmin: Math.min.apply(null, xs.concat([0])), xmax: Math.max.apply(null, xs.concat([1])),
      ymin: o.ymin !== undefined ? o.ymin : Math.min.apply(null, ys.concat([0])), ymax: o.ymax !== undefined ? o.ymax : Math.max.apply(null, ys.concat([1])) * 1.05}, o));
    series.forEach(function (s, si) {
      var d = '', pen = false;
      for (var i = 0; i < s.x.length; i++) {
        var v = s.y[i];
        if (v === null || !isFinite(v)) { pen = false; continue; }
        d += (pen ? 'L' : 'M') + f.x(s.x[i]).toFixed(1) + ' ' + f.y(v).toFixed(1);
        pen = true;
      }
      el('path', {d: d, fill: 'none', stroke: s.color || COLORS[si % COLORS.length], 'stroke-width': 1.5, 'class': 'series'}, f.svg);
    });
    if (series.length > 1 || o.legend) legend(f.box, series.map(function (s) { return s.name; }), series.map(color));
    return f;
  }
  // Rates with intervals: groups [{name, items:[{label, k, n, lo, hi}]}] drawn as dots with whiskers.
  function ciPoints(parent, s, o) {
    var f = frame(parent, Object.assign({ymin: 0, ymax: 1}, o));
    s.forEach(function (c, ci) {
      var col = color(c, ci), d = '';
      c.points.forEach(function (p, i) {
        var x = f.x(p.x), off = (ci - (s.length - 1) / 2) * 3;
        el('line', {x1: x + off, x2: x + off, y1: f.y(p.lo), y2: f.y(p.hi), stroke: col, 'stroke-width': 1.5}, f.svg);
        el('circle', {cx: x + off, cy: f.y(p.rate), r: 3, fill: col, 'class': 'series-point'}, f.svg).appendChild(el('title', {})).textContent =
          c.name + ': ' + p.k + '/' + p.n + ' [' + pct(p.lo) + ', ' + pct(p.hi) + ']';
        d += (i ? 'L' : 'M') + (x + off).toFixed(1) + ' ' + f.y(p.rate).toFixed(1);
      });
      if (o.connect) el('path', {d: d, fill: 'none', stroke: col, 'stroke-width': 1, 'class': 'series'}, f.svg);
    });
    legend(f.box, s.map(function (c) { return c.name; }), s.map(color));
    return f;
  }
  // Horizontal stacked bars: rows [{name, parts:{key: count}}].
  function stacked(parent, rows, keys, o) {
    var W = o.width || 420, rowH = 18, L = 120, H = rows.length * rowH + 10;
    var box = h('div', {class: 'plot'});
    if (o.title) box.appendChild(h('div', {class: 'title'}, o.title));
    var svg = el('svg', {width: W, height: H}, box);
    rows.forEach(function (r, i) {
      var tot = 0; keys.forEach(function (k) { tot += r.parts[k] || 0; });
      var x = L, y = 5 + i * rowH;
      el('text', {x: L - 4, y: y + 12, 'text-anchor': 'end'}, svg).textContent = r.name;
      keys.forEach(function (k, ki) {
        var v = r.parts[k] || 0; if (!v || !tot) return;
        var w = v / tot * (W - L - 10);
        el('rect', {x: x, y: y, width: w, height: rowH - 4, fill: COLORS[ki % COLORS.length]}, svg).appendChild(el('title', {})).textContent = k + ': ' + v;
        x += w;
      });
    });
    parent.appendChild(box);
    legend(box, keys);
  }
  // Histograms of several samples on one axis: samples [{name, values:[]}].
  function histograms(parent, samples, o) {
    var all = [];
    samples.forEach(function (s) { s.values.forEach(function (v) { if (v !== null && isFinite(v)) all.push(v); }); });
    if (!all.length) { parent.appendChild(h('p', {class: 'muted'}, (o.title || '') + ': no values')); return null; }
    var lo = o.xmin !== undefined ? o.xmin : Math.min.apply(null, all), hi = Math.max.apply(null, all);
    if (!(hi > lo)) hi = lo + 1;
    var nb = o.bins || 20, bw = (hi - lo) / nb, ymax = 0;
    var counts = samples.map(function (s) {
      var c = new Array(nb).fill(0);
      s.values.forEach(function (v) { if (v === null || !isFinite(v)) return; c[Math.min(nb - 1, Math.max(0, Math.floor((v - lo) / bw)))]++; });
      c.forEach(function (x) { ymax = Math.max(ymax, x); });
      return c;
    });
    var f = frame(parent, Object.assign({xmin: lo, xmax: hi, ymin: 0, ymax: ymax * 1.05, ylabel: 'flights'}, o));
    counts.forEach(function (c, si) {
      var d = 'M' + f.x(lo) + ' ' + f.y(0);
      c.forEach(function (v, b) { d += 'L' + f.x(lo + b * bw).toFixed(1) + ' ' + f.y(v).toFixed(1) + 'L' + f.x(lo + (b + 1) * bw).toFixed(1) + ' ' + f.y(v).toFixed(1); });
      d += 'L' + f.x(hi) + ' ' + f.y(0);
      el('path', {d: d, fill: 'none', stroke: color(samples[si], si), 'stroke-width': 1.5, 'class': 'series'}, f.svg);
    });
    legend(f.box, samples.map(function (s) { return s.name + ' (' + s.values.filter(function (v) { return v !== null; }).length + ')'; }), samples.map(color));
    return f;
  }
  return {el: el, h: h, fmt: fmt, pct: pct, frame: frame, lines: lines, ciPoints: ciPoints, stacked: stacked,
          histograms: histograms, legend: legend, COLORS: COLORS};
})();
