// A real `insoled run` for the browser tests: its own temporary folder and database, port 0 (the
// log says which port it took), a replayed recording as its source. Stopped with SIGTERM and,
// after stop_timeout_ms, SIGKILL: never left running.
import { spawn, spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const BINARY = process.env.INSOLED_BINARY ?? new URL('../../build/server/insoled', import.meta.url).pathname;
export const SOURCE_DIR = process.env.INSOLED_SOURCE_DIR ?? new URL('../..', import.meta.url).pathname;

// Runs `insoled ARGS` to completion (bounded), feeding `input` on stdin; returns {status, stdout, stderr}.
export function insoled(args, { input = '', cwd, timeout_ms = 120000 } = {}) {
  const r = spawnSync(BINARY, args, { input, cwd, timeout: timeout_ms, encoding: 'utf8' });
  if (r.error) throw r.error;
  return r;
}

// Waits until `test()` is true, checking every `every_ms`, at most `timeout_ms`; throws `what` then.
export async function waitFor(test, what, timeout_ms = 30000, every_ms = 50) {
  const end = Date.now() + timeout_ms;
  for (;;) {
    const v = await test();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out after ${timeout_ms} ms waiting for ${what}`);
    await new Promise((r) => setTimeout(r, every_ms));
  }
}

export class daemon {
  // sets: extra `--set key=value` strings. users: [{name, role, password}] made first with
  // `insoled user add` (the password on stdin). hub: a PostgreSQL URL: `insoled hub` on that
  // database instead of `insoled run` on a SQLite file of its own (users with `insoled hub user add`).
  constructor({ sets = [], users = [], hub = null } = {}) {
    this.dir = mkdtempSync(join(tmpdir(), 'insoled-web-'));
    this.db = join(this.dir, 'insoled.db');
    this.command = hub ? ['hub'] : ['run'];
    this.userAdd = hub ? ['hub', 'user', 'add'] : ['user', 'add'];
    this.sets = [hub ? `hub.database_url=${hub}` : `storage.database=${this.db}`, 'http.bind=127.0.0.1', 'http.port=0',
      `http.web_root=${join(SOURCE_DIR, 'web/dist')}`, ...sets];
    this.users = users;
    this.log = '';
    this.proc = null;
  }

  setArgs() { return this.sets.flatMap((s) => ['--set', s]); }

  async start(timeout_ms = 60000) {
    for (const u of this.users) {
      const r = insoled([...this.userAdd, u.name, '--role', u.role, ...this.setArgs()], { input: `${u.password}\n`, cwd: this.dir });
      if (r.status !== 0) throw new Error(`insoled user add ${u.name} failed: ${r.stderr}`);
    }
    this.proc = spawn(BINARY, [...this.command, ...this.setArgs()], { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] });
    const take = (b) => { this.log += b.toString(); };
    this.proc.stdout.on('data', take);
    this.proc.stderr.on('data', take);
    this.exited = new Promise((r) => this.proc.once('exit', (code, signal) => r({ code, signal })));
    const url = await waitFor(() => {
      if (this.proc.exitCode !== null) throw new Error(`insoled run exited (${this.proc.exitCode}):\n${this.log}`);
      const m = /https?:\/\/127\.0\.0\.1:(\d+)/.exec(this.log);
      return m && Number(m[1]) > 0 ? m[0] : null;
    }, 'the daemon to print its URL', timeout_ms);
    this.url = url.replace(/\/$/, '');
    await waitFor(async () => {
      try { return (await fetch(`${this.url}/api/v1/health`)).ok; } catch { return false; }
    }, '/api/v1/health', timeout_ms);
    return this.url;
  }

  // The first-start admin password the daemon printed, when it made one.
  adminPassword() {
    const m = /password[^A-Za-z0-9]*([A-Za-z0-9+/=_-]{12,})/i.exec(this.log);
    return m ? m[1] : null;
  }

  async stop(stop_timeout_ms = 10000) {
    if (this.proc && this.proc.exitCode === null && this.proc.signalCode === null) {
      this.proc.kill('SIGTERM');
      const timer = setTimeout(() => this.proc.kill('SIGKILL'), stop_timeout_ms);
      const r = await this.exited;
      clearTimeout(timer);
      this.stopResult = r;
    }
    rmSync(this.dir, { recursive: true, force: true });
  }
}
