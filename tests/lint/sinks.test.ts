/**
 * `npm run lint` as part of the tests: src/ passes the sink rule (scripts/lint-sinks.mjs), and
 * the rule is shown to catch each sink, in its usual disguises, and to leave look-alikes alone.
 */
import { spawnSync } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { describe, expect, it } from "vitest";
import { lintPaths, lintSource } from "../../scripts/lint-sinks.mjs";

const rules = (code: string) => lintSource(code, "sample.ts").map((f) => f.rule);

describe("src/", () => {
  it("has no text reaching an HTML or code sink", () => {
    const { files, findings } = lintPaths(["src"]);
    expect(files).toBeGreaterThan(50);
    expect(findings.map((f) => `${f.file}:${f.line}:${f.column} ${f.rule}`)).toEqual([]);
  });
});

describe("the rule catches", () => {
  const planted: [string, string, string][] = [
    ["innerHTML", "assigned", "el.innerHTML = label;"],
    ["innerHTML", "through a string key", 'el["innerHTML"] = label;'],
    ["innerHTML", "through a key made of parts", 'const k = "inner" + "HTML";\nel[k] += label;'],
    ["innerHTML", "through a template key", "el[`inner${'HTML'}`] = label;"],
    ["innerHTML", "behind a type assertion", "(el as any)!.innerHTML = label;"],
    ["innerHTML", "as an object's key (Object.assign, h())", "Object.assign(el, { innerHTML: label });"],
    ["innerHTML", "through Reflect.set", 'Reflect.set(el, "innerHTML", label);'],
    ["outerHTML", "assigned", "node.outerHTML = label;"],
    ["insertAdjacentHTML", "called", 'el.insertAdjacentHTML("beforeend", label);'],
    ["insertAdjacentHTML", "taken as a value", "const f = el.insertAdjacentHTML;"],
    ["document.write", "write", "document.write(label);"],
    ["document.write", "writeln", "document.writeln(label);"],
    ["document.write", "through an alias", "const w = document;\nw.write(label);"],
    ["document.write", "through an alias of an alias", "const d = window.document;\nlet e;\ne = d;\ne.write(label);"],
    ["document.write", "of a frame's document", "frame.contentDocument!.write(label);"],
    ["document.write", "of a node's document", "node.ownerDocument.writeln(label);"],
    ["document.write", "destructured", "const { write } = document;\nwrite(label);"],
    ["eval", "called", "eval(code);"],
    ["eval", "indirectly", "(0, eval)(code);"],
    ["eval", "from window", "window.eval(code);"],
    ["eval", "from globalThis by a string key", 'globalThis["eval"](code);'],
    ["eval", "from an alias of the global object", "const g = self;\ng.eval(code);"],
    ["eval", "aliased", "const run = eval;"],
    ["Function", "constructed", 'new Function("a", code);'],
    ["Function", "called", "Function(code)();"],
    ["Function", "from globalThis", "globalThis.Function(code)();"],
    ["Function", "constructed from window", "new window.Function(code);"],
    ["Function", "destructured from the global object", "const { Function: F } = globalThis;"],
    ["timer-string", "setTimeout with a string", 'setTimeout("tick()", 10);'],
    ["timer-string", "setInterval with a template", "window.setInterval(`${name}()`, 10);"],
    ["timer-string", "setTimeout with a concatenation", 'setTimeout("go(" + n + ")", 10);'],
    ["timer-string", "setTimeout with a string constant", 'const code = "tick()";\nsetTimeout(code, 10);'],
    ["srcdoc", "assigned", "frame.srcdoc = page;"],
    ["srcdoc", "set as an attribute", 'frame.setAttribute("srcdoc", page);'],
    ["srcdoc", "as an object's key", 'h("iframe", { srcdoc: page });'],
    ["createContextualFragment", "called", "document.createRange().createContextualFragment(label);"],
    ["dynamic-global", "a global indexed by a computed name", "window[name](code);"],
  ];
  for (const [rule, how, code] of planted) {
    it(`${rule}: ${how}`, () => {
      expect(rules(code)).toContain(rule);
    });
  }

  it("reports file, line and column of each finding", () => {
    const f = lintSource('const a = 1;\n// é😀\n  el.innerHTML = "x";\n', "src/ui/x.ts");
    expect(f).toEqual([{ file: "src/ui/x.ts", line: 3, column: 3, rule: "innerHTML", message: expect.stringContaining("textContent") }]);
  });

  it("reports a source that does not parse", () => {
    expect(rules("const = ;")).toEqual(["parse"]);
  });
});

describe("the rule leaves alone", () => {
  const clean: [string, string][] = [
    ["a property named innerHTMLish", "el.innerHTMLish = label;\nconst o = { outerHTMLText: 1 };"],
    ["a comment mentioning innerHTML", "// el.innerHTML = label;\n/* document.write(x); eval(x) */\nel.textContent = label;"],
    ["a string mentioning the sinks", 'const s = "innerHTML";\nconst t = `document.write(${x})`;\nsay("eval() and new Function()");'],
    ["reading innerHTML", "const before = el.innerHTML;"],
    ["timers given functions", "setTimeout(() => tick(), 10);\nview?.setTimeout(fetch, 1000);\nwindow.setInterval(tick, 5);"],
    ["write and eval of other objects", "stream.write(label);\nlog.writeln(label);\nmodel.eval(x);\nconst o = { eval: 1, Function: 2 };\nclass A { eval() {} }"],
    ["Function and eval named as types or tested", "let f: Function;\ntype E = typeof eval;\nif (x instanceof Function) f = x;"],
    ["textContent and DOM building", 'const p = document.createElement("p");\np.textContent = label;\nel.append(p);\nel.setAttribute("title", label);'],
  ];
  for (const [what, code] of clean) {
    it(what, () => {
      expect(lintSource(code, "sample.ts")).toEqual([]);
    });
  }
});

describe("npm run lint", () => {
  it("exits 1 and prints file:line:col for a planted sink, 0 for clean sources", () => {
    const dir = mkdtempSync(join(tmpdir(), "lint-sinks-"));
    try {
      writeFileSync(join(dir, "clean.ts"), "export const a = (el: HTMLElement, s: string) => (el.textContent = s);\n");
      const ok = spawnSync(process.execPath, ["scripts/lint-sinks.mjs", dir], { encoding: "utf8" });
      expect(ok.status).toBe(0);
      writeFileSync(join(dir, "bad.ts"), "export function show(el: HTMLElement, s: string) {\n  el.innerHTML = s;\n}\n");
      const bad = spawnSync(process.execPath, ["scripts/lint-sinks.mjs", dir], { encoding: "utf8" });
      expect(bad.status).toBe(1);
      expect(bad.stdout).toMatch(/bad\.ts:2:3 {2}innerHTML /);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
