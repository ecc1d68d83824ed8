// The script of `solwave animate`'s page (port/analysis/animation.cpp
// embeds it at build time; `node --check` lints it in the tests): decodes
// the frames once, draws the axes once into an image, and each frame as
// that image and the string over it. No loop runs on a count taken from
// the data unchecked: the ticks are at most 100 whole steps of a positive
// finite step (ticks below), so that a range of zero, a subnormal or huge
// one, or NaN draws no ticks rather than hanging the tab.
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("solwave-data").textContent);
  var S = D.scale, count = D.frames.length;
  var W = 860, L = 64, R = 24, PH = 300, B = 44;
  var T = 34 + 16 * Math.max(0, D.runs.length - 1);
  var H = T + PH + B, PW = W - L - R, DOT = 1.6;
  // The dashes of `plot` (svg_plot.cpp), so that a run looks the same in both.
  var DASHES = {"solid": [], "dotted": [1.5, 2.5], "dashed": [6, 3], "dash-dot": [10, 3, 1.5, 3]};

  // The frames, decoded once: y of particle i at frame f is ys[f * n + i].
  var runs = D.runs.map(function (run) {
    var text = atob(run.data), n = run.x.length;
    var ys = new Float32Array(count * n), scale = run.amplitude / 32767;
    for (var j = 0, b = 0; j < ys.length; ++j, b += 2) {
      var u = text.charCodeAt(b) | (text.charCodeAt(b + 1) << 8);
      var q = u >= 32768 ? u - 65536 : u;
      ys[j] = q === -32768 ? NaN : q * scale;
    }
    var px = new Float32Array(n);
    for (var i = 0; i < n; ++i) px[i] = xPixel(run.x[i]);
    return {label: run.label, stroke: run.stroke, n: n, px: px, ys: ys,
            dots: n <= 1 || PW / (n - 1) >= 3};
  });

  function xPixel(x) { return L + (x - S.xMin) / (S.xMax - S.xMin) * PW; }
  function yPixel(y) { return T + (S.yHigh - y) / (S.yHigh - S.yLow) * PH; }
  // The whole multiples k of step from low to high: none unless step is a
  // positive finite number and there are at most 100 of them, each a
  // distinct double (k below 2^53), whatever the data holds.
  function ticks(low, high, step) {
    var out = [];
    if (!(step > 0) || !isFinite(step) || !isFinite(low) || !isFinite(high)) return out;
    var first = Math.ceil(low / step - 1e-6), last = Math.floor(high / step + 1e-6);
    if (!isFinite(first) || !isFinite(last) || Math.abs(first) > 1e15 || Math.abs(last) > 1e15 ||
        last - first > 100)
      return out;
    for (var k = first; k <= last; ++k) out.push(k);
    return out;
  }
  function tickText(v) { var s = String(Number(v.toPrecision(6))); return s === "-0" ? "0" : s; }

  var canvas = document.getElementById("string");
  var ratio = window.devicePixelRatio || 1;
  canvas.width = Math.round(W * ratio); canvas.height = Math.round(H * ratio);
  canvas.style.width = W + "px"; canvas.style.height = H + "px";
  var ctx = canvas.getContext("2d");
  ctx.scale(ratio, ratio);

  // What stays: the frame, the axis y = 0, ticks and their labels, legend.
  var back = document.createElement("canvas");
  back.width = canvas.width; back.height = canvas.height;
  (function (g) {
    g.scale(ratio, ratio);
    g.fillStyle = "#fff"; g.fillRect(0, 0, W, H);
    g.strokeStyle = "#999"; g.lineWidth = 0.6;
    g.beginPath(); g.moveTo(L, yPixel(0)); g.lineTo(L + PW, yPixel(0)); g.stroke();
    g.strokeStyle = "#000"; g.lineWidth = 0.8; g.strokeRect(L, T, PW, PH);
    g.fillStyle = "#000"; g.font = "11px sans-serif";
    g.textAlign = "right"; g.textBaseline = "middle";
    g.beginPath();
    ticks(S.yLow, S.yHigh, S.yStep).forEach(function (k) {
      var y = yPixel(k * S.yStep);
      g.moveTo(L, y); g.lineTo(L + 5, y);
      g.fillText(tickText(k * S.yStep), L - 4, y);
    });
    g.textAlign = "center"; g.textBaseline = "top";
    ticks(S.xMin, S.xMax, S.xStep).forEach(function (m) {
      var x = xPixel(m * S.xStep);
      g.moveTo(x, T + PH); g.lineTo(x, T + PH - 5);
      g.fillText(tickText(m * S.xStep), x, T + PH + 6);
    });
    g.stroke();
    g.font = "13px sans-serif"; g.fillText("x", L + PW / 2, T + PH + 24);
    if (D.runs.length > 1) {
      g.textAlign = "left"; g.textBaseline = "middle"; g.font = "12px sans-serif";
      runs.forEach(function (run, r) {
        var y = 10.5 + 16 * r, x0 = W - R - 250;  // on a pixel row: crisp
        g.setLineDash(DASHES[run.stroke]); g.lineWidth = 1.1;
        g.beginPath(); g.moveTo(x0, y); g.lineTo(x0 + 36, y); g.stroke();
        g.setLineDash([]);
        dot(g, run, x0 + 18, y);
        g.fillStyle = "#000"; g.fillText(run.label, x0 + 44, y);
      });
    }
  })(back.getContext("2d"));

  function dot(g, run, x, y) {
    g.beginPath(); g.arc(x, y, DOT, 0, 2 * Math.PI);
    if (run.stroke === "dotted") {
      g.fillStyle = "#fff"; g.fill(); g.lineWidth = 0.6; g.strokeStyle = "#000"; g.stroke();
    } else { g.fillStyle = "#000"; g.fill(); }
  }

  var label = document.getElementById("frame-label");
  var slider = document.getElementById("slider");
  var playButton = document.getElementById("play");
  var speedBox = document.getElementById("speed");
  var frame = 0, playing = false, last = null, owed = 0;

  function draw(f) {
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(back, 0, 0);
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    runs.forEach(function (run) {
      var base = f * run.n, open = false;
      ctx.strokeStyle = "#000"; ctx.lineWidth = 1.1; ctx.setLineDash(DASHES[run.stroke]);
      ctx.beginPath();
      for (var i = 0; i < run.n; ++i) {
        var y = run.ys[base + i];
        if (y !== y) { open = false; continue; }
        if (open) ctx.lineTo(run.px[i], yPixel(y)); else ctx.moveTo(run.px[i], yPixel(y));
        open = true;
      }
      ctx.stroke();
      ctx.setLineDash([]);
      if (run.dots)
        for (var j = 0; j < run.n; ++j) {
          var v = run.ys[base + j];
          if (v === v) dot(ctx, run, run.px[j], yPixel(v));
        }
    });
    var text = "timestep " + D.frames[f][0] + "    t = " + D.frames[f][1];
    ctx.fillStyle = "#000"; ctx.font = "14px sans-serif";
    ctx.textAlign = "left"; ctx.textBaseline = "alphabetic";
    ctx.fillText(text, L + 2, T - 8);
    label.textContent = text + "    (frame " + (f + 1) + " of " + count + ")";
    document.body.setAttribute("data-frame", String(f));
  }

  function show(f) {
    frame = Math.max(0, Math.min(count - 1, f));
    slider.value = String(frame);
    draw(frame);
  }

  function tick(now) {
    if (!playing) return;
    if (last !== null) owed += now - last;
    last = now;
    var interval = 1000 / (D.fps * Number(speedBox.value));
    var steps = Math.floor(owed / interval);
    if (steps > 0) {
      owed -= steps * interval;
      if (frame + steps >= count - 1) { show(count - 1); setPlaying(false); return; }
      show(frame + steps);
    }
    requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? "pause" : "play";
    document.body.setAttribute("data-playing", on ? "1" : "0");
    if (on) {
      if (frame >= count - 1) show(0);
      last = null; owed = 0;
      requestAnimationFrame(tick);
    }
  }

  slider.max = String(count - 1);
  slider.addEventListener("input", function () { show(Number(slider.value)); });
  function button(id, act) {
    document.getElementById(id).addEventListener("click", function (e) { act(); e.currentTarget.blur(); });
  }
  button("play", function () { setPlaying(!playing); });
  button("first", function () { show(0); });
  button("back", function () { show(frame - 1); });
  button("forward", function () { show(frame + 1); });
  button("last", function () { show(count - 1); });
  speedBox.addEventListener("change", function () { owed = 0; speedBox.blur(); });
  var keys = {"ArrowRight": 1, "ArrowUp": 1, "ArrowLeft": -1, "ArrowDown": -1, "PageUp": 10, "PageDown": -10};
  document.addEventListener("keydown", function (e) {
    if (e.ctrlKey || e.altKey || e.metaKey) return;
    if (e.key === " ") setPlaying(!playing);
    else if (e.key in keys) show(frame + keys[e.key]);
    else if (e.key === "Home") show(0);
    else if (e.key === "End") show(count - 1);
    else return;
    e.preventDefault();
  });
  document.addEventListener("keyup", function (e) { if (e.key === " ") e.preventDefault(); });

  // The figure's timesteps, under the slider where their frames are (a
  // mark's left edge is its frame's place); a label that would overlap the
  // one before it goes a row lower.
  var marks = document.getElementById("marks"), rowEnds = [];
  D.marks.forEach(function (k) {
    var f = -1;
    for (var i = 0; i < count; ++i) if (D.frames[i][0] === k) { f = i; break; }
    if (f < 0) return;
    var a = document.createElement("button");
    a.className = "mark"; a.textContent = "t" + k; a.title = D.marksLabel + ": timestep " + k;
    var at = 8 + (marks.clientWidth - 16) * (count > 1 ? f / (count - 1) : 0);
    a.style.left = at + "px";
    marks.appendChild(a);
    var row = 0;
    while (row < rowEnds.length && rowEnds[row] > at - 2) ++row;
    rowEnds[row] = at + a.offsetWidth;
    a.style.top = (row * 15) + "px";
    marks.style.height = (15 * rowEnds.length + 4) + "px";
    a.addEventListener("click", function (e) { show(f); e.currentTarget.blur(); });
  });

  // For whoever drives the page (its tests): where things are drawn.
  window.solwaveAnimation = {
    count: count,
    get frame() { return frame; },
    get playing() { return playing; },
    layout: {left: L, top: T, width: PW, height: PH, dot: DOT,
             xMin: S.xMin, xMax: S.xMax, yLow: S.yLow, yHigh: S.yHigh}
  };
  show(0);
})();
