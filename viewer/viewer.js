/* wmr-nav viewer: draws a navigation mission (map, cost layer, robot, plans, scans, plots) from the
 * messages of the viewer's data format (crates/wmr-nav-viewer/src/format.rs): a `header`, one
 * `sample` per controller period, and the mission's events. One classic script, no build step:
 * the live page (served by `wmr-nav serve`) and the HTML report both inline it.
 *
 *   WmrViewer.mount(root)            -> viewer; viewer.push(msg) / viewer.load(msgs)
 *   WmrViewer.initReplays(document)  -> a "Replay" button on every .wmr-replay element
 *   WmrLive.start(root)              -> the live page: maps, start/goal, obstacles, run
 */
(function (global) {
  'use strict';

  var COLORS = {
    free: [250, 250, 247], occupied: [52, 56, 64], unknown: [178, 182, 188],
    band: [214, 232, 246], lethal: [244, 228, 224],
    sensedOcc: [242, 140, 40], sensedFree: [160, 215, 170],
    truth: '#1f2933', estimate: '#c2185b', reference: '#2e7d32', plan: '#1565c0',
    oldPlan: 'rgba(94, 53, 177, 0.55)', firstPlan: '#64b5f6', rays: 'rgba(229, 57, 53, 0.22)',
    hits: 'rgba(229, 57, 53, 0.85)', obstacle: '#d32f2f', start: '#2e7d32', goal: '#c62828',
    fix: '#00838f', collision: '#ff6f00'
  };

  function el(tag, attrs, children) {
    var e = document.createElement(tag);
    if (attrs) for (var k in attrs) {
      if (k === 'text') e.textContent = attrs[k];
      else if (k === 'html') e.innerHTML = attrs[k];
      else e.setAttribute(k, attrs[k]);
    }
    (children || []).forEach(function (c) { if (c) e.appendChild(c); });
    return e;
  }

  function b64bytes(s) {
    var bin = atob(s), out = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
    return out;
  }

  function fmt(v, d) { return (v === null || v === undefined || !isFinite(v)) ? '–' : v.toFixed(d); }

  /** Index of the last element of the sorted array `a` that is <= x (-1 if none). */
  function lastAtOrBefore(a, x) {
    var lo = 0, hi = a.length - 1, ans = -1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (a[mid] <= x) { ans = mid; lo = mid + 1; } else hi = mid - 1;
    }
    return ans;
  }

  /* ---------------------------------------------------------------- the run's data */

  function Run() {
    this.header = null; this.map = null;
    this.s = { t: [], x: [], y: [], th: [], ex: [], ey: [], eth: [], rx: [], ry: [], rth: [],
      v: [], w: [], vr: [], wr: [], err: [], e1: [], e2: [], e3: [], scan: [], ad: [] };
    this.paths = [];      // {t, points, first}
    this.trajs = [];      // {t, points}
    this.cells = [];      // {t, occupied, freed}
    this.obstacles = [];  // {t, shape}
    this.fixes = []; this.collisions = []; this.stops = [];
    this.finished = null; this.error = null;
    this.version = 0;
  }

  Run.prototype.push = function (m) {
    var s = this.s;
    switch (m.kind) {
      case 'header':
        this.header = m; this.map = m.map;
        (m.obstacles || []).forEach(function (o) { this.obstacles.push({ t: -1, shape: o }); }, this);
        break;
      case 'sample':
        s.t.push(m.t); s.x.push(m.pose[0]); s.y.push(m.pose[1]); s.th.push(m.pose[2]);
        s.ex.push(m.est[0]); s.ey.push(m.est[1]); s.eth.push(m.est[2]);
        s.rx.push(m.ref[0]); s.ry.push(m.ref[1]); s.rth.push(m.ref[2]);
        s.v.push(m.v[0]); s.w.push(m.v[1]); s.vr.push(m.v_ref[0]); s.wr.push(m.v_ref[1]);
        s.err.push(m.err); s.e1.push(m.e[0]); s.e2.push(m.e[1]); s.e3.push(m.e[2]);
        s.scan.push(m.scan || null); s.ad.push(m.adaptive || null);
        break;
      case 'planned': this.paths.push({ t: m.t, points: m.path.points, first: true }); break;
      case 'replanned': this.paths.push({ t: m.t, points: m.path.points, first: false }); break;
      case 'trajectory_rebuilt': this.trajs.push({ t: m.t, points: m.points }); break;
      case 'cells_sensed': this.cells.push({ t: m.t, occupied: m.occupied, freed: m.freed }); break;
      case 'obstacle_added': this.obstacles.push({ t: m.t, shape: m.shape }); break;
      case 'odometry_corrected': this.fixes.push(m); break;
      case 'collision': this.collisions.push(m); break;
      case 'safety_stop': this.stops.push(m); break;
      case 'finished': this.finished = m; break;
      case 'error': this.error = m.message; break;
    }
    this.version++;
  };

  Run.prototype.tEnd = function () {
    var t = this.s.t;
    var last = t.length ? t[t.length - 1] : 0;
    return this.finished ? Math.max(last, this.finished.t) : last;
  };

  Run.prototype.replans = function (T) {
    var n = 0;
    this.paths.forEach(function (p) { if (!p.first && p.t <= T) n++; });
    return n;
  };

  /* ---------------------------------------------------------------- the map layer */

  function MapLayer(map) {
    this.map = map;
    var w = map.width, h = map.height;
    this.base = document.createElement('canvas'); this.base.width = w; this.base.height = h;
    this.over = document.createElement('canvas'); this.over.width = w; this.over.height = h;
    var cells = b64bytes(map.cells), cost = b64bytes(map.cost), pen = map.penalties;
    var maxPen = 0;
    pen.forEach(function (p) { if (p !== null && p > maxPen) maxPen = p; });
    var img = this.base.getContext('2d').createImageData(w, h), d = img.data;
    for (var i = 0; i < w * h; i++) {
      var c;
      if (cells[i] === 1) c = COLORS.occupied;
      else if (cells[i] === 2) c = COLORS.unknown;
      else if (pen[cost[i]] === null) c = COLORS.lethal;
      else {
        var f = maxPen > 0 ? pen[cost[i]] / maxPen : 0;
        c = [COLORS.free[0] + (COLORS.band[0] - COLORS.free[0]) * f,
          COLORS.free[1] + (COLORS.band[1] - COLORS.free[1]) * f,
          COLORS.free[2] + (COLORS.band[2] - COLORS.free[2]) * f];
      }
      d[4 * i] = c[0]; d[4 * i + 1] = c[1]; d[4 * i + 2] = c[2]; d[4 * i + 3] = 255;
    }
    this.base.getContext('2d').putImageData(img, 0, 0);
    this.overImg = this.over.getContext('2d').createImageData(w, h);
    this.applied = 0; this.dirty = false;
  }

  MapLayer.prototype.cellIndex = function (p) {
    var m = this.map;
    var col = Math.floor((p[0] - m.origin[0]) / m.resolution);
    var rowUp = Math.floor((p[1] - m.origin[1]) / m.resolution);
    var row = m.height - 1 - rowUp;
    if (col < 0 || row < 0 || col >= m.width || row >= m.height) return -1;
    return row * m.width + col;
  };

  /** Brings the overlay of sensed cells to the events up to time T. */
  MapLayer.prototype.sync = function (cells, T) {
    var n = 0;
    while (n < cells.length && cells[n].t <= T) n++;
    if (n === this.applied) return;
    var d = this.overImg.data;
    if (n < this.applied) { d.fill(0); this.applied = 0; }
    for (var k = this.applied; k < n; k++) {
      var ev = cells[k];
      ev.occupied.forEach(function (p) { this.paint(d, p, COLORS.sensedOcc, 255); }, this);
      ev.freed.forEach(function (p) { this.paint(d, p, COLORS.sensedFree, 200); }, this);
    }
    this.applied = n;
    this.over.getContext('2d').putImageData(this.overImg, 0, 0);
  };

  MapLayer.prototype.paint = function (d, p, c, a) {
    var i = this.cellIndex(p);
    if (i < 0) return;
    d[4 * i] = c[0]; d[4 * i + 1] = c[1]; d[4 * i + 2] = c[2]; d[4 * i + 3] = a;
  };

  /* ---------------------------------------------------------------- plots */

  var PLOTS = [
    { title: 'Tracking error', unit: 'm', series: [
      { key: 'err', label: '|p − p_ref| (truth)', color: '#1f2933' },
      { key: 'e1', label: 'e₁ (estimate)', color: '#1565c0' },
      { key: 'e2', label: 'e₂ (estimate)', color: '#ef6c00' }] },
    { title: 'Velocities', unit: 'm/s · rad/s', series: [
      { key: 'v', label: 'v', color: '#1565c0' },
      { key: 'vr', label: 'v_ref', color: '#90caf9', dash: [4, 3] },
      { key: 'w', label: 'ω', color: '#c2185b' },
      { key: 'wr', label: 'ω_ref', color: '#f48fb1', dash: [4, 3] }] },
    { title: 'Adaptive parameters (TSK)', unit: '', adaptive: true, series: [
      'A₁₁', 'A₁₂', 'A₂₁', 'A₂₂', 'B₁₁', 'B₁₂', 'B₂₁', 'B₂₂'].map(function (l, i) {
        var cs = ['#1565c0', '#42a5f5', '#2e7d32', '#81c784', '#c62828', '#ef9a9a', '#6a1b9a', '#ba68c8'];
        return { index: i, label: l, color: cs[i] };
      }) }
  ];

  function Plot(spec, box, viewer) {
    this.spec = spec; this.viewer = viewer;
    this.canvas = el('canvas', { class: 'wmr-plot-canvas' });
    this.cache = document.createElement('canvas');
    var legend = el('div', { class: 'wmr-plot-legend' }, spec.series.map(function (s) {
      return el('span', {}, [el('i', { style: 'background:' + s.color }), document.createTextNode(s.label)]);
    }));
    this.note = el('span', { class: 'wmr-plot-note' });
    box.appendChild(el('div', { class: 'wmr-plot' }, [
      el('div', { class: 'wmr-plot-head' }, [el('b', { text: spec.title }),
        spec.unit ? el('span', { class: 'wmr-unit', text: ' [' + spec.unit + ']' }) : null, this.note]),
      legend, this.canvas]));
    this.drawnVersion = -1; this.drawnAt = 0; this.w = 0; this.h = 0;
    var self = this, dragging = false;
    function seek(ev) {
      var r = self.canvas.getBoundingClientRect(), x = ev.clientX - r.left;
      var T = self.tMin + (x - self.pad.l) / (self.w - self.pad.l - self.pad.r) * (self.tMax - self.tMin);
      viewer.seek(Math.max(0, T));
    }
    this.canvas.addEventListener('mousedown', function (ev) { dragging = true; seek(ev); });
    window.addEventListener('mousemove', function (ev) { if (dragging) seek(ev); });
    window.addEventListener('mouseup', function () { dragging = false; });
    this.pad = { l: 46, r: 8, t: 6, b: 18 };
  }

  Plot.prototype.values = function (run, s) {
    if (this.spec.adaptive) {
      var i = s.index;
      return run.s.ad.map(function (a) { return a ? a[i] : NaN; });
    }
    return run.s[s.key];
  };

  /** Redraws the curves into the cache when the data or the size changed (at most 4 times a
   *  second while data streams in). */
  Plot.prototype.refresh = function (run, now) {
    var w = this.canvas.clientWidth, h = this.canvas.clientHeight, dpr = window.devicePixelRatio || 1;
    var resized = w !== this.w || h !== this.h;
    if (!resized && this.drawnVersion === run.version) return;
    if (!resized && now - this.drawnAt < 250 && !run.finished) return;
    this.w = w; this.h = h; this.drawnVersion = run.version; this.drawnAt = now;
    this.canvas.width = this.cache.width = Math.max(1, w * dpr);
    this.canvas.height = this.cache.height = Math.max(1, h * dpr);
    var g = this.cache.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, w, h);
    var t = run.s.t, pad = this.pad;
    this.tMin = 0; this.tMax = Math.max(10, run.tEnd());
    var self = this, lo = Infinity, hi = -Infinity, series = this.spec.series.map(function (s) {
      var v = self.values(run, s);
      for (var i = 0; i < v.length; i++) if (isFinite(v[i])) { lo = Math.min(lo, v[i]); hi = Math.max(hi, v[i]); }
      return { s: s, v: v };
    });
    var any = isFinite(lo);
    this.note.textContent = any ? '' : (this.spec.adaptive ? '  none for this controller' : '');
    if (!any) { lo = -1; hi = 1; }
    if (hi - lo < 1e-9) { hi += 0.5; lo -= 0.5; }
    var m = (hi - lo) * 0.08; lo -= m; hi += m;
    var X = function (tt) { return pad.l + (tt - self.tMin) / (self.tMax - self.tMin) * (w - pad.l - pad.r); };
    var Y = function (v) { return pad.t + (hi - v) / (hi - lo) * (h - pad.t - pad.b); };
    this.X = X;
    g.font = '10px system-ui, sans-serif'; g.fillStyle = '#5f6b7a'; g.strokeStyle = '#e3e7ec'; g.lineWidth = 1;
    niceTicks(lo, hi, 4).forEach(function (v) {
      g.beginPath(); g.moveTo(pad.l, Y(v)); g.lineTo(w - pad.r, Y(v)); g.stroke();
      g.textAlign = 'right'; g.fillText(+v.toPrecision(3) + '', pad.l - 4, Y(v) + 3);
    });
    niceTicks(this.tMin, this.tMax, 6).forEach(function (tt) {
      g.textAlign = 'center'; g.fillText(tt + ' s', X(tt), h - 4);
    });
    g.strokeStyle = 'rgba(94, 53, 177, 0.5)'; g.setLineDash([3, 3]);
    run.paths.forEach(function (p) {
      if (p.first) return;
      g.beginPath(); g.moveTo(X(p.t), pad.t); g.lineTo(X(p.t), h - pad.b); g.stroke();
    });
    g.setLineDash([]);
    var step = Math.max(1, Math.floor(t.length / (2 * (w - pad.l))));
    series.forEach(function (sv) {
      g.strokeStyle = sv.s.color; g.lineWidth = 1.3; g.setLineDash(sv.s.dash || []);
      g.beginPath();
      var pen = false;
      for (var i = 0; i < t.length; i += step) {
        var v = sv.v[i];
        if (!isFinite(v)) { pen = false; continue; }
        if (pen) g.lineTo(X(t[i]), Y(v)); else { g.moveTo(X(t[i]), Y(v)); pen = true; }
      }
      g.stroke();
    });
    g.setLineDash([]);
  };

  Plot.prototype.draw = function (run, T, now) {
    this.refresh(run, now);
    var g = this.canvas.getContext('2d'), dpr = window.devicePixelRatio || 1;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    g.drawImage(this.cache, 0, 0);
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    var x = this.X ? this.X(T) : 0;
    g.strokeStyle = '#e53935'; g.lineWidth = 1.5;
    g.beginPath(); g.moveTo(x, this.pad.t); g.lineTo(x, this.h - this.pad.b); g.stroke();
  };

  function niceTicks(lo, hi, n) {
    var span = hi - lo, raw = span / (n + 1), mag = Math.pow(10, Math.floor(Math.log10(raw)));
    var step = [1, 2, 2.5, 5, 10].map(function (f) { return f * mag; }).find(function (s) { return s >= raw; });
    var out = [];
    for (var v = Math.ceil(lo / step) * step; v <= hi + 1e-12; v += step) out.push(+v.toFixed(10));
    return out;
  }

  /* ---------------------------------------------------------------- the viewer */

  function Viewer(root, opts) {
    opts = opts || {};
    this.root = root; this.run = new Run(); this.layer = null; this.previewMap = null;
    this.T = 0; this.playing = false; this.rate = 1; this.follow = !!opts.live;
    this.view = null; this.dirty = true; this.ready = false;
    this.stats = { frames: 0, drawn: 0, firstDrawMs: null };
    this.overlay = [];   // shapes drawn by the live page (start/goal picks, pending obstacles)
    this.onMapClick = null; this.onMapDrag = null;
    this.build(opts);
    var self = this, last = performance.now();
    function frame(now) {
      self.stats.frames++;
      var dt = (now - last) / 1000; last = now;
      self.tick(dt, now);
      requestAnimationFrame(frame);
    }
    requestAnimationFrame(frame);
  }

  Viewer.prototype.build = function (opts) {
    var self = this;
    this.canvas = el('canvas', { class: 'wmr-map-canvas' });
    this.playBtn = el('button', { class: 'wmr-btn', title: 'play / pause (space)', text: '▶' });
    this.slider = el('input', { type: 'range', min: '0', max: '1000', value: '0', class: 'wmr-slider' });
    this.timeLabel = el('span', { class: 'wmr-time', text: 't = 0.0 s' });
    this.rateSel = el('select', { class: 'wmr-rate', title: 'playback speed' },
      [1, 2, 5, 10, 20, 50].map(function (r) { return el('option', { value: r, text: r + '×' }); }));
    this.rateSel.value = opts.live ? '10' : '10'; this.rate = 10;
    this.followBox = el('input', { type: 'checkbox' }); this.followBox.checked = this.follow;
    var fit = el('button', { class: 'wmr-btn', title: 'fit the map', text: '⤢ fit' });
    this.hud = el('div', { class: 'wmr-hud' });
    this.coords = el('div', { class: 'wmr-coords' });
    var bar = el('div', { class: 'wmr-bar' }, [this.playBtn, this.slider, this.timeLabel, this.rateSel,
      opts.live ? el('label', { class: 'wmr-follow', title: 'follow the newest sample' }, [this.followBox, document.createTextNode(' live')]) : null,
      fit]);
    this.plotBox = el('div', { class: 'wmr-plots' });
    this.legendBox = el('div', { class: 'wmr-legend' });
    this.summaryBox = el('div', { class: 'wmr-summary' });
    var mapWrap = el('div', { class: 'wmr-map' }, [this.canvas, this.hud, this.coords]);
    this.root.classList.add('wmr-viewer');
    this.root.appendChild(el('div', { class: 'wmr-main' }, [mapWrap, bar]));
    this.root.appendChild(el('div', { class: 'wmr-side' }, [this.summaryBox, this.plotBox, this.legendBox]));
    this.plots = PLOTS.map(function (p) { return new Plot(p, self.plotBox, self); });
    this.buildLegend();
    this.playBtn.addEventListener('click', function () { self.setPlaying(!self.playing); });
    this.slider.addEventListener('input', function () {
      self.follow = false; self.followBox.checked = false;
      self.seek(self.slider.value / 1000 * self.run.tEnd());
    });
    this.rateSel.addEventListener('change', function () { self.rate = +self.rateSel.value; });
    this.followBox.addEventListener('change', function () { self.follow = self.followBox.checked; self.dirty = true; });
    fit.addEventListener('click', function () { self.fit(); });
    this.root.addEventListener('keydown', function (ev) {
      if (ev.key === ' ' && ev.target.tagName !== 'INPUT') { ev.preventDefault(); self.setPlaying(!self.playing); }
    });
    this.bindMouse();
  };

  Viewer.prototype.buildLegend = function () {
    var items = [
      ['line', COLORS.firstPlan, 'first plan', [6, 4]], ['line', COLORS.oldPlan, 'earlier replans'],
      ['line', COLORS.plan, 'plan in force', null, 3], ['line', COLORS.reference, 'reference trajectory'],
      ['line', COLORS.truth, 'true path (evaluation only)', null, 2], ['line', COLORS.estimate, 'odometry estimate', [5, 3], 2],
      ['disc', COLORS.truth, 'robot, true pose'], ['ring', COLORS.estimate, 'robot, estimated pose'],
      ['line', 'rgba(229,57,53,0.6)', 'range sensor rays'],
      ['cell', 'rgb(' + COLORS.sensedOcc + ')', 'cells sensed occupied'],
      ['cell', 'rgb(' + COLORS.sensedFree + ')', 'cells sensed free'],
      ['cell', 'rgb(' + COLORS.occupied + ')', 'wall (map)'], ['cell', 'rgb(' + COLORS.band + ')', 'wall band cost'],
      ['cell', 'rgb(' + COLORS.lethal + ')', 'lethal zone'],
      ['hatch', COLORS.obstacle, 'obstacle the map does not show'],
      ['diamond', COLORS.fix, 'known point'], ['dot', COLORS.fix, 'odometry fix'],
      ['dot', COLORS.collision, 'collision'], ['dot', COLORS.reference, 'reference now']
    ];
    var box = this.legendBox;
    box.appendChild(el('b', { text: 'Legend' }));
    items.forEach(function (it) {
      var c = el('canvas', { width: 28, height: 14 }), g = c.getContext('2d');
      g.strokeStyle = it[1]; g.fillStyle = it[1]; g.lineWidth = it[4] || 1.5;
      if (it[0] === 'line') { g.setLineDash(it[3] || []); g.beginPath(); g.moveTo(2, 7); g.lineTo(26, 7); g.stroke(); }
      if (it[0] === 'disc') { g.globalAlpha = 0.35; g.beginPath(); g.arc(14, 7, 6, 0, 7); g.fill(); g.globalAlpha = 1; g.stroke(); }
      if (it[0] === 'ring') { g.setLineDash([3, 2]); g.beginPath(); g.arc(14, 7, 6, 0, 7); g.stroke(); }
      if (it[0] === 'cell') { g.fillRect(8, 1, 12, 12); }
      if (it[0] === 'hatch') { g.strokeRect(6, 1, 16, 12); for (var k = 0; k < 4; k++) { g.beginPath(); g.moveTo(6 + 4 * k, 13); g.lineTo(10 + 4 * k, 1); g.stroke(); } }
      if (it[0] === 'diamond') { g.beginPath(); g.moveTo(14, 1); g.lineTo(20, 7); g.lineTo(14, 13); g.lineTo(8, 7); g.closePath(); g.stroke(); }
      if (it[0] === 'dot') { g.beginPath(); g.arc(14, 7, 4, 0, 7); g.fill(); }
      box.appendChild(el('div', { class: 'wmr-legend-item' }, [c, document.createTextNode(it[2])]));
    });
  };

  Viewer.prototype.bindMouse = function () {
    var self = this, c = this.canvas, down = null;
    c.addEventListener('wheel', function (ev) {
      ev.preventDefault();
      if (!self.view) return;
      var r = c.getBoundingClientRect(), p = self.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      var k = Math.exp(-ev.deltaY * 0.0015);
      self.view.scale = Math.min(400, Math.max(2, self.view.scale * k));
      var q = self.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      self.view.cx += p[0] - q[0]; self.view.cy += p[1] - q[1];
      self.dirty = true;
    }, { passive: false });
    c.addEventListener('mousedown', function (ev) {
      if (!self.view) return;
      var r = c.getBoundingClientRect();
      down = { x: ev.clientX, y: ev.clientY, cx: self.view && self.view.cx, cy: self.view && self.view.cy, moved: false,
        w: self.toWorld(ev.clientX - r.left, ev.clientY - r.top), drag: !!self.onMapDrag && self.onMapDrag('start', self.toWorld(ev.clientX - r.left, ev.clientY - r.top)) };
    });
    window.addEventListener('mousemove', function (ev) {
      var r = c.getBoundingClientRect();
      if (self.view && ev.target === c) {
        var w = self.toWorld(ev.clientX - r.left, ev.clientY - r.top);
        self.coords.textContent = 'x ' + w[0].toFixed(2) + ' m, y ' + w[1].toFixed(2) + ' m';
      }
      if (!down || !self.view) return;
      var dx = ev.clientX - down.x, dy = ev.clientY - down.y;
      if (Math.abs(dx) + Math.abs(dy) > 4) down.moved = true;
      if (down.drag) { self.onMapDrag('move', self.toWorld(ev.clientX - r.left, ev.clientY - r.top)); self.dirty = true; return; }
      if (down.moved) {
        self.view.cx = down.cx - dx / self.view.scale; self.view.cy = down.cy + dy / self.view.scale;
        self.dirty = true;
      }
    });
    window.addEventListener('mouseup', function (ev) {
      if (!down) return;
      var r = c.getBoundingClientRect(), w = self.toWorld(ev.clientX - r.left, ev.clientY - r.top);
      if (down.drag) self.onMapDrag('end', w, down.moved);
      else if (!down.moved && self.onMapClick) self.onMapClick(w);
      down = null; self.dirty = true;
    });
  };

  Viewer.prototype.setPlaying = function (p) {
    this.playing = p; this.playBtn.textContent = p ? '❚❚' : '▶';
    if (p && this.T >= this.run.tEnd() - 1e-9 && !this.follow) this.T = 0;
    this.dirty = true;
  };

  Viewer.prototype.seek = function (T) {
    this.T = Math.min(Math.max(0, T), this.run.tEnd());
    if (this.T < this.run.tEnd() - 1e-9) { this.follow = false; this.followBox.checked = false; }
    this.dirty = true;
  };

  /** Shows a map before any run (the live page, while start and goal are picked). */
  Viewer.prototype.showMap = function (map) {
    this.run = new Run(); this.previewMap = map; this.layer = new MapLayer(map);
    this.T = 0; this.view = null; this.dirty = true; this.summaryBox.innerHTML = '';
  };

  Viewer.prototype.reset = function () {
    this.run = new Run(); this.T = 0; this.dirty = true;
  };

  Viewer.prototype.push = function (m) {
    this.run.push(m);
    if (m.kind === 'header') {
      if (!this.layer || !this.previewMap || this.previewMap.name !== m.map.name) { this.layer = new MapLayer(m.map); this.view = null; }
      else this.layer = new MapLayer(m.map);
      this.previewMap = m.map;
    }
    if (this.follow) this.T = this.run.tEnd();
    if (m.kind === 'finished') this.renderSummary();
    this.dirty = true;
  };

  Viewer.prototype.load = function (msgs) {
    var self = this;
    msgs.forEach(function (m) { self.run.push(m); if (m.kind === 'header') { self.layer = new MapLayer(m.map); self.previewMap = m.map; } });
    this.T = 0; this.view = null; this.dirty = true;
    this.renderSummary();
  };

  Viewer.prototype.renderSummary = function () {
    var f = this.run.finished, h = this.run.header, box = this.summaryBox;
    box.innerHTML = '';
    if (!h) return;
    box.appendChild(el('div', { class: 'wmr-title', text: h.title }));
    box.appendChild(el('div', { class: 'wmr-sub', text: 'controller ' + h.controller + ' · scenario ' + h.scenario + ' · plant ' + h.plant }));
    if (!f) return;
    var s = f.summary;
    var rows = [
      ['outcome', s.reached_goal ? 'goal reached' : 'goal not reached', s.reached_goal ? 'ok' : 'bad'],
      ['stop', s.reason], ['time', fmt(s.time_s, 1) + ' s'], ['distance', fmt(s.distance_m, 2) + ' m'],
      ['replans', s.replans], ['resumed after stops', s.resumes || 0], ['collisions', s.collisions, s.collisions ? 'bad' : ''],
      ['RMS error', fmt(s.rms_position_error_m, 3) + ' m'],
      ['final distance', fmt(s.final_goal_distance_m, 3) + ' m true / ' + fmt(s.final_goal_distance_estimated_m, 3) + ' m est.']
    ];
    box.appendChild(el('table', { class: 'wmr-kv' }, rows.map(function (r) {
      return el('tr', { class: r[2] || '' }, [el('th', { text: r[0] }), el('td', { text: String(r[1]) })]);
    })));
  };

  Viewer.prototype.fit = function () {
    var m = this.previewMap; if (!m) return;
    var W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    var ew = m.width * m.resolution, eh = m.height * m.resolution;
    this.view = { scale: Math.min(W / ew, H / eh) * 0.96, cx: m.origin[0] + ew / 2, cy: m.origin[1] + eh / 2 };
    this.dirty = true;
  };

  Viewer.prototype.toScreen = function (x, y) {
    var v = this.view;
    return [(x - v.cx) * v.scale + this.cw / 2, this.ch / 2 - (y - v.cy) * v.scale];
  };
  Viewer.prototype.toWorld = function (sx, sy) {
    var v = this.view;
    return [(sx - this.cw / 2) / v.scale + v.cx, v.cy - (sy - this.ch / 2) / v.scale];
  };
  /** Page (client) coordinates of a world point: what a test clicks. */
  Viewer.prototype.worldToClient = function (x, y) {
    var r = this.canvas.getBoundingClientRect(), p = this.toScreen(x, y);
    return [r.left + p[0], r.top + p[1]];
  };

  Viewer.prototype.tick = function (dt, now) {
    var end = this.run.tEnd();
    if (this.playing && !this.follow) {
      this.T += dt * this.rate;
      if (this.T >= end) { this.T = end; if (this.run.finished) this.setPlaying(false); }
      this.dirty = true;
    }
    if (this.follow && this.T !== end) { this.T = end; this.dirty = true; }
    var W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    if (W !== this.cw || H !== this.ch) this.dirty = true;
    if (!this.dirty || !this.previewMap) return;
    this.dirty = false;
    this.draw(now);
    this.stats.drawn++;
    if (!this.ready) { this.ready = true; this.stats.firstDrawMs = performance.now(); }
  };

  Viewer.prototype.draw = function (now) {
    var c = this.canvas, dpr = window.devicePixelRatio || 1;
    this.cw = c.clientWidth; this.ch = c.clientHeight;
    if (c.width !== Math.round(this.cw * dpr) || c.height !== Math.round(this.ch * dpr)) {
      c.width = Math.round(this.cw * dpr); c.height = Math.round(this.ch * dpr);
    }
    if (!this.view) this.fit();
    var g = c.getContext('2d'), run = this.run, T = this.T, m = this.previewMap, self = this;
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = '#eef1f4'; g.fillRect(0, 0, this.cw, this.ch);
    var o = this.toScreen(m.origin[0], m.origin[1] + m.height * m.resolution), s = this.view.scale * m.resolution;
    g.imageSmoothingEnabled = false;
    g.drawImage(this.layer.base, o[0], o[1], m.width * s, m.height * s);
    this.layer.sync(run.cells, T);
    g.drawImage(this.layer.over, o[0], o[1], m.width * s, m.height * s);
    if (this.view.scale * m.resolution >= 10) this.drawGrid(g, m);
    run.obstacles.forEach(function (ob) { if (ob.t <= T) self.drawShape(g, ob.shape, COLORS.obstacle, ob.t >= 0); });
    this.overlay.forEach(function (ob) { self.drawShape(g, ob, '#ff9800', true, true); });
    this.drawPaths(g, T);
    var k = lastAtOrBefore(run.s.t, T);
    this.drawTrails(g, k);
    this.drawMarks(g, T);
    if (k >= 0) { this.drawRays(g, k); this.drawRobot(g, k); }
    this.drawScale(g);
    this.updateHud(k);
    var end = run.tEnd();
    this.slider.value = end > 0 ? Math.round(T / end * 1000) : 0;
    this.timeLabel.textContent = 't = ' + T.toFixed(1) + ' / ' + end.toFixed(1) + ' s';
    this.plots.forEach(function (p) { p.draw(run, T, now); });
  };

  Viewer.prototype.drawGrid = function (g, m) {
    g.strokeStyle = 'rgba(0,0,0,0.06)'; g.lineWidth = 1;
    var a = this.toWorld(0, this.ch), b = this.toWorld(this.cw, 0), r = m.resolution;
    g.beginPath();
    for (var x = Math.ceil((a[0] - m.origin[0]) / r) * r + m.origin[0]; x < b[0]; x += r) { var p = this.toScreen(x, 0); g.moveTo(p[0], 0); g.lineTo(p[0], this.ch); }
    for (var y = Math.ceil((a[1] - m.origin[1]) / r) * r + m.origin[1]; y < b[1]; y += r) { var q = this.toScreen(0, y); g.moveTo(0, q[1]); g.lineTo(this.cw, q[1]); }
    g.stroke();
  };

  Viewer.prototype.drawShape = function (g, sh, color, added, pending) {
    g.save();
    g.strokeStyle = color; g.lineWidth = 2; g.setLineDash(pending ? [5, 3] : []);
    g.beginPath();
    if (sh.shape === 'rect') {
      var a = this.toScreen(sh.x0, sh.y1), b = this.toScreen(sh.x1, sh.y0);
      g.rect(a[0], a[1], b[0] - a[0], b[1] - a[1]);
    } else {
      var c = this.toScreen(sh.x, sh.y);
      g.arc(c[0], c[1], sh.r * this.view.scale, 0, 2 * Math.PI);
    }
    g.fillStyle = pending ? 'rgba(255,152,0,0.18)' : 'rgba(211,47,47,0.16)'; g.fill(); g.stroke();
    g.clip();
    g.lineWidth = 1; g.globalAlpha = 0.6; g.setLineDash([]);
    var bb = sh.shape === 'rect' ? [sh.x0, sh.y0, sh.x1, sh.y1] : [sh.x - sh.r, sh.y - sh.r, sh.x + sh.r, sh.y + sh.r];
    var p0 = this.toScreen(bb[0], bb[3]), p1 = this.toScreen(bb[2], bb[1]);
    g.beginPath();
    for (var x = p0[0] - (p1[1] - p0[1]); x < p1[0]; x += 6) { g.moveTo(x, p1[1]); g.lineTo(x + (p1[1] - p0[1]), p0[1]); }
    g.stroke();
    g.restore();
    if (added) {
      var lp = this.toScreen(bb[2], bb[3]);
      g.fillStyle = color; g.font = '11px system-ui, sans-serif'; g.fillText(pending ? 'new' : 'dropped', lp[0] + 3, lp[1]);
    }
  };

  Viewer.prototype.polyline = function (g, pts, color, width, dash) {
    if (!pts || pts.length < 2) return;
    g.strokeStyle = color; g.lineWidth = width; g.setLineDash(dash || []);
    g.beginPath();
    for (var i = 0; i < pts.length; i++) { var p = this.toScreen(pts[i][0], pts[i][1]); if (i) g.lineTo(p[0], p[1]); else g.moveTo(p[0], p[1]); }
    g.stroke(); g.setLineDash([]);
  };

  Viewer.prototype.drawPaths = function (g, T) {
    var run = this.run, cur = -1, self = this;
    run.paths.forEach(function (p, i) { if (p.t <= T) cur = i; });
    run.paths.forEach(function (p, i) {
      if (p.t > T || i === cur) return;
      self.polyline(g, p.points, p.first ? COLORS.firstPlan : COLORS.oldPlan, p.first ? 2 : 1.5, p.first ? [6, 4] : null);
    });
    var tr = null;
    run.trajs.forEach(function (t) { if (t.t <= T) tr = t; });
    if (cur >= 0) this.polyline(g, run.paths[cur].points, COLORS.plan, 3);
    if (tr) this.polyline(g, tr.points, COLORS.reference, 1.5);
  };

  Viewer.prototype.drawTrails = function (g, k) {
    if (k < 1) return;
    var s = this.run.s, self = this;
    function trail(xs, ys, color, dash, w) {
      g.strokeStyle = color; g.lineWidth = w; g.setLineDash(dash); g.beginPath();
      var step = Math.max(1, Math.floor(k / 4000));
      for (var i = 0; i <= k; i += step) { var p = self.toScreen(xs[i], ys[i]); if (i) g.lineTo(p[0], p[1]); else g.moveTo(p[0], p[1]); }
      var q = self.toScreen(xs[k], ys[k]); g.lineTo(q[0], q[1]);
      g.stroke(); g.setLineDash([]);
    }
    trail(s.ex, s.ey, COLORS.estimate, [5, 3], 1.8);
    trail(s.x, s.y, COLORS.truth, [], 2);
  };

  Viewer.prototype.drawMarks = function (g, T) {
    var run = this.run, h = run.header, m = this.previewMap, self = this;
    (m.known_points || []).forEach(function (p) {
      var q = self.toScreen(p[0], p[1]); g.strokeStyle = COLORS.fix; g.lineWidth = 1.5;
      g.beginPath(); g.moveTo(q[0], q[1] - 6); g.lineTo(q[0] + 6, q[1]); g.lineTo(q[0], q[1] + 6); g.lineTo(q[0] - 6, q[1]); g.closePath(); g.stroke();
    });
    run.fixes.forEach(function (f) { if (f.t <= T) self.dot(g, f.at, COLORS.fix, 4); });
    run.collisions.forEach(function (f) { if (f.t <= T) self.dot(g, f.at, COLORS.collision, 6); });
    var start = h ? h.start : this.pickStart, goal = h ? h.goal : this.pickGoal;
    if (start) this.flag(g, start, COLORS.start, 'start');
    if (goal) {
      this.flag(g, goal, COLORS.goal, 'goal');
      if (h) { var q = this.toScreen(goal[0], goal[1]); g.strokeStyle = COLORS.goal; g.setLineDash([2, 3]); g.beginPath(); g.arc(q[0], q[1], h.goal_tolerance_m * this.view.scale, 0, 7); g.stroke(); g.setLineDash([]); }
    }
  };

  Viewer.prototype.dot = function (g, p, color, r) {
    var q = this.toScreen(p[0], p[1]); g.fillStyle = color; g.beginPath(); g.arc(q[0], q[1], r, 0, 7); g.fill();
  };

  Viewer.prototype.flag = function (g, p, color, label) {
    var q = this.toScreen(p[0], p[1]);
    g.fillStyle = color; g.strokeStyle = '#fff'; g.lineWidth = 2;
    g.beginPath(); g.arc(q[0], q[1], 6, 0, 7); g.fill(); g.stroke();
    g.font = 'bold 12px system-ui, sans-serif'; g.lineWidth = 3; g.strokeText(label, q[0] + 9, q[1] - 8); g.fillText(label, q[0] + 9, q[1] - 8);
  };

  Viewer.prototype.drawRays = function (g, k) {
    var s = this.run.s, h = this.run.header, j = k;
    while (j >= 0 && !s.scan[j] && k - j < 10) j--;
    if (j < 0 || !s.scan[j] || !h) return;
    var q = b64bytes(s.scan[j]), b = h.sensor.bearings, R = h.sensor.range_m;
    var p0 = this.toScreen(s.x[j], s.y[j]), th = s.th[j];
    g.strokeStyle = COLORS.rays; g.lineWidth = 1; g.beginPath();
    var hits = [];
    for (var i = 0; i < q.length && i < b.length; i++) {
      var r = q[i] / 250 * R, a = th + b[i];
      var p = this.toScreen(s.x[j] + r * Math.cos(a), s.y[j] + r * Math.sin(a));
      g.moveTo(p0[0], p0[1]); g.lineTo(p[0], p[1]);
      if (q[i] < 250) hits.push(p);
    }
    g.stroke();
    g.fillStyle = COLORS.hits;
    hits.forEach(function (p) { g.fillRect(p[0] - 1.5, p[1] - 1.5, 3, 3); });
  };

  Viewer.prototype.drawRobot = function (g, k) {
    var s = this.run.s, rad = (this.run.header ? this.run.header.robot_radius_m : 0.25) * this.view.scale;
    var self = this;
    function body(x, y, th, color, est) {
      var p = self.toScreen(x, y);
      g.strokeStyle = color; g.lineWidth = 2; g.setLineDash(est ? [4, 3] : []);
      g.beginPath(); g.arc(p[0], p[1], rad, 0, 7);
      if (!est) { g.fillStyle = 'rgba(31,41,51,0.25)'; g.fill(); }
      g.stroke(); g.setLineDash([]);
      g.beginPath(); g.moveTo(p[0], p[1]); g.lineTo(p[0] + Math.cos(th) * rad * 1.5, p[1] - Math.sin(th) * rad * 1.5); g.stroke();
    }
    var rp = this.toScreen(s.rx[k], s.ry[k]);
    g.fillStyle = COLORS.reference; g.beginPath(); g.arc(rp[0], rp[1], 3.5, 0, 7); g.fill();
    body(s.ex[k], s.ey[k], s.eth[k], COLORS.estimate, true);
    body(s.x[k], s.y[k], s.th[k], COLORS.truth, false);
  };

  Viewer.prototype.drawScale = function (g) {
    var target = 120 / this.view.scale, mag = Math.pow(10, Math.floor(Math.log10(target)));
    var len = [1, 2, 5, 10].map(function (f) { return f * mag; }).filter(function (l) { return l <= target; }).pop() || mag;
    var px = len * this.view.scale, x = 14, y = this.ch - 14;
    g.fillStyle = 'rgba(255,255,255,0.85)'; g.fillRect(x - 6, y - 18, px + 12, 24);
    g.strokeStyle = '#1f2933'; g.lineWidth = 2; g.beginPath(); g.moveTo(x, y - 4); g.lineTo(x, y); g.lineTo(x + px, y); g.lineTo(x + px, y - 4); g.stroke();
    g.fillStyle = '#1f2933'; g.font = '11px system-ui, sans-serif'; g.textAlign = 'center'; g.fillText(len + ' m', x + px / 2, y - 6); g.textAlign = 'left';
  };

  Viewer.prototype.updateHud = function (k) {
    var run = this.run, s = run.s;
    if (k < 0) { this.hud.textContent = run.header ? 'waiting for the first sample…' : ''; return; }
    var lines = [
      'true (' + fmt(s.x[k], 2) + ', ' + fmt(s.y[k], 2) + ') m, ' + fmt(s.th[k] * 180 / Math.PI, 0) + '°',
      'estimate (' + fmt(s.ex[k], 2) + ', ' + fmt(s.ey[k], 2) + ') m',
      'v ' + fmt(s.v[k], 2) + ' m/s · ω ' + fmt(s.w[k], 2) + ' rad/s · error ' + fmt(s.err[k] * 100, 1) + ' cm',
      'replans ' + run.replans(this.T) + (run.finished && this.T >= run.tEnd() - 1e-9 ? ' · ' + run.finished.summary.reason : '')
    ];
    this.hud.textContent = lines.join('\n');
  };

  /* ---------------------------------------------------------------- report replays */

  function initReplays(doc) {
    Array.prototype.forEach.call(doc.querySelectorAll('.wmr-replay'), function (box) {
      var btn = box.querySelector('.wmr-replay-open');
      if (!btn) return;
      btn.addEventListener('click', function () {
        var t0 = performance.now();
        var data = JSON.parse(doc.getElementById(box.getAttribute('data-replay')).textContent);
        btn.remove();
        var root = el('div', { tabindex: '0' });
        box.appendChild(root);
        var v = new Viewer(root, { live: false });
        v.load(data);
        v.openedAt = t0;
        box.viewer = v;
        v.setPlaying(true);
      });
    });
  }

  global.WmrViewer = {
    mount: function (root, opts) { return new Viewer(root, opts); },
    initReplays: initReplays,
    b64bytes: b64bytes,
    el: el
  };
})(window);

/* ---------------------------------------------------------------- the live page */
(function (global) {
  'use strict';
  var el = global.WmrViewer.el;

  function start(root) {
    var ui = {}, state = { maps: [], map: null, start: null, goal: null, obstacles: [], tool: 'start', es: null, id: null, drag: null };
    var side = root.querySelector('.wmr-controls'), vroot = root.querySelector('.wmr-live-viewer');
    var viewer = global.WmrViewer.mount(vroot, { live: true });
    global.wmrLive = { viewer: viewer, state: state };
    function field(label, input) { side.appendChild(el('label', { class: 'wmr-field' }, [el('span', { text: label }), input])); return input; }
    ui.map = field('Map', el('select', { id: 'map' }));
    ui.controller = field('Controller', el('select', { id: 'controller' }));
    ui.scenario = field('Scenario', el('select', { id: 'scenario' }));
    ui.plant = field('Plant', el('select', { id: 'plant' }));
    ui.speedup = field('Speed-up', el('select', { id: 'speedup' }, ['1', '2', '5', '10', '20', '50', 'max'].map(function (s) {
      return el('option', { value: s, text: s === 'max' ? 'as fast as possible' : s + '× real time' });
    })));
    ui.speedup.value = '10';
    side.appendChild(el('div', { class: 'wmr-group', text: 'Click the map to' }));
    var tools = el('div', { class: 'wmr-tools' });
    [['start', 'set start'], ['goal', 'set goal'], ['wall', 'draw wall'], ['bin', 'drop bin']].forEach(function (t) {
      var b = el('button', { class: 'wmr-tool', 'data-tool': t[0], id: 'tool-' + t[0], text: t[1] });
      b.addEventListener('click', function () { setTool(t[0]); });
      tools.appendChild(b);
    });
    side.appendChild(tools);
    side.appendChild(el('div', { class: 'wmr-hint', text: 'Walls: drag a rectangle. Bins: click (0.3 m radius). During a run, obstacles go straight into the world; the robot finds them with its sensor.' }));
    ui.example = el('input', { type: 'checkbox', id: 'example-obstacles' }); ui.example.checked = true;
    side.appendChild(el('label', { class: 'wmr-check' }, [ui.example, document.createTextNode(" the map's Example 2 obstacles")]));
    ui.clear = el('button', { class: 'wmr-btn', id: 'clear', text: 'clear my obstacles' });
    ui.run = el('button', { class: 'wmr-btn wmr-primary', id: 'run', text: 'Run mission' });
    side.appendChild(el('div', { class: 'wmr-actions' }, [ui.run, ui.clear]));
    ui.status = el('div', { class: 'wmr-status', id: 'status', text: 'loading maps…' });
    side.appendChild(ui.status);

    function setTool(t) {
      state.tool = t;
      Array.prototype.forEach.call(tools.children, function (b) { b.classList.toggle('on', b.getAttribute('data-tool') === t); });
    }
    setTool('start');
    function status(s, cls) { ui.status.textContent = s; ui.status.className = 'wmr-status ' + (cls || ''); }
    function fill(sel, names, def) {
      sel.innerHTML = '';
      names.forEach(function (n) { sel.appendChild(el('option', { value: n, text: n })); });
      if (def) sel.value = def;
    }
    function showOverlay() {
      viewer.overlay = (ui.example.checked && !state.id ? state.map.example_obstacles : []).concat(state.obstacles);
      viewer.pickStart = state.start; viewer.pickGoal = state.goal; viewer.dirty = true;
    }
    function selectMap(name) {
      state.map = state.maps.find(function (m) { return m.name === name; });
      state.start = state.map.start; state.goal = state.map.goal; state.obstacles = [];
      closeStream(); state.id = null;
      viewer.showMap(state.map); showOverlay();
      status(state.start ? 'Pick start and goal, or run with the map\'s own.' : 'Pick start and goal (or run: chosen far apart).');
    }
    function closeStream() { if (state.es) { state.es.close(); state.es = null; } }

    viewer.onMapClick = function (w) {
      if (state.tool === 'start') state.start = w;
      else if (state.tool === 'goal') state.goal = w;
      else if (state.tool === 'bin') addObstacle({ shape: 'circle', x: +w[0].toFixed(3), y: +w[1].toFixed(3), r: 0.3 });
      if (state.id && (state.tool === 'start' || state.tool === 'goal')) { state.id = null; closeStream(); viewer.showMap(state.map); }
      showOverlay();
    };
    viewer.onMapDrag = function (phase, w, moved) {
      if (state.tool !== 'wall') return false;
      if (phase === 'start') { state.drag = { a: w, b: w }; return true; }
      if (phase === 'move') { state.drag.b = w; viewer.overlay = viewer.overlay.filter(function (o) { return !o.preview; }).concat([rectOf(state.drag, true)]); return true; }
      var r = rectOf(state.drag, false); state.drag = null;
      if (moved && r.x1 - r.x0 > 0.05 && r.y1 - r.y0 > 0.05) addObstacle(r); else showOverlay();
      return true;
    };
    function rectOf(d, preview) {
      var r = { shape: 'rect', x0: +Math.min(d.a[0], d.b[0]).toFixed(3), y0: +Math.min(d.a[1], d.b[1]).toFixed(3),
        x1: +Math.max(d.a[0], d.b[0]).toFixed(3), y1: +Math.max(d.a[1], d.b[1]).toFixed(3) };
      if (preview) Object.defineProperty(r, 'preview', { value: true });
      return r;
    }
    function addObstacle(shape) {
      if (state.id && viewer.run.header && !viewer.run.finished) {
        fetch('/api/missions/' + state.id + '/obstacles', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(shape) })
          .then(function (r) { return r.json().then(function (j) { if (!r.ok) status(j.error, 'bad'); }); });
        showOverlay();
        return;
      }
      state.obstacles.push(shape); showOverlay();
    }
    ui.clear.addEventListener('click', function () { state.obstacles = []; showOverlay(); });
    ui.example.addEventListener('change', showOverlay);
    ui.map.addEventListener('change', function () { selectMap(ui.map.value); });

    ui.run.addEventListener('click', function () {
      var body = { map: state.map.name, controller: ui.controller.value, scenario: ui.scenario.value, plant: ui.plant.value,
        speedup: ui.speedup.value === 'max' ? 'max' : +ui.speedup.value };
      if (state.start) body.start = state.start.map(function (v) { return +v.toFixed(3); });
      if (state.goal) body.goal = state.goal.map(function (v) { return +v.toFixed(3); });
      if (!ui.example.checked) body.obstacles = state.obstacles;
      else if (state.obstacles.length) body.obstacles = state.map.example_obstacles.concat(state.obstacles);
      closeStream();
      status('starting…');
      fetch('/api/missions', { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) })
        .then(function (r) { return r.json().then(function (j) { return { ok: r.ok, j: j }; }); })
        .then(function (res) {
          if (!res.ok) { status(res.j.error, 'bad'); return; }
          state.id = res.j.id; state.obstacles = [];
          viewer.reset(); viewer.overlay = []; viewer.follow = true; viewer.followBox.checked = true;
          status('mission ' + state.id + ' running…');
          var es = new EventSource('/api/missions/' + state.id + '/events');
          state.es = es;
          es.onmessage = function (e) {
            var m = JSON.parse(e.data);
            viewer.push(m);
            if (m.kind === 'finished') {
              es.close();
              status('mission ' + state.id + ': ' + m.summary.reason + (m.summary.reached_goal ? '' : ' (goal not reached)'), m.summary.reached_goal ? 'ok' : 'bad');
            } else if (m.kind === 'error') { es.close(); status(m.message, 'bad'); }
            else if (m.kind === 'replanned') status('mission ' + state.id + ' running… replanned at t = ' + m.t.toFixed(1) + ' s');
          };
          es.onerror = function () { if (!viewer.run.finished) status('stream lost', 'bad'); es.close(); };
        })
        .catch(function (e) { status(String(e), 'bad'); });
    });

    fetch('/api/maps').then(function (r) { return r.json(); }).then(function (j) {
      state.maps = j.maps;
      fill(ui.map, j.maps.map(function (m) { return m.name; }));
      fill(ui.controller, j.controllers, j.defaults.controller);
      fill(ui.scenario, j.scenarios, j.defaults.scenario);
      fill(ui.plant, j.plants, j.defaults.plant);
      selectMap(j.maps[0].name);
    }).catch(function (e) { status('cannot load maps: ' + e, 'bad'); });
  }

  global.WmrLive = { start: start };
})(window);
