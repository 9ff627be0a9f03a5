// The Euler lab: a convention, three angle sliders, the gimbal rings, lock, and the
// elementary rotations one after another. Geometry from /api/euler.
import { get, latest, fmt } from './api.js';
import { View3D, column, circle, apply } from './draw3d.js';

const IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
/** Ring colours by angle index (first, second, third angle). */
export const RING_COLORS = ['#ff7f0e', '#9467bd', '#17becf'];

export class EulerLab {
  constructor(meta, shared, saveUrl) {
    this.saveUrl = saveUrl;
    this.seq = document.getElementById('euler-seq');
    this.lock = document.getElementById('euler-lock');
    this.error = document.getElementById('euler-error');
    this.doc = null;
    this.fetchEuler = latest((p) => get('euler', p));
    for (const r of meta.reps.filter((r) => r.key === 'euler')) {
      const o = document.createElement('option');
      o.value = o.textContent = r.rep.slice(r.rep.indexOf(':') + 1);
      this.seq.append(o);
    }
    this.seq.addEventListener('change', () => this.update());
    const box = document.getElementById('euler-sliders');
    this.sliders = [0, 1, 2].map((i) => {
      const div = document.createElement('div');
      div.className = 'slider';
      div.id = `euler-slider-${i}`;
      div.innerHTML = `<label for="euler-a${i}"></label><input type="range" id="euler-a${i}" min="-180" max="180" step="0.5" value="0"><span class="mono"></span><span class="tag" hidden></span>`;
      box.append(div);
      const input = div.querySelector('input');
      input.addEventListener('input', () => this.update());
      return { div, input, label: div.querySelector('label'), out: div.querySelector('.mono'), tag: div.querySelector('.tag') };
    });
    this.view = new View3D(document.getElementById('euler-view'), { zoom: 0.92, render: (v) => this.draw(v) });
    const steps = document.getElementById('euler-steps');
    this.stepViews = [0, 1, 2].map((k) => {
      const fig = document.createElement('figure');
      fig.innerHTML = `<canvas id="euler-step-${k}" width="200" height="200"></canvas><figcaption></figcaption>`;
      steps.append(fig);
      const view = new View3D(fig.querySelector('canvas'), { zoom: 1.45, render: (v) => this.drawStep(v, k) });
      return { view, caption: fig.querySelector('figcaption') };
    });
    // The exponential map in five steps, from /api/expmap.
    this.expmap = null;
    this.fetchExpmap = latest((p) => get('expmap', p));
    const five = document.getElementById('expmap-steps');
    this.expViews = [0, 1, 2, 3, 4].map((k) => {
      const fig = document.createElement('figure');
      fig.innerHTML = `<canvas id="expmap-step-${k}" width="140" height="140"></canvas><figcaption></figcaption>`;
      five.append(fig);
      const view = new View3D(fig.querySelector('canvas'), { zoom: 1.45, render: (v) => this.drawExpStep(v, k) });
      return { view, caption: fig.querySelector('figcaption') };
    });
  }

  async start(params) {
    const seq = params.get('seq');
    const known = seq && [...this.seq.options].some((o) => o.value === seq);
    this.seq.value = known ? seq : 'ZYX';
    const angles = (params.get('angles') || '30,20,10').split(',').map(Number);
    this.sliders.forEach((s, i) => { s.input.value = Number.isFinite(angles[i]) ? angles[i] : 0; });
    await this.update();
    if (seq && !known) {
      // A link with a sequence the CLI refuses: its message, and ZYX meanwhile.
      const a = await get('euler', { seq, angles: '0,0,0', degrees: '1' });
      if (!a.ok) this.error.textContent = `${a.body.error} (showing ZYX)`;
    }
  }

  toUrl(p) {
    p.set('seq', this.seq.value);
    p.set('angles', this.sliders.map((s) => s.input.value).join(','));
  }

  async update() {
    const angles = this.sliders.map((s) => s.input.value);
    const a = await this.fetchEuler({ seq: this.seq.value, angles: angles.join(','), degrees: '1' });
    if (!a) return;
    if (!a.ok) {
      this.error.textContent = a.body.error;
      return;
    }
    this.error.textContent = '';
    this.doc = a.body;
    this.render();
    this.saveUrl();
    await this.updateExpmap();
  }

  /** The five steps for the rotation vector of the current rotation (degrees). */
  async updateExpmap() {
    const r = this.doc.rotation.rotvec;
    const a = await this.fetchExpmap({ rotvec: r.join(','), degrees: '1' });
    if (!a) return;
    const err = document.getElementById('expmap-error');
    if (!a.ok) {
      err.textContent = a.body.error;
      return;
    }
    err.textContent = '';
    const e = (this.expmap = a.body);
    const section = document.getElementById('euler-expmap');
    section.dataset.singular = e.singular ?? '';
    const deg = (x) => `${fmt(Math.round(x * 100) / 100)}°`;
    document.getElementById('expmap-r').textContent =
      `r = (${e.rotvec.map((x) => fmt(Math.round(x * 1000) / 1000)).join(', ')})°   θ = |r| = ${deg(e.theta)}   α = ${deg(e.alpha)}   β = ${deg(e.beta)}`;
    const note = document.getElementById('expmap-singular');
    note.textContent = e.singular === 'zero'
      ? 'r = 0: there is no axis. versor takes α = β = θ = 0, so every factor is the identity.'
      : e.singular === 'along_x'
        ? `r along the x axis: u is already on x, so step 1 has no angle (any α would do); versor takes α = 0${e.rotvec[0] < 0 ? ', and β = −180° turns −x onto +x' : ''}.`
        : '';
    note.hidden = !e.singular;
    const names = ['R_x(α)', 'R_z(β)', 'R_x(θ)', 'R_z(−β)', 'R_x(−α)'];
    e.steps.forEach((s, k) => {
      this.expViews[k].caption.innerHTML = `${k + 1}: ${names[k]}<br>${deg(s.angle)} about ${s.axis}`;
      const c = this.expViews[k].view.canvas ?? document.getElementById(`expmap-step-${k}`);
      c.dataset.axis = s.axis;
      c.dataset.angle = String(s.angle);
      c.dataset.frame = JSON.stringify(s.frame);
      this.expViews[k].view.redraw();
    });
    const fill = (id, m) => {
      document.getElementById(id).innerHTML = m.map((row) => `<tr>${row.map((x) => `<td>${fmt(Math.round(x * 1e6) / 1e6)}</td>`).join('')}</tr>`).join('');
    };
    fill('expmap-product', e.product);
    fill('expmap-rodrigues', e.rodrigues);
    document.getElementById('expmap-diff').textContent = `largest difference between the two: ${e.difference.toExponential(1)}`;
  }

  drawExpStep(v, k) {
    const e = this.expmap;
    if (!e) return;
    const m = e.steps[k].frame;
    const before = k ? e.steps[k - 1].frame : IDENTITY;
    v.frame(IDENTITY, { len: 1.3, width: 1, alpha: 0.35, labels: false, dash: [3, 3] });
    v.frame(before, { len: 1.2, width: 2, alpha: 0.3, labels: false });
    v.frame(m, { len: 1.2, width: 3 });
    // The step's axis (fixed x or z) and where the axis u has gone.
    const a = e.steps[k].axis === 'x' ? [1, 0, 0] : [0, 0, 1];
    v.polyline([[-a[0] * 1.5, -a[1] * 1.5, -a[2] * 1.5], [a[0] * 1.5, a[1] * 1.5, a[2] * 1.5]], { color: '#888', width: 1, dash: [6, 3] });
    const n = Math.hypot(...e.rotvec);
    if (n > 0) {
      const u = apply(m, e.rotvec.map((x) => x / n));
      v.polyline([[0, 0, 0], u.map((x) => x * 1.45)], { color: '#000', width: 2.5 });
      v.dot(u.map((x) => x * 1.45), { r: 3.5, fill: '#000' });
    }
  }

  render() {
    const d = this.doc;
    const seq = d.convention;
    const moving = d.frame === 'intrinsic';
    this.sliders.forEach((s, i) => {
      const axis = d.steps[i].axis;
      s.label.textContent = `angle ${i + 1}: about ${moving && i > 0 ? 'new ' : ''}${axis}`;
      s.out.textContent = `${fmt(Number(s.input.value))}°`;
      s.label.style.color = RING_COLORS[i];
    });
    const near = d.lock.near;
    this.lock.classList.toggle('near', near);
    this.lock.dataset.near = near ? '1' : '0';
    const dist = `${fmt(Math.round(d.lock.distance * 100) / 100)}°`;
    this.lock.textContent = near
      ? `Gimbal lock near (${dist} from lock): the outer and inner rings are almost in one plane, so angles 1 and 3 now turn the body about nearly the same axis; one degree of freedom is lost.`
      : `Distance to gimbal lock: ${dist} (the middle angle's distance from ${seq[0].toLowerCase() === seq[2].toLowerCase() ? '0° or 180°' : '±90°'}).`;
    for (const i of d.lock.merged_angles) {
      this.sliders[i].div.classList.toggle('merged', near);
      this.sliders[i].tag.hidden = !near;
      this.sliders[i].tag.textContent = near ? `angles ${d.lock.merged_angles.map((k) => k + 1).join(' and ')} now do the same thing` : '';
    }
    d.steps.forEach((s, k) => {
      this.stepViews[k].caption.textContent = `${k + 1}: ${fmt(Math.round(s.angle * 10) / 10)}° about ${moving && k > 0 ? 'new ' : ''}${s.axis}`;
      this.stepViews[k].view.redraw();
    });
    this.view.redraw();
  }

  draw(v) {
    const d = this.doc;
    v.world(1.75);
    if (!d) return;
    d.rings.forEach((ring, n) => {
      const m = ring.matrix;
      const others = [0, 1, 2].filter((i) => i !== ring.axis_index);
      const r = 1.6 - 0.22 * n;
      const pts = circle(column(m, others[0]), column(m, others[1]), r, 96);
      const color = RING_COLORS[ring.angle_index];
      v.polyline(pts, { color, width: 6, alpha: 0.8 });
      const a = ring.axis_world;
      v.polyline([[a[0] * (r + 0.15), a[1] * (r + 0.15), a[2] * (r + 0.15)], [a[0] * (r - 0.15), a[1] * (r - 0.15), a[2] * (r - 0.15)]], { color, width: 4 });
      v.polyline([[-a[0] * (r + 0.15), -a[1] * (r + 0.15), -a[2] * (r + 0.15)], [-a[0] * (r - 0.15), -a[1] * (r - 0.15), -a[2] * (r - 0.15)]], { color, width: 4 });
    });
    const m = d.rotation.matrix;
    v.body(m, { size: 0.9 });
    v.frame(m, { len: 1.0, width: 3 });
    v.label(8, 8, `euler:${d.convention} gimbal: outer ring angle ${d.rings[0].angle_index + 1}, inner ring angle ${d.rings[2].angle_index + 1}`);
  }

  drawStep(v, k) {
    const d = this.doc;
    if (!d) return;
    const step = d.steps[k];
    const before = k ? d.steps[k - 1].matrix : IDENTITY;
    v.frame(IDENTITY, { len: 1.3, width: 1, alpha: 0.35, labels: false, dash: [3, 3] });
    v.frame(before, { len: 1.2, width: 2, alpha: 0.3, labels: false });
    v.body(step.matrix, { size: 0.6, alpha: 0.45 });
    v.frame(step.matrix, { len: 1.2, width: 3 });
    const a = step.axis_world;
    v.polyline([[-a[0] * 1.5, -a[1] * 1.5, -a[2] * 1.5], [a[0] * 1.5, a[1] * 1.5, a[2] * 1.5]], { color: '#000', width: 1, dash: [6, 3] });
    // The server's arc is at radius 0.6; drawn larger, outside the body.
    const arc = step.arc.map((p) => p.map((x) => x * 1.6));
    v.polyline(arc, { color: RING_COLORS[k], width: 3.5 });
    if (arc.length) v.dot(arc[arc.length - 1], { r: 4.5, fill: RING_COLORS[k] });
  }
}
