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

// Debian's Firefox ESR driven by puppeteer-core over WebDriver BiDi (playwright-core cannot drive
// a stock Firefox; puppeteer-core 25 speaks BiDi, which Firefox has built in since 129). Never a
// browser download: executablePath is the Debian binary. Decisions, for root in a container:
// - a fresh profile folder per launch (mkdtemp), removed at close: no state between runs, and no
//   profile lock from a Firefox left over;
// - it runs as root without complaint (checked with firefox-esr 153 headless); the content
//   sandbox stays on;
// - MOZ_CRASHREPORTER_DISABLE (no crash reporter on a crash), MOZ_HEADLESS (headless even where
//   DISPLAY is set), MOZ_DISABLE_AUTO_SAFE_MODE (a killed run must not start the next in safe mode);
// - the tab a test drives is made with newPage() and brought to the front (bringToFront): the
//   first tab of a headless Firefox is not the active one, its document.hasFocus() is false and
//   it fires no focus events at all (focusmanager.testmode, which puppeteer sets, does not help),
//   so keyboard focus could not be tested there;
// - prefs that stop every network call Firefox makes by itself (remote settings, experiments,
//   telemetry, captive portal, updates): the tests talk to 127.0.0.1 only.
export const FIREFOX = process.env.INSOLED_FIREFOX ?? '/usr/bin/firefox-esr';
const FIREFOX_PREFS = {
  'services.settings.server': 'http://127.0.0.1:9/',
  'messaging-system.rsexperimentloader.enabled': false,
  'app.normandy.enabled': false,
  'app.update.enabled': false,
  'app.update.auto': false,
  'toolkit.telemetry.enabled': false,
  'datareporting.healthreport.uploadEnabled': false,
  'datareporting.policy.dataSubmissionEnabled': false,
  'network.captive-portal-service.enabled': false,
  'network.connectivity-service.enabled': false,
  'extensions.getAddons.cache.enabled': false,
  'browser.safebrowsing.malware.enabled': false,
  'browser.safebrowsing.phishing.enabled': false,
  'browser.safebrowsing.downloads.remote.enabled': false,
  'browser.region.network.url': '',
  'browser.newtabpage.enabled': false,
};

export async function launchFirefox({ width = 1280, height = 900 } = {}) {
  const puppeteer = requireWeb('puppeteer-core');
  const profile = mkdtempSync(join(tmpdir(), 'insoled-firefox-'));
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: FIREFOX,
    headless: true,
    userDataDir: profile,
    extraPrefsFirefox: FIREFOX_PREFS,
    defaultViewport: { width, height },
    env: { ...process.env, MOZ_CRASHREPORTER_DISABLE: '1', MOZ_HEADLESS: '1', MOZ_DISABLE_AUTO_SAFE_MODE: '1' },
    timeout: 60000,
    protocolTimeout: 120000,
  });
  return {
    browser,
    async close() {
      await browser.close().catch(() => {});
      rmSync(profile, { recursive: true, force: true });
    },
  };
}
