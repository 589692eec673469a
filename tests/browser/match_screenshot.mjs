// Takes the README's screenshot of a recorded match in the web monitor:
//   node tests/browser/match_screenshot.mjs build/bin/aibo-world \
//        build/matches/demo_2v2.jsonl docs/images/monitor_match.png 300
// (aibo-world serves the recording; the page's slider is set to the frame
// given). Needs what the browser test needs: Debian's chromium and
// playwright-core (npm ci here).
import { chromium } from 'playwright-core';
import { spawn } from 'node:child_process';

const [world, recording, out, frame] = process.argv.slice(2);
if (!frame) {
  console.error('usage: match_screenshot.mjs AIBO_WORLD RECORDING OUT.png FRAME');
  process.exit(1);
}
const server = spawn(world, ['--replay', recording, '--monitor', '0']);
const url = await new Promise((resolve, reject) => {
  server.stdout.on('data', (d) => {
    const m = /(http:\/\/[0-9.:]+\/)/.exec(String(d));
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error(`aibo-world ended (${code})`)));
});
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox'] });
try {
  const page = await browser.newPage({ viewport: { width: 1360, height: 740 } });
  await page.goto(url);
  await page.waitForFunction(() => window.__monitor && window.__monitor.replayFrames() > 0);
  await page.evaluate((n) => {
    const slider = document.getElementById('replay-slider');
    slider.value = String(n);
    slider.dispatchEvent(new Event('input'));
  }, Number(frame));
  await page.waitForTimeout(500);
  await page.screenshot({ path: out });
} finally {
  await browser.close();
  server.kill();
}
