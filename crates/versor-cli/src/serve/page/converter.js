// The converter: one rotation in every form `versor show --json` reports. The table is built
// from the document itself, so a representation added to the command line appears here.
import { get, latest, fmt, flatten } from './api.js';
import { View3D } from './draw3d.js';

const IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/** The table's rows for a show document: [{ id, label, note, values, flags, path }]. */
function rowsOf(doc) {
  const rows = [];
  for (const [key, value] of Object.entries(doc)) {
    if (key === 'input' || key === 'angle_unit' || key === 'frames') continue;
    if (Array.isArray(value) && value.length && value.every((v) => v && typeof v === 'object' && !Array.isArray(v))) {
      value.forEach((item, index) => {
        const names = Object.values(item).filter((v) => typeof v === 'string');
        const flags = Object.entries(item).filter(([, v]) => v === true).map(([k]) => k.replace(/_/g, ' '));
        rows.push({ id: `${key}:${names[0] ?? index}`, key, index, label: `${key} ${names[0] ?? index}`, note: names.slice(1).join(' '), values: flatten(item), flags });
      });
    } else {
      // `null`: a form with no value for this rotation (gibbs at a half turn), in the CLI's words.
      const undef = value === null ? `undefined (${key === 'gibbs' ? 'half turn' : 'no value'})` : null;
      rows.push({ id: key, key, label: key.replace(/_/g, '-'), note: '', values: flatten(value), flags: [], undef });
    }
  }
  return rows;
}

export class Converter {
  constructor(meta, shared, saveUrl) {
    this.meta = meta;
    this.shared = shared;
    this.saveUrl = saveUrl;
    this.select = document.getElementById('conv-rep');
    this.input = document.getElementById('conv-values');
    this.degrees = document.getElementById('conv-degrees');
    this.error = document.getElementById('conv-error');
    this.table = document.getElementById('conv-table');
    this.from = document.getElementById('conv-from');
    this.to = document.getElementById('conv-to');
    this.frameError = document.getElementById('conv-frame-error');
    this.rowEls = new Map();
    this.doc = null;
    this.fetchShow = latest((params) => get('show', params));
    for (const r of meta.reps) {
      const o = document.createElement('option');
      o.value = r.rep;
      o.textContent = `${r.rep}  (${r.layout})`;
      this.select.append(o);
    }
    this.view = new View3D(document.getElementById('conv-view'), { render: (v) => this.draw(v) });
    this.input.addEventListener('input', () => this.convert(this.select.value, this.input.value, null));
    this.select.addEventListener('change', () => this.pick());
    this.degrees.addEventListener('change', () => this.toggleDegrees());
    for (const f of [this.from, this.to]) f.addEventListener('input', () => this.convert(this.select.value, this.input.value, null));
    document.getElementById('conv-share').addEventListener('click', () => copy(location.href));
  }

  /** The rep name that reads a row, if the command line has one. */
  repOf(row) {
    const r = this.meta.reps.find((m) => m.key === row.key && (m.index === undefined || m.index === row.index));
    return r ? r.rep : null;
  }

  async start(params) {
    const rep = params.get('rep') || 'euler:ZYX';
    const values = params.get('values') || '30,20,10';
    this.degrees.checked = params.has('degrees') ? params.get('degrees') !== '0' : !params.has('rep');
    if ([...this.select.options].some((o) => o.value === rep)) this.select.value = rep;
    else {
      const o = document.createElement('option');
      o.value = o.textContent = rep;
      this.select.append(o);
      this.select.value = rep;
    }
    this.input.value = values.replace(/,/g, ', ');
    this.from.value = params.get('from') || '';
    this.to.value = params.get('to') || '';
    await this.convert(rep, this.input.value, null);
  }

  toUrl(p) {
    p.set('rep', this.select.value);
    p.set('values', this.input.value.trim().split(/[\s,]+/).filter(Boolean).join(','));
    if (this.degrees.checked) p.set('degrees', '1');
    if (this.from.value.trim()) p.set('from', this.from.value.trim());
    if (this.to.value.trim()) p.set('to', this.to.value.trim());
  }

  /** The axis conventions as /api/show takes them ({} when neither is given). */
  frames() {
    const p = {};
    if (this.from.value.trim()) p.from_frame = this.from.value.trim();
    if (this.to.value.trim()) p.to_frame = this.to.value.trim();
    return p;
  }

  /** The same conventions the other way: for values typed in the output conventions. */
  framesBack() {
    const f = this.frames();
    if (!f.from_frame && !f.to_frame) return null;
    return { from_frame: f.to_frame ?? f.from_frame, to_frame: f.from_frame ?? f.to_frame };
  }

  /**
   * The rows of the rotation `text` read as `rep` in the input conventions (no change of axes),
   * with angles in degrees when `degrees` (`text` in degrees when `textDegrees`); null when it
   * does not read.
   */
  async inputRows(rep, text, degrees, textDegrees = degrees) {
    const a = await get('show', { rep, values: text, degrees: textDegrees ? '1' : '0' });
    if (!a.ok) return null;
    if (degrees === textDegrees) return rowsOf(a.body);
    const b = await get('show', { rep: 'quat', values: a.body.quat.join(','), degrees: degrees ? '1' : '0' });
    return b.ok ? rowsOf(b.body) : null;
  }

  /** The top field rewritten as `rep` (same rotation, input conventions), if it reads. */
  async rewriteInput(rep, degrees) {
    const rows = await this.inputRows(this.inputRep ?? rep, this.input.value, degrees);
    const row = rows?.find((r) => this.repOf(r) === rep);
    if (row && !row.undef) this.input.value = row.values.map(fmt).join(' ');
  }

  /** A new input representation: its values from the current rotation. */
  async pick() {
    await this.rewriteInput(this.select.value, this.degrees.checked);
    this.convert(this.select.value, this.input.value, null);
  }

  /** Degrees on or off: the same rotation (at full precision), every angle rewritten. */
  async toggleDegrees() {
    if (!this.doc) return this.convert(this.select.value, this.input.value, null);
    const degrees = this.degrees.checked ? '1' : '0';
    // The document's quaternion is already in the output conventions: no change of axes.
    const a = await this.fetchShow({ rep: 'quat', values: this.doc.quat.join(','), degrees });
    if (!a || !a.ok) return;
    const frames = this.doc.frames;
    if (frames) a.body.frames = frames;
    // The top field is in the input conventions: the same quaternion taken back.
    const back = this.framesBack();
    const b = back ? await get('show', { rep: 'quat', values: this.doc.quat.join(','), degrees, ...back }) : null;
    this.render(a.body, null);
    const rows = b?.ok ? rowsOf(b.body) : this.rows;
    const row = rows.find((r) => this.repOf(r) === this.select.value);
    if (row && !row.undef) this.input.value = row.values.map(fmt).join(' ');
    this.saveUrl();
  }

  /** Converts `text` read as `rep`; `source` is the row typed into (null: the top field). */
  async convert(rep, text, source) {
    const field = source ? this.rowEls.get(source) : null;
    let input = text;
    const back = this.framesBack();
    if (source && back) {
      // A row holds the output conventions: its rotation back in the input conventions.
      const b = await this.fetchShow({ rep, values: text, degrees: this.degrees.checked ? '1' : '0', ...back });
      if (!b) return;
      // A failure here is reported by the request below, in the user's direction.
      const row = b.ok ? rowsOf(b.body).find((r) => this.repOf(r) === rep) : null;
      if (row && !row.undef) input = row.values.map(fmt).join(' ');
    }
    const a = await this.fetchShow({ rep, values: input, degrees: this.degrees.checked ? '1' : '0', ...this.frames() });
    if (!a) return;
    if (!a.ok) return this.fail(a.body.error, field);
    this.error.textContent = '';
    this.frameError.textContent = '';
    for (const f of [this.input, this.from, this.to]) f.classList.remove('invalid');
    if (source) {
      this.select.value = rep;
      this.input.value = input;
    }
    this.inputRep = rep;
    this.render(a.body, source);
    this.saveUrl();
  }

  /** The command line's message beside the field it is about; every other field keeps its value. */
  fail(message, field) {
    const from = /^error: arguments: --from-frame /.test(message);
    const to = /^error: arguments: --to-frame /.test(message);
    const pair = !from && !to && /^error: arguments: \S+ to \S+: /.test(message);
    if (from || to || pair) {
      this.frameError.textContent = message;
      this.from.classList.toggle('invalid', from || pair);
      this.to.classList.toggle('invalid', to || pair);
    } else if (field) {
      field.error.textContent = message;
      field.input.classList.add('invalid');
    } else {
      this.error.textContent = message;
      this.input.classList.add('invalid');
    }
  }

  render(doc, source) {
    this.doc = doc;
    this.rows = rowsOf(doc);
    const ids = this.rows.map((r) => r.id).join('|');
    if (ids !== this.tableIds) this.build();
    for (const row of this.rows) {
      const el = this.rowEls.get(row.id);
      el.tr.classList.toggle('source', this.repOf(row) === this.select.value);
      el.error.textContent = '';
      el.input.classList.remove('invalid');
      if (row.id !== source) el.input.value = row.undef ?? row.values.map(fmt).join(' ');
      el.full = row.undef ?? row.values.join(' ');
      el.tr.classList.toggle('undefined', Boolean(row.undef));
      el.flags.innerHTML = '';
      for (const f of row.flags) {
        const b = document.createElement('span');
        b.className = 'badge';
        b.textContent = f;
        el.flags.append(b);
      }
    }
    this.shared.set('rotation', doc);
    this.view.redraw();
  }

  build() {
    this.table.innerHTML = '';
    this.rowEls.clear();
    this.tableIds = this.rows.map((r) => r.id).join('|');
    for (const row of this.rows) {
      const tr = document.createElement('tr');
      tr.dataset.row = row.id;
      const rep = this.repOf(row);
      if (rep) tr.dataset.rep = rep;
      tr.innerHTML = `<td class="label"></td><td class="values"><input spellcheck="false"><div class="error"></div></td><td class="actions"><button>copy</button></td>`;
      // Euler rows name their frame; the others their layout, as the CLI reads them.
      const layout = this.meta.reps.find((m) => m.rep === rep)?.layout ?? '';
      const note = row.note || (row.key === 'euler' ? '' : layout.split(': ').pop());
      tr.querySelector('.label').innerHTML = `${row.label} <small>${note}</small> <span class="flags"></span>`;
      const el = {
        tr,
        input: tr.querySelector('input'),
        error: tr.querySelector('.error'),
        flags: tr.querySelector('.flags'),
        full: '',
      };
      el.input.setAttribute('aria-label', row.label);
      if (rep) el.input.addEventListener('input', () => this.convert(rep, el.input.value, row.id));
      else el.input.readOnly = true;
      tr.querySelector('button').addEventListener('click', () => copy(el.full));
      this.rowEls.set(row.id, el);
      this.table.append(tr);
    }
  }

  draw(v) {
    const m = this.doc ? this.doc.matrix : IDENTITY;
    const f = this.doc?.frames;
    // With axis conventions, each axis is labelled with the output convention's direction.
    const names = (base, c) => (c ? c.letters.map((l, i) => `${base[i]} ${l}`) : base);
    v.canvas.dataset.axes = JSON.stringify([...names('XYZ', f?.world), ...names('xyz', f?.body)]);
    v.frame(IDENTITY, { len: 1.5, width: 1, alpha: 0.55, dash: [4, 4], names: names('XYZ', f?.world) });
    v.body(m, { size: 1.1 });
    v.frame(m, { len: 1.25, width: 3, names: names('xyz', f?.body) });
    const unit = `angles in ${this.doc ? this.doc.angle_unit : 'degrees'}`;
    v.label(8, 8, f
      ? `axes ${f.world.code}/${f.body.code} (${f.world.handedness}), world dashed; ${unit}`
      : `world X Y Z (dashed) and body x y z; ${unit}`);
  }
}

/** Copies text to the clipboard (a textarea fallback where the Clipboard API is missing). */
export async function copy(text) {
  try {
    await navigator.clipboard.writeText(text);
  } catch (e) {
    const t = document.createElement('textarea');
    t.value = text;
    document.body.append(t);
    t.select();
    document.execCommand('copy');
    t.remove();
  }
  document.getElementById('status').textContent = 'copied';
  setTimeout(() => { document.getElementById('status').textContent = ''; }, 1200);
}
