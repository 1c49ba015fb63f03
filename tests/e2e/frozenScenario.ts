/** The scenario of the link that froze the page (issue 26): 2,000 JONSWAP components, transition 600 s, 115 Hs changes within 6 s. */
export const FROZEN_SCENARIO = {
  sea: { type: 'jonswap', direction_deg: 180, ramp_s: 1, transition_s: 600, irregular: { hs_m: 2, tp_s: 8, gamma: 3.3, components: 2000, seed: 1 } },
  simulation: { duration_s: 600 },
  events: Array.from({ length: 115 }, (_, k) => ({ t_s: Math.round(((k + 1) * 6 * 1000) / 116) / 1000, set: { 'sea.irregular.hs_m': Math.round((2 + 0.02 * (k % 40)) * 100) / 100 } })),
};
