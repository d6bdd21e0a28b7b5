// `npm run bench`: bundles bench/main.ts (TypeScript, with the library's sources) with
// rolldown, the bundler Vite uses, into node_modules/.cache, and runs it in this process.
// The peers stay external and load from node_modules as any user of them would.
import { build } from "rolldown";
import { pathToFileURL } from "node:url";
import { resolve } from "node:path";

const file = resolve("node_modules/.cache/curvelab-bench/main.mjs");
await build({
  input: "bench/main.ts",
  platform: "node",
  external: (id) => !id.startsWith(".") && !id.startsWith("/") && !/^[A-Za-z]:/.test(id),
  logLevel: "warn",
  output: { file, format: "esm", sourcemap: false },
});
await import(pathToFileURL(file).href);
