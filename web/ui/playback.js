// Playing a timeline in real time: the Motion panel's planned motion and the
// Control panel's simulated run share it. One animation-frame loop per panel,
// kept in the panel's `local` (`local.playing`, `local.frame`), so a rebuilt
// panel or a new plan stops the old loop.

/**
 * The sample nearest to time `time` s of a timeline `p` (a planned motion or a
 * simulated run: `p.samples` instants `p.t`, evenly spaced from 0).
 */
export function sampleAt(p, time) {
  const n = p.samples;
  if (n < 2) return 0;
  const last = p.t[n - 1];
  return Math.max(0, Math.min(n - 1, Math.round((time / last) * (n - 1))));
}

/** Stops the loop of `local`, if one runs. */
export function stop(local) {
  if (local.frame) cancelAnimationFrame(local.frame);
  local.frame = 0;
  local.playing = false;
}

/**
 * Plays from `start` s (from 0 when at the end) to `total` s at the wall
 * clock's pace: `show(time)` at every animation frame while `alive()` holds.
 * At the end `local.playing` is false before the last `show`, so the button it
 * draws reads "Play" again.
 */
export function play(local, { start, total, alive, show }) {
  stop(local);
  let time = start >= total - 1e-9 ? 0 : start;
  let last = null;
  local.playing = true;
  const tick = (now) => {
    if (!local.playing || !alive()) return stop(local);
    if (last !== null) time = Math.min(total, time + (now - last) / 1000);
    last = now;
    if (time >= total) local.playing = false;
    show(time);
    local.frame = local.playing ? requestAnimationFrame(tick) : 0;
  };
  local.frame = requestAnimationFrame(tick);
}
