// Where the browser tests find the kit and put what they make: web/ (what
// `make build` wrote) and test-artifacts/ (screenshots, measured sizes and times).

import { mkdirSync } from "node:fs";

/** The repository's root, with a trailing slash. */
export const ROOT = new URL("../../../", import.meta.url).pathname;
/** web/, the page and the widget as `make build` leaves them. */
export const WEB = `${ROOT}web/`;
/** test-artifacts/, made if missing. */
export const ART = `${ROOT}test-artifacts/`;
mkdirSync(ART, { recursive: true });
