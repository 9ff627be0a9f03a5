// The interpolation lab: editable keyframes, each method's body-axis path on the sphere, the
// angular speed over time, and play/scrub. Curves from /api/interpolate.
import { post, latest, fmt } from './api.js';
import { View3D } from './draw3d.js';

/** One colour per method, in the order the server lists them. */
export const METHOD_COLORS = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#17becf', '#8c564b', '#e377c2'];

const DEFAULT_KEYS = '0  0 0 0\n1  90 0 0\n2  90 60 30\n3  0 30 150';

export class InterpLab {
  constructor(meta, shared, saveUrl) {
    this.meta = meta;
    this.shared = shared;
    this.saveUrl = saveUrl;
    this.keys = document.getElementById('interp-keys');
    this.rep = document.getElementById('interp-rep');
    this.degrees = document.getElementById('interp-degrees');
    this.axis = document.getElementById('interp-axis');
    this.error = document.getElementById('interp-error');
    this.time = document.getElementById('interp-time');
    this.timeLabel = document.getElementById('interp-time-label');
    this.anim = document.getElementById('interp-anim');
    this.speed = document.getElementById('interp-speed');
    this.data = null;
    this.version = 0;
    this.fetchCurves = latest((doc) => post('interpolate', doc));
    for (const r of meta.reps) {
      const o = document.createElement('option');
      o.value = o.textContent = r.rep;
      this.rep.append(o);
    }
    const box = document.getElementById('interp-methods');
    this.checks = meta.methods.map((m, i) => {
      const l = document.createElement('label');
      l.innerHTML = `<input type="checkbox" checked value="${m}"><span class="swatch"></span>${m}`;
      l.querySelector('.swatch').style.background = METHOD_COLORS[i % METHOD_COLORS.length];
      box.append(l);
      const c = l.querySelector('input');
      c.addEventListener('change', () => this.redraw());
      const o = document.createElement('option');
      o.value = o.textContent = m;
      this.anim.append(o);
      return c;
    });
    let timer = null;
    const soon = () => { clearTimeout(timer); timer = setTimeout(() => this.update(), 120); };
    this.keys.addEventListener('input', soon);
    this.rep.addEventListener('change', () => this.update());
    this.degrees.addEventListener('change', () => this.update());
    this.axis.addEventListener('change', () => this.update());
    this.time.addEventListener('input', () => this.redraw());
    this.anim.addEventListener('change', () => this.redraw());
    this.playing = false;
    document.getElementById('interp-play').addEventListener('click', (e) => this.play(e.target));
    this.view = new View3D(document.getElementById('interp-sphere'), { zoom: 1.5, render: (v) => this.draw(v) });
  }

  async start(params) {
    this.keys.value = params.get('keys') ?? DEFAULT_KEYS;
    const rep = params.get('keyrep') || 'euler:ZYX';
    if ([...this.rep.options].some((o) => o.value === rep)) this.rep.value = rep;
    if (params.has('keydeg')) this.degrees.checked = params.get('keydeg') !== '0';
    if (['x', 'y', 'z'].includes(params.get('axis'))) this.axis.value = params.get('axis');
    await this.update();
  }

  toUrl(p) {
    if (this.keys.value !== DEFAULT_KEYS) p.set('keys', this.keys.value);
    if (this.rep.value !== 'euler:ZYX') p.set('keyrep', this.rep.value);
    if (!this.degrees.checked) p.set('keydeg', '0');
    if (this.axis.value !== 'x') p.set('axis', this.axis.value);
  }

  async update() {
    const a = await this.fetchCurves({
      keyframes: this.keys.value,
      rep: this.rep.value,
      degrees: this.degrees.checked,
      axis: this.axis.value,
      samples: 160,
    });
    if (!a) return;
    if (!a.ok) {
      // The last good curves stay drawn.
      this.error.textContent = a.body.error;
      this.keys.classList.add('invalid');
      return;
    }
    this.error.textContent = '';
    this.keys.classList.remove('invalid');
    this.data = a.body;
    this.version += 1;
    this.shared.set('interp', this.data);
    this.saveUrl();
    this.redraw();
  }

  shown() { this.redraw(); }

  /** The chosen methods' curves, each with its colour. */
  curves() {
    if (!this.data) return [];
    return this.data.methods
      // Earlier methods drawn wider, so that coinciding curves stay visible.
      .map((c, i) => ({ ...c, color: METHOD_COLORS[i % METHOD_COLORS.length], width: Math.max(1.2, 4.2 - 0.55 * i) }))
      .filter((c) => this.checks.find((k) => k.value === c.method)?.checked);
  }

  index(curve) {
    const n = curve.t.length;
    return Math.round((Number(this.time.value) / 1000) * (n - 1));
  }

  redraw() {
    if (!this.data) return;
    const sphere = this.view.canvas;
    sphere.dataset.version = String(this.version);
    const first = this.data.methods[0];
    sphere.dataset.lastPoint = JSON.stringify(first.axis[first.axis.length - 1].map((x) => Math.round(x * 1e6) / 1e6));
    const t = first.t[this.index(first)];
    this.timeLabel.textContent = `t = ${fmt(Math.round(t * 1000) / 1000)}`;
    this.view.redraw();
    this.drawSpeed();
  }

  draw(v) {
    v.sphere(1);
    v.world(1.25);
    if (!this.data) return;
    for (const c of this.curves()) v.polyline(c.axis, { color: c.color, width: c.width });
    this.data.keys.axis.forEach((p, i) => {
      v.dot(p, { r: 5, fill: '#000' });
      v.text(p.map((x) => x * 1.12), `k${i}`, { font: '12px sans-serif' });
    });
    const anim = this.data.methods.find((c) => c.method === this.anim.value) || this.data.methods[0];
    const k = this.index(anim);
    v.body(anim.matrix[k], { size: 0.55, alpha: 0.85 });
    v.frame(anim.matrix[k], { len: 0.6, width: 2, labels: false });
    v.dot(anim.axis[k], { r: 6, fill: '#fff', stroke: '#000' });
    v.label(8, 8, `body ${this.axis.value} axis paths; body animated by ${anim.method}`);
  }

  drawSpeed() {
    const ctx = this.speed.getContext('2d');
    const W = this.speed.width, H = this.speed.height, L = 44, B = 26, T = 10, R = 10;
    ctx.clearRect(0, 0, W, H);
    const curves = this.curves();
    if (!curves.length) return;
    const t0 = this.data.keys.t[0], t1 = this.data.keys.t[this.data.keys.t.length - 1];
    const top = Math.max(1e-9, ...curves.flatMap((c) => c.speed)) * 1.1;
    const x = (t) => L + ((t - t0) / Math.max(t1 - t0, 1e-12)) * (W - L - R);
    const y = (s) => H - B - (s / top) * (H - B - T);
    ctx.strokeStyle = '#999';
    ctx.lineWidth = 1;
    ctx.strokeRect(L, T, W - L - R, H - B - T);
    ctx.fillStyle = '#555';
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'right';
    for (const s of [0, top / 2, top]) ctx.fillText(fmt(Math.round(s * 100) / 100), L - 4, y(s) + 4);
    ctx.textAlign = 'center';
    for (const t of this.data.keys.t) ctx.fillText(fmt(t), x(t), H - B + 14);
    ctx.fillText('angular speed |ω| (rad per unit time) over time', W / 2, H - 2);
    for (const c of curves) {
      ctx.strokeStyle = c.color;
      ctx.lineWidth = c.width;
      ctx.beginPath();
      c.t.forEach((t, i) => (i ? ctx.lineTo(x(t), y(c.speed[i])) : ctx.moveTo(x(t), y(c.speed[i]))));
      ctx.stroke();
    }
    const first = this.data.methods[0];
    const tc = first.t[this.index(first)];
    ctx.strokeStyle = '#000';
    ctx.setLineDash([3, 3]);
    ctx.beginPath();
    ctx.moveTo(x(tc), T);
    ctx.lineTo(x(tc), H - B);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  play(button) {
    this.playing = !this.playing;
    button.textContent = this.playing ? 'pause' : 'play';
    let last = null;
    const tick = (now) => {
      if (!this.playing) return;
      if (last !== null) {
        const v = (Number(this.time.value) + (now - last) * 0.25) % 1001;
        this.time.value = String(v);
        this.redraw();
      }
      last = now;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }
}
