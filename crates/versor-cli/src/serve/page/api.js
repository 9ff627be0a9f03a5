// The server's JSON API. Every rotation on the page comes from here.

/** GET /api/PATH?params: resolves to { ok, status, body } (body is the JSON document). */
export async function get(path, params = {}) {
  const q = new URLSearchParams(params).toString();
  return answer(await fetch(`/api/${path}${q ? '?' + q : ''}`));
}

/** POST /api/PATH with a JSON body. */
export async function post(path, doc) {
  return answer(await fetch(`/api/${path}`, {
    method: 'POST',
    headers: { 'content-type': 'application/json' },
    body: JSON.stringify(doc),
  }));
}

async function answer(res) {
  let body;
  try {
    body = await res.json();
  } catch (e) {
    body = { error: `error: request: the server answered ${res.status} without JSON` };
  }
  return { ok: res.ok, status: res.status, body };
}

/**
 * Runs only the latest of overlapping requests: `latest(f)` returns a function that calls
 * f(...args) and resolves to its answer, or to null when a newer call was made meanwhile.
 */
export function latest(f) {
  let n = 0;
  return async (...args) => {
    const mine = ++n;
    const r = await f(...args);
    return mine === n ? r : null;
  };
}

/** Numbers for display: at most 9 decimals, no trailing zeros. */
export function fmt(x) {
  if (typeof x !== 'number') return String(x);
  const s = (Math.abs(x) < 5e-10 ? 0 : x).toFixed(9).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
}

/** All the numbers inside a JSON value, depth first, in order. */
export function flatten(v, out = []) {
  if (typeof v === 'number') out.push(v);
  else if (Array.isArray(v)) v.forEach((x) => flatten(x, out));
  else if (v && typeof v === 'object') Object.values(v).forEach((x) => flatten(x, out));
  return out;
}
