// The web monitor in a real browser: starts aibo-monitor-demo (paused, so the world holds
// still) on a free port, loads the page in headless Chromium (Debian's, driven by
// playwright-core), checks that every robot is drawn where the world's /state has it (its
// team colour at that spot on the canvas), drags a robot and the ball with the mouse and
// checks that /state shows them moved there, selects a robot, resumes and pauses the world,
// saves a screenshot; then replays the recording the demo made and checks that the page
// shows its first and last frames.
//
// usage: node monitor.spec.mjs --demo PATH/aibo-monitor-demo [--screenshot FILE.png]
// Exit 0: passed; 1: failed; 77: skipped (no chromium or no node_modules), for CTest.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import { CHROMIUM, SKIP, chromiumOrSkip, fail, option, waitFor } from './common.mjs';

// Within a few pixels: the canvas draws about 5 mm per pixel.
const PLACE_TOLERANCE_MM = 30;
const CAMERA_FIXTURE = new URL('../../docs/images/camera_robot_view.png', import.meta.url);
const TEAM_RGB = { red: [0xe5, 0x39, 0x35], blue: [0x1e, 0x88, 0xe5] };

async function main() {
  const chromium = await chromiumOrSkip();
  if (!chromium) return SKIP;
  const demoPath = option('--demo', null);
  if (!demoPath || !fs.existsSync(demoPath)) fail(`no aibo-monitor-demo at ${demoPath}`);
  const screenshot = option('--screenshot', null);

  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'aibo-monitor-'));
  const recording = path.join(tmp, 'match.jsonl');
  // Robot 2's camera image: any PNG will do (the demo has no robot to ask).
  const cameraDir = path.join(tmp, 'camera');
  fs.mkdirSync(cameraDir);
  fs.copyFileSync(CAMERA_FIXTURE, path.join(cameraDir, '2.png'));
  let demo = spawn(demoPath, ['--port', '0', '--paused', '--seed', '1', '--record', recording,
                              '--camera-dir', cameraDir], {
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  let browser = null;
  try {
    let base = await served(demo);
    const state = async () => (await fetch(base + 'state')).json();

    browser = await chromium.launch({
      executablePath: CHROMIUM,
      headless: true,
      // Root in a container has no sandbox; the page is local, never through a proxy.
      args: ['--no-sandbox', '--no-proxy-server'],
    });
    const page = await browser.newPage({ viewport: { width: 1360, height: 740 } });
    page.on('pageerror', (e) => console.log('page error:', e.message));
    await page.goto(base);
    await page.waitForFunction(() => window.__monitor && window.__monitor.framesReceived() > 0);

    // Every robot where the world has it, drawn in its team's colour.
    const world = await state();
    const shown = await page.evaluate(() => window.__monitor.robotsOnScreen());
    if (world.robots.length === 0) fail('the demo world has no robots');
    if (shown.length !== world.robots.length) {
      fail(`page shows ${shown.length} robots, the world has ${world.robots.length}`);
    }
    for (const robot of world.robots) {
      const s = shown.find((r) => r.id === robot.id);
      if (!s) fail(`robot ${robot.id} is not on the page`);
      if (Math.abs(s.wx - robot.x) > 1 || Math.abs(s.wy - robot.y) > 1) {
        fail(`robot ${robot.id} is at (${s.wx}, ${s.wy}) on the page, (${robot.x}, ${robot.y})` +
             ' in the world');
      }
      // A point on the body behind its centre (the arrow covers the centre itself).
      const rx = robot.x - Math.cos(robot.heading) * robot.length / 4;
      const ry = robot.y - Math.sin(robot.heading) * robot.length / 4;
      const rgb = await page.evaluate(([x, y]) => {
        const p = window.__monitor.clientFromWorld(x, y);
        return window.__monitor.pixelAtClient(p.x, p.y);
      }, [rx, ry]);
      const want = TEAM_RGB[robot.team];
      if (rgb.some((c, i) => Math.abs(c - want[i]) > 8)) {
        fail(`robot ${robot.id} (${robot.team}): the canvas has rgb(${rgb}) where its body is`);
      }
    }
    // The page's frame is the world's: x to the right, y up.
    const byX = [...shown].sort((a, b) => a.wx - b.wx);
    for (let i = 1; i < byX.length; ++i) {
      if (byX[i].wx > byX[i - 1].wx + 1 && !(byX[i].x > byX[i - 1].x)) {
        fail('robots further along +x are not further right on the page');
      }
    }
    const byY = [...shown].sort((a, b) => a.wy - b.wy);
    for (let i = 1; i < byY.length; ++i) {
      if (byY[i].wy > byY[i - 1].wy + 1 && !(byY[i].y < byY[i - 1].y)) {
        fail('robots further along +y are not higher on the page');
      }
    }

    // Drag robot 1 to an empty spot and see the world move it there, heading kept.
    const robot = world.robots[0];
    const from = shown.find((r) => r.id === robot.id);
    const target = { x: 250, y: -950 };
    const to = await page.evaluate(([x, y]) => window.__monitor.clientFromWorld(x, y),
                                   [target.x, target.y]);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 12 });
    await page.mouse.up();
    const placed = await waitFor(state, (s) => {
      const r = s.robots.find((q) => q.id === robot.id);
      return Math.hypot(r.x - target.x, r.y - target.y) <= PLACE_TOLERANCE_MM;
    });
    if (!placed) fail(`dragged robot ${robot.id} to (${target.x}, ${target.y}); the world did not move it`);
    const moved = placed.robots.find((q) => q.id === robot.id);
    if (Math.abs(moved.heading - robot.heading) > 1e-6) fail('placing the robot turned it');
    const others = placed.robots.filter((q) => q.id !== robot.id);
    for (const q of others) {
      const before = world.robots.find((r) => r.id === q.id);
      if (q.x !== before.x || q.y !== before.y) fail(`robot ${q.id} moved too`);
    }

    // Drag the ball too.
    const ball = await page.evaluate(() => window.__monitor.ballOnScreen());
    const ballTarget = { x: -300, y: 400 };
    const ballTo = await page.evaluate(([x, y]) => window.__monitor.clientFromWorld(x, y),
                                       [ballTarget.x, ballTarget.y]);
    await page.mouse.move(ball.x, ball.y);
    await page.mouse.down();
    await page.mouse.move(ballTo.x, ballTo.y, { steps: 12 });
    await page.mouse.up();
    const ballPlaced = await waitFor(state, (s) =>
      Math.hypot(s.ball.x - ballTarget.x, s.ball.y - ballTarget.y) <= PLACE_TOLERANCE_MM);
    if (!ballPlaced) fail('dragged the ball; the world did not move it');

    // The page follows: robot 1 is now drawn at its new place.
    await page.waitForFunction(([id, x, y, tol]) => {
      const r = window.__monitor.robotsOnScreen().find((q) => q.id === id);
      return r && Math.hypot(r.wx - x, r.wy - y) <= tol;
    }, [robot.id, target.x, target.y, PLACE_TOLERANCE_MM]);

    // A click (no drag) selects a robot and opens its camera panel with the image the
    // monitor serves for it; a robot without one gets a note instead.
    const onScreen = await page.evaluate(() => window.__monitor.robotsOnScreen());
    const second = onScreen.find((r) => r.id === 2);
    await page.mouse.click(second.x, second.y);
    const selected = await page.evaluate(() => window.__monitor.selected());
    if (selected !== 2) fail(`clicked robot 2; selected is ${selected}`);
    await page.waitForFunction(() => {
      const img = document.getElementById('camera-image');
      return !document.getElementById('camera').hidden && !img.hidden && img.naturalWidth > 0;
    });
    const robot1Now = await page.evaluate(() =>
      window.__monitor.robotsOnScreen().find((r) => r.id === 1));
    await page.mouse.click(robot1Now.x, robot1Now.y);
    if ((await page.evaluate(() => window.__monitor.selected())) !== 1) fail('robot 1 not selected');
    await page.waitForFunction(() => document.getElementById('camera-image').hidden &&
      /No camera image/.test(document.getElementById('camera-note').textContent));

    // Resume: the world runs again (its tick advances), as the page shows.
    const tickBefore = (await state()).tick;
    await page.click('#pause');
    const running = await waitFor(state, (s) => !s.paused && s.tick > tickBefore);
    if (!running) fail('clicking Resume did not set the world running');
    await page.waitForTimeout(1500);
    await page.click('#pause');
    if (!(await waitFor(state, (s) => s.paused))) fail('clicking Pause did not pause the world');

    if (screenshot) {
      fs.mkdirSync(path.dirname(path.resolve(screenshot)), { recursive: true });
      await page.waitForTimeout(300);  // the camera request answered, the note shown
      await page.screenshot({ path: screenshot });
      console.log(`screenshot: ${screenshot}`);
    }
    // The match was recorded; replayed, the page shows its frames and the slider moves
    // through them.
    await stopped(demo);
    const lines = fs.readFileSync(recording, 'utf8').split('\n').filter((l) => l.trim());
    if (lines.length < 10) fail(`the recording has ${lines.length} lines`);
    const first = JSON.parse(lines[0]);
    const last = JSON.parse(lines[lines.length - 1]);
    demo = spawn(demoPath, ['--port', '0', '--replay', recording], {
      stdio: ['ignore', 'pipe', 'inherit'],
    });
    base = await served(demo);
    await page.goto(base);
    await page.waitForFunction(() => window.__monitor && window.__monitor.replayFrames() > 0);
    if ((await page.evaluate(() => window.__monitor.mode())) !== 'replay') fail('not in replay');
    const frames = await page.evaluate(() => window.__monitor.replayFrames());
    if (frames !== lines.length) fail(`replay has ${frames} frames, the file ${lines.length}`);
    const atFrame = async (frame) => {
      const r = await page.evaluate(() => window.__monitor.robotsOnScreen());
      for (const want of frame.robots) {
        const got = r.find((q) => q.id === want.id);
        if (!got || Math.abs(got.wx - want.x) > 1e-6 || Math.abs(got.wy - want.y) > 1e-6) {
          return false;
        }
      }
      return true;
    };
    if (!(await atFrame(first))) fail('replay does not start at the first frame');
    await page.evaluate((n) => {
      const slider = document.getElementById('replay-slider');
      slider.value = String(n - 1);
      slider.dispatchEvent(new Event('input'));
    }, lines.length);
    if (!(await atFrame(last))) fail('the slider at its end does not show the last frame');
    await page.click('#replay-play');  // at the end: plays from the start again
    await page.waitForFunction(() => window.__monitor.snapshot().tick > 0 &&
                                     window.__monitor.snapshot().t_ms > 0);

    console.log(`PASS: ${world.robots.length} robots where the world has them; robot ` +
                `${robot.id} and the ball dragged and placed; ${lines.length} frames ` +
                'recorded and replayed');
    return 0;
  } finally {
    if (browser) await browser.close();
    demo.kill('SIGTERM');
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

// The base URL a started aibo-monitor-demo prints.
function served(demo) {
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error('aibo-monitor-demo did not start')), 10000);
    demo.stdout.on('data', (chunk) => {
      out += chunk;
      const match = out.match(/serving (http:\/\/[^/\s]+\/)/);
      if (match) {
        clearTimeout(timer);
        resolve(match[1]);
      }
    });
    demo.on('exit', (code) => reject(new Error(`aibo-monitor-demo exited with ${code}`)));
  });
}

// Stops a demo and waits until it has gone (its recording closed).
function stopped(demo) {
  return new Promise((resolve) => {
    if (demo.exitCode !== null) {
      resolve();
      return;
    }
    demo.removeAllListeners('exit');
    demo.on('exit', () => resolve());
    demo.kill('SIGTERM');
  });
}

main().then((code) => process.exit(code), (e) => {
  console.error('FAIL:', e.message);
  process.exit(1);
});
