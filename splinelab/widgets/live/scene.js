// The scene of a live figure: what each layer is computed from, evaluated in the page.
//
// The kernel (splinelab.widgets.live) hands the page a scene: the curves as linear maps of
// the points (a piecewise polynomial whose coefficients are matrices times the points,
// one term per power of a page parameter such as the strain k) and the layers, each an
// expression over the points, the curves and the parameters. Everything here is generic:
// matrix products, polynomial evaluation, norms and cross products. The same language
// has a kernel-side interpreter (scene.py); tests hold both to the core's curves.
//
// Arrays are {rows, cols, data: Float64Array} in row-major order; a layer with
// "group": g is drawn as rows/g polylines of g vertices.

export function decode(m) {
  // a matrix from the kernel: base64 of float64 little-endian, with its shape
  if (m === null || m === undefined) return null;
  if (m.data instanceof Float64Array) return m;
  const bytes = atob(m.b64);
  const buffer = new ArrayBuffer(bytes.length);
  const view = new Uint8Array(buffer);
  for (let i = 0; i < bytes.length; i++) view[i] = bytes.charCodeAt(i);
  const data = new Float64Array(buffer);
  const shape = m.shape;
  const rows = shape[0];
  const cols = shape.length > 1 ? shape.slice(1).reduce((a, b) => a * b, 1) : 1;
  return { rows, cols, data, shape };
}

export function matrix(rows, cols) {
  return { rows, cols, data: new Float64Array(rows * cols) };
}

export function param(spec, params) {
  // a number, or {"param": name}: clamped to "min" and "max", then "times", then "plus"
  if (typeof spec === "number") return spec;
  let value = Number(params[spec.param]);
  if (spec.max !== undefined) value = Math.min(value, spec.max);
  if (spec.min !== undefined) value = Math.max(value, spec.min);
  if (spec.times !== undefined) value *= spec.times;
  if (spec.plus !== undefined) value += spec.plus;
  return value;
}

export function affineMatrix(map, params) {
  // A = R(angle) · [[1, shear], [0, 1]] · diag(scale_x, scale_y), the angle in degrees
  // (the kernel's: _scene.affine_matrix)
  const angle = (param(map.angle, params) * Math.PI) / 180;
  const c = Math.cos(angle), s = Math.sin(angle);
  const sx = param(map.scale_x, params), sy = param(map.scale_y, params), h = param(map.shear, params);
  return [[c * sx, (c * h - s) * sy], [s * sx, (s * h + c) * sy]];
}

function termWeight(powers, params) {
  let w = 1.0;
  for (const name in powers) w *= Math.pow(Number(params[name]), powers[name]);
  return w;
}

export function prepareCurve(curve) {
  // decode once: terms [{m: (S*(deg+1)) x w, p: powers}], idx (S x w) point indices
  if (curve._ready) return curve;
  if (curve.coef) curve.coef = decode(curve.coef);
  else if (curve.terms) curve.terms = curve.terms.map((t) => ({ m: decode(t.m), p: t.p }));
  curve._ready = true;
  return curve;
}

export function coefficients(curve, P, params) {
  // the monomial coefficients of every segment: Float64Array (S, deg+1, 2)
  prepareCurve(curve);
  if (curve.coef) return curve.coef.data; // a curve the kernel computed (not of the points)
  if (curve.catmull_rom) return catmullRomCoefficients(curve, P, params); // knots from distances
  const S = curve.S, d1 = curve.deg + 1, w = curve.w, idx = curve.idx;
  const out = new Float64Array(S * d1 * 2);
  for (const term of curve.terms) {
    const weight = termWeight(term.p, params);
    if (weight === 0) continue;
    const m = term.m.data;
    for (let s = 0; s < S; s++) {
      for (let j = 0; j < d1; j++) {
        let x = 0.0, y = 0.0;
        const row = (s * d1 + j) * w;
        for (let c = 0; c < w; c++) {
          const a = m[row + c];
          if (a === 0) continue;
          const p = idx[s * w + c];
          x += a * P.data[2 * p];
          y += a * P.data[2 * p + 1];
        }
        const o = (s * d1 + j) * 2;
        out[o] += weight * x;
        out[o + 1] += weight * y;
      }
    }
  }
  return out;
}

function segmentValue(coef, curve, s, u, order, out, o) {
  // c^(order)(u) of segment s in its own parameter u, by Horner's rule
  const d1 = curve.deg + 1;
  let x = 0.0, y = 0.0;
  for (let j = d1 - 1; j >= order; j--) {
    let factor = 1.0;
    for (let r = 0; r < order; r++) factor *= j - r;
    const c = (s * d1 + j) * 2;
    x = x * u + factor * coef[c];
    y = y * u + factor * coef[c + 1];
  }
  out[o] = x;
  out[o + 1] = y;
}

// how close to a node, relative to the number of segments, a t·S is the node itself
const NODE_SLACK = 8 * 2.220446049250313e-16;

export function segmentAt(S, t) {
  // the segment that holds t and the local parameter: t in [s/S, (s+1)/S), the last closed;
  // t = i/S as written (t·S may round to just below i) is where segment i starts: within
  // rounding of a node, t is at the node (as splinelab.curve finds it)
  const s = Math.min(Math.max(Math.floor(t * S + NODE_SLACK * S), 0), S - 1);
  return [s, t * S - s];
}

function sampleCurve(coef, curve, per, order, segments) {
  // per samples a segment at u = j/per, and the very end: S*per + 1 rows (of the
  // segments [first, stop) only, where given)
  const S = curve.S;
  const [first, stop] = segments || [0, S];
  const out = matrix((stop - first) * per + 1, 2);
  const chain = Math.pow(S, order); // d/dt = S d/du
  for (let s = first; s < stop; s++) {
    for (let j = 0; j < per; j++) segmentValue(coef, curve, s, j / per, order, out.data, 2 * ((s - first) * per + j));
  }
  segmentValue(coef, curve, stop - 1, 1.0, order, out.data, 2 * (stop - first) * per);
  if (order) for (let i = 0; i < out.data.length; i++) out.data[i] *= chain;
  return out;
}

function uniformSamples(coef, curve, count, order) {
  // c^(order) at t = i/(count-1): the samples of plotting.curvature_comb
  const out = matrix(count, 2);
  const chain = Math.pow(curve.S, order);
  for (let i = 0; i < count; i++) {
    const t = i / (count - 1);
    const [s, u] = segmentAt(curve.S, t);
    segmentValue(coef, curve, s, u, order, out.data, 2 * i);
    out.data[2 * i] *= chain;
    out.data[2 * i + 1] *= chain;
  }
  return out;
}

function comb(coef, curve, count, part) {
  // the curvature comb: teeth from c(t) to c(t) - scale kappa N, the longest a fifth of
  // the bounding box's diagonal (plotting.curvature_comb)
  const base = uniformSamples(coef, curve, count, 0);
  const v = uniformSamples(coef, curve, count, 1);
  const a = uniformSamples(coef, curve, count, 2);
  let largestCoordinate = 0.0;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let i = 0; i < count; i++) {
    const x = base.data[2 * i], y = base.data[2 * i + 1];
    largestCoordinate = Math.max(largestCoordinate, Math.abs(x), Math.abs(y));
    x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y);
  }
  const stop = 1e-12 * Math.max(1.0, largestCoordinate);
  const kappa = new Float64Array(count), nx = new Float64Array(count), ny = new Float64Array(count);
  let largest = 0.0;
  for (let i = 0; i < count; i++) {
    const vx = v.data[2 * i], vy = v.data[2 * i + 1];
    const speed = Math.hypot(vx, vy);
    if (speed > stop) {
      const cross = vx * a.data[2 * i + 1] - vy * a.data[2 * i];
      kappa[i] = cross / speed / speed / speed;
      nx[i] = -vy / speed;
      ny[i] = vx / speed;
    }
    largest = Math.max(largest, Math.abs(kappa[i]));
  }
  const diagonal = Math.hypot(x1 - x0, y1 - y0);
  const scale = largest > 0 && Number.isFinite(largest) ? (0.2 * diagonal) / largest : 0.0;
  const tips = matrix(count, 2);
  for (let i = 0; i < count; i++) {
    tips.data[2 * i] = base.data[2 * i] - scale * kappa[i] * nx[i];
    tips.data[2 * i + 1] = base.data[2 * i + 1] - scale * kappa[i] * ny[i];
  }
  if (part === "tips") return tips;
  const teeth = matrix(2 * count, 2); // pairs: base, tip
  for (let i = 0; i < count; i++) {
    teeth.data.set(base.data.subarray(2 * i, 2 * i + 2), 4 * i);
    teeth.data.set(tips.data.subarray(2 * i, 2 * i + 2), 4 * i + 2);
  }
  return teeth;
}

function toBezier(coef, curve) {
  // the Bernstein (Bézier) control points of every segment from its monomial coefficients
  const S = curve.S, n = curve.deg, d1 = n + 1;
  const out = matrix(S * d1, 2);
  const binom = (a, b) => {
    let r = 1;
    for (let i = 1; i <= b; i++) r = (r * (a - b + i)) / i;
    return r;
  };
  for (let s = 0; s < S; s++) {
    for (let i = 0; i <= n; i++) {
      // q_i = sum_{j<=i} C(i,j)/C(n,j) a_j
      let x = 0.0, y = 0.0;
      for (let j = 0; j <= i; j++) {
        const w = binom(i, j) / binom(n, j);
        x += w * coef[(s * d1 + j) * 2];
        y += w * coef[(s * d1 + j) * 2 + 1];
      }
      out.data[2 * (s * d1 + i)] = x;
      out.data[2 * (s * d1 + i) + 1] = y;
    }
  }
  return out;
}

function rows(a, start, count) {
  start = Math.max(0, Math.min(start, a.rows));
  count = Math.max(0, Math.min(count, a.rows - start));
  return { rows: count, cols: a.cols, data: a.data.slice(start * a.cols, (start + count) * a.cols) };
}

function linear(spec, P, params) {
  const n = P.rows;
  let out = null;
  for (const term of spec.terms) {
    const m = decode(term.m);
    if (!spec._decoded) term.m = m;
    const weight = termWeight(term.p || {}, params);
    if (out === null) out = matrix(m.rows, 2);
    if (weight === 0) continue;
    for (let r = 0; r < m.rows; r++) {
      let x = 0.0, y = 0.0;
      for (let c = 0; c < n; c++) {
        const a = m.data[r * n + c];
        if (a === 0) continue;
        x += a * P.data[2 * c];
        y += a * P.data[2 * c + 1];
      }
      out.data[2 * r] += weight * x;
      out.data[2 * r + 1] += weight * y;
    }
  }
  spec._decoded = true;
  return out;
}

export function evaluate(expr, ctx) {
  // ctx: {P, params, scene, cache, memory}; results are cached per evaluation pass
  const key = expr._key || (expr._key = JSON.stringify(expr, (k, v) => (k.startsWith("_") ? undefined : v)));
  if (ctx.cache.has(key)) return ctx.cache.get(key);
  const value = evaluateUncached(expr, ctx);
  ctx.cache.set(key, value);
  return value;
}

function curveCoefficients(name, ctx) {
  const key = "coef:" + name;
  if (!ctx.cache.has(key)) ctx.cache.set(key, coefficients(ctx.scene.curves[name], ctx.P, ctx.params));
  return ctx.cache.get(key);
}

function evaluateUncached(expr, ctx) {
  const { P, params } = ctx;
  switch (expr.op) {
    case "points":
      return P;
    case "const":
      return decode(expr.m);
    case "lin":
      return linear(expr, P, params);
    case "sample": {
      const curve = ctx.scene.curves[expr.curve];
      return sampleCurve(curveCoefficients(expr.curve, ctx), curve, expr.per, expr.order || 0, expr.segments);
    }
    case "at": {
      const curve = ctx.scene.curves[expr.curve];
      const coef = curveCoefficients(expr.curve, ctx);
      const t = param(expr.t, params);
      const [s, u] = segmentAt(curve.S, t);
      const out = matrix(1, 2);
      segmentValue(coef, curve, s, u, expr.order || 0, out.data, 0);
      const chain = Math.pow(curve.S, expr.order || 0);
      out.data[0] *= chain;
      out.data[1] *= chain;
      return out;
    }
    case "each": {
      // every segment at its own parameter u (0: where it starts, 1: where it ends)
      const curve = ctx.scene.curves[expr.curve];
      const coef = curveCoefficients(expr.curve, ctx);
      const out = matrix(curve.S, 2);
      const chain = expr.local ? 1 : Math.pow(curve.S, expr.order || 0);
      for (let s = 0; s < curve.S; s++) segmentValue(coef, curve, s, expr.u, expr.order || 0, out.data, 2 * s);
      for (let i = 0; i < out.data.length; i++) out.data[i] *= chain;
      return out;
    }
    case "pieces": {
      // segment s sampled at u = j/(per) for j = 0..per: (S*(per+1)) rows, group per+1
      const curve = ctx.scene.curves[expr.curve];
      const coef = curveCoefficients(expr.curve, ctx);
      const per = expr.per;
      const out = matrix(curve.S * (per + 1), 2);
      for (let s = 0; s < curve.S; s++)
        for (let j = 0; j <= per; j++) segmentValue(coef, curve, s, j / per, 0, out.data, 2 * (s * (per + 1) + j));
      return out;
    }
    case "segment_of": {
      // the segment index that holds the parameter t, as a 1x1 array
      const curve = ctx.scene.curves[expr.curve];
      const out = matrix(1, 1);
      out.data[0] = segmentAt(curve.S, param(expr.t, params))[0];
      return out;
    }
    case "bezier":
      return toBezier(curveCoefficients(expr.curve, ctx), ctx.scene.curves[expr.curve]);
    case "comb":
      return comb(curveCoefficients(expr.curve, ctx), ctx.scene.curves[expr.curve], expr.count, expr.part);
    case "casteljau":
      return casteljau(expr, evaluate(expr.of, ctx), params);
    case "affine": {
      // x -> A x + b on every row: A and b given (computed by the kernel), or "map", a
      // rotation, shear and scale of page parameters (affineMatrix)
      const a = evaluate(expr.of, ctx);
      const [[a00, a01], [a10, a11]] = expr.map ? affineMatrix(expr.map, ctx.params) : expr.A;
      const [b0, b1] = expr.map ? [param(expr.map.tx, ctx.params), param(expr.map.ty, ctx.params)] : expr.b || [0, 0];
      const out = matrix(a.rows, 2);
      for (let i = 0; i < a.rows; i++) {
        const x = a.data[2 * i], y = a.data[2 * i + 1];
        out.data[2 * i] = a00 * x + a01 * y + b0;
        out.data[2 * i + 1] = a10 * x + a11 * y + b1;
      }
      return out;
    }
    case "rational_arc": {
      // the rational quadratic on the unit circle's arc of theta, weights (1, w, 1)
      // (the kernel's _scene.rational_arc)
      const half = param(expr.theta, ctx.params) / 2;
      const c = Math.cos(half), s = Math.sin(half);
      const P = [[c, -s], [1 / c, 0], [c, s]];
      const w = expr.end === "circle" ? c : expr.end === "0" ? 0 : expr.end === "∞" ? Infinity : Math.pow(10, param(expr.log_weight, ctx.params));
      if (expr.part === "points") {
        const out = matrix(3, 2);
        P.forEach((p, i) => { out.data[2 * i] = p[0]; out.data[2 * i + 1] = p[1]; });
        return out;
      }
      if (w === Infinity) {
        if (expr.part === "shoulder") { const out = matrix(1, 2); out.data[0] = P[1][0]; out.data[1] = P[1][1]; return out; }
        const steps = Math.floor(expr.count / 4);
        const out = matrix(2 * steps + 1, 2);
        for (let k = 0; k <= 2 * steps; k++) {
          const [a, b] = k <= steps ? [P[0], P[1]] : [P[1], P[2]];
          const u = k <= steps ? k / steps : (k - steps) / steps;
          out.data[2 * k] = a[0] + u * (b[0] - a[0]);
          out.data[2 * k + 1] = a[1] + u * (b[1] - a[1]);
        }
        return out;
      }
      const count = expr.part === "shoulder" ? 1 : expr.count;
      const out = matrix(count, 2);
      for (let k = 0; k < count; k++) {
        const t = expr.part === "shoulder" ? 0.5 : k / (count - 1);
        const b0 = (1 - t) * (1 - t), b1 = 2 * w * t * (1 - t), b2 = t * t, d = b0 + b1 + b2;
        out.data[2 * k] = (b0 * P[0][0] + b1 * P[1][0] + b2 * P[2][0]) / d;
        out.data[2 * k + 1] = (b0 * P[0][1] + b1 * P[1][1] + b2 * P[2][1]) / d;
      }
      return out;
    }
    case "apply": {
      // a constant matrix (from the kernel) times another expression
      const m = decode(expr.m), a = evaluate(expr.of, ctx);
      if (!expr._decoded) { expr.m = m; expr._decoded = true; }
      const out = matrix(m.rows, 2);
      for (let r = 0; r < m.rows; r++) {
        let x = 0.0, y = 0.0;
        for (let c = 0; c < a.rows; c++) {
          const w = m.data[r * m.cols + c];
          if (w === 0) continue;
          x += w * a.data[2 * c];
          y += w * a.data[2 * c + 1];
        }
        out.data[2 * r] = x;
        out.data[2 * r + 1] = y;
      }
      return out;
    }
    case "data":
      // an array the scene keeps once, however many layers use it
      return decode(ctx.scene.data[expr.key]);
    case "perspective": {
      // rows (angle, distance) as a camera of the view angle 2·half sees them:
      // (-tan(angle)/tan(half), distance), or (0, away) outside the view
      const a = evaluate(expr.of, ctx);
      const half = param(expr.half, params);
      const out = matrix(a.rows, 2);
      for (let i = 0; i < a.rows; i++) {
        const angle = a.data[2 * i];
        const inside = Math.abs(angle) <= half;
        out.data[2 * i] = inside ? -Math.tan(angle) / Math.tan(half) : 0.0;
        out.data[2 * i + 1] = inside ? a.data[2 * i + 1] : expr.away;
      }
      return out;
    }
    case "transpose": {
      // a 2 x 2 block's rows as columns (a map's matrix from the images of e1 and e2)
      const a = evaluate(expr.of, ctx);
      const out = matrix(2, 2);
      out.data[0] = a.data[0]; out.data[1] = a.data[2]; out.data[2] = a.data[1]; out.data[3] = a.data[3];
      return out;
    }
    case "repeat": {
      // each row "each" times over, or the rows "times" times over
      const a = evaluate(expr.of, ctx);
      const cols = a.cols || 2;
      const each = expr.each !== undefined ? expr.each : 1, times = expr.each !== undefined ? 1 : expr.times;
      const out = matrix(a.rows * each * times, cols);
      let o = 0;
      for (let k = 0; k < times; k++)
        for (let r = 0; r < a.rows; r++)
          for (let e = 0; e < each; e++, o++)
            for (let c = 0; c < cols; c++) out.data[o * cols + c] = a.data[r * cols + c];
      return out;
    }
    case "outer": {
      // row i * rows(of) + k is of[k] * by[i, col]: a shape scaled by a column of weights
      const a = evaluate(expr.of, ctx), b = evaluate(expr.by, ctx);
      const cols = a.cols || 2, bcols = b.cols || 2, col = expr.col || 0;
      const out = matrix(b.rows * a.rows, cols);
      for (let i = 0; i < b.rows; i++) {
        const w = b.data[i * bcols + col];
        for (let j = 0; j < a.rows * cols; j++) out.data[i * a.rows * cols + j] = w * a.data[j];
      }
      return out;
    }
    case "hull":
      return convexHull(evaluate(expr.of, ctx));
    case "crossings":
      return lineCrossings(evaluate(expr.of, ctx), evaluate(expr.line, ctx));
    case "rows": {
      const a = evaluate(expr.of, ctx);
      const start = expr.start_of
        ? evaluate(expr.start_of, ctx).data[0] * (expr.times || 1)
        : param(expr.start, params);
      return rows(a, Math.round(start), expr.count === undefined ? a.rows : expr.count);
    }
    case "cat": {
      const parts = expr.of.map((e) => evaluate(e, ctx));
      const total = parts.reduce((a, p) => a + p.rows, 0);
      const out = matrix(total, 2);
      let o = 0;
      for (const p of parts) {
        out.data.set(p.data, o);
        o += p.data.length;
      }
      return out;
    }
    case "add": {
      // sum of scale_i * of_i (same shapes)
      const parts = expr.of.map((e) => evaluate(e, ctx));
      const out = matrix(parts[0].rows, 2);
      parts.forEach((p, i) => {
        const w = expr.scale ? param(expr.scale[i], params) : 1.0;
        for (let j = 0; j < out.data.length; j++) out.data[j] += w * p.data[j];
      });
      return out;
    }
    case "interleave": {
      // rows a_0, b_0, a_1, b_1, ...: pairs for line segments from a_i to b_i
      const a = evaluate(expr.of[0], ctx), b = evaluate(expr.of[1], ctx);
      const out = matrix(2 * a.rows, 2);
      for (let i = 0; i < a.rows; i++) {
        out.data[4 * i] = a.data[2 * i]; out.data[4 * i + 1] = a.data[2 * i + 1];
        out.data[4 * i + 2] = b.data[2 * i]; out.data[4 * i + 3] = b.data[2 * i + 1];
      }
      return out;
    }
    case "small": {
      // the rows of "at" where the row of "values" is small against the drawing's size
      const values = evaluate(expr.values, ctx), at = evaluate(expr.at, ctx);
      const scale = drawingScale(expr.scale_of.map((e) => evaluate(e, ctx)));
      const keep = [];
      for (let i = 0; i < values.rows; i++) {
        const size = Math.max(Math.abs(values.data[2 * i]), Math.abs(values.data[2 * i + 1]));
        if (size <= expr.tol * scale) keep.push(i);
      }
      const out = matrix(keep.length, 2);
      keep.forEach((i, j) => out.data.set(at.data.subarray(2 * i, 2 * i + 2), 2 * j));
      return out;
    }
    case "changed": {
      // the pieces of the segments that differ from those when the drag began (or from
      // the previous state); ctx.memory holds the baseline coefficients
      const curve = ctx.scene.curves[expr.curve];
      const coef = curveCoefficients(expr.curve, ctx);
      const baseline = ctx.memory && ctx.memory[expr.curve];
      const per = expr.per;
      const changed = changedSegments(baseline, coef, curve, expr.rtol);
      ctx.changed[expr.curve] = changed;
      const out = matrix(changed.length * (per + 1), 2);
      changed.forEach((s, k) => {
        for (let j = 0; j <= per; j++) segmentValue(coef, curve, s, j / per, 0, out.data, 2 * (k * (per + 1) + j));
      });
      out.segments = changed;
      return out;
    }
    case "where": {
      // the rows of "of" while a parameter is in [low, high] ("outside": while it is not)
      const a = evaluate(expr.of, ctx);
      const value = param(expr.value, params);
      const low = expr.low === undefined ? -Infinity : expr.low;
      const high = expr.high === undefined ? Infinity : expr.high;
      const inside = low <= value && value <= high;
      return inside !== Boolean(expr.outside) ? a : rows(a, 0, 0);
    }
    case "columns": {
      // rows (x[i, xcol], y[i, ycol]): one coordinate against another (a graph against t)
      const x = evaluate(expr.x, ctx), y = evaluate(expr.y, ctx);
      const xc = expr.xcol || 0, yc = expr.ycol || 0;
      const out = matrix(Math.min(x.rows, y.rows), 2);
      for (let i = 0; i < out.rows; i++) {
        out.data[2 * i] = x.data[i * x.cols + xc];
        out.data[2 * i + 1] = y.data[i * y.cols + yc];
      }
      return out;
    }
    case "norm": {
      // the length of every row, as one column
      const a = evaluate(expr.of, ctx);
      const out = { rows: a.rows, cols: 1, data: new Float64Array(a.rows) };
      for (let i = 0; i < a.rows; i++) out.data[i] = Math.hypot(a.data[2 * i], a.data[2 * i + 1]);
      return out;
    }
    case "nearest":
      return nearestOn(evaluate(expr.of, ctx), evaluate(expr.on, ctx));
    case "longest": {
      // of pairs (a_i, b_i): the b of the longest pair (the first of equals)
      const a = evaluate(expr.of, ctx);
      let best = -1, length = -Infinity;
      for (let i = 0; 2 * i + 1 < a.rows; i++) {
        const d = Math.hypot(a.data[4 * i + 2] - a.data[4 * i], a.data[4 * i + 3] - a.data[4 * i + 1]);
        if (d > length) { length = d; best = i; }
      }
      return best < 0 ? matrix(0, 2) : rows(a, 2 * best + 1, 1);
    }
    case "self_crossings":
      return crossings(evaluate(expr.of, ctx), Boolean(expr.closed));
    case "moved":
      return moved(expr, ctx);
    case "horner":
      return hornerValues(expr, ctx);
    case "linspace":
      return linspace(param(expr.start, params), param(expr.stop, params), Math.round(param(expr.count, params)));
    case "arc_length":
      return arcLength(expr, ctx);
    case "heading": {
      // the direction of every row in degrees, unwrapped along the rows (numpy.unwrap)
      const a = evaluate(expr.of, ctx);
      const out = { rows: a.rows, cols: 1, data: new Float64Array(a.rows) };
      let correction = 0.0, previous = 0.0;
      for (let i = 0; i < a.rows; i++) {
        const angle = Math.atan2(a.data[2 * i + 1], a.data[2 * i]);
        if (i > 0) {
          const dd = angle - previous;
          let mod = ((((dd + Math.PI) % (2 * Math.PI)) + 2 * Math.PI) % (2 * Math.PI)) - Math.PI;
          if (mod === -Math.PI && dd > 0) mod = Math.PI;
          if (Math.abs(dd) >= Math.PI) correction += mod - dd;
        }
        previous = angle;
        out.data[i] = ((angle + correction) * 180) / Math.PI;
      }
      return out;
    }
    case "curvature": {
      // cross(c', c'') / |c'|^3 for rows of c' and c'' (0 where there is no speed)
      const d1 = evaluate(expr.of[0], ctx), d2 = evaluate(expr.of[1], ctx);
      let largest = 0.0;
      for (let i = 0; i < d1.data.length; i++) largest = Math.max(largest, Math.abs(d1.data[i]));
      const stop = 1e-12 * Math.max(1.0, largest);
      const out = { rows: d1.rows, cols: 1, data: new Float64Array(d1.rows) };
      for (let i = 0; i < d1.rows; i++) {
        const vx = d1.data[2 * i], vy = d1.data[2 * i + 1];
        const speed = Math.hypot(vx, vy);
        if (speed > stop) out.data[i] = (vx * d2.data[2 * i + 1] - vy * d2.data[2 * i]) / speed / speed / speed;
      }
      return out;
    }
    default:
      throw new Error("unknown scene operation " + expr.op);
  }
}

function cascade(a, start, count, t, out, o, levels) {
  // the lerp cascade of rows start .. start+count-1 at t: every level (levels) or the last
  // point only, written at row o of out; returns the next free row
  const work = a.data.slice(2 * start, 2 * (start + count));
  if (levels) {
    out.data.set(work, 2 * o);
    o += count;
  }
  for (let m = count - 1; m >= 1; m--) {
    for (let i = 0; i < m; i++) {
      work[2 * i] = (1.0 - t) * work[2 * i] + t * work[2 * i + 2];
      work[2 * i + 1] = (1.0 - t) * work[2 * i + 1] + t * work[2 * i + 3];
    }
    if (levels) {
      out.data.set(work.subarray(0, 2 * m), 2 * o);
      o += m;
    }
  }
  if (!levels) {
    out.data.set(work.subarray(0, 2), 2 * o);
    o += 1;
  }
  return o;
}

function casteljau(expr, a, params) {
  // every group of rows through the lerp cascade: all levels at t, or the last point at
  // t or at "samples" equal steps of t in [0, 1]
  const group = expr.group === undefined ? a.rows : expr.group;
  const groups = group ? Math.floor(a.rows / group) : 0;
  const part = expr.part || "levels";
  const per = part === "levels" ? (group * (group + 1)) / 2 : expr.samples !== undefined ? expr.samples : 1;
  const out = matrix(groups * per, 2);
  let o = 0;
  for (let g = 0; g < groups; g++) {
    if (part === "levels") o = cascade(a, g * group, group, param(expr.t, params), out, o, true);
    else if (expr.samples !== undefined)
      for (let j = 0; j < expr.samples; j++) o = cascade(a, g * group, group, j / (expr.samples - 1), out, o, false);
    else o = cascade(a, g * group, group, param(expr.t, params), out, o, false);
  }
  return out;
}

function nearestOn(A, B) {
  // each row of A's nearest point on the polyline B (its legs are segments)
  const out = matrix(A.rows, 2);
  for (let r = 0; r < A.rows; r++) {
    const px = A.data[2 * r], py = A.data[2 * r + 1];
    if (B.rows === 1) { out.data[2 * r] = B.data[0]; out.data[2 * r + 1] = B.data[1]; continue; }
    let best = Infinity;
    for (let k = 0; k + 1 < B.rows; k++) {
      const ax = B.data[2 * k], ay = B.data[2 * k + 1];
      const lx = B.data[2 * k + 2] - ax, ly = B.data[2 * k + 3] - ay;
      const length2 = lx * lx + ly * ly;
      const along = (px - ax) * lx + (py - ay) * ly;
      const s = Math.min(1, Math.max(0, length2 > 0 ? along / length2 : 0));
      const fx = ax + s * lx, fy = ay + s * ly;
      const gap = Math.hypot(px - fx, py - fy);
      if (gap < best) { best = gap; out.data[2 * r] = fx; out.data[2 * r + 1] = fy; }
    }
  }
  return out;
}

function largestOf(values) {
  // geometry._scale: the largest magnitude (1 if all are 0)
  let largest = 0.0;
  for (const v of values) largest = Math.max(largest, Math.abs(v));
  return largest > 0 ? largest : 1.0;
}

export function convexHull(a) {
  // splinelab.geometry.convex_hull: Andrew's monotone chain on the points scaled to the
  // unit box, counter-clockwise from the lowest-leftmost, turns under 1e-12 straight
  const tol = 1e-12;
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (let i = 0; i < a.rows; i++) {
    x0 = Math.min(x0, a.data[2 * i]); x1 = Math.max(x1, a.data[2 * i]);
    y0 = Math.min(y0, a.data[2 * i + 1]); y1 = Math.max(y1, a.data[2 * i + 1]);
  }
  const cx = (x0 + x1) / 2.0, cy = (y0 + y1) / 2.0;
  const shifted = [];
  for (let i = 0; i < a.rows; i++) shifted.push(a.data[2 * i] - cx, a.data[2 * i + 1] - cy);
  const size = largestOf(shifted);
  let unit = [];
  for (let i = 0; i < a.rows; i++) unit.push([shifted[2 * i] / size, shifted[2 * i + 1] / size]);
  unit.sort((p, q) => (p[0] !== q[0] ? p[0] - q[0] : p[1] - q[1]));
  unit = unit.filter((p, i) => i === 0 || p[0] !== unit[i - 1][0] || p[1] !== unit[i - 1][1]);
  let hull = unit;
  if (unit.length > 2) {
    const chain = (ordered) => {
      const kept = [];
      for (const p of ordered) {
        while (kept.length >= 2) {
          const o = kept[kept.length - 2], q = kept[kept.length - 1];
          if ((q[0] - o[0]) * (p[1] - o[1]) - (q[1] - o[1]) * (p[0] - o[0]) > tol) break;
          kept.pop();
        }
        kept.push(p);
      }
      return kept;
    };
    const lower = chain(unit), upper = chain(unit.slice().reverse());
    hull = lower.slice(0, -1).concat(upper.slice(0, -1));
  }
  const out = matrix(hull.length, 2);
  hull.forEach((p, i) => {
    out.data[2 * i] = p[0] * size + cx;
    out.data[2 * i + 1] = p[1] * size + cy;
  });
  return out;
}

export function lineCrossings(points, line) {
  // splinelab.geometry.line_crossings: where the polyline changes sides of the line
  // through line's two rows (vertices within 1e-10 of the size count as on it)
  const tol = 1e-10;
  const ax = line.data[0], ay = line.data[1], bx = line.data[2], by = line.data[3];
  const cx = (ax + bx) / 2.0, cy = (ay + by) / 2.0;
  const values = [];
  for (let i = 0; i < points.rows; i++) values.push(points.data[2 * i] - cx, points.data[2 * i + 1] - cy);
  values.push(bx - cx, by - cy);
  const size = largestOf(values);
  const dx = (bx - ax) / size, dy = (by - ay) / size;
  const length = Math.hypot(dx, dy);
  if (!(length > 0.0)) return matrix(0, 2);
  const distance = [], sided = [];
  for (let i = 0; i < points.rows; i++) {
    const ux = (points.data[2 * i] - cx) / size, uy = (points.data[2 * i + 1] - cy) / size;
    distance.push((dx * uy - dy * ux) / length);
    if (Math.abs(distance[i]) > tol && distance[i] !== 0) sided.push(i);
  }
  const found = [];
  for (let k = 0; k + 1 < sided.length; k++) {
    const i = sided[k], j = sided[k + 1];
    if (Math.sign(distance[i]) === Math.sign(distance[j])) continue;
    if (j > i + 1) found.push([points.data[2 * (i + 1)], points.data[2 * (i + 1) + 1]]);
    else {
      const s = distance[i] / (distance[i] - distance[j]);
      found.push([(1.0 - s) * points.data[2 * i] + s * points.data[2 * j], (1.0 - s) * points.data[2 * i + 1] + s * points.data[2 * j + 1]]);
    }
  }
  const out = matrix(found.length, 2);
  found.forEach((p, i) => out.data.set(p, 2 * i));
  return out;
}

function crossings(a, closed) {
  // where a polyline crosses itself: non-neighbouring edges, both parameters in [0, 1)
  // (geometry.self_crossings)
  const m = a.rows - 1;
  const found = [];
  if (m < 3) return matrix(0, 2);
  const cross = (ux, uy, vx, vy) => ux * vy - uy * vx;
  for (let i = 0; i < m; i++) {
    for (let j = i + 2; j < m; j++) {
      if (closed && i === 0 && j === m - 1) continue;
      const ax = a.data[2 * i], ay = a.data[2 * i + 1], bx = a.data[2 * i + 2], by = a.data[2 * i + 3];
      const cx = a.data[2 * j], cy = a.data[2 * j + 1], ex = a.data[2 * j + 2], ey = a.data[2 * j + 3];
      if (Math.min(ax, bx) > Math.max(cx, ex) || Math.min(cx, ex) > Math.max(ax, bx)) continue;
      if (Math.min(ay, by) > Math.max(cy, ey) || Math.min(cy, ey) > Math.max(ay, by)) continue;
      const dx = bx - ax, dy = by - ay, gx = ex - cx, gy = ey - cy;
      const denominator = cross(dx, dy, gx, gy);
      if (Math.abs(denominator) <= 1e-12 * Math.hypot(dx, dy) * Math.hypot(gx, gy)) continue;
      const ox = cx - ax, oy = cy - ay;
      const s = cross(ox, oy, gx, gy) / denominator, r = cross(ox, oy, dx, dy) / denominator;
      if (s >= 0 && s < 1 && r >= 0 && r < 1) found.push(ax + s * dx, ay + s * dy);
    }
  }
  const out = matrix(found.length / 2, 2);
  out.data.set(found);
  return out;
}

export function hornerValues(expr, ctx) {
  // the polynomial of the monomial coefficients "coef" (rows a_0 .. a_N, one column per
  // coordinate) at the first column of "t", by Horner's rule in the core's order
  // (splinelab.curve.horner): v = t a_N; v += a_{N-1}; v *= t; ...; v += a_0, one IEEE
  // operation each (no fused multiply-add), so that the page draws the kernel's bits;
  // each value clipped to [-clip, clip] where "clip" is given
  const a = evaluate(expr.coef, ctx), t = evaluate(expr.t, ctx);
  const d = a.cols || 1, N = a.rows - 1, tcols = t.cols || 1;
  const out = matrix(t.rows, d);
  const clip = expr.clip === undefined ? Infinity : expr.clip;
  for (let i = 0; i < t.rows; i++) {
    const x = t.data[i * tcols];
    for (let c = 0; c < d; c++) {
      let v = a.data[N * d + c];
      if (N > 0) {
        v = x * v;
        for (let j = N - 1; j >= 1; j--) {
          v += a.data[j * d + c];
          v *= x;
        }
        v += a.data[c];
      }
      out.data[i * d + c] = Math.min(Math.max(v, -clip), clip);
    }
  }
  return out;
}

export function linspace(start, stop, count) {
  // count equal steps from start to stop, one column, as numpy.linspace computes them:
  // i * step + start, the last one stop itself
  const out = { rows: Math.max(count, 0), cols: 1, data: new Float64Array(Math.max(count, 0)) };
  const div = count - 1, delta = stop - start, step = delta / div;
  for (let i = 0; i < count; i++) out.data[i] = (div > 0 && step !== 0 ? i * step : (i / div) * delta) + start;
  if (count === 1) out.data[0] = start;
  if (count > 1) out.data[count - 1] = stop;
  return out;
}

function moved(expr, ctx) {
  // how a curve moved since the drag began, sample by sample (scene.py's _moved)
  const curve = ctx.scene.curves[expr.curve];
  const coef = curveCoefficients(expr.curve, ctx);
  const baseline = ctx.memory && ctx.memory[expr.curve];
  const part = expr.part || "pairs";
  if (!baseline || baseline.length !== coef.length) {
    return part === "share" ? { rows: 1, cols: 1, data: new Float64Array(1) } : matrix(0, 2);
  }
  const now = sampleCurve(coef, curve, expr.per, 0);
  const before = sampleCurve(baseline, curve, expr.per, 0);
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const e of expr.scale_of) {
    const a = evaluate(e, ctx);
    for (let i = 0; i < a.rows; i++) {
      x0 = Math.min(x0, a.data[2 * i]); x1 = Math.max(x1, a.data[2 * i]);
      y0 = Math.min(y0, a.data[2 * i + 1]); y1 = Math.max(y1, a.data[2 * i + 1]);
    }
  }
  const tol = expr.tol * Math.hypot(x1 - x0, y1 - y0);
  const m = now.rows;
  const flags = new Uint8Array(m);
  let count = 0;
  for (let i = 0; i < m; i++) {
    flags[i] = Math.hypot(now.data[2 * i] - before.data[2 * i], now.data[2 * i + 1] - before.data[2 * i + 1]) > tol ? 1 : 0;
    count += flags[i];
  }
  if (part === "share") return { rows: 1, cols: 1, data: new Float64Array([count / m]) };
  if (part === "before") return count ? before : matrix(0, 2);
  const pairs = [];
  for (let i = 0; i + 1 < m; i++) if (flags[i] && flags[i + 1]) pairs.push(i);
  const out = matrix(2 * pairs.length, 2);
  pairs.forEach((i, k) => out.data.set(now.data.subarray(2 * i, 2 * i + 4), 4 * k));
  return out;
}

export function drawingScale(arrays) {
  // the largest magnitude among the arrays (1 if all are 0), as _lessons_base.drawing_scale
  let largest = 0.0;
  for (const a of arrays) for (let i = 0; i < a.data.length; i++) largest = Math.max(largest, Math.abs(a.data[i]));
  return largest > 0 ? largest : 1.0;
}

export function changedSegments(baseline, coef, curve, rtol) {
  if (!baseline) return [];
  const d1 = curve.deg + 1;
  if (baseline.length !== coef.length) {
    // a point was added or removed: a segment counts as changed if no old one has its shape
    const S0 = baseline.length / (d1 * 2);
    const tol = rtol * drawingScale([{ data: baseline }, { data: coef }]);
    const out = [];
    for (let s = 0; s < curve.S; s++) {
      let found = false;
      for (let r = 0; r < S0 && !found; r++) {
        let same = true;
        for (let j = 0; j < d1 * 2 && same; j++) same = Math.abs(coef[s * d1 * 2 + j] - baseline[r * d1 * 2 + j]) <= tol;
        found = same;
      }
      if (!found) out.push(s);
    }
    return out;
  }
  const tol = rtol * drawingScale([{ data: baseline }, { data: coef }]);
  const out = [];
  for (let s = 0; s < curve.S; s++) {
    let differs = false;
    for (let j = 0; j < d1 * 2; j++) differs = differs || Math.abs(coef[s * d1 * 2 + j] - baseline[s * d1 * 2 + j]) > tol;
    if (differs) out.push(s);
  }
  return out;
}

export function evaluateScene(scene, P, params, memory) {
  // every layer's vertices (and every page readout's value) for one state
  const ctx = { P, params, scene, cache: new Map(), memory, changed: {} };
  const layers = {};
  for (const layer of scene.layers) {
    layers[layer.name] = {
      at: layer.at ? evaluate(layer.at, ctx) : null,
      from: layer.from ? evaluate(layer.from, ctx) : null,
    };
    // a labels layer's numbers (its text, rounded): the first column of "values"
    if (layer.values) layers[layer.name].values = evaluate(layer.values, ctx);
  }
  const readouts = {};
  for (const readout of scene.readouts || []) {
    readouts[readout.name] = readout.value ? evaluate(readout.value, ctx) : null;
  }
  return { layers, readouts, ctx };
}

export function applyConstraint(scene, P, params) {
  // points set by a constraint (e.g. equal steps on a parabola): P <- C P, with C a
  // matrix, or terms in page parameters (a "lin" expression, as a slider moves)
  if (!scene.constraint) return P;
  if (scene.constraint.op === "lin") return linear(scene.constraint, P, params || {});
  const C = decode(scene.constraint);
  scene.constraint = C;
  const out = matrix(P.rows, 2);
  for (let r = 0; r < P.rows; r++) {
    let x = 0.0, y = 0.0;
    for (let c = 0; c < P.rows; c++) {
      x += C.data[r * P.rows + c] * P.data[2 * c];
      y += C.data[r * P.rows + c] * P.data[2 * c + 1];
    }
    out.data[2 * r] = x;
    out.data[2 * r + 1] = y;
  }
  return out;
}

export function labelTexts(spec, params) {
  // the texts of a labels layer that change with a parameter: those of the segment (of
  // spec.segments equal ones) that holds it
  const [s] = segmentAt(spec.segments, param(spec.t, params));
  return spec.texts[s] || [];
}

// ------------------------------------------------------------------ knot spacing
// The two steps of a scene that are not linear in the points, as small as they can be and
// held to the core by the tests: the Catmull-Rom spline at knot spacing alpha (its knots
// come from the points' distances) and the arc length on the core's intervals.

class ValueError extends Error {}
ValueError.prototype.name = "ValueError"; // as the kernel names the core's refusal

function valueError(message) {
  return new ValueError(message);
}

function gNumber(x) {
  // Python's f"{x:g}": 6 significant digits, no trailing zeros
  return String(Number(x.toPrecision(6)));
}

export function catmullRomCoefficients(curve, P, params) {
  // splinelab.cardinal.CatmullRomSpline: the phantom neighbours of the ends or of a closed
  // curve (_through_points), the uniform tangents (P_{i+1} - P_{i-1}) / 2 for alpha = 0,
  // else Barry and Goldman's with knot intervals |P_{i+1} - P_i|^alpha (_barry_goldman),
  // each segment's tangents scaled to its local u; then the Hermite coefficients
  // (hermite._hermite_coefficients), (S, 4, 2)
  const spec = curve.catmull_rom;
  const alpha = param(spec.alpha, params);
  const n = P.rows, d = P.data;
  const ex = [], ey = [];
  const push = (x, y) => { ex.push(x); ey.push(y); };
  const last = n - 1;
  if (spec.closed) {
    push(d[2 * last], d[2 * last + 1]);
    for (let i = 0; i < n; i++) push(d[2 * i], d[2 * i + 1]);
    push(d[0], d[1]);
    push(d[2], d[3]);
  } else {
    if (spec.ends === "duplicate") push(d[0], d[1]);
    else if (spec.ends === "reflect") push(2 * d[0] - d[2], 2 * d[1] - d[3]);
    for (let i = 0; i < n; i++) push(d[2 * i], d[2 * i + 1]);
    if (spec.ends === "duplicate") push(d[2 * last], d[2 * last + 1]);
    else if (spec.ends === "reflect") push(2 * d[2 * last] - d[2 * last - 2], 2 * d[2 * last + 1] - d[2 * last - 1]);
  }
  const K = ex.length - 2; // the knots ex[1 .. K]
  if (K - 1 !== curve.S) throw valueError(`the curve has ${curve.S} segments, but ${n} points make ${K - 1}`);
  const tx = new Float64Array(K), ty = new Float64Array(K); // the tangent at every knot
  const scale = new Float64Array(K - 1).fill(1.0); // d/du = scale d/ds in each segment
  if (alpha === 0) {
    for (let i = 0; i < K; i++) {
      tx[i] = 0.5 * (ex[i + 2] - ex[i]);
      ty[i] = 0.5 * (ey[i + 2] - ey[i]);
    }
  } else {
    if (spec.ends === "duplicate" && !spec.closed) {
      throw valueError(`ends='duplicate' repeats the end points, which gives a zero knot interval |P_1 - P_0|^alpha = 0 for alpha=${gNumber(alpha)}; use ends='reflect' or 'control'`);
    }
    const steps = K + 1;
    const sx = new Float64Array(steps), sy = new Float64Array(steps), interval = new Float64Array(steps);
    for (let j = 0; j < steps; j++) {
      sx[j] = ex[j + 1] - ex[j];
      sy[j] = ey[j + 1] - ey[j];
      interval[j] = Math.pow(Math.hypot(sx[j], sy[j]), alpha);
      if (!(interval[j] > 0)) {
        // the given points of that step, as CatmullRomSpline._describe_pair names them
        let first, second;
        if (spec.closed) [first, second] = [(j - 1 + n) % n, j % n];
        else {
          const offset = spec.ends === "control" ? 0 : 1;
          [first, second] = [j - offset, j + 1 - offset];
          if (first < 0) [first, second] = [0, 1];
          else if (second > n - 1) [first, second] = [n - 2, n - 1];
        }
        throw valueError(`consecutive points must be distinct for alpha=${gNumber(alpha)} (a zero distance gives a zero knot interval), but points P_${first} and P_${second} coincide`);
      }
    }
    for (let i = 0; i < K; i++) {
      const before = interval[i], after = interval[i + 1], total = before + after;
      const a = after / total, b = before / total;
      tx[i] = a * (sx[i] / before) + b * (sx[i + 1] / after);
      ty[i] = a * (sy[i] / before) + b * (sy[i + 1] / after);
    }
    for (let s = 0; s < K - 1; s++) scale[s] = interval[s + 1];
  }
  const out = new Float64Array((K - 1) * 8);
  for (let s = 0; s < K - 1; s++) {
    const x0 = ex[s + 1], y0 = ey[s + 1];
    const m0x = scale[s] * tx[s], m0y = scale[s] * ty[s];
    const m1x = scale[s] * tx[s + 1], m1y = scale[s] * ty[s + 1];
    const cx = ex[s + 2] - x0, cy = ey[s + 2] - y0;
    const o = s * 8;
    out[o] = x0; out[o + 1] = y0;
    out[o + 2] = m0x; out[o + 3] = m0y;
    out[o + 4] = cx * 3.0 - m0x - m0x - m1x; out[o + 5] = cy * 3.0 - m0y - m0y - m1y;
    out[o + 6] = m0x + m1x - cx - cx; out[o + 7] = m0y + m1y - cy - cy;
  }
  for (let i = 0; i < out.length; i++) {
    if (!Number.isFinite(out[i])) throw valueError("the curve's coefficients came out not finite; try other points");
  }
  return out;
}

function arcTable(expr, ctx) {
  // splinelab.geometry.ArcLengthTable on the core's intervals (expr.edges): the
  // Gauss-Legendre rule (expr.rule, on [-1, 1]) of |c'| on each, and their running sums
  const key = "arc:" + expr.curve + ":" + JSON.stringify(expr.edges) + JSON.stringify(expr.rule);
  if (ctx.cache.has(key)) return ctx.cache.get(key);
  const curve = ctx.scene.curves[expr.curve];
  const coef = curveCoefficients(expr.curve, ctx);
  const [nodes, weights] = expr.rule;
  const velocity = matrix(1, 2);
  const speed = (t) => {
    // |c'(t)| as the core evaluates it: the segment that holds t, d/dt = S d/du
    const [s, u] = segmentAt(curve.S, t);
    segmentValue(coef, curve, s, u, 1, velocity.data, 0);
    return Math.hypot(velocity.data[0] * curve.S, velocity.data[1] * curve.S);
  };
  const gauss = (lo, hi) => {
    const half = 0.5 * (hi - lo), mid = 0.5 * (hi + lo);
    let sum = 0.0;
    for (let k = 0; k < nodes.length; k++) sum += speed(mid + half * nodes[k]) * weights[k];
    return half * sum;
  };
  const edges = evaluate(expr.edges, ctx).data;
  const m = edges.length - 1;
  const lengths = new Float64Array(m), cumulative = new Float64Array(m + 1);
  for (let j = 0; j < m; j++) {
    lengths[j] = gauss(edges[j], edges[j + 1]);
    cumulative[j + 1] = cumulative[j] + lengths[j];
  }
  const table = { edges, lengths, cumulative, total: cumulative[m], gauss, speed };
  ctx.cache.set(key, table);
  return table;
}

function arcParameter(table, s) {
  // ArcLengthTable.parameter: the table brackets s, Newton's method on the length from
  // the interval's start finishes it (bisection where a step leaves the bracket)
  const { edges, lengths, cumulative, total, gauss, speed } = table;
  const m = lengths.length;
  const target = Math.min(Math.max(s, 0.0), total);
  let j = 0; // searchsorted(cumulative, target, "right") - 1, clipped to [0, m - 1]
  while (j + 1 <= m && cumulative[j + 1] <= target) j++;
  j = Math.min(Math.max(j, 0), m - 1);
  let lo = edges[j], hi = edges[j + 1];
  const base = edges[j], remaining = target - cumulative[j];
  const share = lengths[j] > 0 ? remaining / lengths[j] : 0.0;
  let t = lo + Math.min(Math.max(share, 0.0), 1.0) * (hi - lo);
  for (let k = 0; k < 50; k++) {
    const error = gauss(base, t) - remaining;
    if (!(Math.abs(error) > 1e-13 * total)) break;
    if (error > 0) hi = t;
    if (error < 0) lo = t;
    const v = speed(t);
    const newton = v > 0 ? t - error / v : Infinity;
    t = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  return t;
}

function arcLength(expr, ctx) {
  // a curve's length L (1 x 1), the parameter where the length from t = 0 reaches
  // fraction * L (1 x 1), or the point there (1 x 2): a cart at constant speed
  const table = arcTable(expr, ctx);
  if (expr.part === "length") return { rows: 1, cols: 1, data: new Float64Array([table.total]) };
  const fraction = Math.min(Math.max(param(expr.fraction, ctx.params), 0.0), 1.0);
  const t = arcParameter(table, fraction * table.total);
  if (expr.part === "parameter") return { rows: 1, cols: 1, data: new Float64Array([t]) };
  const curve = ctx.scene.curves[expr.curve];
  const [s, u] = segmentAt(curve.S, t);
  const out = matrix(1, 2);
  segmentValue(curveCoefficients(expr.curve, ctx), curve, s, u, 0, out.data, 0);
  return out;
}
