// The picture at the top of README.md: the curve lab on a tutorial scene, in Chromium.
//   node scripts/readme-shot.mjs [preset] [out.png]     (default: fig6-tensions, docs/images/curvelab.png)
// Builds nothing: it starts the Vite dev server on a free port, opens the app with the
// preset, waits until the lab is drawn, and saves a 1280×720 screenshot at device pixel ratio 1.
import { spawn } from "node:child_process";
import { chromium } from "@playwright/test";

const [preset = "fig6-tensions", out = "docs/images/curvelab.png"] = process.argv.slice(2);
const port = 5400 + Math.floor(Math.random() * 400);
const server = spawn("npx", ["vite", "--port", String(port), "--strictPort", "--host", "127.0.0.1"], { stdio: ["ignore", "pipe", "inherit"], detached: true });
const stop = () => {
  try {
    process.kill(-server.pid, "SIGTERM");
  } catch {}
};
try {
  let timer;
  await new Promise((ok, fail) => {
    server.stdout.on("data", (d) => String(d).includes(`${port}`) && ok());
    server.once("exit", () => fail(new Error("vite exited")));
    timer = setTimeout(() => fail(new Error("vite did not start")), 60_000);
  }).finally(() => clearTimeout(timer));
  const executablePath = process.env.CHROMIUM_PATH ?? "/usr/bin/chromium";
  const browser = await chromium.launch({ executablePath, args: ["--no-sandbox", "--disable-gpu"] });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1, colorScheme: "light" });
  await page.goto(`http://127.0.0.1:${port}/`);
  await page.locator(".cl-app[data-ready=true]").waitFor();
  await page.getByRole("button", { name: "Tutorial scenes" }).click();
  await page.locator(`[data-preset="${preset}"]`).click();
  await page.waitForTimeout(800);
  await page.screenshot({ path: out });
  await browser.close();
  console.log(`wrote ${out}`);
} finally {
  stop();
}
