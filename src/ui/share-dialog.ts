/**
 * The dialogs of sharing: "Copy embed code" (the element snippet and the iframe snippet,
 * each with its own Copy button, read-only and height options), and the fallback shown when
 * the browser refuses the clipboard (the text, selected, to copy by hand). A native <dialog>:
 * focus stays inside while it is open, Escape closes it.
 */
import { copyText } from "./clipboard.js";
import { h, nextId } from "./dom.js";
import { EMBED_HEIGHT, elementSnippet, iframeSnippet, type EmbedOptions } from "./embed-code.js";

/** What to do when the clipboard refused: the text is selected. */
const BY_HAND = "The text is selected: press Ctrl+C (⌘C) to copy it.";

function codeBlock(label: string, text: () => string, onCopied: (what: string) => void): { el: HTMLElement; refresh(): void } {
  const id = nextId("cl-code");
  const area = h("textarea", { id, class: "cl-code", readonly: true, rows: label === "Element" ? 6 : 4, spellcheck: "false" });
  const note = h("span", { class: "cl-copied", role: "status" });
  const button = h("button", {
    type: "button",
    class: "cl-btn cl-btn-small",
    onclick: async () => {
      const r = await copyText(area.value);
      if (!r.ok) {
        area.focus();
        area.select();
      }
      note.textContent = r.ok ? "Copied." : `${r.reason} ${BY_HAND}`;
      note.classList.toggle("is-refused", !r.ok);
      if (r.ok) onCopied(label);
    },
  }, `Copy ${label.toLowerCase()}`);
  area.addEventListener("focus", () => area.select());
  const refresh = () => {
    area.value = text();
    note.textContent = "";
    note.classList.remove("is-refused");
  };
  refresh();
  return { el: h("div", {}, h("h3", {}, h("label", { for: id }, label)), area, h("div", { class: "cl-dialog-row" }, button, note)), refresh };
}

function dialogShell(root: HTMLElement, title: string, ...content: Node[]): HTMLDialogElement {
  const tid = nextId("cl-dlg");
  const dialog = h("dialog", { class: "cl-dialog", "aria-labelledby": tid });
  const close = h("button", { type: "button", class: "cl-btn", onclick: () => dialog.close() }, "Close");
  dialog.append(h("h2", { id: tid }, title), ...content, h("div", { class: "cl-dialog-end" }, close));
  dialog.addEventListener("close", () => dialog.remove());
  root.append(dialog);
  dialog.showModal();
  return dialog;
}

/** Shows text to copy by hand, selected, and why the copy did not happen (`reason`). */
export function showCopyFallback(root: HTMLElement, title: string, text: string, reason: string): void {
  const block = codeBlock("Link", () => text, () => undefined);
  const dialog = dialogShell(root, title, h("p", { class: "cl-copy-refused" }, `${reason} ${BY_HAND}`), block.el);
  const area = dialog.querySelector("textarea");
  area?.focus();
  area?.select();
}

/** "Copy embed code": both snippets for the scene as it is now. */
export function showEmbedDialog(root: HTMLElement, base: Omit<EmbedOptions, "readonly" | "height">, onCopied: (what: string) => void): void {
  let readonly = false;
  let height = EMBED_HEIGHT;
  const opts = (): EmbedOptions => ({ ...base, readonly, height });
  const element = codeBlock("Element", () => elementSnippet(opts()), onCopied);
  const iframe = codeBlock("Iframe", () => iframeSnippet(opts()), onCopied);
  const refresh = () => {
    element.refresh();
    iframe.refresh();
  };
  const roId = nextId("cl-ro");
  const hId = nextId("cl-h");
  const ro = h("input", { type: "checkbox", id: roId });
  ro.addEventListener("change", () => {
    readonly = ro.checked;
    refresh();
  });
  const hi = h("input", { type: "number", id: hId, class: "cl-num", min: 160, max: 4000, step: 20, value: String(EMBED_HEIGHT) });
  hi.addEventListener("input", () => {
    const v = Number(hi.value);
    if (Number.isFinite(v) && v >= 160 && v <= 4000) {
      height = v;
      refresh();
    }
  });
  dialogShell(
    root,
    "Embed this scene",
    h("p", {}, "Paste the element into a course page that may load a script: it starts when it scrolls into view and works under a strict Content-Security-Policy. Where only iframes are allowed (many LMS pages), use the iframe."),
    h(
      "div",
      { class: "cl-dialog-row" },
      h("span", { class: "cl-check" }, ro, h("label", { for: roId }, "Read-only (no editing; pan, zoom and t still work)")),
      h("span", { class: "cl-check" }, h("label", { for: hId }, "Height"), hi, "px"),
    ),
    element.el,
    iframe.el,
  );
}
