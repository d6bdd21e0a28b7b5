/**
 * The "Tutorial scenes" menu: every preset, grouped (Figures, Exercises, Ideas), each with
 * its title and section. A menu button opens it; arrow keys move through the items, Escape
 * closes it. The scenes are not part of the page's first download (./on-demand.ts): the menu
 * fetches them once the page is idle after its first drawing, or sooner when the pointer or
 * the focus comes to its button; a menu opened before they have arrived says so.
 */
import type { Preset } from "../state/presets.js";
import type { LabContext } from "./context.js";
import { h, nextId } from "./dom.js";
import { menuKey } from "./menu-button.js";
import { presets } from "./on-demand.js";

const GROUPS: Preset["group"][] = ["Figures", "Exercises", "Ideas"];

export class PresetsMenu {
  readonly el: HTMLElement;
  readonly #app: LabContext;
  readonly #button: HTMLButtonElement;
  readonly #menu: HTMLElement;
  #items: HTMLButtonElement[] = [];
  /** The menu's text while the scenes are on their way, or after they failed to arrive. */
  readonly #status: HTMLElement;
  #filled = false;
  readonly #outside = (e: Event) => {
    if (!this.el.contains(e.composedPath()[0] as Node) && !e.composedPath().includes(this.el)) this.close();
  };

  constructor(app: LabContext) {
    this.#app = app;
    const id = nextId("cl-menu");
    this.#button = h("button", { type: "button", class: "cl-btn cl-btn-menu", "aria-haspopup": "menu", "aria-expanded": "false", "aria-controls": id }, "Tutorial scenes");
    this.#status = h("p", { class: "cl-menu-status", role: "status" }, "Loading the tutorial scenes…");
    this.#menu = h("div", { class: "cl-menu", id, role: "menu", "aria-label": "Tutorial scenes", "aria-busy": "true", hidden: true }, this.#status);
    this.el = h("div", { class: "cl-menu-wrap" }, this.#button, this.#menu);
    // Failures here are silent: opening the menu asks again and explains.
    const fetch = () => void presets.get().catch(() => {});
    this.#button.addEventListener("pointerenter", fetch, { once: true });
    this.#button.addEventListener("focus", fetch, { once: true });
    const view = this.el.ownerDocument.defaultView;
    if (view?.requestIdleCallback) view.requestIdleCallback(fetch, { timeout: 3000 });
    else view?.setTimeout(fetch, 1000);
    this.#button.addEventListener("click", () => (this.#menu.hidden ? this.open() : this.close()));
    this.#button.addEventListener("keydown", (e) => {
      if (e.key === "ArrowDown") {
        e.preventDefault();
        if (this.#menu.hidden) this.open();
        else this.#focusCurrent();
      } else if (e.key === "Escape" && !this.#menu.hidden) {
        // Focus is still on the button while the scenes are on their way.
        e.preventDefault();
        this.close(true);
      }
    });
    this.#menu.addEventListener("keydown", (e) => this.#key(e));
  }

  /** The groups of menu items, made once the scenes have arrived. */
  #fill(list: readonly Preset[]): void {
    this.#filled = true;
    this.#items = [];
    const groups = GROUPS.map((g) => {
      const inGroup = list.filter((p) => p.group === g);
      if (!inGroup.length) return null;
      const gid = nextId("cl-g");
      return h(
        "div",
        { class: "cl-menu-group", role: "group", "aria-labelledby": gid },
        h("div", { class: "cl-menu-heading", id: gid, role: "presentation" }, g),
        ...inGroup.map((p) => {
          const item = h(
            "button",
            { type: "button", role: "menuitem", class: "cl-menu-item", tabindex: -1, "data-preset": p.id, onclick: () => this.#pick(p.id) },
            h("span", { class: "cl-menu-title" }, p.title),
            h("span", { class: "cl-menu-section" }, p.section),
          );
          this.#items.push(item);
          return item;
        }),
      );
    });
    this.#menu.replaceChildren(...groups.filter((g) => g !== null));
    this.#menu.removeAttribute("aria-busy");
  }

  #focusCurrent(): void {
    const cur = this.#items.find((i) => i.dataset.preset === this.#app.store.scene.preset) ?? this.#items[0];
    cur?.focus();
  }

  open(): void {
    this.#menu.hidden = false;
    this.#button.setAttribute("aria-expanded", "true");
    this.el.ownerDocument.addEventListener("pointerdown", this.#outside, true);
    if (this.#filled) {
      this.#focusCurrent();
      return;
    }
    this.#status.textContent = "Loading the tutorial scenes…";
    this.#status.setAttribute("role", "status");
    this.#menu.setAttribute("aria-busy", "true");
    presets.get().then(
      (m) => {
        if (!this.#filled) this.#fill(m.PRESETS);
        // Focus moves into the menu only if it is still open.
        if (!this.#menu.hidden) this.#focusCurrent();
      },
      () => {
        this.#status.textContent = "The tutorial scenes could not be loaded: the connection may be down, or the site was updated since this page was opened. Reload the page to try again; your scene is kept.";
        this.#status.setAttribute("role", "alert");
        this.#menu.removeAttribute("aria-busy");
      },
    );
  }

  close(focusButton = false): void {
    if (this.#menu.hidden) return;
    this.#menu.hidden = true;
    this.#button.setAttribute("aria-expanded", "false");
    this.el.ownerDocument.removeEventListener("pointerdown", this.#outside, true);
    if (focusButton) this.#button.focus();
  }

  #pick(id: string): void {
    this.close(true);
    this.#app.loadPreset(id);
  }

  #key(e: KeyboardEvent): void {
    menuKey(e, this.#items, (focusButton) => this.close(focusButton));
  }

  destroy(): void {
    this.el.ownerDocument.removeEventListener("pointerdown", this.#outside, true);
  }
}
