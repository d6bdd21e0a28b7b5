/**
 * A small menu button (the app's "File" menu): a button that opens a list of actions; arrow
 * keys move through them, Escape closes the list, a click outside closes it.
 */
import { h, nextId } from "./dom.js";

export interface MenuItem {
  readonly label: string;
  readonly run: () => void;
  /** Asked each time the menu opens; a hidden item is not shown. */
  readonly hidden?: () => boolean;
}

export class MenuButton {
  readonly el: HTMLElement;
  readonly #button: HTMLButtonElement;
  readonly #menu: HTMLElement;
  readonly #items: { item: MenuItem; el: HTMLButtonElement }[];
  readonly #outside = (e: Event) => {
    if (!e.composedPath().includes(this.el)) this.close();
  };

  constructor(label: string, items: readonly MenuItem[], title?: string) {
    const id = nextId("cl-menu");
    this.#button = h("button", { type: "button", class: "cl-btn cl-btn-menu", "aria-haspopup": "menu", "aria-expanded": "false", "aria-controls": id, title }, label);
    this.#items = items.map((item) => ({
      item,
      el: h("button", { type: "button", role: "menuitem", class: "cl-menu-item", tabindex: -1, onclick: () => this.#pick(item) }, item.label),
    }));
    this.#menu = h("div", { class: "cl-menu cl-menu-small", id, role: "menu", "aria-label": label, hidden: true }, ...this.#items.map((i) => i.el));
    this.el = h("div", { class: "cl-menu-wrap" }, this.#button, this.#menu);
    this.#button.addEventListener("click", () => (this.#menu.hidden ? this.open() : this.close()));
    this.#button.addEventListener("keydown", (e) => {
      if (e.key === "ArrowDown") {
        e.preventDefault();
        this.open();
      }
    });
    this.#menu.addEventListener("keydown", (e) => this.#key(e));
  }

  #visible(): HTMLButtonElement[] {
    return this.#items.filter((i) => !i.el.hidden).map((i) => i.el);
  }

  open(): void {
    for (const { item, el } of this.#items) el.hidden = item.hidden?.() ?? false;
    this.#menu.hidden = false;
    this.#button.setAttribute("aria-expanded", "true");
    this.#visible()[0]?.focus();
    this.el.ownerDocument.addEventListener("pointerdown", this.#outside, true);
  }

  close(focusButton = false): void {
    if (this.#menu.hidden) return;
    this.#menu.hidden = true;
    this.#button.setAttribute("aria-expanded", "false");
    this.el.ownerDocument.removeEventListener("pointerdown", this.#outside, true);
    if (focusButton) this.#button.focus();
  }

  #pick(item: MenuItem): void {
    this.close(true);
    item.run();
  }

  #key(e: KeyboardEvent): void {
    menuKey(e, this.#visible(), (focusButton) => this.close(focusButton));
  }

  destroy(): void {
    this.el.ownerDocument.removeEventListener("pointerdown", this.#outside, true);
  }
}

/**
 * The keys of an open menu, shared by the menus of the app: arrows, Home and End move through
 * `items`, Escape closes and gives the focus back to the menu's button, Tab closes.
 */
export function menuKey(e: KeyboardEvent, items: readonly HTMLButtonElement[], close: (focusButton: boolean) => void): void {
  const i = items.indexOf(e.target as HTMLButtonElement);
  const go = (k: number) => items[(k + items.length) % items.length]?.focus();
  switch (e.key) {
    case "ArrowDown": go(i + 1); break;
    case "ArrowUp": go(i - 1); break;
    case "Home": go(0); break;
    case "End": go(items.length - 1); break;
    case "Escape": close(true); break;
    case "Tab": close(false); return;
    default: return;
  }
  e.preventDefault();
}
