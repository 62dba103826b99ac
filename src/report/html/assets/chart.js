// The report page's interactive charts, drawn as SVG from the JSON in each study's
// <script class="chart-data"> (src/report/html/charts.rs gives its form). Hover shows the values
// under the pointer, dragging a box zooms to it (a flat drag: that axis only), a double click or
// "Reset zoom" goes back to the first view ("Whole range": every series' extent, where the first
// view is narrower); a legend entry hides or shows its series.
// With the URL fragment #selftest the page checks its own charts after building them and writes
// the outcome into the element #selftest-result (read by tests/it/outputs.rs in a browser).
(function () {
  'use strict';
  var NS = 'http://www.w3.org/2000/svg';
  var COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2',
    '#7f7f7f', '#bcbd22', '#17becf'];
  var HEIGHT = 380;
  var M = { left: 78, right: 18, top: 14, bottom: 46 };

  function node(name, attrs, parent) {
    var e = document.createElementNS(NS, name);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }

  function html(name, cls, parent, text) {
    var e = document.createElement(name);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  // A value for reading: 5 significant figures, exponent form when very small or large.
  function fmt(v) {
    if (v === 0) return '0';
    var a = Math.abs(v);
    if (a < 1e-3 || a >= 1e6) return v.toExponential(4).replace(/\.?0+e/, 'e');
    return String(Number(v.toPrecision(5)));
  }

  // 1, 2 or 5 times a power of ten, about `count` ticks over [lo, hi].
  function niceTicks(lo, hi, count) {
    var raw = (hi - lo) / count;
    var mag = Math.pow(10, Math.floor(Math.log10(raw)));
    var r = raw / mag;
    var step = (r < 1.5 ? 1 : r < 3 ? 2 : r < 7 ? 5 : 10) * mag;
    var ticks = [];
    for (var t = Math.ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
      ticks.push(Math.abs(t) < step * 1e-9 ? 0 : Number(t.toPrecision(12)));
    }
    return { ticks: ticks, step: step };
  }

  function tickLabel(v, step) {
    if (v === 0) return '0';
    var a = Math.abs(v);
    if (a < 1e-3 || a >= 1e6) return v.toExponential(Math.max(0, Math.min(6, Math.round(Math.log10(a / step))))).replace('e+', 'e');
    var decimals = Math.max(0, Math.min(10, -Math.floor(Math.log10(step) + 1e-9)));
    return v.toFixed(decimals);
  }

  // Ticks of an axis over [lo, hi] in axis space (log10 of the value on a log axis), as
  // { at: axis-space position, label }.
  function axisTicks(lo, hi, log, count) {
    if (!log) {
      var n = niceTicks(lo, hi, count);
      return n.ticks.map(function (t) { return { at: t, label: tickLabel(t, n.step) }; });
    }
    if (hi - lo >= 1.5) {
      var every = Math.max(1, Math.ceil((hi - lo) / count));
      var out = [];
      for (var e = Math.ceil(lo); e <= Math.floor(hi); e++) {
        if (e % every === 0) out.push({ at: e, label: Math.abs(e) < 4 ? String(Math.pow(10, e)) : '1e' + e });
      }
      return out;
    }
    var m = niceTicks(Math.pow(10, lo), Math.pow(10, hi), count);
    return m.ticks.filter(function (t) { return t > 0; })
      .map(function (t) { return { at: Math.log10(t), label: tickLabel(t, m.step) }; });
  }

  function Chart(parent, spec, index) {
    this.spec = spec;
    this.index = index;
    this.logY = !!spec.y.log;
    this.hidden = spec.series.map(function () { return false; });
    this.series = spec.series.map(function (s) {
      var monotone = true;
      for (var i = 1; i < s.x.length; i++) if (s.x[i] < s.x[i - 1]) { monotone = false; break; }
      return { name: s.name, style: s.style, x: s.x, y: s.y, color: s.color, monotone: monotone };
    });
    this.box = html('div', 'chart', parent);
    this.box.setAttribute('data-title', spec.title);
    html('div', 'title', this.box, spec.title);
    this.width = Math.max(480, Math.round(parent.clientWidth || 900));
    this.svg = node('svg', { viewBox: '0 0 ' + this.width + ' ' + HEIGHT, role: 'img' }, this.box);
    node('title', {}, this.svg).textContent = spec.title;
    this.pw = this.width - M.left - M.right;
    this.ph = HEIGHT - M.top - M.bottom;
    this.tip = html('div', 'tip', this.box);
    this.tools(spec);
    this.legend();
    this.reset();
  }

  Chart.prototype.tools = function (spec) {
    var self = this;
    var tools = html('div', 'tools', this.box);
    var reset = html('button', '', tools, 'Reset zoom');
    reset.type = 'button';
    reset.addEventListener('click', function () { self.reset(); });
    if (spec.y.range) {
      var all = html('button', '', tools, 'Whole range');
      all.type = 'button';
      all.addEventListener('click', function () { self.whole(false); });
    }
    if (spec.y.toggle) {
      var label = html('label', '', tools);
      var box = html('input', '', label);
      box.type = 'checkbox';
      box.checked = this.logY;
      label.appendChild(document.createTextNode(' log ' + spec.y.label + ' '));
      box.addEventListener('change', function () { self.logY = box.checked; self.reset(); });
    }
    html('span', 'hint', tools, 'drag to zoom · double-click to reset' + (this.series.length > 1 ? ' · click a legend entry to hide it' : ''));
  };

  Chart.prototype.legend = function () {
    var self = this;
    if (this.series.length < 2) return;
    var legend = html('div', 'legend', this.box);
    this.series.forEach(function (s, i) {
      var item = html('span', '', legend);
      var swatch = html('i', '', item);
      swatch.style.background = self.color(i);
      item.appendChild(document.createTextNode(s.name));
      item.addEventListener('click', function () {
        self.hidden[i] = !self.hidden[i];
        item.classList.toggle('off', self.hidden[i]);
        self.draw();
      });
    });
  };

  Chart.prototype.color = function (k) {
    return this.series[k].color || COLORS[k % COLORS.length];
  };

  Chart.prototype.ax = function (v, isY) {
    if (isY && this.logY) return v > 0 ? Math.log10(v) : NaN;
    if (!isY && this.spec.x.log) return v > 0 ? Math.log10(v) : NaN;
    return v;
  };

  Chart.prototype.value = function (a, isY) {
    return (isY ? this.logY : this.spec.x.log) ? Math.pow(10, a) : a;
  };

  // The first view, kept as `home`: the whole range of the visible series (a little margin in
  // y), or the specification's y range.
  Chart.prototype.reset = function () {
    this.whole(true);
  };

  // The whole range of the visible series; `first`: the specification's y range if it has one.
  Chart.prototype.whole = function (first) {
    var x = [Infinity, -Infinity], y = [Infinity, -Infinity];
    var self = this;
    this.series.forEach(function (s, k) {
      if (self.hidden[k]) return;
      for (var i = 0; i < s.x.length; i++) {
        var a = self.ax(s.x[i], false), b = self.ax(s.y[i], true);
        if (!isFinite(a) || !isFinite(b)) continue;
        if (a < x[0]) x[0] = a;
        if (a > x[1]) x[1] = a;
        if (b < y[0]) y[0] = b;
        if (b > y[1]) y[1] = b;
      }
    });
    [x, y].forEach(function (r) {
      if (!isFinite(r[0])) { r[0] = 0; r[1] = 1; }
      if (r[1] - r[0] < 1e-12 * Math.max(1, Math.abs(r[0]))) {
        var d = Math.abs(r[0]) * 0.1 || 1;
        r[0] -= d; r[1] += d;
      }
    });
    var pad = (y[1] - y[0]) * 0.04;
    this.view = { x: x, y: [y[0] - pad, y[1] + pad] };
    if (first && this.spec.y.range && !this.logY) this.view.y = this.spec.y.range.slice();
    this.equalise();
    this.home = { x: this.view.x.slice(), y: this.view.y.slice() };
    this.draw();
  };

  // Equal scale on both axes (an orbit): the range that is narrower per pixel grows about its
  // centre.
  Chart.prototype.equalise = function () {
    if (!this.spec.equal) return;
    var v = this.view;
    var ux = (v.x[1] - v.x[0]) / this.pw, uy = (v.y[1] - v.y[0]) / this.ph;
    var u = Math.max(ux, uy);
    var cx = (v.x[0] + v.x[1]) / 2, cy = (v.y[0] + v.y[1]) / 2;
    v.x = [cx - u * this.pw / 2, cx + u * this.pw / 2];
    v.y = [cy - u * this.ph / 2, cy + u * this.ph / 2];
  };

  Chart.prototype.px = function (a) {
    return M.left + (a - this.view.x[0]) / (this.view.x[1] - this.view.x[0]) * this.pw;
  };

  Chart.prototype.py = function (b) {
    return M.top + (1 - (b - this.view.y[0]) / (this.view.y[1] - this.view.y[0])) * this.ph;
  };

  Chart.prototype.draw = function () {
    this.equalise();
    while (this.svg.childNodes.length > 1) this.svg.removeChild(this.svg.lastChild);
    var svg = this.svg, self = this, spec = this.spec;
    var clip = 'rotor-clip-' + this.index;
    var defs = node('defs', {}, svg);
    node('rect', { x: M.left, y: M.top, width: this.pw, height: this.ph }, node('clipPath', { id: clip }, defs));
    node('rect', { x: M.left, y: M.top, width: this.pw, height: this.ph, fill: '#fff', stroke: '#888' }, svg);
    axisTicks(this.view.x[0], this.view.x[1], spec.x.log, Math.max(3, Math.round(this.pw / 110))).forEach(function (t) {
      var x = self.px(t.at);
      node('line', { x1: x, x2: x, y1: M.top, y2: M.top + self.ph, stroke: '#e4e4e4' }, svg);
      node('text', { x: x, y: M.top + self.ph + 17, 'text-anchor': 'middle', 'font-size': 12 }, svg).textContent = t.label;
    });
    axisTicks(this.view.y[0], this.view.y[1], this.logY, Math.max(3, Math.round(this.ph / 60))).forEach(function (t) {
      var y = self.py(t.at);
      node('line', { x1: M.left, x2: M.left + self.pw, y1: y, y2: y, stroke: '#e4e4e4' }, svg);
      node('text', { x: M.left - 6, y: y + 4, 'text-anchor': 'end', 'font-size': 12 }, svg).textContent = t.label;
    });
    node('text', { x: M.left + this.pw / 2, y: HEIGHT - 8, 'text-anchor': 'middle', 'font-size': 13 }, svg)
      .textContent = spec.x.label + (spec.x.unit ? ' [' + spec.x.unit + ']' : '');
    node('text', { x: 14, y: M.top + this.ph / 2, 'text-anchor': 'middle', 'font-size': 13,
      transform: 'rotate(-90 14 ' + (M.top + this.ph / 2) + ')' }, svg)
      .textContent = spec.y.label + (spec.y.unit ? ' [' + spec.y.unit + ']' : '');
    var plot = node('g', { 'clip-path': 'url(#' + clip + ')' }, svg);
    this.series.forEach(function (s, k) {
      if (!self.hidden[k]) self.drawSeries(plot, s, self.color(k));
    });
    this.marks = node('g', {}, svg);
    this.band = node('rect', { fill: 'rgba(31,119,180,0.12)', stroke: '#1f77b4', 'stroke-dasharray': '4 3', visibility: 'hidden' }, svg);
    this.overlay = node('rect', { x: M.left, y: M.top, width: this.pw, height: this.ph, fill: 'transparent',
      'pointer-events': 'all', cursor: 'crosshair' }, svg);
    this.listen();
  };

  // Each pixel column's first, lowest, highest and last point, in order: the line looks the
  // same (its envelope is kept, no peak is lost) with at most 4 points a column.
  function envelope(points) {
    var out = [], column = [];
    var flush = function () {
      if (!column.length) return;
      var lo = column[0], hi = column[0];
      column.forEach(function (p) { if (p[1] < lo[1]) lo = p; if (p[1] > hi[1]) hi = p; });
      var mid = lo[0] <= hi[0] ? [lo, hi] : [hi, lo];
      out.push(column[0], mid[0], mid[1], column[column.length - 1]);
      column = [];
    };
    points.forEach(function (p) {
      if (column.length && Math.floor(p[0]) !== Math.floor(column[0][0])) flush();
      column.push(p);
    });
    flush();
    return out;
  }

  // A series' path through its points inside the view (past 3 points per pixel column, a
  // monotone series' envelope), and its markers.
  Chart.prototype.drawSeries = function (parent, s, color) {
    var self = this;
    var pts = [];
    for (var i = 0; i < s.x.length; i++) {
      var a = this.ax(s.x[i], false), b = this.ax(s.y[i], true);
      pts.push(isFinite(a) && isFinite(b) ? [this.px(a), this.py(b)] : null);
    }
    if (s.style.indexOf('line') === 0 || s.style === 'dash') {
      // Runs of drawable points (a point off a log axis breaks the line), far outside the view
      // dropped.
      var runs = [], run = [];
      pts.forEach(function (p) {
        var off = !p || (s.monotone && (p[0] < M.left - self.pw || p[0] > M.left + 2 * self.pw));
        if (off) { if (run.length) runs.push(run); run = []; } else run.push(p);
      });
      if (run.length) runs.push(run);
      var d = runs.map(function (r) {
        if (s.monotone && r.length > 3 * self.pw) r = envelope(r);
        return 'M' + r.map(function (p) { return p[0].toFixed(1) + ' ' + p[1].toFixed(1); }).join(' L');
      }).join(' ');
      if (d) {
        var attrs = { d: d, fill: 'none', stroke: color, 'stroke-width': 1.6, 'stroke-linejoin': 'round' };
        if (s.style === 'dash') attrs['stroke-dasharray'] = '6 4';
        node('path', attrs, parent);
      }
    }
    if (s.style.indexOf('markers') >= 0) {
      pts.forEach(function (p) {
        if (p) node('circle', { cx: p[0].toFixed(1), cy: p[1].toFixed(1), r: 3.5, fill: color, stroke: '#fff' }, parent);
      });
    }
  };

  // The pointer's position in the chart's own coordinates.
  Chart.prototype.at = function (e) {
    var r = this.svg.getBoundingClientRect();
    return [(e.clientX - r.left) * this.width / r.width, (e.clientY - r.top) * HEIGHT / r.height];
  };

  Chart.prototype.listen = function () {
    var self = this, o = this.overlay;
    o.addEventListener('mousedown', function (e) { self.drag = self.at(e); e.preventDefault(); });
    o.addEventListener('mousemove', function (e) {
      var p = self.at(e);
      if (self.drag) self.showBand(self.drag, p); else self.hover(p);
    });
    o.addEventListener('mouseup', function (e) {
      var from = self.drag;
      self.drag = null;
      self.band.setAttribute('visibility', 'hidden');
      if (from) self.zoom(from, self.at(e));
    });
    o.addEventListener('mouseleave', function () {
      self.drag = null;
      self.band.setAttribute('visibility', 'hidden');
      self.tip.style.display = 'none';
      while (self.marks.firstChild) self.marks.removeChild(self.marks.firstChild);
    });
    o.addEventListener('dblclick', function () {
      self.view = { x: self.home.x.slice(), y: self.home.y.slice() };
      self.draw();
    });
  };

  Chart.prototype.showBand = function (a, b) {
    var x0 = Math.min(a[0], b[0]), y0 = Math.min(a[1], b[1]);
    this.band.setAttribute('x', x0);
    this.band.setAttribute('y', y0);
    this.band.setAttribute('width', Math.abs(a[0] - b[0]));
    this.band.setAttribute('height', Math.abs(a[1] - b[1]));
    this.band.setAttribute('visibility', 'visible');
  };

  // Zoom to the dragged box; a drag under 6 px along an axis keeps that axis' range.
  Chart.prototype.zoom = function (a, b) {
    var dx = Math.abs(a[0] - b[0]), dy = Math.abs(a[1] - b[1]);
    if (dx < 6 && dy < 6) return;
    var self = this;
    var toX = function (p) { return self.view.x[0] + (p - M.left) / self.pw * (self.view.x[1] - self.view.x[0]); };
    var toY = function (p) { return self.view.y[0] + (1 - (p - M.top) / self.ph) * (self.view.y[1] - self.view.y[0]); };
    if (dx >= 6) this.view.x = [toX(Math.min(a[0], b[0])), toX(Math.max(a[0], b[0]))];
    if (dy >= 6) this.view.y = [toY(Math.max(a[1], b[1])), toY(Math.min(a[1], b[1]))];
    this.draw();
  };

  // The readout under the pointer: the x there and each visible line's value at its nearest
  // point; a marker series (peaks, critical speeds) only when the pointer is within 24 px of one
  // of its points; a series whose x is not ordered (an orbit) at its point nearest the pointer.
  Chart.prototype.hover = function (p) {
    var self = this, spec = this.spec;
    while (this.marks.firstChild) this.marks.removeChild(this.marks.firstChild);
    var xa = this.view.x[0] + (p[0] - M.left) / this.pw * (this.view.x[1] - this.view.x[0]);
    var lines = [spec.x.label + ' = ' + fmt(this.value(xa, false)) + ' ' + spec.x.unit];
    this.series.forEach(function (s, k) {
      if (self.hidden[k] || !s.x.length) return;
      var best = -1;
      if (s.monotone && s.style.indexOf('line') === 0) {
        var lo = 0, hi = s.x.length - 1, target = self.value(xa, false);
        while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (s.x[mid] < target) lo = mid; else hi = mid; }
        best = Math.abs(s.x[lo] - target) <= Math.abs(s.x[hi] - target) ? lo : hi;
      } else {
        var bestD = Infinity;
        for (var i = 0; i < s.x.length; i++) {
          var qx = self.px(self.ax(s.x[i], false)), qy = self.py(self.ax(s.y[i], true));
          var dd = (qx - p[0]) * (qx - p[0]) + (qy - p[1]) * (qy - p[1]);
          if (dd < bestD) { bestD = dd; best = i; }
        }
        if (s.monotone && bestD > 24 * 24) return;
      }
      var bx = self.ax(s.x[best], false), by = self.ax(s.y[best], true);
      if (!isFinite(bx) || !isFinite(by)) return;
      node('circle', { cx: self.px(bx), cy: self.py(by), r: 4.5, fill: 'none', stroke: self.color(k), 'stroke-width': 2 }, self.marks);
      if (s.monotone && s.style.indexOf('line') === 0) {
        lines.push(s.name + ': ' + fmt(s.y[best]) + ' ' + spec.y.unit);
      } else if (s.monotone) {
        lines.push(s.name + ': ' + fmt(s.y[best]) + ' ' + spec.y.unit + ' at ' + fmt(s.x[best]) + ' ' + spec.x.unit);
      } else {
        lines.push(s.name + ': ' + spec.x.label + ' = ' + fmt(s.x[best]) + ' ' + spec.x.unit + ', ' +
          spec.y.label + ' = ' + fmt(s.y[best]) + ' ' + spec.y.unit);
      }
    });
    node('line', { x1: p[0], x2: p[0], y1: M.top, y2: M.top + this.ph, stroke: '#999', 'stroke-dasharray': '2 3' }, this.marks);
    this.tip.textContent = lines.join('\n');
    this.tip.style.display = 'block';
    var r = this.svg.getBoundingClientRect(), scale = r.width / this.width;
    var left = p[0] * scale + 14, top = p[1] * scale + 10;
    if (left + this.tip.offsetWidth > r.width) left = p[0] * scale - this.tip.offsetWidth - 14;
    this.tip.style.left = Math.max(0, left) + 'px';
    this.tip.style.top = top + 'px';
  };

  var charts = [];
  document.querySelectorAll('script.chart-data').forEach(function (data) {
    var parent = data.previousElementSibling;
    JSON.parse(data.textContent).forEach(function (spec) {
      if (spec.series.some(function (s) { return s.x.length; })) charts.push(new Chart(parent, spec, charts.length));
    });
  });

  // #selftest: hover the middle of each chart, zoom by a drag and reset by a double click, and
  // write what happened (and any error the page met) into the page.
  function selftest() {
    var mouse = function (target, type, x, y) {
      var r = target.getBoundingClientRect();
      target.dispatchEvent(new MouseEvent(type, { bubbles: true, clientX: r.left + x * r.width, clientY: r.top + y * r.height }));
    };
    var report = {
      studies: Array.prototype.map.call(document.querySelectorAll('section.study'), function (s) { return s.getAttribute('data-study'); }),
      charts: charts.length,
      hovers: [],
      zooms: [],
      errors: null
    };
    charts.forEach(function (c) {
      mouse(c.overlay, 'mousemove', 0.5, 0.5);
      report.hovers.push({ chart: c.spec.title, readout: c.tip.style.display === 'block' ? c.tip.textContent : '' });
      var before = c.view.x[1] - c.view.x[0];
      mouse(c.overlay, 'mousedown', 0.3, 0.3);
      mouse(c.overlay, 'mousemove', 0.6, 0.7);
      mouse(c.overlay, 'mouseup', 0.6, 0.7);
      var zoomed = c.view.x[1] - c.view.x[0] < before;
      mouse(c.overlay, 'dblclick', 0.5, 0.5);
      var span = c.home.x[1] - c.home.x[0];
      var home = Math.abs(c.home.x[0] - c.view.x[0]) <= 1e-9 * span && Math.abs(c.home.x[1] - c.view.x[1]) <= 1e-9 * span;
      report.zooms.push(zoomed && home);
    });
    report.errors = window.rotorErrors || [];
    var out = document.createElement('pre');
    out.id = 'selftest-result';
    out.textContent = JSON.stringify(report);
    document.body.appendChild(out);
  }
  // After the load event: errors of anything later on the page are caught too.
  if (location.hash === '#selftest') window.addEventListener('load', selftest);
})();
