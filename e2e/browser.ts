/**
 * Which Chromium the end-to-end tests drive: $CHROMIUM_PATH when set, else Debian's
 * /usr/bin/chromium, else the browser Playwright itself installed (if any).
 */
import { existsSync } from "node:fs";

export function chromiumPath(): string | undefined {
  const fromEnv = process.env.CHROMIUM_PATH;
  if (fromEnv) return fromEnv;
  for (const p of ["/usr/bin/chromium", "/usr/bin/chromium-browser"]) if (existsSync(p)) return p;
  return undefined;
}

/** Flags for a headless Chromium on a machine without a GPU or network. */
export const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--disable-gpu",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-quic",
];
