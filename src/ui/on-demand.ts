/**
 * Parts of the lab that a page fetches only when it needs them, each a chunk of its own: the
 * tutorial scenes (their data and notes), the constraint lab panel, and the app's share and
 * export code. A page that draws the default scene never downloads them.
 *
 * `get()` starts the download once and returns the module; `now()` gives it synchronously
 * once it has arrived (null before), so drawing code can ask without waiting. A failed
 * download is not remembered here, so the next `get()` asks again; but browsers may keep the
 * failure of a module URL for the life of the page, so the caller shows `loadFailed(...)`,
 * which asks for a reload, in place of the missing part.
 */
import type * as PresetsModule from "../state/presets.js";
import type { LabMessage } from "./messages.js";

export interface OnDemand<T> {
  /** The module, once it has arrived; null before. */
  now(): T | null;
  /** Starts the download (once) and resolves with the module. */
  get(): Promise<T>;
}

export function onDemand<T>(load: () => Promise<T>): OnDemand<T> {
  let value: T | null = null;
  let pending: Promise<T> | null = null;
  return {
    now: () => value,
    get() {
      pending ??= load().then(
        (m) => (value = m),
        (e: unknown) => {
          pending = null;
          throw e;
        },
      );
      return pending;
    },
  };
}

/** The tutorial scenes (src/state/presets.ts): fetched when a scene or an attribute names one, or the scenes menu opens. */
export const presets: OnDemand<typeof PresetsModule> = onDemand(() => import("../state/presets.js"));

/** The banner for a part that could not be downloaded (`what` starts the sentence). */
export function loadFailed(what: string, id: string): LabMessage {
  return {
    kind: "error",
    id,
    title: `${what} could not be loaded.`,
    text: "The connection may be down, or the site was updated since this page was opened. Reload the page to try again; your scene is kept.",
  };
}
