// Log in: user name and password; says clearly why a login failed (wrong password, locked out
// for N seconds, server unreachable) and counts a lock-out down.
import { useEffect, useRef, useState } from 'preact/hooks';
import { html } from '../ui/html.js';
import { login, explain } from '../api.js';

export function LoginView({ notice, onLogin }) {
  const [error, setError] = useState('');
  const [lockedUntil, setLockedUntil] = useState(0);
  const [now, setNow] = useState(Date.now());
  const [busy, setBusy] = useState(false);
  const userRef = useRef(null);
  useEffect(() => { userRef.current?.focus(); }, []);
  useEffect(() => {
    if (lockedUntil <= now) return undefined;
    const id = setTimeout(() => setNow(Date.now()), 250);
    return () => clearTimeout(id);
  }, [lockedUntil, now]);
  const locked_s = Math.max(0, Math.ceil((lockedUntil - now) / 1000));

  const submit = async (ev) => {
    ev.preventDefault();
    const f = new FormData(ev.currentTarget);
    setBusy(true);
    setError('');
    try {
      onLogin(await login(String(f.get('user')), String(f.get('password'))));
    } catch (e) {
      if (e.status === 401) setError('Wrong user name or password.');
      else if (e.status === 429) {
        const s = e.retry_after_s ?? 60;
        setLockedUntil(Date.now() + s * 1000);
        setNow(Date.now());
        setError(`Too many failed logins: locked out for ${s} s.`);
      } else setError(explain(e));
    } finally {
      setBusy(false);
    }
  };

  return html`<main id="main" class="login" data-view="login">
    <h1 tabindex="-1">insoled: log in</h1>
    ${notice && html`<p class="notice" role="status" id="login-notice">${notice}</p>`}
    <form onSubmit=${submit} aria-describedby="login-error">
      <label for="user">User name</label>
      <input id="user" name="user" autocomplete="username" required ref=${userRef} />
      <label for="password">Password</label>
      <input id="password" name="password" type="password" autocomplete="current-password" required />
      <button type="submit" disabled=${busy || locked_s > 0}>${locked_s > 0 ? `Locked: ${locked_s} s` : 'Log in'}</button>
    </form>
    <p id="login-error" class="error" role="alert">${error}</p>
  </main>`;
}
