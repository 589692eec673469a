// Takes the README's screenshot of a live match in the web monitor, a robot
// clicked so that its camera panel shows:
//   node tests/browser/live_screenshot.mjs build docs/images/monitor_live.png
// Starts aibo-world (real time, with the monitor) and two Chaser robots from
// the build folder given, clicks the first robot, waits for its camera, saves
// the page. Needs Debian's chromium and playwright-core (npm ci here).
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';

import { worldPorts } from './common.mjs';

const [build, out] = process.argv.slice(2);
if (!out) {
  console.error('usage: live_screenshot.mjs BUILD_DIR OUT.png');
  process.exit(1);
}
const bin = `${build}/bin`;
const chaser = `${build}/sample_robots/Chaser/MS`;
const world = spawn(`${bin}/aibo-world`, ['--port', '0', '--monitor', '0', '--wait-for', '2',
  '--duration', '60', '--realtime', '--place', 'red1=-600,-200,20', '--place', 'blue1=900,300,200']);
const ports = await worldPorts(world);
const robots = ['red1', 'blue1'].map((name) => spawn(`${bin}/aibo-robot`, [chaser, '--world',
  `127.0.0.1:${ports.worldPort}`, '--name', name, '--team', name.slice(0, -1), '--realtime']));
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 760 } });
  await page.goto(ports.monitorUrl);
  await page.waitForTimeout(4000);
  const onScreen = await page.evaluate(() => window.__monitor.robotsOnScreen());
  if (onScreen.length) await page.mouse.click(onScreen[0].x, onScreen[0].y);
  await page.waitForTimeout(3000);
  await page.screenshot({ path: out });
} finally {
  await browser.close();
  for (const r of robots) r.kill();
  world.kill();
}
