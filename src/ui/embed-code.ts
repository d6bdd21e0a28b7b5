/**
 * The snippets behind "Copy embed code": the `<curve-lab>` element for pages that may load a
 * script, and an iframe of the embed page for hosts that allow only iframes. Plain strings,
 * no DOM, so they are tested as text. Every value is escaped for an HTML attribute or text,
 * though the state itself uses only URL-safe characters.
 */
import { FAMILY_LABELS, type Scene } from "../state/scene.js";
import { presets } from "./on-demand.js";

export interface EmbedOptions {
  /** The scene as encodeState gives it. */
  readonly state: string;
  /** The folder of the curvelab site, ending in "/" (where index.html, embed.html and curve-lab.js live). */
  readonly base: string;
  /** View only: pan, zoom and the parameter slider still work. */
  readonly readonly?: boolean;
  /** Height in CSS pixels. */
  readonly height?: number;
  /** A short description, the placeholder's text and the iframe's title. */
  readonly title: string;
}

/** Default height of an embed, in CSS pixels. */
export const EMBED_HEIGHT = 480;

/** Text safe inside an HTML attribute value in double quotes, or as element text. */
export function htmlText(s: string): string {
  return s.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
}

/**
 * What a scene shows, in a few words: its preset's title (once the tutorial scenes have been
 * fetched, see on-demand.ts), or its curve families.
 */
export function sceneTitle(scene: Scene): string {
  const p = scene.preset ? presets.now()?.findPreset(scene.preset) : undefined;
  if (p) return p.title;
  const names = [...new Set(scene.curves.map((c) => FAMILY_LABELS[c.family]))];
  if (names.length === 0) return "Interactive curve";
  return `Interactive curve: ${names.slice(0, 3).join(", ")}${names.length > 3 ? ", …" : ""}`;
}

function height(o: EmbedOptions): number {
  const h = Math.round(o.height ?? EMBED_HEIGHT);
  return Number.isFinite(h) ? Math.min(4000, Math.max(160, h)) : EMBED_HEIGHT;
}

/**
 * The element snippet: the script (once per page is enough) and the element, with fallback
 * content that reads well before the script runs or without it: the title and a link that
 * opens the same scene in the app.
 */
export function elementSnippet(o: EmbedOptions): string {
  const base = htmlText(o.base);
  const state = htmlText(o.state);
  // `fit`: the embed frames the curves in its own box, which is rarely the size of the
  // canvas the scene was made on.
  const attrs = [`state="${state}"`, `height="${height(o)}px"`, "fit", o.readonly ? "readonly" : ""].filter(Boolean).join(" ");
  return [
    `<script type="module" src="${base}curve-lab.js"></script>`,
    `<curve-lab ${attrs}>`,
    `  ${htmlText(o.title)} — <a href="${base}index.html#${state}">open it in curvelab</a>.`,
    `</curve-lab>`,
  ].join("\n");
}

/** The iframe snippet: the embed page with the scene in its hash. */
export function iframeSnippet(o: EmbedOptions): string {
  const src = `${o.base}embed.html?${o.readonly ? "readonly&" : ""}fit#${o.state}`;
  return `<iframe src="${htmlText(src)}" title="${htmlText(o.title)}" width="100%" height="${height(o)}" loading="lazy"></iframe>`;
}
