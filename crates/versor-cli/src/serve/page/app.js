// The page: four labs on tabs, shared state, and the state in the URL.
import { get } from './api.js';
import { Converter } from './converter.js';
import { EulerLab } from './euler.js';
import { InterpLab } from './interp.js';
import { SpacesLab } from './spaces.js';

/** What the labs share: the converter's rotation and the interpolation lab's curves. */
export const shared = {
  rotation: null,      // the latest good `versor show --json` document
  interp: null,        // the latest good /api/interpolate answer
  listeners: [],
  set(key, value) {
    this[key] = value;
    this.listeners.forEach((f) => f(key, value));
  },
  on(f) { this.listeners.push(f); },
};

const labs = {};
let lab = 'converter';

/** Rewrites the URL from every lab's state (history.replaceState, no reload). */
export function saveUrl() {
  const p = new URLSearchParams();
  if (lab !== 'converter') p.set('lab', lab);
  for (const l of Object.values(labs)) l.toUrl(p);
  const s = p.toString().replace(/%3A/g, ':').replace(/%2C/g, ',');
  history.replaceState(null, '', s ? `?${s}` : location.pathname);
}

function show(name) {
  if (!labs[name]) name = 'converter';
  lab = name;
  document.querySelectorAll('.lab').forEach((s) => s.classList.toggle('active', s.id === `lab-${name}`));
  document.querySelectorAll('#tabs button').forEach((b) => b.classList.toggle('active', b.dataset.lab === name));
  labs[name].shown?.();
  saveUrl();
}

async function main() {
  const meta = await get('meta');
  if (!meta.ok) {
    document.getElementById('status').textContent = meta.body.error;
    return;
  }
  const params = new URLSearchParams(location.search);
  labs.converter = new Converter(meta.body, shared, saveUrl);
  labs.euler = new EulerLab(meta.body, shared, saveUrl);
  labs.interp = new InterpLab(meta.body, shared, saveUrl);
  labs.spaces = new SpacesLab(meta.body, shared, saveUrl);
  document.querySelectorAll('#tabs button').forEach((b) => b.addEventListener('click', () => show(b.dataset.lab)));
  await Promise.all(Object.values(labs).map((l) => l.start(params)));
  show(params.get('lab') || 'converter');
  document.body.dataset.ready = '1';
}

main().catch((e) => {
  document.getElementById('status').textContent = `page error: ${e.message}`;
});
