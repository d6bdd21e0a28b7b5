/**
 * embed.html, the page for hosts that allow only iframes: one `<curve-lab>` filling the
 * frame, its scene from the hash (`embed.html#<state>`), options from the query
 * (`?readonly&panels=blending,matrix&theme=dark&fit`). A new hash replaces the scene — the
 * embedding page chose it — and the reader's changes are written back to the hash, so the
 * frame's own "Open in full app" and a reload keep them.
 */
import { CurveLabElement } from "./curve-lab.js";
import { defineCurveLab } from "./define.js";

defineCurveLab("curve-lab", { appUrl: new URL("./index.html", location.href).href });

const el = document.querySelector<CurveLabElement>("curve-lab");
if (el) {
  const q = new URLSearchParams(location.search);
  for (const name of ["readonly", "panels", "theme", "preset", "fit"]) {
    const v = q.get(name);
    if (v !== null) el.setAttribute(name, v);
  }
  const fromHash = () => {
    const text = location.hash.slice(1);
    if (text) el.setAttribute("state", text);
  };
  fromHash();
  window.addEventListener("hashchange", fromHash);
  el.addEventListener("change", (e) => {
    const text = (e as CustomEvent<string>).detail;
    history.replaceState(history.state, "", `#${text}`);
    // The attribute follows, so that the element does not take its own news for a new scene.
    el.setAttribute("state", text);
  });
}
