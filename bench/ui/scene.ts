/**
 * The benchmark's copy of the app page, for builds of the app that do not yet open a scene
 * from the URL hash: the same `mountLab` and page styles as src/ui/main.ts, with the scene
 * read from `#<encodeState(scene)>`. Only `npm run bench:ui` builds it; the site does not
 * ship it.
 */
import { decodeState } from "../../src/state/codec.js";
import { mountLab } from "../../src/ui/lab.js";
import { PresetsMenu } from "../../src/ui/presets-menu.js";
import pageCss from "../../src/ui/page.css?inline";

const sheet = new CSSStyleSheet();
sheet.replaceSync(pageCss);
document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];

const root = document.getElementById("app");
const r = decodeState(location.hash);
if (root) mountLab(root, { ...(r.ok ? { scene: r.scene } : {}), scenesMenu: (ctx) => new PresetsMenu(ctx) });
if (!r.ok) console.error(`curvelab bench: ${r.error}`);
