// Representation spaces: the pi-ball of rotation vectors (antipodal points of its shell are
// one rotation) and the quaternion double cover (q and -q), with the interpolation lab's paths.
import { get, latest, fmt } from './api.js';
import { View3D } from './draw3d.js';
import { METHOD_COLORS } from './interp.js';

const PI = Math.PI;
const scale = (p, s) => p.map((x) => x * s);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

export class SpacesLab {
  constructor(meta, shared, saveUrl) {
    this.shared = shared;
    this.saveUrl = saveUrl;
    this.angle = document.getElementById('spaces-angle');
    this.angleLabel = document.getElementById('spaces-angle-label');
    this.axisLabel = document.getElementById('spaces-axis');
    this.note = document.getElementById('spaces-ball-note');
    this.fetchShow = latest((p) => get('show', p));
    this.doc = null;       // the rotation the slider makes
    this.axis = [0, 0, 1];
    this.ball = new View3D(document.getElementById('spaces-ball'), { zoom: 1.45, render: (v) => this.drawBall(v) });
    this.quat = new View3D(document.getElementById('spaces-quat'), { zoom: 0.95, yaw: 0, pitch: 0.3, render: (v) => this.drawQuat(v) });
    this.angle.addEventListener('input', () => this.turn());
    shared.on((key, value) => {
      if (key === 'rotation' && value !== this.doc) {
        this.axis = value.axis_angle.axis;
        const deg = value.angle_unit === 'degrees' ? value.axis_angle.angle : (value.axis_angle.angle * 180) / PI;
        this.angle.value = String(Math.round(deg));
        this.doc = value;
        this.redraw();
      }
      if (key === 'interp') this.redraw();
    });
  }

  async start() {}

  toUrl() {}

  shown() { this.redraw(); }

  /** The slider: a turn by the angle about the current axis, converted by the server. */
  async turn() {
    const a = await this.fetchShow({ rep: 'axis-angle', values: [...this.axis, this.angle.value].join(','), degrees: '1' });
    if (!a || !a.ok) return;
    this.doc = a.body;
    this.redraw();
  }

  redraw() {
    if (!this.doc) return;
    const d = this.doc;
    this.axisLabel.textContent = `(${this.axis.map((x) => fmt(Math.round(x * 1000) / 1000)).join(', ')})`;
    this.angleLabel.textContent = `${this.angle.value}°`;
    const len = Math.hypot(...d.rotvec);
    const lenRad = d.angle_unit === 'degrees' ? (len * PI) / 180 : len;
    const turned = Number(this.angle.value) % 360;
    this.note.textContent = turned > 180
      ? `A turn of ${turned}° is the turn of ${360 - turned}° the other way: the point has crossed the shell and reappears on the opposite side (|r| = ${fmt(Math.round((lenRad * 180) / PI * 10) / 10)}°).`
      : `The rotation vector r = angle × axis; its length is the angle (|r| = ${fmt(Math.round((lenRad * 180) / PI * 10) / 10)}°). At 180° the point is on the shell, where antipodal points are one rotation.`;
    this.ball.redraw();
    this.quat.redraw();
  }

  /** The document's rotation vector in radians. */
  rotvecRad(d) {
    return d.angle_unit === 'degrees' ? d.rotvec.map((x) => (x * PI) / 180) : d.rotvec;
  }

  drawBall(v) {
    // Drawn at 1/pi scale: the shell is the unit sphere.
    v.sphere(1);
    v.world(1.15);
    v.label(8, 8, '|r| = π on the shell; the centre is the identity');
    const interp = this.shared.interp;
    if (interp) {
      interp.methods.forEach((c, i) => {
        const pts = c.rotvec.map((r) => scale(r, 1 / PI));
        // A jump across the ball is the path leaving through the shell and coming back at
        // the antipode: not a line to draw.
        v.brokenPath(pts, (a, b) => dist(a, b) > 1, { color: METHOD_COLORS[i % METHOD_COLORS.length], width: 1.5, alpha: 0.7 });
      });
    }
    if (!this.doc) return;
    const p = scale(this.rotvecRad(this.doc), 1 / PI);
    const r = Math.hypot(...p);
    v.polyline([[0, 0, 0], p], { color: '#000', width: 1 });
    v.dot(p, { r: 6, fill: '#e53935' });
    if (r > 0.85) {
      // Near the shell: the antipodal point, the same rotation when |r| = pi.
      const q = scale(p, -1);
      v.polyline([p, q], { color: '#e53935', width: 1, dash: [4, 4] });
      v.dot(q, { r: 6, fill: null, stroke: '#e53935' });
      v.text(scale(q, 1.15), r > 0.999 ? 'same rotation' : 'antipode', { color: '#e53935' });
    }
  }

  drawQuat(v) {
    // Two balls: vector parts of the w >= 0 half (left) and of the w < 0 half (right).
    const L = [0, -1.25, 0], R = [0, 1.25, 0];
    const at = (q) => {
      const c = q[3] >= 0 ? L : R;
      return [c[0] + q[0], c[1] + q[1], c[2] + q[2]];
    };
    v.sphere(1, { center: L });
    v.sphere(1, { center: R });
    v.text([0, -1.25, -1.3], 'w ≥ 0', { font: '14px sans-serif' });
    v.text([0, 1.25, -1.3], 'w < 0', { font: '14px sans-serif' });
    const interp = this.shared.interp;
    if (interp) {
      interp.methods.forEach((c, i) => {
        const color = METHOD_COLORS[i % METHOD_COLORS.length];
        const jump = (a, b) => dist(a, b) > 0.8;
        v.brokenPath(c.quat.map(at), jump, { color, width: 1.8, alpha: 0.8 });
        v.brokenPath(c.quat.map((q) => at(q.map((x) => -x))), jump, { color, width: 1, alpha: 0.45, dash: [4, 3] });
      });
    }
    if (!this.doc) return;
    const q = this.doc.quat;
    const neg = q.map((x) => -x);
    v.dot(at(q), { r: 6, fill: '#e53935' });
    v.text(at(q).map((x, i) => x + (i === 2 ? 0.15 : 0)), 'q', { color: '#e53935', font: 'bold 13px sans-serif' });
    v.dot(at(neg), { r: 6, fill: null, stroke: '#e53935' });
    v.text(at(neg).map((x, i) => x + (i === 2 ? 0.15 : 0)), '−q', { color: '#e53935', font: 'bold 13px sans-serif' });
    v.label(8, 8, `q = (${q.map((x) => fmt(Math.round(x * 1000) / 1000)).join(', ')}) and −q: one rotation`);
  }
}
