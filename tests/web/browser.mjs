// Debian's Chromium driven by playwright-core (never a browser of Playwright's own), headless,
// with a fresh profile folder removed at close.
import { createRequire } from 'node:module';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const webDir = new URL('../../web/', import.meta.url).pathname;
export const requireWeb = createRequire(join(webDir, 'package.json'));
const { chromium } = requireWeb('playwright-core');

export const CHROMIUM = process.env.INSOLED_CHROMIUM ?? '/usr/bin/chromium';

export async function launch({ width = 1280, height = 900 } = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'insoled-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width, height },
    acceptDownloads: true,
    timeout: 60000,
  });
  return {
    context,
    async close() {
      await context.close().catch(() => {});
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

// axe-core's source, to inject into a page (addScriptTag with content is CSP-exempt only through
// the DevTools protocol, which Playwright's evaluate uses).
export const AXE_SOURCE = requireWeb('axe-core').source;
