// The exercise: the instructor's compose view, or the student's items (see
// exercise-panel.js, fetched when the panel is shown or an exercise is open).
// What a page must know at once stays here and in exercise-items.js (fetched
// only for an exercise link): hiding the open items' answers before the
// panel's own code has arrived. (A link's exercise code is ../link.js's.)

import { courseworkStrings, lazyPanel } from "./coursework.js";

let items = null;
let loadingItems = null;

/** exercise-items.js (decoding a link, what is hidden where) and the coursework strings, once. */
export function exerciseItems() {
  loadingItems ??= Promise.all([import("./exercise-items.js"), courseworkStrings()])
    .then(([m]) => (items = m))
    .catch((e) => {
      loadingItems = null;
      throw e;
    });
  return loadingItems;
}

export default lazyPanel({
  name: "exercise",
  load: () => import("./exercise-panel.js"),
  needed: (root, ctx) => Boolean(ctx.state.exercise) || (ctx.options.compose && !root.closest("details:not([open])")),
  // Every item open until the panel's code knows better: all answers hidden.
  before(roots, ctx) {
    if (!ctx.state.exercise || !items) return;
    let desc;
    try {
      desc = items.decodeExercise(ctx.state.exercise);
    } catch {
      return;
    }
    const { keys } = items.hiddenOf(desc, desc.items.map(() => true), ctx.results.rne().steps, ctx.model.joints);
    items.maskAnswers(roots, keys, ctx.state, ctx.t);
  },
});
