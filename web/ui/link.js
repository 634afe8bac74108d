// A shared link's model, packed: the model's JSON compressed with the browser's
// CompressionStream("deflate-raw") and written in base64url (RFC 4648 section 5),
// so an edited 6-joint arm takes about a kilobyte of URL instead of several.
// The rest of the link is written and read by the core (src/page_state/link.rs),
// but for its exercise's code, which the page looks for before anything else.

/** The `exercise=` code of a hash or an address, or null. */
export function exerciseCode(hash) {
  const m = /(?:^|[#?&])exercise=([^&#]*)/.exec(String(hash || ""));
  return m ? decodeURIComponent(m[1]) : null;
}

/** The model JSON packed for a link. */
export async function packModel(json) {
  const stream = new Blob([json]).stream().pipeThrough(new CompressionStream("deflate-raw"));
  const bytes = new Uint8Array(await new Response(stream).arrayBuffer());
  let text = "";
  for (const b of bytes) text += String.fromCharCode(b);
  return btoa(text).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** The model JSON of a packed one; rejects with the reason when it was cut short or damaged. */
export async function unpackModel(packed) {
  let binary;
  try {
    binary = atob(packed.replace(/-/g, "+").replace(/_/g, "/"));
  } catch {
    throw new Error("not base64url");
  }
  const bytes = Uint8Array.from(binary, (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate-raw"));
  try {
    return await new Response(stream).text();
  } catch (e) {
    throw new Error(`cannot be unpacked (${e.message || e}); the link may have been cut short`);
  }
}
