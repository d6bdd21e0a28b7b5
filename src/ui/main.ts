/** The app page: the curve lab, full window, its scene in the link and in the browser. */
import { startApp } from "./app.js";
import pageCss from "./page.css?inline";

const sheet = new CSSStyleSheet();
sheet.replaceSync(pageCss);
document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];

const root = document.getElementById("app");
if (root) startApp(root);
