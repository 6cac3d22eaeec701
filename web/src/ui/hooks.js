// Small hooks shared by the views.
import { useEffect, useRef, useState } from 'preact/hooks';
import { explain } from '../api.js';

// Runs load() now and every period_ms (null: once); {data, error, loading, reload}. A failed
// reload keeps the last data and shows the error beside it.
export function usePoll(load, deps, period_ms = null) {
  const [state, setState] = useState({ data: null, error: null, loading: true });
  const alive = useRef(true);
  const tick = useRef(0);
  const run = async () => {
    const mine = ++tick.current;
    try {
      const data = await load();
      if (alive.current && mine === tick.current) setState({ data, error: null, loading: false });
    } catch (e) {
      if (alive.current && mine === tick.current) setState((s) => ({ ...s, error: explain(e), loading: false }));
    }
  };
  useEffect(() => {
    alive.current = true;
    setState({ data: null, error: null, loading: true });
    run();
    const id = period_ms ? setInterval(run, period_ms) : null;
    return () => { alive.current = false; if (id) clearInterval(id); };
  }, deps);
  return { ...state, reload: run };
}

// The current time in seconds, updated every period_ms.
export function useNow(period_ms = 1000) {
  const [now, setNow] = useState(Date.now() / 1000);
  useEffect(() => {
    const id = setInterval(() => setNow(Date.now() / 1000), period_ms);
    return () => clearInterval(id);
  }, [period_ms]);
  return now;
}
