// headless_chromium.mjs: Debian's Chromium (SEAMLESS_CHROMIUM overrides the path) headless, driven by npm
// playwright-core, with WebGL on SwiftShader and nothing reaching the network; for the tests that render in a
// browser (render_three.mjs here, tests/web/web_test.mjs). launchChromium() resolves with the browser
// context and close(), which also removes its throwaway profile folder.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

export async function launchChromium() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'seamless-chromium-'));
  let context;
  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: process.env.SEAMLESS_CHROMIUM || '/usr/bin/chromium',
      headless: true,
      args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
             '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    });
  } catch (e) {
    fs.rmSync(profile, { recursive: true, force: true });
    throw e;
  }
  return {
    context,
    close: async () => {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}
