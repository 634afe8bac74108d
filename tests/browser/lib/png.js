// Reads the pixels of a PNG screenshot (8-bit RGB or RGBA, not interlaced: what
// Chromium writes), so tests can count pixels instead of trusting logs.

import { inflateSync } from "node:zlib";

export function decodePng(buf) {
  let off = 8;
  let width = 0, height = 0, channels = 4;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString("latin1", off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const [depth, color, , , interlace] = [data[8], data[9], data[10], data[11], data[12]];
      if (depth !== 8 || interlace !== 0 || (color !== 2 && color !== 6)) throw new Error(`unsupported PNG (${depth}, ${color}, ${interlace})`);
      channels = color === 6 ? 4 : 3;
    } else if (type === "IDAT") idat.push(data);
    else if (type === "IEND") break;
    off += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(width * height * 4);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? line[x - channels] : 0;
      const b = prev[x];
      const c = x >= channels ? prev[x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      line[x] = v & 0xff;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 4; k++) out[(y * width + x) * 4 + k] = k < channels ? line[x * channels + k] : 255;
    }
    prev = line;
  }
  return { width, height, data: out };
}

/** Pixels that differ from `rgb` by more than `tol` in some channel. */
export function countUnlike(img, rgb, tol = 12) {
  let n = 0;
  for (let k = 0; k < img.data.length; k += 4) {
    if (Math.abs(img.data[k] - rgb[0]) > tol || Math.abs(img.data[k + 1] - rgb[1]) > tol || Math.abs(img.data[k + 2] - rgb[2]) > tol) n++;
  }
  return n;
}

/**
 * Pixels that differ between two images, over the part they share (an element's
 * screenshot may be a row taller when it sits at a fractional position).
 */
export function countDiff(a, b, tol = 12) {
  let n = 0;
  const w = Math.min(a.width, b.width);
  const h = Math.min(a.height, b.height);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = (y * a.width + x) * 4;
      const j = (y * b.width + x) * 4;
      if (Math.abs(a.data[i] - b.data[j]) > tol || Math.abs(a.data[i + 1] - b.data[j + 1]) > tol || Math.abs(a.data[i + 2] - b.data[j + 2]) > tol) n++;
    }
  }
  return n;
}
