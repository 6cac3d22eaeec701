// Small pieces shared by the views.
import { html } from './html.js';
import { zoneLabel } from '../lib/time.js';
import { stateLabel } from '../lib/format.js';

export const ErrorNote = ({ error }) => (error ? html`<p class="error" role="alert">${error}</p>` : null);

export const Loading = ({ what }) => html`<p class="muted" role="status">Loading ${what}…</p>`;

// "Times in Europe/Berlin, UTC+01:00": shown on every view that shows times.
export const ZoneNote = ({ tz, now }) => html`<p class="zone">Times in <strong>${tz ? zoneLabel(now, tz) : 'UTC'}</strong></p>`;

export const StateChip = ({ state }) => html`<span class=${`chip state-${state ?? 'unknown'}`}>${stateLabel(state)}</span>`;

// A labelled figure: <div><dt>label</dt><dd>value</dd></div> inside a <dl class="figures">.
export const Figure = ({ label, value, id }) => html`<div class="figure"><dt>${label}</dt><dd id=${id}>${value}</dd></div>`;
