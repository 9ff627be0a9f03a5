// A small camera for Canvas 2D: orbit (yaw about world z, pitch), a mild perspective, and
// drawing helpers for frames, bodies, circles and paths. Only projection maths lives here:
// rotations arrive as matrices (rows, as `versor show --json` prints them) from the server.

export const AXIS_COLORS = ['#d62728', '#2ca02c', '#1f77b4'];

/** Column `i` of a row-major 3x3 matrix: where body axis i points in world coordinates. */
export function column(m, i) {
  return [m[0][i], m[1][i], m[2][i]];
}

/** The matrix applied to a body point: world coordinates of it (drawing a rotated body). */
export function apply(m, p) {
  return [0, 1, 2].map((r) => m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2]);
}

const scale3 = (p, s) => [p[0] * s, p[1] * s, p[2] * s];

/** Points of the circle centre + radius (u cos t + v sin t), u and v orthonormal. */
export function circle(u, v, radius, n = 72, center = [0, 0, 0]) {
  const pts = [];
  for (let k = 0; k <= n; k++) {
    const t = (2 * Math.PI * k) / n;
    const c = Math.cos(t) * radius, s = Math.sin(t) * radius;
    pts.push([0, 1, 2].map((i) => center[i] + u[i] * c + v[i] * s));
  }
  return pts;
}

// The body, in body coordinates: a nose on +x, wings along y (the left one swept more),
// a fin on +z, so that every half turn shows.
const BODY = {
  faces: [
    { pts: [[0.95, 0, 0], [-0.45, 0.12, 0], [-0.45, -0.12, 0]], fill: '#90a4ae' },
    { pts: [[0.25, 0, 0], [-0.2, 0.7, 0], [-0.35, 0.7, 0], [-0.2, 0, 0]], fill: '#b0bec5' },
    { pts: [[0.25, 0, 0], [-0.35, -0.55, 0], [-0.45, -0.55, 0], [-0.2, 0, 0]], fill: '#b0bec5' },
    { pts: [[-0.15, 0, 0], [-0.45, 0, 0.42], [-0.5, 0, 0.42], [-0.45, 0, 0]], fill: '#ffb74d' },
  ],
};

/** A canvas with an orbiting camera. `render(view)` is called after every orbit move. */
export class View3D {
  constructor(canvas, { zoom = 1, yaw = 0.65, pitch = 0.38, render = () => {} } = {}) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.yaw = yaw;
    this.pitch = pitch;
    this.zoom = zoom;
    this.render = render;
    this.center = [canvas.width / 2, canvas.height / 2];
    let drag = null;
    canvas.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX, y: e.clientY, yaw: this.yaw, pitch: this.pitch };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      this.yaw = drag.yaw - (e.clientX - drag.x) * 0.01;
      this.pitch = Math.max(-1.5, Math.min(1.5, drag.pitch + (e.clientY - drag.y) * 0.01));
      this.redraw();
    });
    const end = () => { drag = null; };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
  }

  redraw() {
    this.clear();
    this.render(this);
  }

  clear() {
    const { ctx, canvas } = this;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
  }

  /** World point -> [screen x, screen y, depth (towards the viewer)]. */
  project(p) {
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const right = -sy * p[0] + cy * p[1];
    const toward = cy * p[0] + sy * p[1];
    const up = cp * p[2] - sp * toward;
    const depth = sp * p[2] + cp * toward;
    const f = 6 / (6 - depth);
    const s = (Math.min(this.canvas.width, this.canvas.height) / 4.2) * this.zoom * f;
    return [this.center[0] + right * s, this.center[1] - up * s, depth];
  }

  polyline(pts, { color = '#333', width = 1.5, dash = [], alpha = 1, close = false } = {}) {
    const { ctx } = this;
    if (pts.length < 2) return;
    ctx.save();
    ctx.globalAlpha = alpha;
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.beginPath();
    pts.forEach((p, i) => {
      const [x, y] = this.project(p);
      if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
    });
    if (close) ctx.closePath();
    ctx.stroke();
    ctx.restore();
  }

  /** A path that may jump (a break where `breakAt(a, b)` is true between neighbours). */
  brokenPath(pts, breakAt, style) {
    let run = [];
    pts.forEach((p, i) => {
      if (i > 0 && breakAt(pts[i - 1], p)) {
        this.polyline(run, style);
        run = [];
      }
      run.push(p);
    });
    this.polyline(run, style);
  }

  dot(p, { r = 4, fill = '#000', stroke = null } = {}) {
    const { ctx } = this;
    const [x, y] = this.project(p);
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    if (fill) { ctx.fillStyle = fill; ctx.fill(); }
    if (stroke) { ctx.strokeStyle = stroke; ctx.lineWidth = 2; ctx.stroke(); }
  }

  text(p, s, { color = '#333', font = '13px sans-serif', align = 'center' } = {}) {
    const { ctx } = this;
    const [x, y] = this.project(p);
    ctx.fillStyle = color;
    ctx.font = font;
    ctx.textAlign = align;
    ctx.textBaseline = 'middle';
    ctx.fillText(s, x, y);
  }

  label(x, y, s, { color = '#333', font = '13px sans-serif', align = 'left' } = {}) {
    const { ctx } = this;
    ctx.fillStyle = color;
    ctx.font = font;
    ctx.textAlign = align;
    ctx.textBaseline = 'top';
    ctx.fillText(s, x, y);
  }

  /** The frame whose axes are the columns of `m` (identity: the world frame). */
  frame(m, { len = 1, width = 3, alpha = 1, labels = true, dash = [], names = 'xyz' } = {}) {
    for (let i = 0; i < 3; i++) {
      const tip = scale3(column(m, i), len);
      this.polyline([[0, 0, 0], tip], { color: AXIS_COLORS[i], width, alpha, dash });
      if (labels) {
        const font = names === 'xyz' ? 'bold 13px sans-serif' : '11px sans-serif';
        this.text(scale3(tip, 1.1), names[i], { color: AXIS_COLORS[i], font });
      }
    }
  }

  /** The world frame: dashed, labelled X Y Z (the body's axes are x y z). */
  world(len = 1.5) {
    this.frame([[1, 0, 0], [0, 1, 0], [0, 0, 1]], { len, width: 1, alpha: 0.55, dash: [4, 4], names: 'XYZ' });
  }

  /** The asymmetric body turned by `m`, faces painted back to front. */
  body(m, { size = 1, alpha = 0.9 } = {}) {
    const { ctx } = this;
    const faces = BODY.faces.map((f) => {
      const pts = f.pts.map((p) => this.project(apply(m, scale3(p, size))));
      const depth = pts.reduce((s, p) => s + p[2], 0) / pts.length;
      return { pts, depth, fill: f.fill };
    }).sort((a, b) => a.depth - b.depth);
    ctx.save();
    ctx.globalAlpha = alpha;
    for (const f of faces) {
      ctx.beginPath();
      f.pts.forEach(([x, y], i) => (i ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.closePath();
      ctx.fillStyle = f.fill;
      ctx.strokeStyle = '#455a64';
      ctx.lineWidth = 1;
      ctx.fill();
      ctx.stroke();
    }
    ctx.restore();
  }

  /** A wireframe sphere: a few meridians and parallels, and its outline. */
  sphere(radius = 1, { color = '#ccc', center = [0, 0, 0] } = {}) {
    for (let k = 0; k < 6; k++) {
      const a = (k * Math.PI) / 6;
      this.polyline(circle([Math.cos(a), Math.sin(a), 0], [0, 0, 1], radius, 72, center), { color, width: 1 });
    }
    for (const z of [-0.5, 0, 0.5]) {
      const r = Math.sqrt(1 - z * z) * radius;
      this.polyline(circle([1, 0, 0], [0, 1, 0], r, 72, [center[0], center[1], center[2] + z * radius]), { color, width: 1 });
    }
    // The outline: a circle facing the camera.
    const cy = Math.cos(this.yaw), sy = Math.sin(this.yaw);
    const cp = Math.cos(this.pitch), sp = Math.sin(this.pitch);
    const rightV = [-sy, cy, 0];
    const upV = [-sp * cy, -sp * sy, cp];
    this.polyline(circle(rightV, upV, radius, 96, center), { color: '#999', width: 1.2 });
  }
}
