/* robocell 3D view: a cell (or one robot) drawn by Meshcat's three.js viewer, played back
 * in time by forward kinematics of the planned joint values (docs/view.md).
 *
 * The scene data (robocell.view.scene) is a JSON block; this script
 *   - sends every object to the Meshcat viewer as a `set_object` command (three.js JSON),
 *   - evaluates world_from_frame_i = base · Π pre_k · Motion(q_k) · post_k (the chain model
 *     of robocell.view.chain, float64) at the shown time and moves each frame with a
 *     `set_transform` command,
 *   - draws labels as HTML over the canvas, and the play / pause / speed / time controls,
 *   - links a Gantt chart (an inline SVG whose bars have ids) both ways,
 *   - exposes window.robocellViews[id] (and window.robocellView, the first one) for tests:
 *     poses(t) returns every frame's pose in the cell frame read back from the scene graph.
 */
(function () {
  "use strict";

  function motion(prismatic, q) {
    if (prismatic) return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, q], [0, 0, 0, 1]];
    const c = Math.cos(q), s = Math.sin(q);
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]];
  }

  function mul(A, B) {
    const C = [[0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0, 0]];
    for (let i = 0; i < 4; i++)
      for (let j = 0; j < 4; j++) {
        let s = 0;
        for (let k = 0; k < 4; k++) s += A[i][k] * B[k][j];
        C[i][j] = s;
      }
    return C;
  }

  /* world_from_frame_i (i = 0 … n) and world_from_tool, as robocell.view.chain.chain_fk. */
  function fk(chain, q) {
    let T = chain.base;
    const out = [T];
    for (let i = 0; i < chain.n; i++) {
      T = mul(mul(mul(T, chain.pre[i]), motion(chain.prismatic[i], q[i])), chain.post[i]);
      out.push(T);
    }
    out.push(mul(T, chain.tool));
    return out;
  }

  function colMajor(T) {
    const a = [];
    for (let j = 0; j < 4; j++) for (let i = 0; i < 4; i++) a.push(T[i][j]);
    return a;
  }

  /* The joint values shown at time t (robocell.view.scene.pose_at is the same rule). */
  function qAt(segs, rest, t) {
    let q = rest;
    for (const s of segs) {
      if (t < s.start) break;
      const tt = s.t, Q = s.q, local = t - s.start;
      if (local >= tt[tt.length - 1]) { q = Q[Q.length - 1]; continue; }
      let lo = 0, hi = tt.length - 1;
      while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (tt[mid] <= local) lo = mid; else hi = mid; }
      const w = tt[hi] > tt[lo] ? (local - tt[lo]) / (tt[hi] - tt[lo]) : 0;
      return Q[lo].map((v, j) => v + w * (Q[hi][j] - v));
    }
    return q;
  }

  function el(tag, attrs, text) {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function View(root, scene) {
    const THREE = MeshCat.THREE;
    const self = this;
    this.scene = scene;
    this.time = 0;
    this.playing = false;
    this.speed = 4;
    const pane = root.querySelector(".rc-pane");
    const viewer = new MeshCat.Viewer(pane);
    this.viewer = viewer;
    // The viewer fills its pane, not the window (Meshcat sizes to window.innerHeight).
    const size = viewer.set_3d_pane_size.bind(viewer);
    viewer.set_3d_pane_size = function (w, h) {
      size(w === undefined ? pane.clientWidth : w, h === undefined ? pane.clientHeight : h);
    };
    viewer.set_3d_pane_size();
    viewer.set_property(["Grid"], "visible", false);
    viewer.set_property(["Axes"], "visible", false);
    viewer.set_property(["Background"], "top_color", [0.97, 0.98, 0.99]);
    viewer.set_property(["Background"], "bottom_color", [0.80, 0.84, 0.88]);
    const t0 = performance.now();
    for (const o of scene.objects) {
      for (const g of o.object.geometries || []) {
        // STL meshes travel as base64 in the JSON; Meshcat's loader reads their bytes.
        if (g.type === "_meshfile_geometry" && g.encoding === "base64") {
          g.data = Uint8Array.from(atob(g.data), (ch) => ch.charCodeAt(0));
          delete g.encoding;
        }
      }
      viewer.handle_command({ type: "set_object", path: "/meshcat" + o.path, object: o.object });
    }
    this.objectsMs = performance.now() - t0;
    this.root3d = viewer.scene_tree.find(["meshcat"]).object;
    this.links = scene.robots.map((r) => r.links.map((p) => ["meshcat"].concat(p.split("/").filter((x) => x))));

    // Camera: from the front-right, above, looking at the middle of the cell.
    const ext = scene.extent || [[-1, -1, 0], [1, 1, 1]];
    const c = [0, 1, 2].map((k) => (ext[0][k] + ext[1][k]) / 2);
    const span = Math.max(ext[1][0] - ext[0][0], ext[1][1] - ext[0][1], ext[1][2] - ext[0][2], 0.8);
    const toThree = (p) => new THREE.Vector3(p[0], p[2], -p[1]); // Meshcat's Y-up world
    viewer.camera.position.copy(toThree([c[0] + 0.55 * span, c[1] - 0.75 * span, c[2] + 0.6 * span]));
    viewer.controls.target.copy(toThree(c));
    viewer.controls.update();

    // Labels over the canvas.
    const overlay = root.querySelector(".rc-labels");
    this.labels = scene.labels.map((l) => {
      const d = el("span", { class: "rc-label rc-" + l.kind }, l.text);
      overlay.appendChild(d);
      return { el: d, p: new THREE.Vector3(l.xyz[0], l.xyz[1], l.xyz[2]), kind: l.kind };
    });
    this.showPoints = true;

    // Controls.
    const bar = root.querySelector(".rc-controls");
    this.slider = bar.querySelector(".rc-time");
    this.clock = bar.querySelector(".rc-clock");
    this.activity = bar.querySelector(".rc-activity");
    this.alarm = root.querySelector(".rc-alarm");
    this.playButton = bar.querySelector(".rc-play");
    const duration = scene.duration || 0;
    this.slider.max = String(duration);
    this.slider.addEventListener("input", () => { self.pause(); self.setTime(parseFloat(self.slider.value)); });
    this.playButton.addEventListener("click", () => (self.playing ? self.pause() : self.play()));
    const speed = bar.querySelector(".rc-speed");
    speed.addEventListener("change", () => { self.speed = parseFloat(speed.value); });
    this.speed = parseFloat(speed.value);
    const pts = bar.querySelector(".rc-show-labels");
    pts.addEventListener("change", () => { self.showPoints = pts.checked; self.drawLabels(); });
    if (!duration) {
      for (const e of bar.querySelectorAll(".rc-timed")) e.style.display = "none";
    }
    this.ganttCursors = [];
    this.setTime(0);
    let last = null;
    function tick(now) {
      if (self.playing && last !== null) {
        let t = self.time + ((now - last) / 1000) * self.speed;
        if (t > duration) t = 0;
        self.setTime(t);
      }
      last = now;
      self.drawLabels();
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
    window.addEventListener("resize", () => viewer.set_3d_pane_size());
  }

  View.prototype.play = function () { this.playing = true; this.playButton.textContent = "❚❚ pause"; };
  View.prototype.pause = function () { this.playing = false; this.playButton.textContent = "▶ play"; };

  /* Show the cell at time t (s on the Gantt chart's axis). */
  View.prototype.setTime = function (t) {
    const sc = this.scene;
    t = Math.max(0, Math.min(t, sc.duration || 0));
    this.time = t;
    sc.robots.forEach((rb, k) => {
      const key = rb.id || "robot";
      const q = qAt(sc.tracks[key] || [], sc.rest[key], t);
      const frames = fk(rb.chain, q);
      frames.forEach((T, i) => this.viewer.set_transform(this.links[k][i], colMajor(T)));
    });
    this.viewer.set_dirty();
    this.slider.value = String(t);
    this.clock.textContent = "t = " + t.toFixed(2) + " s / " + (sc.duration || 0).toFixed(2) + " s";
    this.activity.textContent = this.activityAt(t);
    const near = (sc.events || []).filter((e) => e.time !== null && Math.abs(e.time - t) < 0.6);
    this.alarm.textContent = near.map((e) => "move " + e.move + ": " + e.text).join("; ");
    this.alarm.style.display = near.length ? "block" : "none";
    for (const cur of this.ganttCursors) cur(t);
  };

  View.prototype.activityAt = function (t) {
    const out = [];
    for (const g of this.scene.gantt || []) {
      if (g.start <= t && t < g.end && String(g.resource).toLowerCase().startsWith("robot")) {
        out.push((this.scene.robots.length > 1 ? g.resource + ": " : "") + g.label);
      }
    }
    return out.join(" · ");
  };

  View.prototype.drawLabels = function () {
    const v = this.viewer, canvas = v.renderer.domElement;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    this.root3d.updateMatrixWorld(true);
    v.camera.updateMatrixWorld(true);
    for (const l of this.labels) {
      if (l.kind === "point" && !this.showPoints) { l.el.style.display = "none"; continue; }
      const p = l.p.clone().applyMatrix4(this.root3d.matrixWorld).project(v.camera);
      const on = p.z < 1 && Math.abs(p.x) <= 1.05 && Math.abs(p.y) <= 1.05;
      l.el.style.display = on ? "block" : "none";
      if (on) {
        l.el.style.left = ((p.x + 1) / 2) * w + "px";
        l.el.style.top = ((1 - p.y) / 2) * h + "px";
      }
    }
  };

  /* Poses of every robot frame (0 … n, then the tool) in the cell frame at time t, read
   * back from the scene graph: {robot id: [4x4 row-major] * (n + 2)}. */
  View.prototype.poses = function (t) {
    this.setTime(t);
    const THREE = MeshCat.THREE;
    this.root3d.updateMatrixWorld(true);
    const inv = new THREE.Matrix4().copy(this.root3d.matrixWorld).invert();
    const out = {};
    this.scene.robots.forEach((rb, k) => {
      out[rb.id || "robot"] = this.links[k].map((path) => {
        const m = new THREE.Matrix4().multiplyMatrices(inv, this.viewer.scene_tree.find(path).object.matrixWorld);
        const e = m.elements; // column-major
        return [0, 1, 2, 3].map((i) => [0, 1, 2, 3].map((j) => e[j * 4 + i]));
      });
    });
    return out;
  };

  /* The robots' frame origins on the screen at the shown time: [x0, y0, x1, y1] in CSS px
   * of the page (for the screenshot tests). */
  View.prototype.robotScreenBox = function () {
    const v = this.viewer, THREE = MeshCat.THREE;
    this.root3d.updateMatrixWorld(true);
    v.camera.updateMatrixWorld(true);
    const r = v.renderer.domElement.getBoundingClientRect();
    let box = [Infinity, Infinity, -Infinity, -Infinity];
    this.links.forEach((paths) => paths.forEach((path) => {
      const p = new THREE.Vector3().setFromMatrixPosition(v.scene_tree.find(path).object.matrixWorld).project(v.camera);
      const x = r.left + window.scrollX + ((p.x + 1) / 2) * r.width;
      const y = r.top + window.scrollY + ((1 - p.y) / 2) * r.height;
      box = [Math.min(box[0], x), Math.min(box[1], y), Math.max(box[2], x), Math.max(box[3], y)];
    }));
    return box;
  };

  /* Link a Gantt chart: `svg` holds bars with the ids in `bars` ([{id, start, end}]); a
   * click on a bar shows its start, and a vertical line marks the shown time. */
  View.prototype.linkGantt = function (svg, bars) {
    const self = this;
    const found = bars.map((b) => ({ b: b, e: svg.querySelector('[id="' + b.id + '"]') })).filter((x) => x.e);
    if (!found.length) return;
    for (const { b, e } of found) {
      e.style.cursor = "pointer";
      e.addEventListener("click", () => { self.pause(); self.setTime(b.start); });
      const title = document.createElementNS("http://www.w3.org/2000/svg", "title");
      title.textContent = b.label + " (" + b.start.toFixed(2) + " s; click to show it in 3D)";
      e.appendChild(title);
    }
    // Time → SVG x from two bars' own extents (the bars are drawn on the time axis).
    const boxes = found.map(({ b, e }) => ({ b: b, r: e.getBBox() }));
    boxes.sort((p, q) => p.b.start - q.b.start);
    const p = boxes[0], q = boxes[boxes.length - 1];
    const scale = q.b.end > p.b.start ? (q.r.x + q.r.width - p.r.x) / (q.b.end - p.b.start) : 1;
    const x0 = p.r.x - scale * p.b.start;
    const top = Math.min.apply(null, boxes.map((x) => x.r.y));
    const bottom = Math.max.apply(null, boxes.map((x) => x.r.y + x.r.height));
    const line = document.createElementNS("http://www.w3.org/2000/svg", "line");
    line.setAttribute("class", "rc-gantt-cursor");
    line.setAttribute("y1", String(top - 4));
    line.setAttribute("y2", String(bottom + 4));
    line.setAttribute("stroke", "#e03131");
    line.setAttribute("stroke-width", "2");
    line.style.pointerEvents = "none";
    svg.appendChild(line);
    const move = (t) => { const x = x0 + scale * t; line.setAttribute("x1", String(x)); line.setAttribute("x2", String(x)); };
    this.ganttCursors.push(move);
    this.ganttScale = { x0: x0, scale: scale };
    move(this.time);
  };

  /* Test hooks driven by the page address, for a browser without a scripting channel
   * (headless Chromium's --dump-dom): `#t=12.5` shows that time; `&test=poses:1,2.5`,
   * `click:ID`, `screen`, `screenat:t1,t2`, `boxes:SELECTOR` write JSON into the element #robocell-test.
   * They run when the page has loaded and again whenever the fragment changes. */
  function selfTest(view, hash) {
    const args = {};
    for (const kv of (hash || "").replace(/^#/, "").split("&")) {
      const i = kv.indexOf("=");
      if (i > 0) args[kv.slice(0, i)] = decodeURIComponent(kv.slice(i + 1));
    }
    if (args.t !== undefined) view.setTime(parseFloat(args.t));
    if (args.play !== undefined) view.play();
    if (args.test === undefined) return;
    const out = { duration: view.scene.duration, ready_ms: view.readyMs, build_ms: view.buildMs, objects_ms: view.objectsMs, render_ms: view.renderMs };
    for (const part of args.test.split(";")) {
      const [what, arg] = [part.split(":")[0], part.split(":").slice(1).join(":")];
      if (what === "poses") out.poses = arg.split(",").map((x) => ({ t: parseFloat(x), poses: view.poses(parseFloat(x)) }));
      if (what === "click") {
        const e = document.getElementById(arg);
        if (e) e.dispatchEvent(new MouseEvent("click", { bubbles: true }));
        out.click = { id: arg, found: !!e, time: view.time, slider: parseFloat(view.slider.value) };
        const cur = document.querySelector(".rc-gantt-cursor");
        out.click.cursor_x = cur ? parseFloat(cur.getAttribute("x1")) : null;
        out.gantt = view.ganttScale || null;
      }
      if (what === "screenat") {
        // The robots' screen boxes at several times (the camera does not move with time).
        out.screenat = arg.split(",").map((x) => { view.setTime(parseFloat(x)); return { t: view.time, robot: view.robotScreenBox() }; });
      }
      if (what === "screen") {
        view.viewer.render();
        const r = view.viewer.renderer.domElement.getBoundingClientRect();
        out.screen = {
          robot: view.robotScreenBox(),
          canvas: [r.left + scrollX, r.top + scrollY, r.right + scrollX, r.bottom + scrollY],
          time: view.time,
          alarm: view.alarm.style.display === "none" ? "" : view.alarm.textContent,
        };
      }
      if (what === "boxes") {
        out.boxes = Array.from(document.querySelectorAll(arg)).map((e) => {
          const r = e.getBoundingClientRect();
          return { id: e.id, text: e.textContent, box: [r.left, r.top, r.right, r.bottom] };
        });
      }
    }
    const pre = document.getElementById("robocell-test") || document.body.appendChild(el("pre", { id: "robocell-test" }));
    pre.textContent = JSON.stringify(out);
  }

  window.robocellViews = window.robocellViews || {};
  window.robocellStartView = function (id) {
    const startMs = performance.now();
    const root = document.getElementById(id);
    const scene = JSON.parse(document.getElementById(id + "-data").textContent);
    let view;
    try {
      view = new View(root, scene);
    } catch (e) {
      root.querySelector(".rc-pane").textContent = "The 3D view needs WebGL, which this browser does not offer: " + e;
      return null;
    }
    window.robocellViews[id] = view;
    if (!window.robocellView) window.robocellView = view;
    const g = scene.ganttLink;
    if (g) {
      const svg = document.getElementById(g.container) && document.getElementById(g.container).querySelector("svg");
      if (svg) view.linkGantt(svg, g.bars);
    }
    const r0 = performance.now();
    view.viewer.render();
    view.renderMs = performance.now() - r0;
    view.readyMs = performance.now(); // since the page started loading
    view.buildMs = view.readyMs - startMs; // building the scene and its first frame
    if (window.robocellView === view) {
      selfTest(view, location.hash);
      window.addEventListener("hashchange", (e) => selfTest(view, new URL(e.newURL).hash));
    }
    root.setAttribute("data-view-ready", "yes");
    return view;
  };
})();
