/** Heading anchors, as GitHub makes them, shared by the renderer and the API page's index. */

/** A heading's anchor: lower case, punctuation dropped, spaces to hyphens. */
export function slug(text: string): string {
  return text
    .toLowerCase()
    .trim()
    .replace(/[^\p{L}\p{N}\s_-]/gu, "")
    .replace(/\s/g, "-");
}

/** Anchors for the headings of one page, in order: a repeated one gets -1, -2, … */
export function slugger(): (text: string) => string {
  const used = new Map<string, number>();
  return (text) => {
    const id = slug(text) || "section";
    const n = used.get(id) ?? 0;
    used.set(id, n + 1);
    return n > 0 ? `${id}-${n}` : id;
  };
}
