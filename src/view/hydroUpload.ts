/**
 * Upload hydrodynamic database: one Capytaine .nc, or WAMIT .1 (+ .3, .hst, .8 or .9 mean drift) picked together. Sizes
 * are checked before reading; the worker reads, converts and fits them (the app reloads the run
 * with the database only once it is accepted: a refusal leaves the run as it is).
 */
import { checkHydroFileSize, HydroReadError } from '../physics/hydro/readers/errors.ts';
import type { HydroSummary, HydroUploadFile } from '../worker/protocol.ts';
import type { Hud } from './hud.ts';
import { pickFiles } from './share.ts';

/** The picked files, read; null when nothing was picked or they were refused (said in the banner). */
export async function pickHydroFiles(hud: Hud): Promise<HydroUploadFile[] | null> {
  const picked = await pickFiles('.nc,.h5,.hdf5,.1,.3,.hst,.8,.9,application/x-netcdf');
  if (picked.length === 0) return null;
  try {
    for (const f of picked) checkHydroFileSize(f.name, f.size);
  } catch (e) {
    if (e instanceof HydroReadError) { hud.banner(`Hydrodynamic database refused: ${e.message}`, 'refusal'); return null; }
    throw e;
  }
  try {
    return await Promise.all(picked.map(async (f) => ({ name: f.name, bytes: await f.arrayBuffer() })));
  } catch (e) {
    hud.banner(`Could not read ${picked.map((f) => f.name).join(', ')}: ${(e as Error).message}`, 'refusal');
    return null;
  }
}

/** The summary shown under the upload button. */
export function hydroSummaryText(s: HydroSummary): string {
  const fit = s.fit ? `; radiation fit ${s.fit.pairs.length} pairs, ${s.fit.stateCount} states, orders ${s.fit.pairs.map((p) => `${p.pair} ${p.order} (R2 A ${p.r2A}, B ${p.r2B})`).join(', ')}` : '';
  return `${s.name}: ${s.dofs.length} DOFs; omega ${s.frequencies.min_rad_s}-${s.frequencies.max_rad_s} rad/s (${s.frequencies.count}); `
    + `headings ${s.headings.values_deg.join(', ')} deg; A_inf from ${s.addedMassInfiniteSource === 'file' ? 'the file' : 'extrapolation'}${fit}.`
    + (s.warnings.length ? ` Warnings: ${s.warnings.map((w) => w.message).join(' ')}` : '');
}
