/** Builds bench/ui/scene.html (a scene from the URL hash) for `npm run bench:ui`, outside the site. */
import { fileURLToPath } from "node:url";
import { defineConfig } from "vite";

const here = fileURLToPath(new URL(".", import.meta.url));

export default defineConfig({
  root: here,
  base: "./",
  logLevel: "warn",
  build: {
    outDir: fileURLToPath(new URL("../../dist/bench-ui", import.meta.url)),
    emptyOutDir: true,
    rollupOptions: { input: { scene: fileURLToPath(new URL("scene.html", import.meta.url)) } },
  },
});
