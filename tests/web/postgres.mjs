// A real PostgreSQL for the browser tests of the clinic hub (Debian's postgresql 15, as
// tests/support/postgres_server.cpp starts it for the C++ tests): its own temporary cluster
// (initdb, trust for the `insoled` role), 127.0.0.1 on a free port, fsync off; as root, run as the
// `postgres` user through setpriv. stop() ends it (SIGTERM, then SIGKILL after a bound) and
// removes the folder.
import { spawn, spawnSync } from 'node:child_process';
import { chownSync, mkdtempSync, rmSync, readFileSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { waitFor } from './daemon.mjs';

const BIN = process.env.INSOLED_PG_BIN ?? '/usr/lib/postgresql/15/bin';

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); });
  });
}

function postgresUser() {
  const r = spawnSync('id', ['-u', 'postgres'], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error('running as root and there is no postgres user (scripts/install-deps.sh installs postgresql)');
  const g = spawnSync('id', ['-g', 'postgres'], { encoding: 'utf8' });
  return { uid: Number(r.stdout), gid: Number(g.stdout) };
}

export class postgres {
  constructor() {
    this.dir = mkdtempSync(join(tmpdir(), 'insoled-web-pg-'));
    this.asPostgres = process.getuid() === 0;
    if (this.asPostgres) { const u = postgresUser(); chownSync(this.dir, u.uid, u.gid); }
    this.proc = null;
  }

  argv(args) {
    return this.asPostgres ? ['/usr/bin/setpriv', ['--reuid=postgres', '--regid=postgres', '--init-groups', '--pdeathsig=KILL', '--', ...args]]
      : [args[0], args.slice(1)];
  }

  run(args, timeout_ms = 60000) {
    const [cmd, a] = this.argv(args);
    const r = spawnSync(cmd, a, { encoding: 'utf8', timeout: timeout_ms });
    if (r.status !== 0) throw new Error(`${args.join(' ')} failed (${r.status}): ${r.stderr}`);
    return r.stdout;
  }

  async start(timeout_ms = 60000) {
    this.port = await freePort();
    this.run([`${BIN}/initdb`, '-D', join(this.dir, 'data'), '-U', 'insoled', '--auth=trust', '-E', 'UTF8', '--locale=C', '--no-sync', '--no-instructions']);
    const [cmd, a] = this.argv([`${BIN}/postgres`, '-D', join(this.dir, 'data'), '-k', this.dir, '-p', String(this.port),
      '-c', 'listen_addresses=127.0.0.1', '-c', 'fsync=off', '-c', 'synchronous_commit=off', '-c', 'full_page_writes=off']);
    this.proc = spawn(cmd, a, { stdio: ['ignore', 'ignore', 'pipe'] });
    this.log = '';
    this.proc.stderr.on('data', (b) => { this.log += b.toString(); });
    this.exited = new Promise((r) => this.proc.once('exit', (code, signal) => r({ code, signal })));
    await waitFor(() => {
      if (this.proc.exitCode !== null) throw new Error(`postgres exited at start:\n${this.log}`);
      return spawnSync(`${BIN}/pg_isready`, ['-h', '127.0.0.1', '-p', String(this.port), '-U', 'insoled', '-d', 'postgres'], { timeout: 5000 }).status === 0;
    }, 'PostgreSQL to accept connections', timeout_ms, 100);
    return this;
  }

  // psql -c SQL on `db` (no password: trust), its output.
  sql(db, sql) {
    const r = spawnSync(`${BIN}/psql`, ['-h', '127.0.0.1', '-p', String(this.port), '-U', 'insoled', '-d', db, '-v', 'ON_ERROR_STOP=1', '-qAt', '-c', sql],
      { encoding: 'utf8', timeout: 60000 });
    if (r.status !== 0) throw new Error(`psql: ${r.stderr}`);
    return r.stdout;
  }

  url(db) { return `postgresql://insoled@127.0.0.1:${this.port}/${db}`; }

  async stop(stop_timeout_ms = 10000) {
    if (this.proc && this.proc.exitCode === null && this.proc.signalCode === null) {
      this.proc.kill('SIGTERM');
      const timer = setTimeout(() => this.proc.kill('SIGKILL'), stop_timeout_ms);
      await this.exited;
      clearTimeout(timer);
    }
    rmSync(this.dir, { recursive: true, force: true });
  }
}
