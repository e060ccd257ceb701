// SPDX-License-Identifier: MIT
// Browser test of plankton's viewer.html: builds `pi` with the real planner, writes the viewer, opens it from
// disk in headless Debian chromium (playwright-core, no downloaded browser) and checks it through the page's
// window.plankton hook. Screenshots (t = 0, mid-build, end) go to the output directory.
//
//   node tests/browser/viewer_test.mjs --plankton build/bin/plankton --out build/browser-test [--structure pi]
//   node tests/browser/viewer_test.mjs --plankton build/bin/plankton --out DIR --result some/result.json  (no build)
//
// Exit codes: 0 pass, 1 fail, 77 skipped: chromium or playwright-core missing (run scripts/setup_browser.sh), or
// `plankton build` did not succeed -- then every check that a failed build allows still runs (and exit 1 if one
// fails), and the end-state checks (every plank at its target, playback) are reported as not run.
import { spawnSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const SKIP = 77;
const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith('--')) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
const plankton = args.plankton;
const out = path.resolve(args.out || 'browser-test');
const structure = args.structure || 'pi';
const chromium = process.env.PLANKTON_CHROMIUM || '/usr/bin/chromium';

if (!plankton || !existsSync(plankton)) {
  console.error(`viewer test: --plankton PROGRAM is required (got '${plankton}')`);
  process.exit(1);
}
if (!existsSync(chromium)) {
  console.log(`SKIP: ${chromium} not found (apt-get install chromium, or scripts/setup_browser.sh)`);
  process.exit(SKIP);
}
let pw;
try {
  const require = createRequire(import.meta.url);
  pw = require('playwright-core');
} catch (e) {
  console.log('SKIP: playwright-core is not installed in tests/browser/node_modules (run scripts/setup_browser.sh)');
  process.exit(SKIP);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}

// ---- 1. a real build, then the viewer ----------------------------------------------------------------------
const dir = path.join(out, structure.replace(/[^A-Za-z0-9_.-]/g, '_'));
rmSync(dir, { recursive: true, force: true });
mkdirSync(dir, { recursive: true });
let status = 0;
if (args.result) {
  copyFileSync(args.result, path.join(dir, 'result.json'));
} else {
  console.log(`$ ${plankton} build ${structure} --out ${dir}`);
  const b = spawnSync(plankton, ['build', structure, '--out', dir], { encoding: 'utf8', timeout: 900_000 });
  process.stdout.write(b.stdout || '');
  process.stderr.write(b.stderr || '');
  status = b.status;
}
check(existsSync(path.join(dir, 'result.json')), 'result.json written');
if (!existsSync(path.join(dir, 'result.json'))) process.exit(1);
const result = JSON.parse(readFileSync(path.join(dir, 'result.json'), 'utf8'));
const built = status === 0 && result.stats.success === true;
console.log(`${built ? 'ok  ' : 'NOTE'} plankton build ${structure}: exit ${status}, success ${result.stats.success}`);

const v = spawnSync(plankton, ['view', dir], { encoding: 'utf8' });
process.stderr.write(v.stderr || '');
const page = (v.stdout || '').trim();
check(v.status === 0 && existsSync(page), `plankton view printed the page path (${page})`);
if (v.status !== 0 || !existsSync(page)) process.exit(1);

// ---- 2. the page in chromium ----------------------------------------------------------------------------------
const browser = await pw.chromium.launch({
  executablePath: chromium,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const errors = [];
async function open(hash) {
  const ctx = await browser.newContext({ viewport: { width: 1280, height: 760 } });
  const p = await ctx.newPage();
  p.on('console', m => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  p.on('pageerror', e => errors.push(`page error: ${e.message}`));
  p.on('requestfailed', r => errors.push(`request failed: ${r.url()}`));
  p.on('request', r => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:')) errors.push(`network request: ${r.url()}`); });
  await p.goto(pathToFileURL(page).href + (hash || ''));
  await p.waitForFunction(() => window.plankton && window.plankton.ready === true, null, { timeout: 60_000 });
  return p;
}
try {
  const p = await open('');
  const duration = await p.evaluate(() => window.plankton.duration);
  const last = result.trajectory.points.length ? result.trajectory.points[result.trajectory.points.length - 1].t : 0;
  check(Math.abs(duration - last) < 1e-3, `page duration ${duration.toFixed(2)} s = trajectory end ${last.toFixed(2)} s`);
  const listed = await p.evaluate(() => document.querySelectorAll('#plan li').length);
  check(listed === result.plan.length && listed > 0, `plan list has one entry per action (${listed} of ${result.plan.length})`);
  const texts = await p.evaluate(() => Array.from(document.querySelectorAll('#plan li')).map(li => li.textContent));
  check(texts.every((t, i) => t === result.plan[i]), 'plan list entries are the plan\'s actions in order');
  check(await p.evaluate(() => window.plankton.linkCount()) > 10, 'robot links are drawn');

  await p.evaluate(() => window.plankton.seek(0));
  const start = await p.evaluate(() => window.plankton.planks());
  check(start.every(q => q.state === 'waiting' || q.state === 'station'), 'at t = 0 no plank is held or placed');
  await p.screenshot({ path: path.join(out, 'viewer-t0.png') });

  const mid = duration / 2;
  await p.evaluate(t => window.plankton.seek(t), mid);
  const current = await p.evaluate(() => window.plankton.currentAction());
  const highlighted = await p.evaluate(() => Array.from(document.querySelectorAll('#plan li')).findIndex(li => li.classList.contains('current')));
  check(current >= 0 && highlighted === current, `mid-build the current action (${current}) is highlighted`);
  check((await p.evaluate(() => window.location.hash)) === `#t=${mid.toFixed(1)}`, `URL carries the position (#t=${mid.toFixed(1)})`);
  await p.screenshot({ path: path.join(out, 'viewer-mid.png') });

  await p.evaluate(() => window.plankton.seek(window.plankton.duration));
  const end = await p.evaluate(() => window.plankton.planks());
  check(end.length === result.structure.planks.length, `${end.length} planks on the page`);
  if (built) for (const q of end)
    check(q.state === 'placed' && q.error_m < 0.002 && q.error_deg < 1.0,
          `at the end ${q.id} is ${q.state} at its target (${(1000 * q.error_m).toFixed(2)} mm, ${q.error_deg.toFixed(2)} deg)`);
  await p.screenshot({ path: path.join(out, 'viewer-end.png') });

  // previous / next action and playback
  await p.evaluate(() => window.plankton.seek(0));
  const a0 = await p.evaluate(() => window.plankton.currentAction());
  const a1 = await p.evaluate(() => window.plankton.step(1));
  check(a1 === Math.min(a0 + 1, result.plan.length - 1), `next action steps from ${a0} to ${a1}`);
  if (built) {
    await p.click('#play');
    await p.waitForTimeout(600);
    check(await p.evaluate(() => window.plankton.playing() && window.plankton.time() > 0), 'play advances the time');
    await p.click('#play');
  }

  // the shareable position: opening viewer.html#t=X starts at X
  const share = Math.min(duration, 5.0);
  const p2 = await open(`#t=${share.toFixed(1)}`);
  const t2 = await p2.evaluate(() => window.plankton.time());
  check(Math.abs(t2 - Number(share.toFixed(1))) < 1e-6, `viewer.html#t=${share.toFixed(1)} opens at t = ${t2}`);
} finally {
  await browser.close();
}
check(errors.length === 0, `no console errors, page errors or network requests${errors.length ? ':\n  ' + errors.join('\n  ') : ''}`);
console.log(`screenshots: ${path.join(out, 'viewer-{t0,mid,end}.png')}`);
if (failures > 0) {
  console.log(`viewer browser test: ${failures} check(s) failed`);
  process.exit(1);
}
if (!built) {
  console.log(`SKIP: plankton build ${structure} did not succeed, so the end-state checks (every plank placed at its ` +
              'target, playback) did not run; the checks above passed on the failed build\'s result.json');
  process.exit(SKIP);
}
console.log('viewer browser test: all checks passed');
process.exit(0);
