/**
 * A bounded list of messages for the reader of a repaired or decoded scene. A hostile input
 * can have a problem in every one of its thousands of numbers; the list keeps the first few
 * and counts the rest, so that the message shown in the page stays readable and small.
 */
export class Warnings {
  /** Messages kept in full; the rest are only counted. */
  static readonly MAX = 12;
  private readonly kept: string[] = [];
  private dropped = 0;

  add(message: string): void {
    if (this.kept.length < Warnings.MAX) this.kept.push(message);
    else this.dropped++;
  }

  /** The kept messages, then one line counting the others. */
  list(): string[] {
    const out = this.kept.slice();
    if (this.dropped > 0) out.push(`…and ${this.dropped} more problem${this.dropped === 1 ? "" : "s"}.`);
    return out;
  }
}

/** A short, printable rendering of an untrusted value for a message (never throws). */
export function describe(value: unknown): string {
  try {
    if (typeof value === "number") {
      if (Number.isNaN(value)) return "NaN";
      if (!Number.isFinite(value)) return value > 0 ? "Infinity" : "-Infinity";
      return String(Number(value.toPrecision(6)));
    }
    if (typeof value === "string") {
      const s = value.length > 24 ? `${value.slice(0, 24)}…` : value;
      return JSON.stringify(s);
    }
    if (value === null) return "null";
    if (Array.isArray(value)) return "a list";
    return typeof value === "object" ? "an object" : typeof value;
  } catch {
    return "an unreadable value";
  }
}
