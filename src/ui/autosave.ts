/**
 * The scene kept in the browser (localStorage), so that work survives a reload without a
 * link. Two slots: the current scene, and the previous one — saved work that a link
 * replaced, kept until the user restores it or another link replaces it. Stored as the
 * scene's JSON (exact, unlike a link's 1/100 unit), and read back through repairScene like
 * any file, since storage can hold anything. Storage may be missing or full (private
 * windows, sandboxed frames): then nothing is saved and nothing breaks.
 */
import { repairScene } from "../state/repair.js";
import type { Scene } from "../state/scene.js";

export const AUTOSAVE_KEY = "curvelab:scene";
export const PREVIOUS_KEY = "curvelab:previous-scene";

/** The page's localStorage, or null where reading it throws (storage disabled). */
export function browserStorage(): Storage | null {
  try {
    const s = globalThis.localStorage;
    return s ?? null;
  } catch {
    return null;
  }
}

export class SceneStore {
  readonly #storage: Storage | null;

  constructor(storage: Storage | null) {
    this.#storage = storage;
  }

  #read(key: string): Scene | null {
    try {
      const text = this.#storage?.getItem(key);
      if (!text) return null;
      const r = repairScene(JSON.parse(text));
      return r.ok ? r.scene : null;
    } catch {
      return null;
    }
  }

  #write(key: string, scene: Scene | null): boolean {
    try {
      if (!this.#storage) return false;
      if (scene) this.#storage.setItem(key, JSON.stringify(scene));
      else this.#storage.removeItem(key);
      return true;
    } catch {
      return false;
    }
  }

  /** The autosaved scene, or null. */
  load(): Scene | null {
    return this.#read(AUTOSAVE_KEY);
  }
  /** Saves the scene; false when the browser refused. */
  save(scene: Scene): boolean {
    return this.#write(AUTOSAVE_KEY, scene);
  }
  /** The scene a link replaced, or null. */
  previous(): Scene | null {
    return this.#read(PREVIOUS_KEY);
  }
  keepPrevious(scene: Scene | null): boolean {
    return this.#write(PREVIOUS_KEY, scene);
  }
}
