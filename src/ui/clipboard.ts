/**
 * The clipboard. Browsers refuse it in insecure pages, in frames not allowed to write it,
 * and when the user or a policy denied the permission; the caller then shows the text,
 * selected, to copy by hand (share-dialog.ts), and says why.
 */

/** What came of a copy: done, or refused with the reason to show. */
export type CopyResult = { readonly ok: true } | { readonly ok: false; readonly reason: string };

/** The part of the Clipboard API this needs (navigator.clipboard, which may be missing). */
export interface TextClipboard {
  writeText(text: string): Promise<void>;
}

/** The sentence for a refused copy, from the browser's error (its name, never its message). */
export function refusalReason(error: unknown): string {
  const name = typeof error === "object" && error !== null && "name" in error ? String(error.name) : "";
  if (name === "NotAllowedError" || name === "SecurityError") return "The browser refused to copy to the clipboard (permission denied).";
  return "The browser refused to copy to the clipboard.";
}

/** Copies text by the Clipboard API. */
export async function copyText(text: string, clipboard: TextClipboard | null | undefined = globalThis.navigator?.clipboard): Promise<CopyResult> {
  if (!clipboard || typeof clipboard.writeText !== "function") {
    return { ok: false, reason: "The browser refused to copy to the clipboard (this page may not use it)." };
  }
  try {
    await clipboard.writeText(text);
    return { ok: true };
  } catch (e) {
    return { ok: false, reason: refusalReason(e) };
  }
}
