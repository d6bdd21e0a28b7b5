/** Types for lint-sinks.mjs (used by tests/lint/sinks.test.ts). */
export interface SinkFinding {
  readonly file: string;
  readonly line: number;
  readonly column: number;
  readonly rule: string;
  readonly message: string;
}
export declare function lintSource(code: string, file?: string): SinkFinding[];
export declare function sourceFiles(dir: string): string[];
export declare function lintPaths(paths: readonly string[], cwd?: string): { files: number; findings: SinkFinding[] };
