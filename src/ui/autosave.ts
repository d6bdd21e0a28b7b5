/**
 * The scene kept in the browser (localStorage), so that work survives a reload without a
 * link. Two slots: the current scene, and the previous one — saved work that a link
 * replaced, kept until the user restores it or another link replaces it. Stored as the
 * scene's JSON (exact, unlike a link's 1/100 unit), and read back through repairScene like
 * any file, since storage can hold anything. Storage may be missing or full (private
 * windows, sandboxed frames): then nothing is saved, nothing breaks, and the app says once
 * that the work will not be kept (notKeptMessage). A write that is refused leaves the last
 * scene that fitted; a later, smaller one is saved again.
 */
import { repairScene } from "../state/repair.js";
import type { Scene } from "../state/scene.js";
import type { LabMessage } from "./messages.js";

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

/** Why the browser did not keep a scene: no storage at all, or not enough room for it. */
export type StorageRefusal = "unavailable" | "full";

/** The kind of refusal an error of Storage's setItem stands for. */
export function refusalOf(error: unknown): StorageRefusal {
  const name = typeof error === "object" && error !== null && "name" in error ? String(error.name) : "";
  // Firefox names it NS_ERROR_DOM_QUOTA_REACHED; old WebKit threw code 22.
  const code = typeof error === "object" && error !== null && "code" in error ? Number(error.code) : 0;
  return name === "QuotaExceededError" || name === "NS_ERROR_DOM_QUOTA_REACHED" || code === 22 || code === 1014 ? "full" : "unavailable";
}

/** The notice that work is not kept across reloads, said once, politely, with what still works. */
export function notKeptMessage(why: StorageRefusal): LabMessage {
  return {
    kind: "info",
    id: "storage",
    title: "Your work will not be kept across reloads.",
    text: `${why === "full" ? "The browser's storage for this page is full." : "This browser does not let the page store anything (a private window, or storage turned off)."} Everything else works; to keep the scene, use Copy link or File › Export JSON.`,
  };
}

export class SceneStore {
  readonly #storage: Storage | null;
  #refusal: StorageRefusal | null = null;

  constructor(storage: Storage | null) {
    this.#storage = storage;
  }

  /** Why the last write was refused, or null when it worked. */
  get refusal(): StorageRefusal | null {
    return this.#refusal;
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
    if (!this.#storage) {
      this.#refusal = "unavailable";
      return false;
    }
    try {
      if (scene) this.#storage.setItem(key, JSON.stringify(scene));
      else this.#storage.removeItem(key);
      this.#refusal = null;
      return true;
    } catch (e) {
      this.#refusal = refusalOf(e);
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
