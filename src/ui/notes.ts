/**
 * The preset's notes above the canvas: its title, the tutorial section, and what to notice.
 * Embedded (`folded`), the text waits behind a "What to notice" button, since the page
 * around the embed has its own words and the canvas needs the height.
 *
 * The notes live with the tutorial scenes, which are fetched on demand: a scene that names a
 * preset starts the download, and the notes appear when it has arrived (`pending` until then).
 */
import type { Scene } from "../state/scene.js";
import { h, nextId, setText } from "./dom.js";
import { presets } from "./on-demand.js";

export class Notes {
  readonly el: HTMLElement;
  readonly #title: HTMLElement;
  readonly #section: HTMLElement;
  readonly #group: HTMLElement;
  readonly #text: HTMLElement;
  #hiddenFor: string | null = null;
  #shown: string | null = null;
  readonly #arrived: () => void;
  readonly #failed: () => void;
  /** The preset whose notes are being fetched, or whose download failed (not asked again). */
  #loading: string | null = null;
  #failedFor: string | null = null;

  /** `arrived` runs when the tutorial scenes have been fetched; `failed` when they could not be. */
  constructor(folded = false, arrived: () => void = () => {}, failed: () => void = () => {}) {
    this.#arrived = arrived;
    this.#failed = failed;
    this.#title = h("h2", { class: "cl-notes-title" });
    this.#section = h("span", { class: "cl-badge" });
    this.#group = h("span", { class: "cl-badge cl-badge-quiet" });
    this.#text = h("p", { class: "cl-notes-text" });
    const close = h("button", { type: "button", class: "cl-btn cl-btn-icon cl-notes-close", "aria-label": "Hide notes", onclick: () => this.#hide() }, "×");
    let more: HTMLButtonElement | null = null;
    if (folded) {
      const tid = nextId("cl-notes");
      this.#text.id = tid;
      this.#text.hidden = true;
      more = h("button", { type: "button", class: "cl-btn cl-btn-small cl-btn-quiet", "aria-expanded": "false", "aria-controls": tid }, "What to notice");
      more.addEventListener("click", () => {
        this.#text.hidden = !this.#text.hidden;
        more!.setAttribute("aria-expanded", String(!this.#text.hidden));
      });
    }
    this.el = h("aside", { class: `cl-notes${folded ? " is-folded" : ""}`, "aria-label": "About this scene" }, h("div", { class: "cl-notes-head" }, this.#title, this.#section, this.#group, more, close), this.#text);
    this.el.hidden = true;
  }

  #hide(): void {
    this.#hiddenFor = this.#shown;
    this.el.hidden = true;
  }

  /** Whether the notes of the scene last drawn are still on their way. */
  get pending(): boolean {
    return this.#loading !== null;
  }

  #fetch(id: string): void {
    if (this.#loading === id || this.#failedFor === id) return;
    this.#loading = id;
    presets.get().then(
      () => {
        this.#loading = null;
        this.#arrived();
      },
      () => {
        this.#loading = null;
        this.#failedFor = id;
        this.#failed();
      },
    );
  }

  update(scene: Scene): void {
    const mod = presets.now();
    if (scene.preset && !mod) this.#fetch(scene.preset);
    const p = scene.preset && mod ? mod.findPreset(scene.preset) : undefined;
    const id = p?.id ?? null;
    if (id !== this.#shown) {
      this.#shown = id;
      if (p) {
        setText(this.#title, p.title);
        setText(this.#section, p.section);
        setText(this.#group, p.group === "Figures" ? "Figure" : p.group === "Exercises" ? "Exercise" : "Idea");
        setText(this.#text, p.notes);
      }
    }
    this.el.hidden = !p || this.#hiddenFor === id;
  }
}
