// The converter: one rotation in every form `versor show --json` reports. The table is built
// from the document itself, so a representation added to the command line appears here.
import { get, latest, fmt, flatten } from './api.js';
import { View3D } from './draw3d.js';

const IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];

/** The table's rows for a show document: [{ id, label, note, values, flags, path }]. */
function rowsOf(doc) {
  const rows = [];
  for (const [key, value] of Object.entries(doc)) {
    if (key === 'input' || key === 'angle_unit') continue;
    if (Array.isArray(value) && value.length && value.every((v) => v && typeof v === 'object' && !Array.isArray(v))) {
      value.forEach((item, index) => {
        const names = Object.values(item).filter((v) => typeof v === 'string');
        const flags = Object.entries(item).filter(([, v]) => v === true).map(([k]) => k.replace(/_/g, ' '));
        rows.push({ id: `${key}:${names[0] ?? index}`, key, index, label: `${key} ${names[0] ?? index}`, note: names.slice(1).join(' '), values: flatten(item), flags });
      });
    } else {
      rows.push({ id: key, key, label: key.replace(/_/g, '-'), note: '', values: flatten(value), flags: [] });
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
    await this.convert(rep, this.input.value, null);
  }

  toUrl(p) {
    p.set('rep', this.select.value);
    p.set('values', this.input.value.trim().split(/[\s,]+/).filter(Boolean).join(','));
    if (this.degrees.checked) p.set('degrees', '1');
  }

  /** A new input representation: its values from the current rotation. */
  pick() {
    const row = this.rows?.find((r) => this.repOf(r) === this.select.value);
    if (row) this.input.value = row.values.map(fmt).join(' ');
    this.convert(this.select.value, this.input.value, null);
  }

  /** Degrees on or off: the same rotation, every angle rewritten. */
  async toggleDegrees() {
    if (!this.doc) return this.convert(this.select.value, this.input.value, null);
    const a = await this.fetchShow({ rep: 'quat', values: this.doc.quat.join(','), degrees: this.degrees.checked ? '1' : '0' });
    if (!a || !a.ok) return;
    this.render(a.body, null);
    const row = this.rows.find((r) => this.repOf(r) === this.select.value);
    if (row) this.input.value = row.values.map(fmt).join(' ');
    this.saveUrl();
  }

  /** Converts `text` read as `rep`; `source` is the row typed into (null: the top field). */
  async convert(rep, text, source) {
    const a = await this.fetchShow({ rep, values: text, degrees: this.degrees.checked ? '1' : '0' });
    if (!a) return;
    const field = source ? this.rowEls.get(source) : null;
    if (!a.ok) {
      // The command line's message beside the field; every other field keeps its last good value.
      if (field) {
        field.error.textContent = a.body.error;
        field.input.classList.add('invalid');
      } else {
        this.error.textContent = a.body.error;
        this.input.classList.add('invalid');
      }
      return;
    }
    this.error.textContent = '';
    this.input.classList.remove('invalid');
    if (source) {
      this.select.value = rep;
      this.input.value = text;
    }
    this.render(a.body, source);
    this.saveUrl();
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
      if (row.id !== source) el.input.value = row.values.map(fmt).join(' ');
      el.full = row.values.join(' ');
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
      tr.querySelector('.label').innerHTML = `${row.label} <small>${row.note}</small> <span class="flags"></span>`;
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
    v.world(1.5);
    v.body(m, { size: 1.1 });
    v.frame(m, { len: 1.25, width: 3 });
    v.label(8, 8, `world X Y Z (dashed) and body x y z; angles in ${this.doc ? this.doc.angle_unit : 'degrees'}`);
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
