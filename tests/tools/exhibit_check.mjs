// Opens an exhibition package's index.html from disk (file://) in headless Chromium, waits for
// the viewer to show the model, saves a screenshot, clicks the first hotspot (a second
// screenshot, *_hotspot.png) and prints
// "loaded=... nodes=N hotspots=N info=... network=N" and "labels=A|B|...".
// Usage: node exhibit_check.mjs PACKAGE_DIR SCREENSHOT.png [CHROMIUM]
// Run from the build tree's test-tools-npm folder, beside its node_modules.
import { chromium } from 'playwright-core';
import path from 'node:path';

const [dir, screenshot, executable = '/usr/bin/chromium'] = process.argv.slice(2);
if (!dir || !screenshot) {
  console.error('usage: node exhibit_check.mjs PACKAGE_DIR SCREENSHOT.png [CHROMIUM]');
  process.exit(2);
}

// No network on the machines that run this, and none needed: the package must work offline.
// WebGL comes from SwiftShader (software), as there is no GPU.
const browser = await chromium.launch({
  executablePath: executable,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync'],
});
let status = 1;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const problems = [];
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  let network = 0;  // requests that leave the disk
  await page.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:'))
      return route.continue();
    ++network;
    problems.push(`network request: ${url}`);
    return route.abort();
  });
  await page.goto('file://' + path.resolve(dir, 'index.html'));
  await page.waitForSelector('body[data-model-loaded="true"], body[data-model-error]',
                             { timeout: 90000 });
  const body = await page.evaluate(() => ({ ...document.body.dataset }));
  const labels = await page.$$eval('.hotspot', (els) => els.map((e) => e.textContent));
  await page.screenshot({ path: screenshot });
  let info = '';
  if (labels.length > 0) {
    await page.click('.hotspot');
    await page.waitForSelector('#info:not([hidden]) h2', { timeout: 10000 });
    info = await page.textContent('#info h2');
    await page.waitForTimeout(500);  // let the camera settle on the new target
    await page.screenshot({ path: screenshot.replace(/\.png$/, '_hotspot.png') });
  }
  console.log(`loaded=${body.modelLoaded ?? 'false'} nodes=${body.nodeCount ?? 0} ` +
              `hotspots=${body.hotspots ?? 0} info=${info} network=${network}`);
  console.log(`labels=${labels.join('|')}`);
  if (body.modelError) console.log(`error=${body.modelError}`);
  for (const p of problems) console.log(p);
  status = body.modelLoaded === 'true' && problems.length === 0 ? 0 : 1;
} catch (e) {
  console.log(`failed: ${e.message}`);
} finally {
  await browser.close();
}
process.exit(status);
