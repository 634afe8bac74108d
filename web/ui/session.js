// The arm a page or a widget shows, and how its state changes: one module for
// the page (web/app.js) and the widget (web/widget/littlera-widget.js), so the
// two adopt a Robot and fit a patch the same way. (Where a widget's model comes
// from, a preset, a URL, a URDF or an exercise, is web/widget/models.js: the
// page reads its model from its link.)

import { patched } from "./host.js";

/**
 * What both keep of an adopted arm: the Robot, its JSON, its model object, its
 * joint limits and the state's rules for it (the core's `StateRules`, `name` a
 * preset's or "custom").
 */
export function adopt(mod, robot, name) {
  const modelJson = robot.toJson();
  return { robot, modelJson, model: robot.model(), limits: robot.limits(), rules: new mod.StateRules(modelJson, name) };
}

/** The state a patch makes, fitted to the arm by its rules. */
export const fitted = (rules, state, patch) => rules.fit(patched(state, patch)).state;

/** The core's constants for the panels (`StateRules.constants()`), read once per package. */
const constantsCache = new WeakMap();
export function coreConstants(rules) {
  const kind = rules.constructor;
  if (!constantsCache.has(kind)) constantsCache.set(kind, kind.constants());
  return constantsCache.get(kind);
}
