/** Types for serve-static.mjs (used by the end-to-end tests). */
export declare const STRICT_CSP: string;
export declare function serveStatic(dir: string, options?: { port?: number; csp?: string | null; host?: string }): Promise<{ url: string; close: () => Promise<void> }>;
