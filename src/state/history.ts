/**
 * Undo and redo over scenes. A history is a plain value: every operation returns a new one.
 *
 * Two kinds of change reach it. `commit` records an edit (a point moved, a setting
 * changed); consecutive commits with the same `key` merge into one step, so a whole drag or a
 * slider sweep is undone at once. `replace` changes what is not an edit (the view, the
 * parameter slider, the overlays, the selection) without a step. Undoing an edit keeps those
 * display fields as they are now, so undo never pans the view or moves the slider; a
 * commit marked `whole` (loading a preset or another scene) is undone in full.
 */
import type { Scene } from "./scene.js";

/** Display fields an ordinary undo leaves as they are. */
export const DISPLAY_FIELDS = ["view", "t", "show", "panels", "powerOrder", "compare"] as const;

interface Step {
  readonly scene: Scene;
  /** The edit that led away from `scene`: its merge key and whether it replaced everything. */
  readonly key: string | null;
  readonly whole: boolean;
}

export interface History {
  readonly past: readonly Step[];
  readonly present: Scene;
  readonly future: readonly Step[];
}

/** How many steps are kept. */
export const HISTORY_LIMIT = 200;

export function createHistory(scene: Scene): History {
  return { past: [], present: scene, future: [] };
}

export interface CommitOptions {
  /** Commits with the same non-null key in a row are one step. */
  readonly key?: string | null;
  /** Undo restores the whole earlier scene, display fields included. */
  readonly whole?: boolean;
}

/** Records `next` as an edit of the present scene. A commit that changes nothing is ignored. */
export function commit(h: History, next: Scene, options: CommitOptions = {}): History {
  if (next === h.present) return h;
  const key = options.key ?? null;
  const whole = options.whole ?? false;
  const last = h.past[h.past.length - 1];
  if (key !== null && last && last.key === key && h.future.length === 0) {
    return { past: h.past, present: next, future: [] };
  }
  const past = [...h.past, { scene: h.present, key, whole }];
  if (past.length > HISTORY_LIMIT) past.splice(0, past.length - HISTORY_LIMIT);
  return { past, present: next, future: [] };
}

/** Changes the present scene without an undo step (view, slider, overlays, selection). */
export function replace(h: History, next: Scene): History {
  return next === h.present ? h : { ...h, present: next };
}

/** Ends any merging: the next commit starts a new step even with the same key. */
export function seal(h: History): History {
  const last = h.past[h.past.length - 1];
  if (!last || last.key === null) return h;
  return { ...h, past: [...h.past.slice(0, -1), { ...last, key: null }] };
}

function keepDisplay(target: Scene, from: Scene): Scene {
  const out: Scene = { ...target };
  for (const f of DISPLAY_FIELDS) (out as unknown as Record<string, unknown>)[f] = from[f];
  // The selection may point past the end of the restored curves.
  if (!out.curves[out.selected]) out.selected = 0;
  if (out.selectedPoint >= (out.curves[out.selected]?.points.length ?? 0)) out.selectedPoint = -1;
  return out;
}

export const canUndo = (h: History): boolean => h.past.length > 0;
export const canRedo = (h: History): boolean => h.future.length > 0;

/** Steps back one edit. */
export function undo(h: History): History {
  const step = h.past[h.past.length - 1];
  if (!step) return h;
  const present = step.whole ? step.scene : keepDisplay(step.scene, h.present);
  return { past: h.past.slice(0, -1), present, future: [...h.future, { scene: h.present, key: null, whole: step.whole }] };
}

/** Steps forward one undone edit. */
export function redo(h: History): History {
  const step = h.future[h.future.length - 1];
  if (!step) return h;
  const present = step.whole ? step.scene : keepDisplay(step.scene, h.present);
  return { past: [...h.past, { scene: h.present, key: null, whole: step.whole }], present, future: h.future.slice(0, -1) };
}
