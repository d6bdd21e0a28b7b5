/** The app page: the curve lab, full window. */
import { mountLab } from "./lab.js";
import pageCss from "./page.css?inline";

const sheet = new CSSStyleSheet();
sheet.replaceSync(pageCss);
document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];

const root = document.getElementById("app");
if (root) mountLab(root);
