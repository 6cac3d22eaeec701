// htm bound to preact: html`<div>...</div>` everywhere in the views.
import { h } from 'preact';
import htm from 'htm';
export const html = htm.bind(h);
