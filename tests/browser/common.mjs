// What the browser tests and screenshot scripts share: options, failing, finding Debian's
// chromium and playwright-core (or saying why the test is skipped), the ports a world
// announces, polling until something holds.
export const SKIP = 77;
export const CHROMIUM = process.env.AIBO_CHROMIUM || '/usr/bin/chromium';

// The value after name on the command line, or fallback.
export function option(name, fallback) {
  const i = process.argv.indexOf(name);
  return i >= 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

export function fail(message) {
  throw new Error(message);
}

// playwright-core's chromium, or null after saying why the test is skipped.
export async function chromiumOrSkip() {
  const fs = await import('node:fs');
  if (!fs.existsSync(CHROMIUM)) {
    console.log(`SKIP: no chromium at ${CHROMIUM} (apt-get install chromium)`);
    return null;
  }
  try {
    const { chromium } = await import('playwright-core');
    return chromium;
  } catch (e) {
    console.log('SKIP: playwright-core is not installed (cd tests/browser && npm ci)');
    return null;
  }
}

// The world's ports, from its "listening on" and "monitor at" lines.
export function worldPorts(world) {
  return new Promise((resolve, reject) => {
    let worldPort = null;
    let monitorUrl = null;
    world.stdout.on('data', (d) => {
      const s = String(d);
      let m = /listening on [0-9.]+:(\d+)/.exec(s);
      if (m) worldPort = m[1];
      m = /monitor at (http:\/\/[0-9.:]+\/)/.exec(s);
      if (m) monitorUrl = m[1];
      if (worldPort && monitorUrl) resolve({ worldPort, monitorUrl });
    });
    world.on('exit', (code) => reject(new Error(`aibo-world ended (${code})`)));
  });
}

// Polls fn until pred holds (the value) or 5 s pass (null).
export async function waitFor(fn, pred) {
  for (let i = 0; i < 50; ++i) {
    const value = await fn();
    if (pred(value)) return value;
    await new Promise((r) => setTimeout(r, 100));
  }
  return null;
}
