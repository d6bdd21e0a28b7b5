// Declarations for curvelab/element: tsc emits them for the element and everything it
// imports into a scratch folder; only the element's own files are kept, beside its bundle.
// They may refer to the state's declarations (dist/state, shipped too) but to nothing of the
// app's internals, which the package does not ship: that is checked here.
import { spawnSync } from "node:child_process";
import { copyFileSync, existsSync, readFileSync, readdirSync, rmSync } from "node:fs";
import { join } from "node:path";

const scratch = "dist/.element-types";
rmSync(scratch, { recursive: true, force: true });
const tsc = spawnSync("npx", ["tsc", "-p", "src/element"], { stdio: "inherit" });
if (tsc.status !== 0) process.exit(tsc.status ?? 1);

let bad = false;
for (const f of readdirSync(join(scratch, "element")).filter((f) => f.endsWith(".d.ts"))) {
  const text = readFileSync(join(scratch, "element", f), "utf8");
  for (const m of text.matchAll(/^(?:import|export)\b[^;]*?\bfrom\s+"([^"]+)"/gm)) {
    const spec = m[1];
    const ok = spec.startsWith("./") || spec.startsWith("../state/") || spec.startsWith("../lib/");
    if (!ok) {
      console.error(`element-types: ${f} imports ${spec}, which the package does not ship`);
      bad = true;
    } else if (spec.startsWith("../") && !existsSync(join("dist", spec.slice(3).replace(/\.js$/, ".d.ts")))) {
      console.error(`element-types: ${f} imports ${spec}, but dist/${spec.slice(3)} has no declarations (run build:lib first)`);
      bad = true;
    }
  }
  copyFileSync(join(scratch, "element", f), join("dist/element", f));
}
rmSync(scratch, { recursive: true, force: true });
process.exit(bad ? 1 : 0);
