// The live figure: drawn in the page from the scene (scene.js, joined in front of this
// file by splinelab.widgets.live), with its controls, readouts and keyboard access.
//
// A drag, a key press or a page slider (one that only moves t or k) is drawn at once in
// its own event handler, with no kernel round trip. The state then goes to the kernel
// (throttled: one message in flight, and never more than the kernel can answer with 5 %
// of a core), which answers with the readouts that need the core; until they arrive
// they are marked pending. Changes that alter the matrices (the ends, a point added)
// go to the kernel at once and are drawn when its new scene arrives.

const NS = "splinelab-live";
const SYNC_MIN_MS = 150; // the shortest interval between two updates for the kernel
// the kernel's busy share at most, while a student drags, is 5 %: the page spaces its
// updates for 4 % of what the kernel times itself, the rest for what it cannot time
// (taking the message in, the comm's own work; lesson 05's rollercoaster measured
// 5.2 % at a 5 % aim, 4.2 % at 4 %: tests/benchmarks/bench_live.py --every-lesson)
const KERNEL_SHARE = 0.04;
const OFFLINE_AFTER_MS = 2500; // no answer by then: this page has no kernel
const CONTROL_KEYS = new Set(["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Home", "End", "PageUp", "PageDown"]);

function sameValue(a, b) {
  // a parameter's value as the kernel saved it (numbers to rounding)
  return typeof a === "number" && typeof b === "number" ? Math.abs(a - b) < 1e-9 : a === b;
}

function el(tag, attrs = {}, children = []) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k === "text") node.textContent = v;
    else node.setAttribute(k, v);
  }
  for (const child of children) node.appendChild(child);
  return node;
}

export function formatNumber(x) {
  // as a person rounds: 4 significant digits, rounding noise shown as 0
  if (!Number.isFinite(x)) return String(x);
  if (Math.abs(x) < 1e-12) return "0";
  const text = Number(x.toPrecision(4)).toString();
  return text.includes("e") ? Number(x).toPrecision(3) : text;
}

export function formatRows(a, group) {
  // a readout array as text: (x, y) for one row, [(x, y), ...] for several
  const largest = Math.max(1e-300, ...Array.from(a.data, Math.abs));
  const clean = (v) => (Math.abs(v) <= 1e-12 * largest ? 0 : v);
  const row = (i) => "(" + formatNumber(clean(a.data[2 * i])) + ", " + formatNumber(clean(a.data[2 * i + 1])) + ")";
  if (a.cols === 1) return formatNumber(a.data[0]);
  if (a.rows === 1) return row(0);
  const out = [];
  for (let i = 0; i < a.rows; i++) out.push(row(i));
  return "[" + out.join(", ") + "]";
}

function niceStep(span, target) {
  const raw = span / Math.max(1, target);
  const power = Math.pow(10, Math.floor(Math.log10(raw)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * power >= raw) return m * power;
  return 10 * power;
}

function tickLabel(v, step) {
  const digits = Math.max(0, -Math.floor(Math.log10(step) + 1e-9));
  const text = (Math.abs(v) < step * 1e-6 ? 0 : v).toFixed(Math.min(digits + 1, 8));
  return text.replace(/\.?0+$/, "").replace("-", "−") || "0";
}

class Figure {
  constructor(model, root) {
    this.model = model;
    this.root = root;
    this.frames = 0; // frames drawn (tests and benchmarks read data-frames)
    this.drag = null; // {index, panel, pointerId}
    this.selected = null;
    this.memory = null; // the curves' coefficients when the drag began (for "changed")
    this.revision = model.get("revision") || 0;
    this.kernelSeen = false;
    this.lastSync = 0;
    this.syncTimer = null;
    this.inFlight = false;
    this.playing = null;
    this.views = [];
    this.adopt();
    this.build();
    this.listen();
    this.resize();
    this.draw();
    this.ping();
  }

  // ------------------------------------------------------------------ state
  adopt() {
    // the kernel's state (at first, and whenever the kernel changes it itself)
    const points = this.model.get("points");
    this.P = { rows: points.length, cols: 2, data: new Float64Array(points.flat()) };
    this.params = { ...this.model.get("params") };
    this.scene = this.model.get("scene");
    this.sceneState = { points, params: this.params }; // what its kernel layers are of
    this.epoch = this.model.get("epoch");
    if (this.drag && this.drag.index >= this.P.rows) this.drag = null;
    if (this.selected !== null && this.selected >= this.P.rows) this.selected = this.P.rows - 1;
    for (const layer of this.scene.layers) if (layer.name === undefined) throw new Error("layer without name");
    this.views = [];
  }

  pointsList() {
    const out = [];
    for (let i = 0; i < this.P.rows; i++) out.push([this.P.data[2 * i], this.P.data[2 * i + 1]]);
    return out;
  }

  // ------------------------------------------------------------------ DOM
  build() {
    const root = this.root;
    root.classList.add(NS, "splinelab-explorer"); // one class for every figure of the lessons
    this.controlBar = el("div", { class: `${NS}-controls` });
    this.panelsBox = el("div", { class: `${NS}-panels` });
    this.legendBox = el("div", { class: `${NS}-legend` });
    this.readoutBox = el("table", { class: `${NS}-readouts splinelab-readouts` });
    this.sideBox = el("div", { class: `${NS}-side` });
    this.statusBox = el("div", { class: `${NS}-status`, role: "status", "aria-live": "polite" });
    this.body = el("div", { class: `${NS}-body` }, [
      el("div", { class: `${NS}-main` }, [this.panelsBox, this.legendBox, this.readoutBox]),
      this.sideBox,
    ]);
    root.append(this.controlBar, this.body, this.statusBox);
    this.buildControls();
    this.buildPanels();
    this.renderSide();
    this.renderStatus();
  }

  buildControls() {
    this.controlBar.replaceChildren();
    if (!this.controlKeys) {
      // a control's own keys (the arrows of a slider) stay with it: the notebook and the
      // slideshow, listening on the page, must not also turn them into a cell or a slide
      this.controlKeys = (e) => {
        if (CONTROL_KEYS.has(e.key)) e.stopPropagation();
      };
      this.controlBar.addEventListener("keydown", this.controlKeys);
    }
    this.inputs = {};
    for (const c of this.model.get("controls")) {
      const id = `${NS}-${Math.random().toString(36).slice(2)}`;
      if (c.kind === "slider") {
        const input = el("input", { type: "range", id, min: c.min, max: c.max, step: c.step });
        input.value = this.params[c.name];
        const output = el("output", { for: id, class: `${NS}-value` });
        const show = () => (output.textContent = c.integer ? String(input.value) : Number(input.value).toFixed(2));
        show();
        input.addEventListener("input", () => {
          show();
          this.setParam(c, c.integer ? parseInt(input.value, 10) : parseFloat(input.value));
        });
        this.inputs[c.name] = { input, show, c };
        this.controlBar.append(el("label", { class: `${NS}-control`, for: id }, [el("span", { text: c.label }), input, output]));
      } else if (c.kind === "choice") {
        const input = el("select", { id });
        for (const o of c.options) input.append(el("option", { value: o, text: o }));
        input.value = this.params[c.name];
        input.addEventListener("change", () => this.setParam(c, input.value));
        this.inputs[c.name] = { input, c };
        this.controlBar.append(el("label", { class: `${NS}-control`, for: id }, [el("span", { text: c.label }), input]));
      } else if (c.kind === "toggle") {
        const input = el("input", { type: "checkbox", id });
        input.checked = Boolean(this.params[c.name]);
        input.addEventListener("change", () => this.setParam(c, input.checked));
        this.inputs[c.name] = { input, c };
        this.controlBar.append(el("label", { class: `${NS}-control ${NS}-toggle`, for: id }, [input, el("span", { text: c.label })]));
      } else if (c.kind === "button") {
        const button = el("button", { type: "button", class: `${NS}-button`, title: c.tooltip || "" , text: c.label });
        button.addEventListener("click", () => {
          for (const [name, value] of Object.entries(c.set)) {
            const control = this.inputs[name];
            this.setParam(control.c, value);
          }
          this.syncInputs();
        });
        this.controlBar.append(button);
      } else if (c.kind === "play") {
        const button = el("button", { type: "button", class: `${NS}-button ${NS}-play`, "aria-pressed": "false", text: "▶ " + c.label });
        button.addEventListener("click", () => this.togglePlay(c, button));
        this.playButton = button;
        this.controlBar.prepend(button);
      }
    }
    this.syncInputs();
  }

  syncInputs() {
    for (const { input, show, c } of Object.values(this.inputs)) {
      if (c.kind === "toggle") input.checked = Boolean(this.params[c.name]);
      else input.value = this.params[c.name];
      if (c.kind === "slider" && c.max_of) input.max = this.scene.limits[c.max_of];
      if (show) show();
      const disabled = c.disabled_by && this.params[c.disabled_by];
      input.disabled = Boolean(disabled);
      input.title = disabled ? c.disabled_reason || "" : "";
      if (c.shown_when) {
        // a control that means something in some cases only ([param, value or values])
        // is hidden in the others
        const label = input.closest("label");
        const cases = [].concat(c.shown_when[1]).map(String);
        if (label) label.style.display = cases.includes(String(this.params[c.shown_when[0]])) ? "" : "none";
      }
    }
  }

  buildPanels() {
    const scene = this.scene;
    this.panelsBox.replaceChildren();
    this.panelsBox.style.gridTemplateColumns = `repeat(${scene.cols || 1}, minmax(0, 1fr))`;
    this.panels = scene.panels.map((panel, i) => {
      const title = el("div", { class: `${NS}-title` });
      const canvas = el("canvas", { class: `${NS}-canvas` });
      const holder = el("div", { class: `${NS}-panel` }, [title, canvas]);
      const draggable = (scene.drag_panels || [0]).includes(i);
      if (draggable) {
        canvas.setAttribute("tabindex", "0");
        canvas.setAttribute("role", "application");
        canvas.setAttribute("aria-roledescription", "figure with draggable points");
        canvas.setAttribute("aria-label", `${panel.aria || "figure"}: Tab here, then [ and ] pick a point, the arrow keys move it (Shift: further)` + (scene.editable ? ", Delete removes it" : ""));
        const list = el("ul", { class: `${NS}-sr`, role: "listbox", id: `${NS}-list-${Math.random().toString(36).slice(2)}` });
        holder.append(list);
        canvas.setAttribute("aria-controls", list.id);
        this.list = this.list || list;
      }
      this.panelsBox.append(holder);
      return { spec: panel, title, canvas, holder, draggable };
    });
    this.renderLegend();
  }

  renderLegend() {
    this.legendBox.replaceChildren();
    for (const item of this.scene.legend || []) {
      const swatch = el("span", { class: `${NS}-swatch ${NS}-swatch-${item.kind || "line"}` });
      swatch.style.setProperty("--color", item.color);
      if (item.dash) swatch.classList.add(`${NS}-dashed`);
      this.legendBox.append(el("span", { class: `${NS}-legend-item` }, [swatch, el("span", { text: item.label })]));
    }
  }

  renderSide() {
    const html = this.model.get("side_html");
    this.sideBox.innerHTML = html;
    this.sideBox.style.display = html ? "" : "none";
    this.sideBox.classList.toggle(`${NS}-pending`, this.pending());
  }

  renderStatus() {
    const text = this.model.get("status");
    this.statusBox.textContent = text;
    this.statusBox.classList.toggle(`${NS}-error`, Boolean(this.model.get("status_error")));
  }

  // ------------------------------------------------------------------ kernel
  pending() {
    return (this.model.get("computed") || 0) < this.revision;
  }

  ping() {
    // a page without a kernel (the offline edition's widget manager has none) knows at
    // once; elsewhere the kernel's first answer to a ping says it is there
    const manager = this.model.widget_manager;
    if (manager && !("kernel" in manager)) {
      this.offline = true;
      this.renderReadouts();
      return;
    }
    this.model.send({ type: "ping" });
    setTimeout(() => {
      if (!this.kernelSeen) {
        this.offline = true;
        this.renderReadouts();
      }
    }, OFFLINE_AFTER_MS);
  }

  changed({ immediate = false } = {}) {
    // the page's state changed: the kernel hears of it, throttled
    this.revision += 1;
    this.renderReadoutsSoon();
    if (immediate) {
      clearTimeout(this.syncTimer);
      this.syncTimer = null;
      this.sync();
      return;
    }
    if (this.syncTimer !== null) return;
    const cost = this.model.get("cost") || 0;
    const interval = Math.max(SYNC_MIN_MS, cost / KERNEL_SHARE);
    const wait = Math.max(0, this.lastSync + interval - performance.now());
    this.syncTimer = setTimeout(() => {
      this.syncTimer = null;
      this.sync();
    }, wait);
  }

  sync() {
    if (this.inFlight && !this.offline) {
      // one update in flight: the answer sends the newest state
      this.syncAgain = true;
      return;
    }
    this.lastSync = performance.now();
    this.inFlight = !this.offline;
    this.model.set("points", this.pointsList());
    this.model.set("params", { ...this.params });
    this.model.set("revision", this.revision);
    this.model.save_changes();
  }

  answered() {
    this.kernelSeen = true;
    this.offline = false;
    this.inFlight = false;
    if (this.syncAgain || (this.model.get("computed") || 0) < this.revision) {
      this.syncAgain = false;
      if ((this.model.get("computed") || 0) < this.revision && !this.drag) this.changed();
    }
  }

  // ------------------------------------------------------------------ events
  listen() {
    const m = this.model;
    this.handlers = [
      ["change:scene", () => {
        this.showScene(m.get("scene"));
      }],
      ["change:epoch", () => {
        if (m.get("epoch") === this.epoch) return;
        this.adopt();
        this.revision = Math.max(this.revision, m.get("computed") || 0);
        this.syncInputs();
        this.resize();
        this.draw();
      }],
      ["change:computed", () => { this.answered(); this.renderReadouts(); this.renderSide(); }],
      ["change:kernel_readouts", () => this.renderReadouts()],
      ["change:side_html", () => this.renderSide()],
      ["change:status", () => this.renderStatus()],
      ["change:status_error", () => this.renderStatus()],
      ["change:look", () => this.applyStyle()],
      ["msg:custom", (msg) => {
        if (msg && msg.type === "pong") this.answered();
      }],
    ];
    for (const [name, fn] of this.handlers) m.on(name, fn);
    this.applyStyle();
    for (const panel of this.panels) this.listenPanel(panel);
    this.observer = new ResizeObserver(() => {
      if (this.resize()) this.draw();
    });
    this.observer.observe(this.root);
    // the slideshow shows and hides cells by their classes, and the area a figure can
    // be seen in changes with them (and with the fragments revealed below it on its
    // slide): fit again then, once the page has laid it out, once a frame at most
    this.cellWatch = new MutationObserver(() => {
      if (this.refitFrame) return;
      this.refitFrame = requestAnimationFrame(() => {
        this.refitFrame = null;
        this.watchArea();
        if (this.resize()) this.draw();
      });
    });
    requestAnimationFrame(() => {
      const cell = this.root.closest(".jp-Cell");
      const cells = cell && cell.parentElement ? cell.parentElement.children : [];
      for (const c of cells) {
        if (c.classList.contains("jp-Cell")) this.cellWatch.observe(c, { attributes: true, attributeFilter: ["class"] });
      }
      this.watchArea();
      if (this.resize()) this.draw();
    });
    this.onWindowResize = () => {
      if (this.resize()) this.draw();
    };
    window.addEventListener("resize", this.onWindowResize);
  }

  listenPanel(panel) {
    if (panel.listening) return;
    panel.listening = true;
    const canvas = panel.canvas;
    canvas.addEventListener("pointerdown", (e) => this.onPointerDown(e, panel));
    canvas.addEventListener("pointermove", (e) => this.onPointerMove(e, panel));
    // a drag follows pointerrawupdate where the browser has it: it arrives as the pointer
    // moves, where pointermove waits for the next animation frame (a frame later on screen)
    if ("onpointerrawupdate" in window) {
      canvas.addEventListener("pointerrawupdate", (e) => this.onPointerRaw(e, panel));
    }
    canvas.addEventListener("pointerup", (e) => this.onPointerUp(e, panel));
    canvas.addEventListener("pointercancel", (e) => this.onPointerUp(e, panel));
    canvas.addEventListener("pointerleave", () => {
      if (!this.drag && this.hover !== null) {
        this.hover = null;
        this.draw();
      }
    });
    if (panel.draggable) {
      canvas.addEventListener("keydown", (e) => this.onKey(e, panel));
      canvas.addEventListener("focus", () => {
        if (this.selected === null) this.selected = this.firstFree();
        this.keyboard = true;
        this.announce();
        this.draw();
      });
      canvas.addEventListener("blur", () => {
        this.keyboard = false;
        this.draw();
      });
    }
  }

  applyStyle() {
    this.root.classList.toggle(`${NS}-projector`, this.model.get("look") === "projector");
    if (this.resize()) this.draw();
  }

  destroy() {
    for (const [name, fn] of this.handlers) this.model.off(name, fn);
    this.observer.disconnect();
    this.cellWatch.disconnect();
    window.removeEventListener("resize", this.onWindowResize);
    if (this.playing) cancelAnimationFrame(this.playing.frame);
  }

  fixed() {
    // the points that cannot be dragged: indices, or "all"
    if (this.scene.fixed === "all") return { has: () => true };
    return new Set(this.scene.fixed || []);
  }

  firstFree() {
    const fixed = this.fixed();
    for (let i = 0; i < this.P.rows; i++) if (!fixed.has(i)) return i;
    return null;
  }

  pixel(panelIndex, x, y) {
    const v = this.views[panelIndex];
    return [v.ox + (x - v.x0) * v.sx, v.oy - (y - v.y0) * v.sy];
  }

  data(panelIndex, px, py) {
    const v = this.views[panelIndex];
    return [v.x0 + (px - v.ox) / v.sx, v.y0 + (v.oy - py) / v.sy];
  }

  local(e, panel) {
    const r = panel.canvas.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  }

  hit(panelIndex, px, py) {
    const fixed = this.fixed();
    let best = null, bestDistance = (this.scene.pick_radius || 12) * this.scale;
    let locked = null;
    for (let i = 0; i < this.P.rows; i++) {
      const [x, y] = this.pixel(panelIndex, this.P.data[2 * i], this.P.data[2 * i + 1]);
      const d = Math.hypot(x - px, y - py);
      if (d <= bestDistance) {
        if (fixed.has(i)) locked = i;
        else {
          best = i;
          bestDistance = d;
        }
      }
    }
    return best !== null ? { index: best } : locked !== null ? { locked } : null;
  }

  onPointerDown(e, panel) {
    if (!panel.draggable || e.button !== 0) return;
    e.preventDefault(); // no focus from the mouse: Space and Esc stay with the page
    const index = this.panels.indexOf(panel);
    const [px, py] = this.local(e, panel);
    const hit = this.hit(index, px, py);
    if (hit && hit.locked !== undefined) {
      this.setStatus(this.scene.locked_message || "This point is set by the figure and cannot be dragged.");
      return;
    }
    if (hit && e.shiftKey) {
      if (this.scene.editable) this.model.send({ type: "remove", index: hit.index });
      return;
    }
    if (hit) {
      this.drag = { index: hit.index, panel: index, pointerId: e.pointerId };
      this.selected = hit.index;
      panel.canvas.setPointerCapture(e.pointerId);
      this.remember();
      this.draw();
      return;
    }
    if (this.scene.editable) {
      const xy = this.data(index, px, py);
      this.model.send({ type: "add", xy, revision: this.revision });
      this.setStatus("");
    }
  }

  remember() {
    // the curves as the drag begins: "changed" layers compare with them
    this.memory = {};
    for (const name in this.scene.curves) this.memory[name] = coefficients(this.scene.curves[name], this.P, this.params);
  }

  onPointerRaw(e, panel) {
    // a drag step drawn as soon as the pointer moves (the pointermove that follows, at the
    // same place, has nothing left to do)
    if (!this.drag || e.pointerId !== this.drag.pointerId || e.buttons === 0) return;
    if (!this.views[this.panels.indexOf(panel)]) return;
    this.dragTo(e, panel);
  }

  dragTo(e, panel) {
    const [px, py] = this.local(e, panel);
    if (this.drag.at && this.drag.at[0] === px && this.drag.at[1] === py) return;
    this.drag.at = [px, py];
    this.movePoint(this.drag.index, this.data(this.drag.panel, px, py));
  }

  onPointerMove(e, panel) {
    const index = this.panels.indexOf(panel);
    if (!this.views[index]) return;
    if (this.drag && e.pointerId === this.drag.pointerId) {
      if (e.buttons === 0) return this.onPointerUp(e, panel);
      this.dragTo(e, panel);
      return;
    }
    if (!panel.draggable) return;
    const [px, py] = this.local(e, panel);
    const hit = this.hit(index, px, py);
    const hover = hit && hit.index !== undefined ? hit.index : null;
    panel.canvas.style.cursor = hover !== null ? "grab" : this.scene.editable ? "crosshair" : "default";
    if (hover !== this.hover) {
      this.hover = hover;
      this.draw();
    }
  }

  onPointerUp(e, panel) {
    if (!this.drag || e.pointerId !== this.drag.pointerId) return;
    this.drag = null; // the drag's baseline stays: what changed stays lit until the next
    try {
      panel.canvas.releasePointerCapture(e.pointerId);
    } catch (_) {
      // released already
    }
    this.views = this.views.map((v) => ({ ...v, refit: true })); // refit now if needed
    this.draw();
    this.changed({ immediate: true });
    this.announce();
  }

  movePoint(i, xy) {
    const P = { rows: this.P.rows, cols: 2, data: this.P.data.slice() };
    // a toggle the scene names ("keep_x_when") keeps the point's x: a vertical drag only
    const keepX = this.scene.keep_x_when && this.params[this.scene.keep_x_when];
    P.data[2 * i] = keepX ? this.P.data[2 * i] : xy[0];
    P.data[2 * i + 1] = xy[1];
    const before = this.P;
    this.P = applyConstraint(this.scene, P, this.params);
    if (!this.draw()) {
      this.P = before; // the status says why; the points stay where the figure is drawn
      return;
    }
    this.changed();
  }

  onKey(e, panel) {
    if (e.key === "Escape") {
      panel.canvas.blur(); // the slideshow and the notebook hear Esc
      return;
    }
    const n = this.P.rows;
    if (e.key === "]" || e.key === "[") {
      const fixed = this.fixed();
      let i = this.selected === null ? -1 : this.selected;
      for (let k = 0; k < n; k++) {
        i = (i + (e.key === "]" ? 1 : -1) + n) % n;
        if (!fixed.has(i)) break;
      }
      this.selected = fixed.has(i) ? null : i; // every point fixed: none to pick
      this.announce();
      this.draw();
      e.preventDefault();
      e.stopPropagation();
      return;
    }
    const moves = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] };
    if (moves[e.key] && this.selected !== null && this.views[0]) {
      const v = this.views[this.panels.indexOf(panel)];
      const step = (e.shiftKey ? 0.1 : 0.01) * Math.max(v.x1 - v.x0, v.y1 - v.y0);
      const i = this.selected;
      if (!this.memory) this.remember();
      this.movePoint(i, [this.P.data[2 * i] + moves[e.key][0] * step, this.P.data[2 * i + 1] + moves[e.key][1] * step]);
      clearTimeout(this.keyTimer);
      this.keyTimer = setTimeout(() => this.announce(), 400);
      e.preventDefault();
      e.stopPropagation();
      return;
    }
    if ((e.key === "Delete" || e.key === "Backspace") && this.scene.editable && this.selected !== null) {
      this.model.send({ type: "remove", index: this.selected });
      e.preventDefault();
      e.stopPropagation();
    }
  }

  announce() {
    // the points' accessible names, and the selected one announced
    if (!this.list) return;
    const names = this.scene.point_names || [];
    const items = [];
    for (let i = 0; i < this.P.rows; i++) {
      // without a name, point i is P and i in subscript digits (as the lessons name points)
      const name = names[i] || `P${String(i).replace(/[0-9]/g, (d) => "₀₁₂₃₄₅₆₇₈₉"[d])}`;
      const text = `${name} at (${formatNumber(this.P.data[2 * i])}, ${formatNumber(this.P.data[2 * i + 1])})`;
      const item = el("li", { role: "option", id: `${this.list.id}-${i}`, "aria-selected": String(i === this.selected), text });
      items.push(item);
    }
    this.list.replaceChildren(...items);
    const canvas = this.panels.find((p) => p.draggable).canvas;
    if (this.selected !== null) canvas.setAttribute("aria-activedescendant", `${this.list.id}-${this.selected}`);
    canvas.dataset.selected = this.selected === null ? "" : String(this.selected);
  }

  setParam(control, value) {
    const before = this.params[control.name];
    this.params = { ...this.params, [control.name]: value };
    this.memory = null;
    if (control.page) {
      if (this.offlineNote) this.setStatus(""); // what needed Python is no longer asked
      // a constraint in page parameters moves the points it sets
      if (this.scene.constraint && this.scene.constraint.op === "lin") {
        this.P = applyConstraint(this.scene, this.P, this.params);
      }
      // no kernel: the kernel's layers at this value, if the saved page holds them here
      const saved = this.offline && control.kernel_layers && this.useVariant(control.name, value);
      if (!saved && !this.draw()) {
        this.params = { ...this.params, [control.name]: before }; // the status says why
        this.syncInputs();
        return;
      }
      this.changed();
    } else if (this.offline) {
      // no kernel: the state the saved page holds for this value, if it holds one
      if (this.useVariant(control.name, value)) this.setStatus("");
      else {
        // the control goes back to what the figure shows
        this.params = { ...this.params, [control.name]: before };
        this.syncInputs();
        const asked = control.kind === "toggle" ? `${control.label || control.name} ${value ? "on" : "off"}` : `${control.label || control.name} = ${value}`;
        this.setStatus(`${asked} needs Python: open the lesson in JupyterLab or on Binder to compute it.`);
        this.offlineNote = true;
      }
    } else {
      this.setStatus("");
      this.changed({ immediate: true }); // new matrices come from the kernel
    }
  }

  useVariant(name, value) {
    // the saved state (the kernel's last) with one of the kernel's parameters changed,
    // from the variants it saved (splinelab.widgets.live.save_offline_variants): valid
    // while every other parameter the kernel computes has its saved value, and, for a
    // figure whose scene depends on where the points are, while they are where they were
    const saved = this.model.get("params") || {};
    const savedPoints = this.model.get("points") || [];
    const variants = this.model.get("variants") || [];
    const controls = this.model.get("controls") || [];
    for (const c of controls) {
      if (!c.name || (c.page && !c.kernel_layers) || c.name === name) continue;
      if (c.name in saved && !sameValue(this.params[c.name], saved[c.name])) return false;
    }
    const atSaved = this.P.rows === savedPoints.length
      && savedPoints.every((p, i) => p[0] === this.P.data[2 * i] && p[1] === this.P.data[2 * i + 1]);
    if (variants.some((v) => v.at_points) && !atSaved) return false;
    let state;
    if (sameValue(value, saved[name])) {
      const moved = this.variant && this.variant.points !== null;
      state = { scene: this.model.get("scene"), params: saved, points: moved ? savedPoints : null, readouts: null };
    } else {
      state = variants.find((v) => v.param === name && sameValue(v.value, value));
      if (!state) return false;
    }
    const pageParams = {};
    for (const c of controls) if (c.page && c.name in this.params) pageParams[c.name] = this.params[c.name];
    this.variant = state.readouts === null ? null : state;
    const scene = state.scene || this.variantScene(state);
    if (state.points === "scene") {
      // the variant's scene says where it puts the points (LiveFigure.variant_points)
      const ctx = { P: this.P, params: state.params, scene, cache: new Map(), memory: null, changed: {} };
      const points = evaluate(scene.points, ctx);
      this.P = { rows: points.rows, cols: 2, data: Float64Array.from(points.data) };
    } else if (state.points && state.points.b64) {
      // a variant's points, as the kernel encodes arrays (LiveFigure.variant_points)
      const points = decode(state.points);
      this.P = { rows: points.rows, cols: 2, data: points.data };
    } else if (state.points) this.P = { rows: state.points.length, cols: 2, data: new Float64Array(state.points.flat()) };
    this.params = { ...state.params, ...pageParams };
    this.sceneState = { points: this.pointsList(), params: state.params }; // the variant's points, however saved
    this.memory = null;
    if (this.selected !== null && this.selected >= this.P.rows) this.selected = this.P.rows - 1;
    this.showScene(scene);
    this.renderReadouts();
    return true;
  }

  variantScene(variant) {
    // a saved variant keeps what differs from the saved scene (LiveFigure.variant_scene)
    // (its layers name the saved layers it keeps; its curves are those that differ)
    const saved = this.model.get("scene");
    const scene = { ...saved };
    for (const key of variant.scene_drop || []) delete scene[key];
    const patch = { ...variant.scene_patch };
    if (patch.layers) {
      const kept = new Map((saved.layers || []).map((layer) => [layer.name, layer]));
      patch.layers = patch.layers.map((x) => (typeof x === "string" ? kept.get(x) : x));
    }
    for (const key of ["curves", "data"]) {
      // the entries that differ (null: gone)
      if (!patch[key] || !saved[key]) continue;
      const merged = { ...saved[key], ...patch[key] };
      for (const k of Object.keys(merged)) if (merged[k] === null) delete merged[k];
      patch[key] = merged;
    }
    if (patch.panels && saved.panels) {
      // a saved panel by its index, or [index, changed keys, dropped keys]
      patch.panels = patch.panels.map((x) => {
        if (typeof x === "number") return saved.panels[x];
        if (!Array.isArray(x)) return x;
        const [index, changed, dropped] = x;
        const panel = { ...saved.panels[index] };
        for (const k of dropped || []) delete panel[k];
        return { ...panel, ...changed };
      });
    }
    return { ...scene, ...patch };
  }

  showScene(scene) {
    // draw a new scene: new panels if their number changed, else the same panels with a
    // new spec (a title, axis names or limits of this case)
    this.scene = scene;
    this.views = [];
    if (this.panels.length !== scene.panels.length) {
      this.buildPanels();
      for (const panel of this.panels) this.listenPanel(panel);
    } else {
      this.panels.forEach((panel, i) => (panel.spec = scene.panels[i]));
      this.renderLegend();
    }
    this.syncInputs();
    this.resize();
    this.draw();
  }

  setStatus(text) {
    this.offlineNote = false;
    this.staleNote = false;
    this.statusBox.textContent = text;
    this.statusBox.classList.remove(`${NS}-error`);
  }

  togglePlay(control, button) {
    if (this.playing) {
      cancelAnimationFrame(this.playing.frame);
      this.playing = null;
      button.setAttribute("aria-pressed", "false");
      button.textContent = "▶ " + control.label;
      this.changed({ immediate: true });
      return;
    }
    button.setAttribute("aria-pressed", "true");
    button.textContent = "❚❚ " + control.label;
    const slider = this.inputs[control.param];
    let last = performance.now();
    const step = (now) => {
      const elapsed = now - last;
      if (elapsed >= control.interval) {
        last = now;
        let value = Number(this.params[control.param]) + control.stride / control.steps;
        if (value > 1 + 1e-12) value = 0;
        this.params = { ...this.params, [control.param]: Math.min(1, value) };
        if (slider) {
          slider.input.value = this.params[control.param];
          slider.show();
        }
        this.draw();
        this.changed();
      }
      this.playing.frame = requestAnimationFrame(step);
    };
    this.playing = { frame: requestAnimationFrame(step) };
  }

  // ------------------------------------------------------------------ layout
  resize() {
    // each canvas fills its share of the output area's width, in CSS pixels, and the
    // figure with its controls and readouts fits the window's height
    const width = this.panelsBox.clientWidth || this.root.clientWidth;
    this.ratio = this.ratio || window.devicePixelRatio || 1;
    this.scale = this.scale || 1;
    this.font = this.font || 13;
    if (!width) return false; // not in the page yet: the resize observer calls again
    const scene = this.scene;
    const cols = scene.cols || 1;
    const rows = Math.ceil(scene.panels.length / cols);
    const gap = 8;
    const w = Math.floor((width - gap * (cols - 1)) / cols);
    // the height left for the canvases: what the notebook (or the slide) shows at once,
    // less the controls, titles, legend and readouts of this figure
    const visible = this.visibleHeight();
    const drawn = this.panels.reduce((sum, p, i) => sum + (i % cols === 0 ? p.canvas.getBoundingClientRect().height : 0), 0);
    const others = this.root.getBoundingClientRect().height - drawn;
    // the least a panel gets: on a slide the figure must fit; in the notebook, a panel too
    // flat to read is worse than a scroll
    const deck = this.root.closest(".jp-Deck");
    if (deck && this.offSlide()) return false; // fitted when its slide comes
    const least = deck ? 160 : 240;
    let free = visible - 56;
    if (deck) {
      // on a slide the figure fits with what the slide shows above it (the cells of the
      // slide before it, its own code), whatever fonts make of its readouts: measured
      // from the slide's first cell, not from the window, so that it is the same height
      // wherever the slideshow puts the slide (centred while it is short, scrolled to a
      // fragment below)
      const slide = deck.getBoundingClientRect();
      const height = Math.min(slide.bottom, window.innerHeight) - Math.max(slide.top, 0);
      const box = this.root.getBoundingClientRect();
      const above = box.top - this.slideTop(slide.top);
      // and with the fragments the slide reveals below it (the slideshow lays them out
      // before it shows them) where they take three tenths of the slide at most: they
      // then appear with the figure whole; longer ones scroll the slide as they come
      const after = Math.max(0, this.slideBottom(box.bottom) - box.bottom);
      const below = after <= 0.3 * height ? after : 0;
      const fits = height - above - below - 24 - 16;
      if (fits > 0) free = Math.min(free, fits);
    }
    const room = Math.max(least * rows, free - others);
    const h = Math.floor(Math.max(160, Math.min(w * (scene.aspect || 0.6), room / rows)));
    const ratio = window.devicePixelRatio || 1;
    const projector = this.model.get("look") === "projector";
    this.scale = Math.max(1, Math.min(2.2, (w * cols) / 760)) * (projector ? 1.25 : 1);
    const font = Math.max(projector ? 16 : 12, Math.min(30, 12.5 * this.scale));
    this.root.style.setProperty("--splinelab-font", `${font}px`);
    let changed = false;
    for (const panel of this.panels) {
      const c = panel.canvas;
      const now = c.getBoundingClientRect();
      // a change of a pixel or two (a scroll bar coming and going) is not followed: no
      // resize loop
      const same = Math.abs(now.width - w) <= 2 && Math.abs(now.height - h) <= 2 && c.width > 300;
      if (!same && (c.width !== Math.round(w * ratio) || c.height !== Math.round(h * ratio))) {
        c.width = Math.round(w * ratio);
        c.height = Math.round(h * ratio);
        c.style.width = `${w}px`;
        c.style.height = `${h}px`;
        changed = true;
      }
    }
    if (changed) this.views = [];
    this.ratio = ratio;
    this.font = font;
    return changed;
  }

  watchArea() {
    // the scrolling area the figure is seen in: its size decides the figure's height
    const area = this.scroller();
    if (area && area !== this.area) {
      if (this.area) this.observer.unobserve(this.area);
      this.area = area;
      this.observer.observe(area);
    }
  }

  scroller() {
    for (let a = this.outside(); a !== null; a = a.parentElement) {
      const style = getComputedStyle(a);
      if (["auto", "scroll"].includes(style.overflowY) && a.clientHeight > 0) return a;
    }
    return null;
  }

  outside() {
    // the first element outside the figure's output area: the output area's own boxes
    // (which scroll, as the slideshow makes them) are as tall as the figure, so they
    // cannot say how much room it has
    const output = this.root.closest(".jp-OutputArea, .output_area");
    return (output || this.root).parentElement;
  }

  offSlide() {
    // the slideshow hides the cells of the other slides (no height, not visible)
    const cell = this.root.closest(".jp-Cell");
    return cell !== null && (cell.getBoundingClientRect().height === 0 || getComputedStyle(cell).visibility === "hidden");
  }

  slideTop(fallback) {
    // the top of the slide the figure is on: of the first of its notebook's cells the
    // slideshow shows (a cell it hides has no height and no place)
    const cell = this.root.closest(".jp-Cell");
    for (const c of cell && cell.parentElement ? cell.parentElement.children : []) {
      if (!c.classList.contains("jp-Cell")) continue;
      const box = c.getBoundingClientRect();
      if (box.height > 0 && getComputedStyle(c).visibility !== "hidden") return box.top;
    }
    return fallback;
  }

  slideBottom(fallback) {
    // the bottom of what the slide lays out: of the last of the notebook's cells on it
    const cell = this.root.closest(".jp-Cell");
    let bottom = fallback;
    for (let c = cell; c !== null; c = c.nextElementSibling) {
      if (!c.classList.contains("jp-Cell")) continue;
      const b = c.getBoundingClientRect();
      if (b.height > 0 && getComputedStyle(c).visibility !== "hidden") bottom = Math.max(bottom, b.bottom);
    }
    return bottom;
  }

  visibleHeight() {
    // the scrolling area the figure sits in (the notebook's, a slide's), else the window
    // (from outside the output area, which is only as tall as the figure); on a slide,
    // the slide's height
    // (the slideshow's own box: the notebook's scrolling area on a slide is only as
    // tall as the slide's content, which the slideshow centres)
    const deck = this.root.closest(".jp-Deck");
    if (deck) return Math.min(deck.clientHeight, window.innerHeight);
    const area = this.scroller();
    return area ? Math.min(area.clientHeight, window.innerHeight) : window.innerHeight;
  }

  fitView(index, box, w, h, margins) {
    // equal scale: the extent with a margin, centred in the panel; a panel with
    // `equal: false` (a graph against t, bars) scales each axis to its own extent, and
    // `limits` ([x0, x1, y0, y1], null for "from the data") fix what they name
    const spec = this.scene.panels[index] || {};
    const limits = spec.limits || [null, null, null, null];
    if (spec.equal === false) return this.freeView(box, limits, w, h, margins);
    let [x0, x1, y0, y1] = box.map((v, i) => (limits[i] === null || limits[i] === undefined ? v : limits[i]));
    const pad = 0.08;
    let dx = x1 - x0, dy = y1 - y0;
    const size = Math.max(dx, dy, 1e-9 * Math.max(1, Math.abs(x0), Math.abs(y0)), 1e-300);
    if (dx < size * 1e-3) { x0 -= size / 2; x1 += size / 2; dx = x1 - x0; }
    if (dy < size * 1e-3) { y0 -= size / 2; y1 += size / 2; dy = y1 - y0; }
    x0 -= pad * dx; x1 += pad * dx; y0 -= pad * dy; y1 += pad * dy;
    const [left, right, top, bottom] = margins;
    const pw = w - left - right, ph = h - top - bottom;
    const s = Math.min(pw / (x1 - x0), ph / (y1 - y0));
    const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
    const hx = pw / s / 2, hy = ph / s / 2;
    return { x0: cx - hx, x1: cx + hx, y0: cy - hy, y1: cy + hy, sx: s, sy: s, ox: left, oy: h - bottom, w, h };
  }

  freeView(box, limits, w, h, margins) {
    const axis = (lo, hi, fixedLo, fixedHi) => {
      const given = (v) => v !== null && v !== undefined;
      let a = given(fixedLo) ? fixedLo : lo, b = given(fixedHi) ? fixedHi : hi;
      if (!(b - a > 1e-12 * Math.max(1, Math.abs(a)))) { a -= 0.5; b += 0.5; }
      const pad = 0.05 * (b - a);
      return [given(fixedLo) ? a : a - pad, given(fixedHi) ? b : b + pad];
    };
    const [x0, x1] = axis(box[0], box[1], limits[0], limits[1]);
    const [y0, y1] = axis(box[2], box[3], limits[2], limits[3]);
    const [left, right, top, bottom] = margins;
    const pw = w - left - right, ph = h - top - bottom;
    return { x0, x1, y0, y1, sx: pw / (x1 - x0), sy: ph / (y1 - y0), ox: left, oy: h - bottom, w, h, free: true };
  }

  holds(view, box) {
    if (view && view.free) return false; // graphs follow their data at once
    if (!view) return false;
    const [x0, x1, y0, y1] = box;
    if (x0 < view.x0 || x1 > view.x1 || y0 < view.y0 || y1 > view.y1) return false;
    const share = Math.max((x1 - x0) / (view.x1 - view.x0), (y1 - y0) / (view.y1 - view.y0));
    return share >= 0.6;
  }

  // ------------------------------------------------------------------ drawing
  draw() {
    let result;
    try {
      result = evaluateScene(this.scene, this.P, this.params, this.memory);
    } catch (error) {
      this.statusBox.textContent = `${error.name}: ${error.message}. The figure shows the last valid state.`;
      this.statusBox.classList.add(`${NS}-error`);
      this.drawFailed = true;
      return false;
    }
    if (this.drawFailed) {
      this.drawFailed = false;
      this.setStatus(""); // drawn again: what was refused is no longer asked
    }
    this.result = result;
    this.noteStale();
    const scene = this.scene;
    const boxes = scene.panels.map(() => [Infinity, -Infinity, Infinity, -Infinity]);
    const grow = (box, a) => {
      if (!a) return;
      for (let i = 0; i < a.rows; i++) {
        const x = a.data[2 * i], y = a.data[2 * i + 1];
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        box[0] = Math.min(box[0], x); box[1] = Math.max(box[1], x);
        box[2] = Math.min(box[2], y); box[3] = Math.max(box[3], y);
      }
    };
    for (const layer of scene.layers) {
      if (layer.extent === false || !this.visible(layer)) continue;
      const value = result.layers[layer.name];
      const target = layer.panel || 0;
      if (layer.kind === "arrows") {
        grow(boxes[target], value.from);
        grow(boxes[target], this.arrowTips(layer, value));
      } else grow(boxes[target], value.at);
    }
    grow(boxes[0], this.P);
    if (scene.shared) {
      const all = boxes.reduce((a, b) => [Math.min(a[0], b[0]), Math.max(a[1], b[1]), Math.min(a[2], b[2]), Math.max(a[3], b[3])]);
      boxes.forEach((b, i) => (boxes[i] = all));
    }
    this.panels.forEach((panel, i) => {
      const c = panel.canvas;
      const w = c.width / this.ratio, h = c.height / this.ratio;
      const spec = scene.panels[i] || {};
      const margins = [
        (spec.ylabel ? 4.6 : 3.4) * this.font, 0.8 * this.font,
        0.8 * this.font, (spec.xlabel ? 3.2 : 2.0) * this.font,
      ];
      const view = this.views[i];
      const box = boxes[i];
      if (!Number.isFinite(box[0])) return;
      const keep = view && view.w === w && view.h === h && (this.drag || this.playing ? true : this.holds(view, box));
      this.views[i] = keep ? { ...view, refit: false } : this.fitView(i, box, w, h, margins);
      this.drawPanel(panel, i, result);
    });
    this.frames += 1;
    this.root.dataset.frames = String(this.frames);
    this.renderReadoutsSoon();
    return true;
  }

  noteStale() {
    // with no kernel, once the points or a parameter the kernel's layers depend on have
    // left the state those layers were computed for, they are drawn faded and the status
    // line names them (the rest of the figure follows, computed here)
    const kernelLayers = this.scene.layers.filter((l) => l.kernel);
    let stale = false;
    if (this.offline && kernelLayers.length && this.sceneState) {
      const points = this.sceneState.points || [];
      stale = this.P.rows !== points.length || points.some((p, i) => p[0] !== this.P.data[2 * i] || p[1] !== this.P.data[2 * i + 1]);
      for (const c of this.model.get("controls") || []) {
        if (c.kernel_layers && !sameValue(this.params[c.name], (this.sceneState.params || {})[c.name])) stale = true;
      }
    }
    this.stale = stale;
    if (!stale) {
      if (this.staleNote) this.setStatus("");
      return;
    }
    if (this.staleNote || this.statusBox.textContent) return; // said, or another word first
    const names = [...new Set(kernelLayers.map((l) => l.label || l.name))].join(", ");
    this.setStatus(`Faded: ${names}, from the saved state (no Python here to compute them again: open the lesson in JupyterLab or on Binder).`);
    this.staleNote = true;
  }

  visible(layer) {
    if (!layer.when) return true;
    return Boolean(this.params[layer.when]) !== Boolean(layer.unless);
  }

  arrowTips(layer, value) {
    const scale = layer.scale === undefined ? 1 : layer.scale;
    const tips = { rows: value.from.rows, cols: 2, data: new Float64Array(value.from.data.length) };
    for (let i = 0; i < tips.data.length; i++) tips.data[i] = value.from.data[i] + scale * value.at.data[i];
    return tips;
  }

  titleText(spec) {
    if (typeof spec.title === "string" || spec.title === undefined) return spec.title || "";
    const t = spec.title;
    for (const [value, text] of t.cases || []) if (Math.abs(Number(this.params[t.param]) - value) < 1e-12) return text;
    return t.format.replace(`{${t.param}}`, formatNumber(Number(this.params[t.param])));
  }

  drawPanel(panel, index, result) {
    const c = panel.canvas;
    const ctx = c.getContext("2d");
    const view = this.views[index];
    const r = this.ratio;
    ctx.setTransform(r, 0, 0, r, 0, 0);
    ctx.clearRect(0, 0, view.w, view.h);
    panel.title.textContent = this.titleText(panel.spec);
    this.drawAxes(ctx, view, panel.spec);
    ctx.save();
    ctx.beginPath();
    ctx.rect(view.ox, view.oy - (view.y1 - view.y0) * view.sy, (view.x1 - view.x0) * view.sx, (view.y1 - view.y0) * view.sy);
    ctx.clip();
    const layers = this.scene.layers
      .filter((l) => (l.panel || 0) === index && l.kind !== "labels" && this.visible(l))
      .sort((a, b) => (a.z || 0) - (b.z || 0));
    for (const layer of layers) this.drawLayer(ctx, index, layer, result.layers[layer.name]);
    ctx.restore();
    // the points and the highlighted one are not clipped: a point dragged out stays seen
    if (panel.draggable || this.scene.points_in_every_panel) this.drawPoints(ctx, index);
    const labels = this.scene.layers.filter((l) => (l.panel || 0) === index && l.kind === "labels" && this.visible(l));
    this.placeLabels(ctx, index, labels, result);
  }

  drawAxes(ctx, v, spec) {
    const font = this.font;
    ctx.save();
    ctx.font = `${0.85 * font}px sans-serif`;
    ctx.fillStyle = "#555";
    ctx.strokeStyle = "#e4e4e4";
    ctx.lineWidth = 1;
    const w = (v.x1 - v.x0) * v.sx, h = (v.y1 - v.y0) * v.sy;
    const top = v.oy - h;
    const xs = niceStep(v.x1 - v.x0, Math.max(2, Math.floor(w / (5.5 * font))));
    const ys = niceStep(v.y1 - v.y0, Math.max(2, Math.floor(h / (2.8 * font))));
    ctx.textAlign = "center";
    ctx.textBaseline = "top";
    for (let x = Math.ceil(v.x0 / xs) * xs; x <= v.x1 + 1e-9 * xs; x += xs) {
      const px = v.ox + (x - v.x0) * v.sx;
      ctx.beginPath(); ctx.moveTo(px, top); ctx.lineTo(px, v.oy); ctx.stroke();
      ctx.fillText(tickLabel(x, xs), px, v.oy + 0.3 * font);
    }
    ctx.textAlign = "right";
    ctx.textBaseline = "middle";
    for (let y = Math.ceil(v.y0 / ys) * ys; y <= v.y1 + 1e-9 * ys; y += ys) {
      const py = v.oy - (y - v.y0) * v.sy;
      ctx.beginPath(); ctx.moveTo(v.ox, py); ctx.lineTo(v.ox + w, py); ctx.stroke();
      ctx.fillText(tickLabel(y, ys), v.ox - 0.35 * font, py);
    }
    ctx.strokeStyle = "#888";
    ctx.strokeRect(v.ox, top, w, h);
    ctx.fillStyle = "#333";
    ctx.font = `${font}px sans-serif`;
    if (spec.xlabel) {
      ctx.textAlign = "center";
      ctx.textBaseline = "bottom";
      ctx.fillText(spec.xlabel, v.ox + w / 2, v.h - 0.2 * font);
    }
    if (spec.ylabel) {
      ctx.save();
      ctx.translate(0.3 * font, top + h / 2);
      ctx.rotate(-Math.PI / 2);
      ctx.textAlign = "center";
      ctx.textBaseline = "top";
      ctx.fillText(spec.ylabel, 0, 0);
      ctx.restore();
    }
    ctx.restore();
  }

  lineWidth(layer) {
    const projector = this.model.get("look") === "projector";
    return (layer.width || 2) * (projector ? 1.5 : 1) * Math.max(1, this.scale * 0.8);
  }

  polyline(ctx, index, a, start, count) {
    ctx.beginPath();
    for (let i = 0; i < count; i++) {
      const [x, y] = this.pixel(index, a.data[2 * (start + i)], a.data[2 * (start + i) + 1]);
      if (i === 0) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
  }

  marker(ctx, x, y, shape, size) {
    ctx.beginPath();
    if (shape === "s") ctx.rect(x - size, y - size, 2 * size, 2 * size);
    else if (shape === "D") {
      ctx.moveTo(x, y - size * 1.3); ctx.lineTo(x + size * 1.3, y); ctx.lineTo(x, y + size * 1.3); ctx.lineTo(x - size * 1.3, y); ctx.closePath();
    } else if (shape === "v") { // a triangle pointing down
      ctx.moveTo(x - size * 1.2, y - size * 0.8); ctx.lineTo(x + size * 1.2, y - size * 0.8); ctx.lineTo(x, y + size * 1.3); ctx.closePath();
    } else if (shape === "*") { // a five-pointed star
      for (let k = 0; k < 10; k++) {
        const r = (k % 2 ? 0.6 : 1.5) * size, angle = -Math.PI / 2 + (k * Math.PI) / 5;
        if (k === 0) ctx.moveTo(x + r * Math.cos(angle), y + r * Math.sin(angle));
        else ctx.lineTo(x + r * Math.cos(angle), y + r * Math.sin(angle));
      }
      ctx.closePath();
    } else ctx.arc(x, y, size, 0, 2 * Math.PI);
  }

  drawLayer(ctx, index, layer, value) {
    const a = value.at;
    if (!a || a.rows === 0) return;
    ctx.save();
    ctx.globalAlpha = (layer.alpha === undefined ? 1 : layer.alpha) * (layer.kernel && this.stale ? 0.3 : 1);
    ctx.strokeStyle = layer.color || "#000";
    ctx.fillStyle = layer.fill || layer.color || "#000";
    ctx.lineWidth = this.lineWidth(layer);
    ctx.lineJoin = "round";
    ctx.lineCap = "round";
    if (layer.dash) ctx.setLineDash(layer.dash.map((d) => d * Math.max(1, this.scale * 0.8)));
    if (layer.kind === "line") {
      const group = layer.group || (layer.closed ? a.rows : a.rows);
      for (let s = 0; s + group <= a.rows; s += group) {
        this.polyline(ctx, index, a, s, group);
        if (layer.closed) ctx.closePath();
        ctx.stroke();
      }
    } else if (layer.kind === "markers") {
      const size = (layer.size || 4) * Math.max(1, this.scale * 0.8);
      for (let i = 0; i < a.rows; i++) {
        const [x, y] = this.pixel(index, a.data[2 * i], a.data[2 * i + 1]);
        this.marker(ctx, x, y, layer.marker || "o", size);
        if (layer.hollow) {
          ctx.fillStyle = "#fff";
          ctx.fill();
        } else ctx.fill();
        if (layer.edge) {
          ctx.strokeStyle = layer.edge;
          ctx.lineWidth = 1.5;
          ctx.stroke();
          ctx.strokeStyle = layer.color || "#000";
        } else if (layer.hollow) ctx.stroke();
      }
    } else if (layer.kind === "bars") {
      // rows (x, height): a bar from 0, `bar` wide in x (data units)
      const half = (layer.bar || 0.8) / 2;
      for (let i = 0; i < a.rows; i++) {
        const x = a.data[2 * i], y = a.data[2 * i + 1];
        const [p0, q0] = this.pixel(index, x - half, 0);
        const [p1, q1] = this.pixel(index, x + half, y);
        ctx.fillRect(Math.min(p0, p1), Math.min(q0, q1), Math.abs(p1 - p0), Math.abs(q1 - q0));
      }
    } else if (layer.kind === "fill") {
      // a shaded region: each group of rows is a closed polygon
      const group = layer.group || a.rows;
      for (let s = 0; s + group <= a.rows; s += group) {
        this.polyline(ctx, index, a, s, group);
        ctx.closePath();
        ctx.fill();
      }
    } else if (layer.kind === "arrows") {
      const tips = this.arrowTips(layer, value);
      const head = 0.75 * this.font;
      for (let i = 0; i < tips.rows; i++) {
        const [x0, y0] = this.pixel(index, value.from.data[2 * i], value.from.data[2 * i + 1]);
        const [x1, y1] = this.pixel(index, tips.data[2 * i], tips.data[2 * i + 1]);
        const length = Math.hypot(x1 - x0, y1 - y0);
        if (length < 1e-9) continue;
        const ux = (x1 - x0) / length, uy = (y1 - y0) / length;
        const h = Math.min(head, 0.45 * length);
        ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1 - ux * h * 0.8, y1 - uy * h * 0.8); ctx.stroke();
        ctx.beginPath();
        ctx.moveTo(x1, y1);
        ctx.lineTo(x1 - ux * h - uy * h * 0.45, y1 - uy * h + ux * h * 0.45);
        ctx.lineTo(x1 - ux * h + uy * h * 0.45, y1 - uy * h - ux * h * 0.45);
        ctx.closePath();
        ctx.fill();
      }
    }
    ctx.restore();
  }

  drawPoints(ctx, index) {
    // the draggable points, numbered by the layer "points" if the scene has none
    const style = this.scene.point_style || {};
    const fixed = this.fixed();
    const size = (style.size || 5) * Math.max(1, this.scale * 0.8);
    ctx.save();
    for (let i = 0; i < this.P.rows; i++) {
      const [x, y] = this.pixel(index, this.P.data[2 * i], this.P.data[2 * i + 1]);
      // per point (lists in point_style): "markers", "colors", "hollow" (indices)
      this.marker(ctx, x, y, (style.markers && style.markers[i]) || style.marker || "o", size);
      const color = (style.colors && style.colors[i]) || style.color || "#D55E00";
      const hollow = style.hollow && style.hollow.includes(i);
      ctx.fillStyle = hollow ? "#fff" : fixed.has(i) ? "#999" : color;
      ctx.fill();
      ctx.strokeStyle = hollow ? color : "#fff";
      ctx.lineWidth = hollow ? 2 : 1.5;
      ctx.stroke();
    }
    const lit = this.drag ? this.drag.index : this.keyboard ? this.selected : this.hover;
    if (lit !== null && lit !== undefined && lit < this.P.rows) {
      const [x, y] = this.pixel(index, this.P.data[2 * lit], this.P.data[2 * lit + 1]);
      ctx.beginPath();
      ctx.arc(x, y, size * 2.1, 0, 2 * Math.PI);
      ctx.strokeStyle = "#fff";
      ctx.lineWidth = 5.5;
      ctx.stroke();
      ctx.strokeStyle = this.scene.highlight || "#F0E442";
      ctx.lineWidth = 3.5;
      ctx.stroke();
      if (this.keyboard) {
        ctx.setLineDash([3, 3]);
        ctx.strokeStyle = "#000";
        ctx.lineWidth = 1;
        ctx.stroke();
      }
    }
    ctx.restore();
  }

  placeLabels(ctx, index, layers, result) {
    // every label beside its anchor, in the free spot that overlaps least: other
    // labels, the markers, the lines the scene says to avoid, the panel's edge
    const font = this.font;
    const view = this.views[index];
    ctx.save();
    ctx.font = `${font}px sans-serif`;
    ctx.textBaseline = "middle";
    ctx.textAlign = "left";
    const placed = [];
    const obstacles = [];
    for (let i = 0; i < this.P.rows; i++) obstacles.push(this.pixel(index, this.P.data[2 * i], this.P.data[2 * i + 1]));
    const avoid = [];
    for (const layer of this.scene.layers) {
      if ((layer.panel || 0) !== index || !this.visible(layer) || layer.kind === "labels") continue;
      const value = result.layers[layer.name];
      const a = layer.kind === "arrows" ? this.arrowTips(layer, value) : value.at;
      if (!a) continue;
      for (let i = 0; i < a.rows; i++) avoid.push(this.pixel(index, a.data[2 * i], a.data[2 * i + 1]));
      if (layer.kind === "arrows") for (let i = 0; i < value.from.rows; i++) avoid.push(this.pixel(index, value.from.data[2 * i], value.from.data[2 * i + 1]));
    }
    const overlap = (a, b) => Math.max(0, Math.min(a[2], b[2]) - Math.max(a[0], b[0])) * Math.max(0, Math.min(a[3], b[3]) - Math.max(a[1], b[1]));
    const directions = [[1, -1], [-1, -1], [1, 1], [-1, 1], [0, -1.3], [0, 1.3], [1.3, 0], [-1.3, 0]];
    const top = view.oy - (view.y1 - view.y0) * view.sy, right = view.ox + (view.x1 - view.x0) * view.sx;
    for (const layer of layers) {
      const a = result.layers[layer.name].at;
      if (!a) continue;
      const texts = layer.text_by
        ? labelTexts(layer.text_by, this.params)
        : layer.values ? this.valueTexts(result.layers[layer.name].values) : layer.text || [];
      for (let i = 0; i < a.rows && i < texts.length; i++) {
        const [x, y] = this.pixel(index, a.data[2 * i], a.data[2 * i + 1]);
        if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
        const tw = ctx.measureText(texts[i]).width, th = font * 1.1;
        let best = null, bestCost = Infinity;
        for (const [dx, dy] of directions) {
          for (const reach of [0.8, 1.6]) {
            const cx = x + dx * font * reach + (dx > 0 ? 0 : dx < 0 ? -tw : -tw / 2);
            const cy = y + dy * font * reach * 0.9 - th / 2;
            const box = [cx, cy, cx + tw, cy + th];
            let cost = reach > 1 ? 2 : 0;
            for (const p of placed) cost += 50 * overlap(box, p) / (th * th);
            for (const [ox, oy] of obstacles) if (ox > box[0] - 6 && ox < box[2] + 6 && oy > box[1] - 6 && oy < box[3] + 6) cost += 20;
            for (const [ox, oy] of avoid) if (ox > box[0] && ox < box[2] && oy > box[1] && oy < box[3]) cost += 1;
            if (box[0] < view.ox || box[2] > right || box[1] < top || box[3] > view.oy) cost += 100;
            if (cost < bestCost) {
              bestCost = cost;
              best = box;
            }
          }
        }
        if (best === null) continue;
        placed.push(best);
        ctx.fillStyle = "rgba(255,255,255,0.75)";
        ctx.fillRect(best[0] - 2, best[1], best[2] - best[0] + 4, best[3] - best[1]);
        ctx.fillStyle = layer.color || "#222";
        ctx.fillText(texts[i], best[0], (best[1] + best[3]) / 2);
      }
    }
    ctx.restore();
    this.placedLabels = this.placedLabels || {};
    this.placedLabels[index] = placed;
  }

  valueTexts(a) {
    // a labels layer's numbers as text: each row's first column
    const out = [];
    for (let i = 0; i < a.rows; i++) out.push(formatNumber(a.data[i * a.cols]));
    return out;
  }

  renderReadoutsSoon() {
    if (this.readoutFrame) return;
    this.readoutFrame = requestAnimationFrame(() => {
      this.readoutFrame = null;
      this.renderReadouts();
    });
  }

  renderReadouts() {
    // the page's readouts (computed with the figure) and the kernel's (pending until
    // the kernel answers the state drawn)
    const rows = [];
    const result = this.result;
    for (const readout of this.scene.readouts || []) {
      let text;
      if (readout.param) {
        const value = Math.min(Number(this.params[readout.param]), readout.max === undefined ? Infinity : readout.max);
        text = readout.cases || readout.format ? this.caseText(readout) : formatNumber(value);
      }
      else if (readout.changed_of) {
        const segments = (result.ctx.changed[readout.changed_of] || []).map((s) => s + (readout.plus || 0));
        text = readout.as === "count" ? String(segments.length) : segments.length ? segments.join(", ") : "none";
      } else text = formatRows(result.readouts[readout.name]);
      rows.push([readout.name, text, ""]);
    }
    const pending = this.pending();
    const kernelReadouts = this.offline && this.variant ? this.variant.readouts : this.model.get("kernel_readouts");
    for (const [name, text] of kernelReadouts || []) {
      const note = pending ? (this.offline ? "from the saved state (no Python here)" : "computing…") : "";
      rows.push([name, text, note]);
    }
    this.readoutBox.replaceChildren(
      ...rows.map(([name, text, note]) => {
        const td = el("td", { "data-readout": name }, [el("code", { text })]);
        if (note) td.append(el("span", { class: `${NS}-note`, text: " " + note }));
        const tr = el("tr", {}, [el("th", { text: name }), td]);
        if (note) tr.classList.add(`${NS}-pending`);
        return tr;
      }),
    );
    this.sideBox.classList.toggle(`${NS}-pending`, pending);
  }

  caseText(readout) {
    for (const [value, text] of readout.cases || []) if (Math.abs(Number(this.params[readout.param]) - value) < 1e-12) return text;
    return readout.format.replace(`{${readout.param}}`, formatNumber(Number(this.params[readout.param])));
  }
}

// Once per page: when the slideshow (jupyterlab-slideshow) ends, give the lecturer back
// the notebook as it was. The slideshow collapses both sidebars when it starts and leaves
// them so, and the notebook shows its top: the sidebars open at the start are noted and
// their tabs pressed again, and the cell of the slide last shown is brought to the top
// until the lecturer scrolls, clicks or types. Each figure notes its notebook panel.
function watchDeck() {
  if (window.splinelabDeck || typeof MutationObserver === "undefined") return window.splinelabDeck;
  const watch = (window.splinelabDeck = { open: [], panel: null, collapsed: null, guard: null });
  watch.note = (target) => {
    if (!target || target.splinelabDeckNoted) return;
    target.splinelabDeckNoted = true;
    new MutationObserver(() => {
      if (target.classList.contains("jp-Deck")) watch.panel = target;
    }).observe(target, { attributes: true, attributeFilter: ["class"] });
  };
  const press = (tab) => {
    const b = tab.getBoundingClientRect();
    const at = { bubbles: true, cancelable: true, button: 0, isPrimary: true, pointerId: 1, clientX: b.left + b.width / 2, clientY: b.top + b.height / 2 };
    tab.dispatchEvent(new PointerEvent("pointerdown", at));
    document.dispatchEvent(new PointerEvent("pointerup", at));
  };
  const back = (shown) => {
    const cell = shown && shown.querySelector(".jp-Cell.jp-mod-active");
    const area = cell && cell.closest(".jp-WindowedPanel-outer");
    if (!area) return;
    const align = () => {
      area.scrollTop += cell.getBoundingClientRect().top - area.getBoundingClientRect().top;
    };
    const keep = new ResizeObserver(align);
    const events = ["wheel", "pointerdown", "keydown", "touchstart"];
    const end = () => {
      keep.disconnect();
      events.forEach((name) => window.removeEventListener(name, end, true));
    };
    events.forEach((name) => window.addEventListener(name, end, true));
    keep.observe(area.firstElementChild || area);
    align();
    setTimeout(end, 5000);
  };
  // the sidebars, watched once: while presenting, for when the slideshow first collapses
  // them (none of their tabs current); after it, for a late collapse to undo (watch.guard)
  const bars = new MutationObserver(() => {
    if (!watch.presenting) {
      if (watch.guard) watch.guard();
    } else if (watch.collapsed === null && !document.querySelector(".jp-SideBar .lm-TabBar-tab.lm-mod-current")) {
      watch.collapsed = performance.now();
    }
  });
  for (const bar of document.querySelectorAll(".jp-SideBar")) {
    bars.observe(bar, { attributes: true, attributeFilter: ["class"], subtree: true });
  }
  new MutationObserver(() => {
    const presenting = document.body.dataset.jpDeckMode === "presenting";
    if (presenting && !watch.presenting) {
      // the slideshow marks the page first and collapses the sidebars later
      watch.open = [...document.querySelectorAll(".jp-SideBar .lm-TabBar-tab.lm-mod-current")]
        .map((tab) => tab.dataset.id)
        .filter(Boolean);
      watch.collapsed = null;
    } else if (!presenting && watch.presenting) {
      const shown = watch.panel, open = watch.open; // as they were before the slideshow
      const reopen = () => {
        for (const id of open) {
          const tab = document.querySelector(`.jp-SideBar .lm-TabBar-tab[data-id=${JSON.stringify(id)}]`);
          if (tab && !tab.classList.contains("lm-mod-current")) press(tab);
        }
      };
      setTimeout(() => {
        reopen();
        back(shown);
      }, 150);
      // the slideshow collapses the sidebars once its first slide is up (which takes
      // seconds on a busy machine) and once more a second later: when that comes after
      // the end, they open again at once, until the lecturer does something, or 2.5 s
      // after the first collapse (10 s after the end if it has not come yet)
      const left = watch.collapsed === null ? 10000 : watch.collapsed + 2500 - performance.now();
      if (left > 0 && open.length) {
        const touched = (e) => e.isTrusted && stop(); // the lecturer's, not our presses
        let timer = null;
        const stop = () => {
          clearTimeout(timer);
          watch.guard = null;
          ["pointerdown", "keydown"].forEach((n) => window.removeEventListener(n, touched, true));
        };
        setTimeout(() => {
          watch.guard = reopen;
          ["pointerdown", "keydown"].forEach((n) => window.addEventListener(n, touched, true));
          reopen(); // a collapse between the first reopening and now
          timer = setTimeout(stop, Math.max(left - 200, 200));
        }, 200);
      }
    }
    watch.presenting = presenting;
  }).observe(document.body, { attributes: true, attributeFilter: ["data-jp-deck-mode"] });
  watch.presenting = document.body.dataset.jpDeckMode === "presenting";
  return watch;
}

export default {
  render({ model, el: root }) {
    const figure = new Figure(model, root);
    const deck = watchDeck();
    const note = () => deck && deck.note(root.closest(".jp-NotebookPanel") || root.closest(".jp-Deck"));
    note();
    requestAnimationFrame(note); // once the view is in the page
    root.__splinelab = figure; // tests read the state the page drew
    return () => figure.destroy();
  },
};
