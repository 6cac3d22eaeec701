#!/usr/bin/env python3
"""HTTP abuse against a real `insoled run`, with a legitimate client timed throughout (RELIABILITY.md).

Starts the daemon on its simulated insole (a database of its own in a scratch folder, an admin
with an API token made by `insoled user add` / `insoled token create`), then runs one attack after
another, each for --phase-s seconds, while a legitimate client asks GET .../status every 50 ms on
a connection of its own from 127.0.0.1. The legitimate client is a process of its own (this script
with --legit-client, blocking sockets): a clinician is on another machine, and timed inside the
attackers' asyncio loop its latency was mostly Python's scheduling behind the attack tasks. The attackers connect from 127.0.0.2 (all of 127/8 is
loopback), as an attacker from another address would, so that the per-address limits apply to
them and not to the clinician. Attacks:
  baseline       nothing
  slowloris      400 connections, each sending a header line every second and never finishing
  flood          connections opened and closed as fast as 16 tasks can, half of them sending nothing
  big_headers    requests with 64 KiB of headers (431) and 20 KB targets (414), back to back
  ws_garbage     WebSocket upgrades with another user's token, then invalid frames (bad opcodes, unmasked,
                 a 16 MiB length, random bytes), again and again
  brute_force    wrong passwords for "ops" and for unknown users, 8 tasks (429 after a few)
  forged         forged session cookies and bearer tokens, 8 tasks
Prints, per phase, the legitimate client's answers, failures and latency (median, p99, max, ms),
and what the attackers got back. Needs only Python's standard library.

  bench/server/http_abuse.py [--insoled build/server/insoled] [--phase-s 10] [--only PHASES] [--strict]
                             [--compare-in-loop]

ctest `http_abuse` runs it with 2 s phases and --strict: every request of the legitimate client
answered 200 under every attack (its latency is a figure of RELIABILITY.md, never asserted).
"""
import argparse
import asyncio
import base64
import errno
import json
import os
import random
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

ATTACKER = "127.0.0.2"


def legit_process(port, path, token):
    """The legitimate client, in a process of its own (`--legit-client`): a clinician is on another
    machine, so its latency must not include this script's own scheduling behind the attack tasks.
    Blocking sockets, no asyncio. Reads commands on stdin: "go" starts a phase (a new connection, one
    request every 50 ms), "stop" ends it and prints one JSON line {"lat_ms": [...], "errors": [...]},
    end of input ends the process."""
    import select
    import socket
    import sys

    def exchange(sock, buf):
        sock.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer {token}\r\n\r\n".encode())
        while b"\r\n\r\n" not in buf:
            chunk = sock.recv(65536)
            if not chunk:
                raise ConnectionResetError("closed by the server")
            buf += chunk
        head, _, rest = buf.partition(b"\r\n\r\n")
        status = int(head.split(b" ", 2)[1])
        length = int(re.search(rb"(?i)content-length: *(\d+)", head).group(1))
        while len(rest) < length:
            chunk = sock.recv(65536)
            if not chunk:
                raise ConnectionResetError("closed by the server")
            rest += chunk
        return status, rest[length:]

    running, sock, buf, lat_ms, errors = False, None, b"", [], []
    while True:
        ready, _, _ = select.select([sys.stdin], [], [], 0.05 if running else None)
        if ready:
            cmd = sys.stdin.readline().strip()
            if cmd == "go":
                running, lat_ms, errors = True, [], []
            elif cmd == "stop" or not cmd:
                print(json.dumps({"lat_ms": lat_ms, "errors": errors}), flush=True)
                running = False
                if sock:
                    sock.close()
                sock, buf = None, b""
                if not cmd:
                    return
            continue
        t0 = time.perf_counter()
        try:
            if sock is None:
                sock, buf = socket.create_connection(("127.0.0.1", port), timeout=5), b""
            status, buf = exchange(sock, buf)
            lat_ms.append((time.perf_counter() - t0) * 1000)
            if status != 200:
                errors.append(f"status {status}")
        except Exception as e:  # a refused, reset or timed-out request is a failure of the promise
            errors.append(type(e).__name__)
            if sock:
                sock.close()
            sock, buf = None, b""


async def in_loop_client(port, path, token, stop, lat_ms, errors):
    """--compare-in-loop only: the legitimate client as this script first ran it, a task of the
    attackers' own asyncio loop, timed beside the separate process to show what the harness adds."""
    reader = writer = None
    while not stop.is_set():
        t0 = time.perf_counter()
        try:
            if writer is None:
                reader, writer = await asyncio.wait_for(asyncio.open_connection("127.0.0.1", port), 5)
            writer.write(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer {token}\r\n\r\n".encode())
            await writer.drain()
            head = await asyncio.wait_for(reader.readuntil(b"\r\n\r\n"), 5)
            status = int(head.split(b" ", 2)[1])
            length = int(re.search(rb"(?i)content-length: *(\d+)", head).group(1))
            await asyncio.wait_for(reader.readexactly(length), 5)
            lat_ms.append((time.perf_counter() - t0) * 1000)
            if status != 200:
                errors.append(f"status {status}")
        except Exception as e:
            errors.append(type(e).__name__)
            if writer:
                writer.close()
            reader = writer = None
        await asyncio.sleep(0.05)
    if writer:
        writer.close()


async def attacker_connect(port):
    return await asyncio.wait_for(asyncio.open_connection("127.0.0.1", port, local_addr=(ATTACKER, 0)), 5)


async def slowloris(port, stop, got):
    conns = []
    for _ in range(400):
        try:
            r, w = await attacker_connect(port)
            w.write(b"GET /api/v1/health HTTP/1.1\r\nHost: x\r\n")
            conns.append(w)
        except Exception as e:
            got[failure_name(e)] = got.get(failure_name(e), 0) + 1
    got["open"] = len(conns)
    while not stop.is_set():
        for w in conns:
            try:
                w.write(b"X-a: b\r\n")
            except Exception:
                pass
        await asyncio.sleep(1)
    closed = sum(1 for w in conns if w.is_closing() or w.transport.get_extra_info("socket") is None)
    got["closed_by_server_or_reset"] = closed
    for w in conns:
        w.close()


async def one_exchange(port, data, got, read_limit=65536):
    try:
        r, w = await attacker_connect(port)
        if data:
            w.write(data)
            await w.drain()
        try:
            head = await asyncio.wait_for(r.read(read_limit), 3)
            m = re.match(rb"HTTP/1.1 (\d+)", head)
            key = m.group(1).decode() if m else ("closed" if not head else "other")
        except asyncio.TimeoutError:
            key = "no answer in 3 s"
        got[key] = got.get(key, 0) + 1
        w.close()
    except Exception as e:
        got[failure_name(e)] = got.get(failure_name(e), 0) + 1


async def flood(port, stop, got):
    async def task(i):
        while not stop.is_set():
            await one_exchange(port, b"" if i % 2 else b"GET /api/v1/health HTTP/1.1\r\nHost: x\r\n\r\n", got)
    await asyncio.gather(*(task(i) for i in range(16)))


async def big_headers(port, stop, got):
    big = b"GET /api/v1/health HTTP/1.1\r\nHost: x\r\n" + b"".join(b"X-%d: %s\r\n" % (i, b"a" * 1000) for i in range(64)) + b"\r\n"
    long_target = b"GET /" + b"a" * 20000 + b" HTTP/1.1\r\nHost: x\r\n\r\n"
    async def task(i):
        while not stop.is_set():
            await one_exchange(port, big if i % 2 else long_target, got)
    await asyncio.gather(*(task(i) for i in range(8)))


async def ws_garbage(port, path, token, stop, got):
    frames = [bytes([0x83, 0x80]) + os.urandom(4),              # reserved opcode 3, masked
              bytes([0x81, 0x05]) + b"hello",                    # unmasked client frame
              bytes([0x82, 0xFF]) + (16 << 20).to_bytes(8, "big") + os.urandom(4),  # 16 MiB length
              os.urandom(64)]
    async def task(i):
        while not stop.is_set():
            key = base64.b64encode(os.urandom(16)).decode()
            hs = (f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                  f"Sec-WebSocket-Key: {key}\r\nSec-WebSocket-Version: 13\r\nAuthorization: Bearer {token}\r\n\r\n")
            try:
                r, w = await attacker_connect(port)
                w.write(hs.encode())
                await w.drain()
                head = await asyncio.wait_for(r.readuntil(b"\r\n\r\n"), 3)
                if b" 101 " not in head:
                    got["upgrade refused"] = got.get("upgrade refused", 0) + 1
                    w.close()
                    continue
                w.write(frames[i % len(frames)])
                await w.drain()
                try:
                    while await asyncio.wait_for(r.read(65536), 3):
                        pass
                    got["closed by server"] = got.get("closed by server", 0) + 1
                except asyncio.TimeoutError:
                    got["left open 3 s"] = got.get("left open 3 s", 0) + 1
                w.close()
            except Exception as e:
                got[failure_name(e)] = got.get(failure_name(e), 0) + 1
    await asyncio.gather(*(task(i) for i in range(8)))


async def brute_force(port, stop, got):
    async def task(i):
        n = 0
        while not stop.is_set():
            user = "ops" if i % 2 else f"nobody{n}"
            body = json.dumps({"user": user, "password": f"guess-{n}"}).encode()
            req = (b"POST /api/v1/session HTTP/1.1\r\nHost: 127.0.0.1\r\nOrigin: http://127.0.0.1\r\n"
                   b"Content-Type: application/json\r\nContent-Length: %d\r\n\r\n%s" % (len(body), body))
            await one_exchange(port, req, got)
            n += 1
    await asyncio.gather(*(task(i) for i in range(8)))


async def forged(port, path, stop, got):
    async def task(i):
        while not stop.is_set():
            fake = base64.urlsafe_b64encode(os.urandom(32)).decode().rstrip("=")
            auth = f"Cookie: insoled_session={fake}\r\n" if i % 2 else f"Authorization: Bearer {fake}\r\n"
            await one_exchange(port, f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n{auth}\r\n".encode(), got)
    await asyncio.gather(*(task(i) for i in range(8)))


def failure_name(e):
    """An exception as the attackers' tally names it: a plain OSError with its errno (e.g. EADDRNOTAVAIL,
    this machine's ports for 127.0.0.2 used up by TIME_WAIT, is not an answer of the server)."""
    if type(e) is OSError and e.errno:
        return f"OSError {errno.errorcode.get(e.errno, e.errno)}"
    return type(e).__name__


def summary(lat_ms, errors):
    if not lat_ms:
        return f"no answer at all, {len(errors)} failures"
    s = sorted(lat_ms)
    p99 = s[min(len(s) - 1, int(len(s) * 0.99))]
    return (f"{len(s)} answers, {len(errors)} failures, median {statistics.median(s):.1f} ms, "
            f"p99 {p99:.1f} ms, max {s[-1]:.1f} ms")


async def run(args, port, token, attacker_token, wearer):
    status_path = f"/api/v1/wearers/{wearer}/status"
    stream_path = f"/api/v1/wearers/{wearer}/stream"
    phases = [("baseline", lambda stop, got: stop.wait()),
              ("slowloris", lambda stop, got: slowloris(port, stop, got)),
              ("flood", lambda stop, got: flood(port, stop, got)),
              ("big_headers", lambda stop, got: big_headers(port, stop, got)),
              ("ws_garbage", lambda stop, got: ws_garbage(port, stream_path, attacker_token, stop, got)),
              ("brute_force", lambda stop, got: brute_force(port, stop, got)),
              ("forged", lambda stop, got: forged(port, status_path, stop, got))]
    legit = await asyncio.create_subprocess_exec(
        sys.executable, os.path.abspath(__file__), "--legit-client", str(port), status_path, token,
        stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE)
    worst, failures = 0.0, 0
    try:
        for name, attack in phases:
            if args.only and name not in args.only.split(","):
                continue
            stop, got = asyncio.Event(), {}
            legit.stdin.write(b"go\n")
            await legit.stdin.drain()
            atk = asyncio.create_task(attack(stop, got))
            in_loop_lat, in_loop_errs = [], []
            if args.compare_in_loop:
                in_loop = asyncio.create_task(in_loop_client(port, status_path, token, stop, in_loop_lat, in_loop_errs))
            await asyncio.sleep(args.phase_s)
            legit.stdin.write(b"stop\n")
            await legit.stdin.drain()
            answer = json.loads(await asyncio.wait_for(legit.stdout.readline(), 30))
            lat, errs = answer["lat_ms"], answer["errors"]
            stop.set()
            await asyncio.wait_for(asyncio.gather(atk, return_exceptions=True), 30)
            worst, failures = report(name, lat, errs, got, worst, failures)
            if args.compare_in_loop:
                await asyncio.wait_for(in_loop, 30)
                print(f"{'':12s} the same client inside the attackers' loop: {summary(in_loop_lat, in_loop_errs)}",
                      flush=True)
    finally:
        legit.stdin.close()
        await asyncio.wait_for(legit.wait(), 30)
    print(f"worst legitimate answer over all phases: {worst:.1f} ms", flush=True)
    return failures


def report(name, lat, errs, got, worst, failures):
    worst = max([worst] + lat)
    failures += len(errs) + (0 if lat else 1)
    print(f"{name:12s} legitimate client: {summary(lat, errs)}; attackers got {dict(sorted(got.items()))}",
          flush=True)
    if errs:
        print(f"{'':12s} failures: {errs[:10]}", flush=True)
    return worst, failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap.add_argument("--insoled", default=os.path.join(root, "build", "server", "insoled"))
    ap.add_argument("--phase-s", type=float, default=10)
    ap.add_argument("--only", help="comma-separated phases")
    ap.add_argument("--strict", action="store_true",
                    help="exit 1 when the legitimate client misses an answer (the ctest; no timing asserted)")
    ap.add_argument("--compare-in-loop", action="store_true",
                    help="also time a second legitimate client inside the attackers' asyncio loop (the old way)")
    ap.add_argument("--legit-client", nargs=3, metavar=("PORT", "PATH", "TOKEN"), help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.legit_client:
        return legit_process(int(args.legit_client[0]), args.legit_client[1], args.legit_client[2])
    scratch = tempfile.mkdtemp(prefix="insoled-abuse-")
    db = os.path.join(scratch, "home.sqlite")
    daemon = None
    try:
        subprocess.run([args.insoled, "user", "add", "ops", "--role", "admin", "--set", f"storage.database={db}"],
                       input="abuse-bench-password-1\n", text=True, check=True, capture_output=True)
        tok = subprocess.run([args.insoled, "token", "create", "--user", "ops", "--set", f"storage.database={db}"],
                             text=True, check=True, capture_output=True).stdout.strip().splitlines()[-1]
        # The WebSocket attacker is a logged-in user of its own (its token's rate limit is its own).
        subprocess.run([args.insoled, "user", "add", "mallory", "--role", "clinician", "--set",
                        f"storage.database={db}"], input="abuse-bench-password-2\n", text=True, check=True,
                       capture_output=True)
        bad_tok = subprocess.run([args.insoled, "token", "create", "--user", "mallory", "--set",
                                  f"storage.database={db}"],
                                 text=True, check=True, capture_output=True).stdout.strip().splitlines()[-1]
        daemon = subprocess.Popen([args.insoled, "run", "--set", "http.port=0", "--set", f"storage.database={db}"],
                                  stderr=subprocess.PIPE, text=True)
        port = None
        deadline = time.time() + 60
        while port is None and time.time() < deadline:
            line = daemon.stderr.readline()
            m = re.search(r"dashboard at http://127\.0\.0\.1:(\d+)/", line)
            port = int(m.group(1)) if m else None
        if port is None:
            raise SystemExit("the daemon did not start its server")
        # Drain the daemon's log meanwhile, or its pipe fills and it blocks.
        import threading
        threading.Thread(target=lambda: shutil.copyfileobj(daemon.stderr, open(os.path.join(scratch, "log"), "w")),
                         daemon=True).start()
        import urllib.request
        req = urllib.request.Request(f"http://127.0.0.1:{port}/api/v1/wearers", headers={"Authorization": f"Bearer {tok}"})
        wearer = json.load(urllib.request.urlopen(req, timeout=10))["wearers"][0]["id"]
        print(f"insoled on port {port}, wearer {wearer}, phases of {args.phase_s:g} s, "
              f"load average {os.getloadavg()[0]:.2f}", flush=True)
        failures = asyncio.run(run(args, port, tok, bad_tok, wearer))
        if args.strict and failures:
            raise SystemExit(f"the legitimate client failed {failures} times")
    finally:
        if daemon:
            daemon.send_signal(signal.SIGINT)
            try:
                daemon.wait(30)
            except subprocess.TimeoutExpired:
                daemon.kill()
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()
