/**
 * The app's single source of truth: the scene, inside an undo history, and the library
 * curves built from it. Curves are built lazily and memoized by the identity of their state
 * (the actions share untouched curves), so a frame rebuilds only what an edit changed, and
 * undo/redo back to an earlier state costs no rebuild at all.
 */
import { build, type Built } from "../state/build.js";
import { rebuildMoved } from "../state/rebuild.js";
import { canRedo, canUndo, commit, createHistory, redo, replace, seal, undo, type CommitOptions, type History } from "../state/history.js";
import type { CurveState, Family, Scene } from "../state/scene.js";
import type { PolyCurve } from "../lib/polynomial.js";

export type Good = Extract<Built, { ok: true }> & { curve: PolyCurve };

export interface Entry {
  readonly state: CurveState;
  readonly built: Built;
  /** The last curve that built, shown while the state is in error (null if it never built). */
  readonly good: Good | null;
}

const builds = new WeakMap<CurveState, Built>();
const compareBuilds = new WeakMap<CurveState, Map<Family, Built>>();

/**
 * build(), memoized per state object. With the state it replaces (`prev`, whose build is
 * known), a move of points reuses the old segments (see rebuild.ts).
 */
export function built(state: CurveState, prev?: CurveState): Built {
  let b = builds.get(state);
  if (!b) {
    const pb = prev ? builds.get(prev) : undefined;
    b = (prev && pb && rebuildMoved(prev, pb, state)) || build(state);
    builds.set(state, b);
  }
  return b;
}

/** The same points under another family (the side-by-side locality view). */
export function builtAs(state: CurveState, family: Family): Built {
  let m = compareBuilds.get(state);
  if (!m) compareBuilds.set(state, (m = new Map()));
  let b = m.get(family);
  if (!b) m.set(family, (b = build({ ...state, family })));
  return b;
}

export class Store {
  #h: History;
  #entries: Entry[] = [];
  #for: readonly CurveState[] | null = null;
  #compareGood: Good | null = null;
  readonly #listeners = new Set<(scene: Scene) => void>();

  constructor(scene: Scene) {
    this.#h = createHistory(scene);
  }

  get scene(): Scene {
    return this.#h.present;
  }
  get canUndo(): boolean {
    return canUndo(this.#h);
  }
  get canRedo(): boolean {
    return canRedo(this.#h);
  }

  /** One entry per curve, rebuilt only for states that changed. */
  entries(): readonly Entry[] {
    const curves = this.scene.curves;
    if (curves === this.#for) return this.#entries;
    const prev = this.#entries;
    this.#entries = curves.map((state, i) => {
      const old = prev[i];
      if (old && old.state === state) return old;
      const b = built(state, old?.state);
      const good = b.ok ? (b as Good) : (old?.good ?? null);
      return { state, built: b, good };
    });
    this.#for = curves;
    return this.#entries;
  }

  /** The selected curve's points under the compare family, and its last good build. */
  compare(): { built: Built; good: Good | null } | null {
    const s = this.scene;
    const sel = s.curves[s.selected];
    if (!s.compare || !sel) return null;
    const b = builtAs(sel, s.compare);
    if (b.ok) this.#compareGood = b as Good;
    return { built: b, good: b.ok ? (b as Good) : this.#compareGood };
  }

  #set(h: History): void {
    if (h === this.#h) return;
    this.#h = h;
    for (const f of this.#listeners) f(h.present);
  }

  /** An edit (see history.ts for keys and whole-scene commits). */
  commit(next: Scene, options?: CommitOptions): void {
    this.#set(commit(this.#h, next, options));
  }
  /** A change that is not an edit: view, slider, overlays, selection. */
  replace(next: Scene): void {
    this.#set(replace(this.#h, next));
  }
  /** Ends a merged run of commits (the end of a drag). */
  seal(): void {
    this.#h = seal(this.#h);
  }
  undo(): void {
    this.#set(undo(this.#h));
  }
  redo(): void {
    this.#set(redo(this.#h));
  }

  subscribe(f: (scene: Scene) => void): () => void {
    this.#listeners.add(f);
    return () => this.#listeners.delete(f);
  }
}
