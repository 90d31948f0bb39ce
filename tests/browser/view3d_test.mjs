// The pages of `agpush show --out X.html` in Debian's chromium, headless with
// SwiftShader's WebGL (no GPU), driven by playwright-core (package-lock.json
// here). For a sample's page and a sheet's, it checks what a person would
// see: no console errors, the cloud drawn on the canvas (its height ramp is
// blue), a different picture at another time, and the time in the address
// (#t=): read at load, followed on hashchange, written by the slider.
//
// Usage: node view3d_test.mjs CHROMIUM SAMPLE.html SHEET.html  (view3d_test.sh)
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [executablePath, ...pages] = process.argv.slice(2);
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'agpush-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath,
  headless: true,
  viewport: { width: 1000, height: 700 },
  args: ['--enable-unsafe-swiftshader', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--no-first-run'],
});

// In the page: the canvas read back (preserveDrawingBuffer keeps it), kept as
// window.previous for the next call, with the pixels that are not the white
// background, the blue ones of the height ramp (b > r + 30, b > g), and how
// many differ from the previous read.
function readCanvas(selector) {
  const canvas = document.querySelector(selector);
  const copy = document.createElement('canvas');
  copy.width = canvas.width;
  copy.height = canvas.height;
  const context2d = copy.getContext('2d');
  context2d.drawImage(canvas, 0, 0);
  const rgba = context2d.getImageData(0, 0, copy.width, copy.height).data;
  let drawn = 0, blue = 0, changed = 0;
  for (let i = 0; i < rgba.length; i += 4) {
    const [r, g, b] = [rgba[i], rgba[i + 1], rgba[i + 2]];
    drawn += r !== 255 || g !== 255 || b !== 255;
    blue += b > r + 30 && b > g;
    const before = window.previous;
    if (before) changed += r !== before[i] || g !== before[i + 1] || b !== before[i + 2];
  }
  window.previous = rgba;
  return { width: copy.width, height: copy.height, drawn, blue, changed };
}

const rendered = (page) => page.evaluate(() => Number(document.body.dataset.rendered || 0));
async function afterRender(page, before, action) {
  await action();
  await page.waitForFunction((n) => Number(document.body.dataset.rendered || 0) > n, before,
                             { polling: 50, timeout: 15000 });
}

async function check(file) {
  const name = path.basename(file);
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));

  await afterRender(page, 0, () => page.goto(`file://${file}#t=0`));
  const selector = (await page.$('#sheet-canvas')) ? '#sheet-canvas' : '#view canvas';
  assert.equal(await page.inputValue('#time'), '0', `${name}: #t=0 read at load`);
  const start = await page.evaluate(readCanvas, selector);
  assert.ok(start.width > 100 && start.height > 100, `${name}: canvas ${start.width} x ${start.height}`);
  assert.ok(start.drawn > 2000, `${name}: ${start.drawn} drawn pixels at t = 0`);
  assert.ok(start.blue > 100, `${name}: ${start.blue} pixels of the height ramp at t = 0`);

  const end = Number(await page.$eval('#time', (e) => e.max));
  assert.ok(end > 0.2, `${name}: the poses end at ${end} s`);
  await afterRender(page, await rendered(page), () => page.evaluate(() => { location.hash = '#t=99'; }));
  assert.equal(Number(await page.inputValue('#time')), end, `${name}: #t=99 is the end, ${end} s`);
  const last = await page.evaluate(readCanvas, selector);
  assert.ok(last.changed > 200, `${name}: ${last.changed} pixels differ between t = 0 and the end`);

  await afterRender(page, await rendered(page), () => page.fill('#time', '0.25'));
  assert.equal(await page.evaluate(() => location.hash), '#t=0.250', `${name}: the slider writes #t=`);
  assert.ok((await page.evaluate(readCanvas, selector)).changed > 0, `${name}: t = 0.25 is another picture`);
  assert.deepEqual(errors, [], `${name}: console errors`);
  await page.close();
  console.log(`${name}: ok (${start.width} x ${start.height}, ${start.drawn} drawn, ${start.blue} ramp, ` +
              `${last.changed} changed from t = 0 to ${end} s)`);
}

try {
  for (const file of pages) await check(file);
  console.log(`${pages.length} passed, 0 failed`);
} finally {
  await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
