// End-to-end tests of `versor serve` in headless Chromium (Debian's /usr/bin/chromium), driven
// by playwright-core. Expected values come from the `versor` command itself (VERSOR_BIN), so
// the page is checked against the CLI, not against numbers copied here.
//
//   VERSOR_URL=http://127.0.0.1:PORT/ VERSOR_BIN=target/release/versor OUT=dir node run.mjs
import { chromium } from 'playwright-core';
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import assert from 'node:assert/strict';

const URL_ = process.env.VERSOR_URL;
const BIN = process.env.VERSOR_BIN;
const OUT = process.env.OUT || 'browser-out';
if (!URL_ || !BIN) {
  console.error('set VERSOR_URL and VERSOR_BIN');
  process.exit(2);
}
mkdirSync(OUT, { recursive: true });

/** `versor show --json ...` parsed. */
function cliShow(rep, values, degrees) {
  const args = ['show', rep, ...values.map((v) => ` ${v}`), '--json'];
  if (degrees) args.push('--degrees');
  return JSON.parse(execFileSync(BIN, args, { encoding: 'utf8' }));
}

/** The one-line message `versor ARGS` prints on standard error (with `input` on stdin). */
function cliError(args, input = '') {
  const r = spawnSync(BIN, args, { input, encoding: 'utf8' });
  assert.notEqual(r.status, 0, `versor ${args.join(' ')} should fail`);
  return r.stderr.trim();
}

function flatten(v, out = []) {
  if (typeof v === 'number') out.push(v);
  else if (Array.isArray(v)) v.forEach((x) => flatten(x, out));
  else if (v && typeof v === 'object') Object.values(v).forEach((x) => flatten(x, out));
  return out;
}

const numbers = (s) => s.trim().split(/[\s,]+/).filter(Boolean).map(Number);

function close(got, want, what, tol = 1e-8) {
  assert.equal(got.length, want.length, `${what}: ${got} vs ${want}`);
  got.forEach((g, i) => assert.ok(Math.abs(g - want[i]) <= tol, `${what}[${i}]: page ${g}, CLI ${want[i]}`));
}

/** The converter's rows as { id: numbers }. */
async function rows(page) {
  return page.$$eval('#conv-table tr', (trs) => Object.fromEntries(trs.map((tr) => [tr.dataset.row, tr.querySelector('input').value])));
}

/** Every row of the page against the CLI document `doc`. */
function checkAll(found, doc, skip = null) {
  let n = 0;
  for (const [key, value] of Object.entries(doc)) {
    if (key === 'input' || key === 'angle_unit') continue;
    if (Array.isArray(value) && value.every((v) => typeof v === 'object' && !Array.isArray(v))) {
      value.forEach((item) => {
        const id = `${key}:${Object.values(item).find((v) => typeof v === 'string')}`;
        if (id !== skip) { close(numbers(found[id]), flatten(item), id, 1e-8 * 180); n++; }
      });
    } else if (key !== skip) {
      close(numbers(found[key]), flatten(value), key, 1e-8 * 180);
      n++;
    }
  }
  return n;
}

async function slide(page, id, value) {
  await page.$eval(id, (el, v) => {
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, value);
}

const tests = [];
const test = (name, f) => tests.push({ name, f });

test('converter: typing a rotation updates every other representation', async (page) => {
  await page.goto(URL_);
  await page.waitForSelector('body[data-ready="1"]');
  await page.selectOption('#conv-rep', 'euler:ZYX');
  await page.check('#conv-degrees');
  await page.fill('#conv-values', '40 -25 70');
  const doc = cliShow('euler:ZYX', ['40', '-25', '70'], true);
  await page.waitForFunction(() => location.search.includes('values=40,-25,70'));
  const n = checkAll(await rows(page), doc);
  assert.ok(n >= 28, `only ${n} rows checked`);
  assert.ok(new URL(page.url()).search.includes('rep=euler:ZYX&values=40,-25,70&degrees=1'), page.url());
  // Typing into another row: the quaternion row drives the rest.
  await page.fill('tr[data-row="quat"] input', '0.5 0.5 0.5 0.5');
  const doc2 = cliShow('quat', ['0.5', '0.5', '0.5', '0.5'], true);
  await page.waitForFunction(() => document.querySelector('#conv-rep').value === 'quat');
  await page.waitForFunction((v) => document.querySelector('tr[data-row="rotvec"] input').value.startsWith(v), String(Math.round(doc2.rotvec[0])));
  checkAll(await rows(page), doc2, 'quat');
  await page.screenshot({ path: join(OUT, 'converter.png') });
});

test('converter: the degrees toggle rewrites every angle; copy buttons copy full precision', async (page) => {
  await page.goto(`${URL_}?rep=euler:ZYX&values=30,20,10&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  const deg = cliShow('euler:ZYX', ['30', '20', '10'], true);
  await page.uncheck('#conv-degrees');
  await page.waitForFunction(() => !location.search.includes('degrees'));
  checkAll(await rows(page), cliShow('quat', deg.quat.map(String), false));
  close(numbers(await page.inputValue('#conv-values')), [30, 20, 10].map((a) => (a * Math.PI) / 180), 'top field in radians', 1e-8);
  await page.click('tr[data-row="quat"] button');
  close(numbers(await page.evaluate(() => navigator.clipboard.readText())), deg.quat, 'copied quat', 0);
  await page.click('tr[data-row="matrix"] button');
  close(numbers(await page.evaluate(() => navigator.clipboard.readText())), flatten(deg.matrix), 'copied matrix', 0);
});

test('converter: gimbal lock is marked where it occurs', async (page) => {
  await page.goto(`${URL_}?rep=euler:ZYX&values=10,90,0&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  const doc = cliShow('euler:ZYX', ['10', '90', '0'], true);
  const locked = doc.euler.filter((e) => e.gimbal_lock).map((e) => `euler:${e.sequence}`);
  assert.ok(locked.length > 0);
  const marked = await page.$$eval('#conv-table tr', (trs) => trs.filter((tr) => tr.querySelector('.badge')?.textContent === 'gimbal lock').map((tr) => tr.dataset.row));
  assert.deepEqual(marked.sort(), locked.sort());
});

test('shared URL opens the converter already converted', async (page) => {
  await page.goto(`${URL_}?rep=euler:ZYX&values=30,20,10&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  assert.equal(await page.inputValue('#conv-rep'), 'euler:ZYX');
  assert.ok(await page.isChecked('#conv-degrees'));
  checkAll(await rows(page), cliShow('euler:ZYX', ['30', '20', '10'], true));
  // Radians too.
  await page.goto(`${URL_}?rep=rotvec&values=0.1,-0.2,0.3`);
  await page.waitForSelector('body[data-ready="1"]');
  assert.ok(!(await page.isChecked('#conv-degrees')));
  checkAll(await rows(page), cliShow('rotvec', ['0.1', '-0.2', '0.3'], false));
});

test('converter: each bad input shows the CLI message beside its field, others keep their values', async (page) => {
  await page.goto(`${URL_}?rep=euler:ZYX&values=30,20,10&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  const cases = [
    { field: '#conv-values', text: '1 2', args: ['show', 'euler:ZYX', '1', '2'] },
    { field: '#conv-values', text: '1 x 2', args: ['show', 'euler:ZYX', '1', 'x', '2'] },
    { field: '#conv-values', text: '1 nan 2', args: ['show', 'euler:ZYX', '1', 'nan', '2'] },
    { row: 'quat', text: '0 0 0 0', args: ['show', 'quat', '0', '0', '0', '0'] },
    { row: 'matrix', text: '1 0 0 0 1 0 0 0 2', args: ['show', 'matrix', '1', '0', '0', '0', '1', '0', '0', '0', '2'] },
    { row: 'matrix', text: '-1 0 0 0 1 0 0 0 1', args: ['show', 'matrix', ' -1', '0', '0', '0', '1', '0', '0', '0', '1'] },
    { row: 'axis_angle', text: '0 0 0 1', args: ['show', 'axis-angle', '0', '0', '0', '1'] },
    { row: 'rotvec', text: '1 2 3 4', args: ['show', 'rotvec', '1', '2', '3', '4'] },
  ];
  for (const c of cases) {
    const before = await rows(page);
    const want = cliError(c.args);
    const input = c.field ?? `tr[data-row="${c.row}"] input`;
    const error = c.field ? '#conv-error' : `tr[data-row="${c.row}"] .error`;
    await page.fill(input, c.text);
    await page.waitForFunction(([sel, w]) => document.querySelector(sel).textContent === w, [error, want]);
    const after = await rows(page);
    for (const [id, v] of Object.entries(before)) {
      if (id !== c.row) assert.equal(after[id], v, `${c.text}: row ${id} changed`);
    }
    if (c.row) {
      await page.fill(input, before[c.row]);
      await page.waitForFunction((sel) => document.querySelector(sel).textContent === '', error);
    }
  }
  await page.fill('tr[data-row="matrix"] input', '1 0 0 0 1 0 0 0 2');
  await page.waitForSelector('tr[data-row="matrix"] input.invalid');
  await page.screenshot({ path: join(OUT, 'converter-error.png') });
  // An unknown representation in a shared link.
  await page.goto(`${URL_}?rep=nope&values=1,2,3`);
  await page.waitForSelector('body[data-ready="1"]');
  assert.equal(await page.textContent('#conv-error'), cliError(['show', 'nope', '1', '2', '3']));
  // And an Euler sequence the CLI refuses.
  await page.goto(`${URL_}?lab=euler&seq=ZZX&angles=1,2,3`);
  await page.waitForSelector('body[data-ready="1"]');
  await page.waitForFunction(() => document.querySelector('#euler-error').textContent !== '');
  assert.equal(await page.textContent('#euler-error'), `${cliError(['show', 'euler:ZZX', '1', '2', '3'])} (showing ZYX)`);
});

test('euler lab: the middle slider at lock marks the indicator and the two merged sliders', async (page) => {
  await page.goto(`${URL_}?lab=euler&seq=ZYX&angles=30,20,10`);
  await page.waitForSelector('body[data-ready="1"]');
  assert.equal(await page.getAttribute('#euler-lock', 'data-near'), '0');
  await page.screenshot({ path: join(OUT, 'euler.png') });
  for (const [seq, mid] of [['ZYX', 89], ['ZYX', -90], ['xyz', 88], ['ZXZ', 3], ['zxz', 178]]) {
    await page.selectOption('#euler-seq', seq);
    await slide(page, '#euler-a1', mid);
    await page.waitForSelector('#euler-lock[data-near="1"]');
    assert.match(await page.textContent('#euler-lock'), /Gimbal lock near/);
    for (const i of [0, 2]) assert.ok(await page.$eval(`#euler-slider-${i}`, (e) => e.classList.contains('merged')), `${seq} slider ${i}`);
    assert.ok(!(await page.$eval('#euler-slider-1', (e) => e.classList.contains('merged'))));
    if (seq === 'ZYX' && mid === 89) await page.screenshot({ path: join(OUT, 'euler-lock.png') });
  }
  await page.selectOption('#euler-seq', 'ZYX');
  await slide(page, '#euler-a1', 45);
  await page.waitForSelector('#euler-lock[data-near="0"]');
  assert.match(await page.textContent('#euler-lock'), /Distance to gimbal lock: 45°/);
  assert.ok(new URL(page.url()).search.includes('seq=ZYX&angles=30,45,10'), page.url());
});

/** 3x3 matrices as arrays of rows: a b. */
const matmul = (a, b) => a.map((row) => [0, 1, 2].map((j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));

/** The five-step section's state: per step its axis, angle (degrees) and frame. */
async function expSteps(page) {
  return page.$$eval('#expmap-steps canvas', (cs) => cs.map((c) => ({ axis: c.dataset.axis, angle: Number(c.dataset.angle), frame: JSON.parse(c.dataset.frame) })));
}

/** The numbers of a matrix table on the page. */
const tableOf = (page, id) => page.$$eval(`${id} td`, (tds) => tds.map((td) => Number(td.textContent)));

test('euler lab: the exponential map in five steps agrees with the CLI, singular cases as stated', async (page) => {
  await page.goto(`${URL_}?lab=euler&seq=ZYX&angles=30,20,10`);
  await page.waitForSelector('body[data-ready="1"]');
  await page.waitForSelector('#expmap-step-4[data-frame]');
  assert.equal(await page.$('#euler-expmap.pending'), null, 'the placeholder is gone');
  const doc = cliShow('euler:ZYX', ['30', '20', '10'], true);
  const r = doc.rotvec;
  const steps = await expSteps(page);
  assert.deepEqual(steps.map((s) => s.axis), ['x', 'z', 'x', 'z', 'x']);
  // Each frame is the one before turned by the step's factor, the CLI's matrix of that turn.
  let frame = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
  for (const [k, s] of steps.entries()) {
    const factor = cliShow('axis-angle', [...(s.axis === 'x' ? ['1', '0', '0'] : ['0', '0', '1']), String(s.angle)], true).matrix;
    frame = matmul(factor, frame);
    close(flatten(s.frame), flatten(frame), `frame after step ${k + 1}`, 1e-9);
  }
  // The last frame is the rotation itself, and the angles are the lecture's.
  close(flatten(steps[4].frame), flatten(doc.matrix), 'product vs versor show', 1e-9);
  const theta = Math.hypot(...r);
  close([steps[2].angle], [theta], 'theta = |r|', 1e-9);
  const u = r.map((x) => x / theta);
  close([steps[0].angle, steps[1].angle], [-Math.atan2(u[2], u[1]) * 180 / Math.PI, -Math.atan2(Math.hypot(u[1], u[2]), u[0]) * 180 / Math.PI], 'alpha, beta', 1e-9);
  close([steps[3].angle, steps[4].angle], [-steps[1].angle, -steps[0].angle], 'the undo steps', 0);
  // After step 2 the axis u lies on x (the frame's first row is u).
  close(steps[1].frame[0], u, 'u after step 2', 1e-12);
  close(await tableOf(page, '#expmap-product'), flatten(doc.matrix), 'product table', 1e-6);
  close(await tableOf(page, '#expmap-rodrigues'), flatten(doc.matrix), 'Rodrigues table', 1e-6);
  assert.ok(await page.isHidden('#expmap-singular'));
  await page.locator('#euler-expmap').screenshot({ path: join(OUT, 'expmap.png') });
  // r along +x, along -x, and r = 0 (ZYX: the third angle is about x).
  for (const [angles, singular, text] of [['0,0,40', 'along_x', /r along the x axis.*α = 0\.$/], ['0,0,-40', 'along_x', /β = −180°/], ['0,0,0', 'zero', /r = 0: there is no axis/]]) {
    const a = angles.split(',');
    for (const i of [0, 1, 2]) await slide(page, `#euler-a${i}`, a[i]);
    await page.waitForSelector(`#euler-expmap[data-singular="${singular}"]`);
    await page.waitForFunction((t) => new RegExp(t).test(document.querySelector('#expmap-singular').textContent), text.source);
    const st = await expSteps(page);
    const want = cliShow('euler:ZYX', a, true);
    close(flatten(st[4].frame), flatten(want.matrix), `${angles}: product`, 1e-9);
    if (singular === 'zero') st.forEach((s) => { close([s.angle], [0], 'angle', 0); close(flatten(s.frame), [1, 0, 0, 0, 1, 0, 0, 0, 1], 'identity', 0); });
    else {
      close([st[0].angle], [0], `${angles}: alpha`, 0);
      close([st[1].angle], [Number(a[2]) < 0 ? -180 : 0], `${angles}: beta`, 1e-12);
    }
    if (angles === '0,0,-40') await page.locator('#euler-expmap').screenshot({ path: join(OUT, 'expmap-minus-x.png') });
  }
});

test('converter: axis conventions change the rotation as versor show --from-frame --to-frame does', async (page) => {
  await page.goto(`${URL_}?rep=rotvec&values=0.1,-0.2,0.3`);
  await page.waitForSelector('body[data-ready="1"]');
  await page.fill('#conv-from', 'unity');
  await page.fill('#conv-to', 'ros');
  await page.waitForFunction(() => location.search.includes('from=unity&to=ros'));
  const want = JSON.parse(execFileSync(BIN, ['show', '--from-frame', 'unity', '--to-frame', 'ros', '--json', 'rotvec', '0.1', ' -0.2', '0.3'], { encoding: 'utf8' }));
  const plain = cliShow('rotvec', ['0.1', '-0.2', '0.3'], false);
  assert.notDeepEqual(want.quat, plain.quat);
  const n = checkAll(await rows(page), want);
  assert.ok(n >= 28, `only ${n} rows checked`);
  // The 3D view's axes carry ROS's directions.
  assert.deepEqual(JSON.parse(await page.getAttribute('#conv-view', 'data-axes')), ['X F', 'Y L', 'Z U', 'x F', 'y L', 'z U']);
  await page.screenshot({ path: join(OUT, 'converter-frames.png') });
  // Typing into a row: its numbers are in the output conventions (ROS).
  await page.fill('tr[data-row="quat"] input', '0 0 0.6 0.8');
  const typed = cliShow('quat', ['0', '0', '0.6', '0.8'], false);
  await page.waitForFunction(() => document.querySelector('#conv-rep').value === 'quat');
  checkAll(await rows(page), typed, 'quat');
  // ... and the top field holds the same rotation in Unity's axes, as the CLI takes it back.
  const top = numbers(await page.inputValue('#conv-values'));
  const back = JSON.parse(execFileSync(BIN, ['show', '--from-frame', 'ros', '--to-frame', 'unity', '--json', 'quat', '0', '0', '0.6', '0.8'], { encoding: 'utf8' }));
  close(top, back.quat, 'top field in Unity axes', 1e-8);
  // A shared link keeps the conventions.
  await page.goto(`${URL_}?rep=euler:ZYX&values=30,20,10&degrees=1&from=opencv&to=opengl`);
  await page.waitForSelector('body[data-ready="1"]');
  assert.equal(await page.inputValue('#conv-from'), 'opencv');
  const cv = JSON.parse(execFileSync(BIN, ['show', '--from-frame', 'opencv', '--to-frame', 'opengl', '--json', '--degrees', 'euler:ZYX', '30', '20', '10'], { encoding: 'utf8' }));
  checkAll(await rows(page), cv);
});

test('converter: a bad axis code shows the CLI message beside the field', async (page) => {
  await page.goto(`${URL_}?rep=euler:ZYX&values=30,20,10&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  const before = await rows(page);
  for (const [from, to, bad] of [['xyz', '', '#conv-from'], ['ros', 'FFU', '#conv-to'], ['enu', 'flu', '#conv-to']]) {
    const args = ['show'];
    if (from) args.push('--from-frame', from);
    if (to) args.push('--to-frame', to);
    const want = cliError([...args, 'quat', '0', '0', '0', '1']);
    await page.fill('#conv-from', from);
    await page.fill('#conv-to', to);
    await page.waitForFunction((w) => document.querySelector('#conv-frame-error').textContent === w, want);
    assert.ok(await page.$eval(bad, (e) => e.classList.contains('invalid')), `${bad} marked`);
    assert.deepEqual(await rows(page), before, 'the rows keep their values');
  }
  await page.screenshot({ path: join(OUT, 'converter-frame-error.png') });
  await page.fill('#conv-from', '');
  await page.fill('#conv-to', '');
  await page.waitForFunction(() => document.querySelector('#conv-frame-error').textContent === '');
  assert.ok(!(await page.$eval('#conv-to', (e) => e.classList.contains('invalid'))));
});

test('converter: gibbs at a half turn, and typing into each new representation drives the others', async (page) => {
  await page.goto(`${URL_}?rep=quat&values=0,0,1,0&degrees=1`);
  await page.waitForSelector('body[data-ready="1"]');
  const half = cliShow('quat', ['0', '0', '1', '0'], true);
  assert.equal(half.gibbs, null);
  assert.equal(await page.inputValue('tr[data-row="gibbs"] input'), 'undefined (half turn)');
  const { gibbs, ...rest } = half;
  checkAll(await rows(page), rest);
  await page.locator('tr[data-row="6d_rows"]').scrollIntoViewIfNeeded();
  await page.screenshot({ path: join(OUT, 'converter-gibbs.png') });
  // Each new form typed into drives the rest, as the CLI reads that form.
  const other = cliShow('euler:ZYX', ['40', '-25', '70'], true);
  for (const [row, rep] of [['quat_wxyz', 'quat-wxyz'], ['mrp', 'mrp'], ['gibbs', 'gibbs'], ['6d', '6d'], ['6d_rows', '6d-rows']]) {
    const values = flatten(other[row]).map((x) => x.toFixed(9));
    await page.fill(`tr[data-row="${row}"] input`, values.join(' '));
    const want = cliShow(rep, values, true);
    await page.waitForFunction((r) => document.querySelector('#conv-rep').value === r, rep);
    checkAll(await rows(page), want, row);
    close(numbers(await page.inputValue('#conv-values')), values.map(Number), `${rep} top field`, 0);
  }
  // Back to the half turn through the MRP row (|p| = 1): gibbs is undefined again.
  await page.fill('tr[data-row="mrp"] input', '0 0 1');
  await page.waitForFunction(() => document.querySelector('tr[data-row="gibbs"] input').value === 'undefined (half turn)');
});

test('interpolation lab: editing a keyframe redraws the paths; bad keyframes show the CLI message', async (page) => {
  await page.goto(`${URL_}?lab=interp`);
  await page.waitForSelector('body[data-ready="1"]');
  await page.waitForSelector('#interp-sphere[data-version]');
  const v0 = Number(await page.getAttribute('#interp-sphere', 'data-version'));
  await page.screenshot({ path: join(OUT, 'interp.png') });
  const keys = '0 0 0 0\n1 90 0 0\n2 90 60 30\n3 -120 10 40';
  await page.fill('#interp-keys', keys);
  await page.waitForFunction((v) => Number(document.querySelector('#interp-sphere').dataset.version) > v, v0);
  // The path ends at the new last keyframe's body x axis, as the CLI computes it.
  const m = cliShow('euler:ZYX', ['-120', '10', '40'], true).matrix;
  const last = JSON.parse(await page.getAttribute('#interp-sphere', 'data-last-point'));
  close(last, [m[0][0], m[1][0], m[2][0]], 'path end', 1e-6);
  // Scrub and play.
  await slide(page, '#interp-time', 500);
  assert.match(await page.textContent('#interp-time-label'), /t = 1\.5/);
  await page.click('#interp-play');
  await page.waitForTimeout(300);
  await page.click('#interp-play');
  assert.notEqual(await page.inputValue('#interp-time'), '500');
  await page.screenshot({ path: join(OUT, 'interp-edited.png') });
  // Errors, as `versor interpolate` words them (keyframes as quaternions).
  await page.selectOption('#interp-rep', 'quat');
  await page.uncheck('#interp-degrees');
  const good = await page.getAttribute('#interp-sphere', 'data-version');
  for (const text of ['0 0 0 0 1\n0 0 0 1 0', '0 0 0 0 1\n1 0 0 1', '0 0 0 0 1\n1 0 0 0 0', '0 0 0 0 1\n1 0 q 0 1', '']) {
    const want = cliError(['interpolate', '--at', '0'], text);
    await page.fill('#interp-keys', text);
    await page.waitForFunction((w) => document.querySelector('#interp-error').textContent === w, want.replace('no keyframes on standard input', 'no keyframes'));
  }
  assert.equal(await page.getAttribute('#interp-sphere', 'data-version'), good, 'a bad edit must not redraw');
});

test('representation spaces: a turn past 180 degrees reappears on the other side of the shell', async (page) => {
  await page.goto(`${URL_}?rep=axis-angle&values=0,0,1,90&degrees=1&lab=spaces`);
  await page.waitForSelector('body[data-ready="1"]');
  await slide(page, '#spaces-angle', 200);
  await page.waitForFunction(() => document.querySelector('#spaces-ball-note').textContent.includes('crossed the shell'));
  assert.match(await page.textContent('#spaces-ball-note'), /\|r\| = 160°/);
  await page.screenshot({ path: join(OUT, 'spaces.png') });
});

test('3D view: dragging orbits the camera', async (page) => {
  await page.goto(URL_);
  await page.waitForSelector('body[data-ready="1"]');
  const pixels = () => page.$eval('#conv-view', (c) => c.toDataURL());
  const before = await pixels();
  const box = await page.locator('#conv-view').boundingBox();
  await page.mouse.move(box.x + 200, box.y + 200);
  await page.mouse.down();
  await page.mouse.move(box.x + 300, box.y + 240, { steps: 5 });
  await page.mouse.up();
  assert.notEqual(await pixels(), before);
});

test('the page loads nothing from outside the server', async (page) => {
  const outside = [];
  page.on('request', (r) => { if (!r.url().startsWith(URL_)) outside.push(r.url()); });
  await page.goto(URL_);
  await page.waitForSelector('body[data-ready="1"]');
  for (const lab of ['euler', 'interp', 'spaces']) await page.click(`#tabs button[data-lab="${lab}"]`);
  assert.deepEqual(outside, []);
});

/** Chromium with a fresh profile (its --user-data-dir), removed by the returned close(). */
async function launch(extra = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'versor-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 900 },
    permissions: ['clipboard-read', 'clipboard-write'],
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run', '--disable-quic'],
    ...extra,
  });
  return { context, close: async () => { await context.close(); rmSync(profile, { recursive: true, force: true }); } };
}

/** The README's pictures (DOCS_IMG=dir): each lab at 3/4 scale. */
async function docsImages(dir) {
  mkdirSync(dir, { recursive: true });
  const { context, close } = await launch({ deviceScaleFactor: 0.75, viewport: { width: 1280, height: 860 } });
  const page = await context.newPage();
  const shots = [
    ['converter', '?rep=euler:ZYX&values=30,20,10&degrees=1&from=unity&to=ros'],
    ['euler', '?lab=euler&seq=ZYX&angles=30,87,10'],
    ['expmap', '?lab=euler&seq=ZYX&angles=30,20,10', '#euler-expmap'],
    ['interp', '?lab=interp'],
    ['spaces', '?lab=spaces&rep=axis-angle&values=0.6,0,0.8,170&degrees=1'],
  ];
  for (const [name, query, part] of shots) {
    await page.goto(URL_ + query);
    await page.waitForSelector('body[data-ready="1"]');
    if (name === 'interp') await slide(page, '#interp-time', 620);
    await page.waitForTimeout(200);
    if (part) await page.locator(part).screenshot({ path: join(dir, `${name}.png`) });
    else await page.screenshot({ path: join(dir, `${name}.png`) });
  }
  await close();
}

const { context, close: closeBrowser } = await launch();
let failed = 0;
for (const t of tests) {
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const start = Date.now();
  try {
    await t.f(page);
    assert.deepEqual(errors, [], 'JavaScript errors on the page');
    console.log(`ok   ${t.name} (${Date.now() - start} ms)`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${t.name}\n     ${e.message.split('\n').join('\n     ')}`);
    await page.screenshot({ path: join(OUT, `failed-${tests.indexOf(t)}.png`) }).catch(() => {});
  }
  await page.close();
}
await closeBrowser();
if (process.env.DOCS_IMG) await docsImages(process.env.DOCS_IMG);
console.log(`${tests.length - failed} passed, ${failed} failed; screenshots in ${OUT}`);
process.exit(failed ? 1 : 0);
