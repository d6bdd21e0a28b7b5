import { defineConfig, type Plugin } from "vitest/config";

/**
 * In development, /curve-lab.js is the element's site entry, as `npm run build` writes it
 * beside index.html; so the lecture-page samples and copied embed code work the same in both.
 */
function elementScript(): Plugin {
  return {
    name: "curvelab-element-script",
    configureServer(server) {
      server.middlewares.use((req, _res, next) => {
        if (req.url === "/curve-lab.js" || req.url?.startsWith("/curve-lab.js?")) req.url = "/src/element/site.ts";
        next();
      });
    },
  };
}

export default defineConfig({
  // Relative asset paths, so the built site works from any folder of any static host.
  base: "./",
  plugins: [elementScript()],
  build: {
    outDir: "dist/site",
    emptyOutDir: true,
    // The preload polyfill is an inline script, which a strict Content-Security-Policy blocks.
    modulePreload: { polyfill: false },
    rollupOptions: {
      input: {
        main: "index.html",
        embed: "embed.html",
        "embed-demo": "embed-demo.html",
        "embed-bench": "embed-bench.html",
      },
    },
  },
  test: {
    include: ["tests/**/*.test.ts"],
    environment: "node",
    testTimeout: 60_000,
  },
});
