// The monitor's CPU tables in a real browser: starts aibo-world (real time, with the monitor)
// and one SlowEye robot run with --cpu ers210, loads the page in headless Chromium (Debian's,
// driven by playwright-core), waits until the page's table for the robot shows SlowEye's
// skipped images, selects the robot (its camera shows beside the field), pauses the world from
// the page, and checks that every cell of the table is what /state's report says; a robot
// without --cpu (a Crawl beside it) has no table. Saves a screenshot.
//
// usage: node cpu.spec.mjs --bin BUILD/bin --ms BUILD/sample_robots [--screenshot FILE.png]
// Exit 0: passed; 1: failed; 77: skipped (no chromium or no node_modules), for CTest.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';

import { CHROMIUM, SKIP, chromiumOrSkip, fail, option, waitFor, worldPorts } from './common.mjs';

// The page's cells for one object of the report, as monitor.js writes them.
function expectedCells(o) {
  return [o.object, String(o.handlers), o.cpu_percent.toFixed(1) + '%',
          (o.p50_us / 1000).toFixed(1), (o.p90_us / 1000).toFixed(1),
          (o.p99_us / 1000).toFixed(1), String(o.images_skipped), String(o.effector_underruns)];
}

async function main() {
  const chromium = await chromiumOrSkip();
  if (!chromium) return SKIP;
  const bin = option('--bin', null);
  const samples = option('--ms', null);
  if (!bin || !fs.existsSync(path.join(bin, 'aibo-world'))) fail(`no aibo-world in ${bin}`);
  if (!samples || !fs.existsSync(path.join(samples, 'SlowEye', 'MS'))) {
    fail(`no SlowEye tree in ${samples}`);
  }
  const screenshot = option('--screenshot', null);

  const world = spawn(path.join(bin, 'aibo-world'),
                      ['--port', '0', '--monitor', '0', '--realtime', '--wait-for', '2',
                       '--duration', '60', '--place', 'slow=-900,-300,30',
                       '--place', 'plain=900,300,200'],
                      { stdio: ['ignore', 'pipe', 'ignore'] });
  const robots = [];
  let browser = null;
  try {
    const { worldPort, monitorUrl } = await worldPorts(world);
    const robot = (name, tree, extra) => spawn(path.join(bin, 'aibo-robot'),
      [path.join(samples, tree, 'MS'), '--world', `127.0.0.1:${worldPort}`, '--name', name,
       '--realtime', '--duration', '60', ...extra], { stdio: 'ignore' });
    robots.push(robot('slow', 'SlowEye', ['--cpu', 'ers210']));
    robots.push(robot('plain', 'Crawl', ['--team', 'blue']));

    browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: ['--no-sandbox', '--no-proxy-server'],
    });
    const page = await browser.newPage({ viewport: { width: 1360, height: 900 } });
    page.on('pageerror', (e) => console.log('page error:', e.message));
    await page.goto(monitorUrl);
    await page.waitForFunction(() => window.__monitor && window.__monitor.framesReceived() > 0);

    // A table for the robot with --cpu, its SlowEye row with images skipped, within 20 s.
    await page.waitForFunction(() => {
      const snap = window.__monitor.snapshot();
      const slow = snap && snap.robots.find((r) => r.name === 'slow');
      const rows = slow && window.__monitor.cpuTables()[String(slow.id)];
      const eye = rows && rows.find((cells) => cells[0] === 'slowEye');
      return eye && Number(eye[6]) > 0;
    }, null, { timeout: 20000 });

    // Select the slow robot, so that the panel beside shows its camera too (the screenshot).
    const onScreen = await page.evaluate(() => window.__monitor.robotsOnScreen());
    const mine = onScreen.find((r) => r.name === 'slow');
    if (!mine) fail('the slow robot is not drawn');
    await page.mouse.click(mine.x, mine.y);
    await page.waitForFunction(() => !document.getElementById('camera-image').hidden &&
                                     document.getElementById('camera-image').naturalWidth > 0,
                               null, { timeout: 20000 });

    // Pause from the page; the report then holds still and the table must match /state.
    await page.click('#pause');
    await page.waitForFunction(() => window.__monitor.snapshot().paused);
    const state = await (await fetch(monitorUrl + 'state')).json();
    const slow = state.robots.find((r) => r.name === 'slow');
    const plain = state.robots.find((r) => r.name === 'plain');
    if (!slow || !slow.cpu) fail(`/state has no CPU report for slow: ${JSON.stringify(slow)}`);
    if (!plain || plain.cpu) fail('the robot without --cpu has a report in /state');
    const want = slow.cpu.objects.map(expectedCells);
    const shown = await waitFor(
      () => page.evaluate(() => window.__monitor.cpuTables()),
      (tables) => JSON.stringify(tables[String(slow.id)]) === JSON.stringify(want));
    if (!shown) {
      const now = await page.evaluate(() => window.__monitor.cpuTables());
      fail(`page shows ${JSON.stringify(now)}, /state says ${JSON.stringify(want)}`);
    }
    if (String(plain.id) in shown) fail('the page shows a table for the robot without --cpu');
    const names = want.map((cells) => cells[0]);
    if (!names.includes('slowEye') || !names.includes('slowMove')) {
      fail(`the table's objects are ${names}, not SlowEye's tree`);
    }
    const caption = await page.textContent(`table.cpu[data-robot="${slow.id}"] caption`);
    if (!caption.includes('--cpu ers210')) fail(`caption: ${caption}`);
    console.log(`cpu table: ${JSON.stringify(want)}`);

    if (screenshot) {
      fs.mkdirSync(path.dirname(path.resolve(screenshot)), { recursive: true });
      await page.screenshot({ path: screenshot, fullPage: true });
      console.log(`screenshot: ${screenshot}`);
    }
    console.log('PASS');
    return 0;
  } finally {
    if (browser) await browser.close();
    for (const r of robots) r.kill();
    world.kill();
  }
}

main().then((code) => process.exit(code), (e) => {
  console.error('FAIL:', e.message);
  process.exit(1);
});
