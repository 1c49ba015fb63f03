/** The analysis subcommands: decay, rao and mooring-curve; exit code 2 naming the bad option. */
import { describe, expect, it } from 'vitest';
import { main, EXIT_INVALID, EXIT_OK } from '../../src/cli/main.ts';
import { raoCsvHeader } from '../../src/physics/analysis/rao.ts';
import { STEPPED_SUBCOMMANDS, type Interrupt } from '../../src/cli/analysisCommands.ts';

function run(args: string[], isTTY = false) {
  let out = '', err = '';
  const code = main(args, { stdout: (s) => { out += s; }, stderr: (s) => { err += s; }, isTTY });
  return { code, out, err };
}
const dataLines = (s: string) => s.split('\n').filter((l) => l && !l.startsWith('#'));

describe('npm run simulate -- decay | rao | mooring-curve', () => {
  it('decay --preset free-heave writes a one-row CSV with simulated and linear periods', () => {
    const r = run(['decay', '--preset', 'free-heave', '--set', 'hydrodynamics.model=closed-form']);
    expect(r.code).toBe(EXIT_OK);
    const [header, row] = dataLines(r.out);
    const h = header.split(','), v = row.split(',');
    expect(v[h.indexOf('dof')]).toBe('heave');
    const sim = Number(v[h.indexOf('period_sim_s')]), th = Number(v[h.indexOf('period_theory_damped_s')]);
    expect(Math.abs(sim / th - 1)).toBeLessThan(0.005);
    expect(r.err).toMatch(/heave: period .* simulated vs .* linear/);
    expect(v.length).toBe(h.length);
    expect(v[h.indexOf('theory')]).toBe('constant A and B');
  });

  it('decay with model bem: the theory column names A and B at omega_n, and the row keeps its columns', () => {
    const r = run(['decay', '--preset', 'free-heave', '--set', 'hydrodynamics.model=bem']);
    expect(r.code).toBe(EXIT_OK);
    const [header, row] = dataLines(r.out);
    const h = header.split(','), v = row.split(',');
    expect(v.length).toBe(h.length);
    expect(v[h.indexOf('theory')]).toBe('A and B of the radiation memory at omega_n (iterated)');
    expect(r.err).toMatch(/linear, A and B of the radiation memory at omega_n/);
  });

  it('rao writes CSV with the documented header, one row per frequency, progress on a terminal in order', () => {
    const r = run(['rao', '--heading', '180', '--omega', '1.0,1.4', '--jobs', '1'], true);
    expect(r.code).toBe(EXIT_OK);
    const lines = dataLines(r.out);
    expect(lines[0]).toBe(raoCsvHeader().join(','));
    expect(lines).toHaveLength(3);
    expect(r.err).toMatch(/rao: 1\/2 \(omega 1 rad\/s\)\nrao: 2\/2 \(omega 1.4 rad\/s\)/);
    // Not a terminal, or --quiet: no progress.
    expect(run(['rao', '--heading', '180', '--omega', '1.0,1.4', '--jobs', '1']).err).not.toMatch(/rao: /);
    expect(run(['rao', '--heading', '180', '--omega', '1.0,1.4', '--jobs', '1', '--quiet'], true).err).not.toMatch(/rao: /);
    expect(r.out).toMatch(/# phase: e\^\{\+i omega t\}/);
  });

  it('mooring-curve on the moored preset', () => {
    const r = run(['mooring-curve', '--preset', 'wave-mooring', '--dof', 'sway', '--offsets', '-1:1:1']);
    expect(r.code).toBe(EXIT_OK);
    const lines = dataLines(r.out);
    expect(lines[0]).toBe('offset_m,restoring_force_kN,bow_starboard_tension_kN,bow_port_tension_kN,stern_port_tension_kN,stern_starboard_tension_kN');
    expect(lines).toHaveLength(4);
    expect(r.out).toMatch(/tangent stiffness at the mean pose/);
  });

  it('bad arguments exit 2 and name the option', () => {
    const cases: [string[], RegExp][] = [
      [['rao', '--heading', '180'], /--omega is required/],
      [['rao', '--omega', '1'], /--heading is required/],
      [['rao', '--heading', 'north', '--omega', '1'], /--heading must be a number/],
      [['rao', '--heading', '180', '--omega', '0.3:2:0'], /--omega must be/],
      [['rao', '--heading', '180', '--omega', '50'], /--omega must be/],
      [['rao', '--heading', '180', '--omega', '1', '--jobs', '0'], /--jobs must be/],
      [['decay', '--dof', 'heel'], /--dof must be one of/],
      [['decay', '--preset', 'nope'], /unknown preset 'nope'/],
      [['decay', '--wobble', '1'], /unknown option --wobble/],
      [['mooring-curve', '--offsets', 'x'], /--offsets must be/],
      [['mooring-curve', '--dof', 'heave'], /--dof must be surge or sway/],
      [['mooring-curve'], /mooring\.enabled/],
      [['decay', '--set', 'initial.roll_deg=95'], /initial\.roll_deg = 95 deg is outside/],
    ];
    for (const [args, re] of cases) {
      const r = run(args);
      expect(r.code, args.join(' ')).toBe(EXIT_INVALID);
      expect(r.err, args.join(' ')).toMatch(re);
      expect(r.out).toBe('');
    }
  });
});

describe('the analysis commands as steps (what SIGINT/SIGTERM stop in a real process)', () => {
  /** Runs the stepped command, setting the interrupt after `after` steps; the code and output. */
  /** Runs the steps, signalling after `after` yields, or once `after(out)` holds (a yield may fall inside a case). */
  function interrupted(args: string[], after: number | ((out: string) => boolean), code = 130) {
    let out = '', err = '';
    const interrupt: Interrupt = { code: null };
    const steps = STEPPED_SUBCOMMANDS[args[0]](args.slice(1), { stdout: (s) => { out += s; }, stderr: (s) => { err += s; } }, interrupt);
    for (let k = 0; ; k++) {
      const r = steps.next();
      if (r.done) return { code: r.value, out, err };
      if (interrupt.code === null && (typeof after === 'number' ? k + 1 === after : after(out))) interrupt.code = code;
    }
  }

  it('mooring-curve stopped after 5 of 21 offsets: the first 5 rows as the whole run writes them, then the trailer; exit 130', () => {
    const args = ['mooring-curve', '--preset', 'wave-mooring', '--offsets', '-10:10:1'];
    const whole = run(args);
    expect(whole.code).toBe(EXIT_OK);
    const r = interrupted(args, 5);
    expect(r.code).toBe(130);
    const lines = r.out.trimEnd().split('\n');
    expect(lines.at(-1)).toBe('# interrupted at offset -5 m: 5 of 21 offsets written; the curve is not complete');
    const rows = dataLines(r.out), wholeRows = dataLines(whole.out);
    expect(rows).toEqual(wholeRows.slice(0, 6)); // the header and the first 5 rows, bit for bit
    // The built scenario's warnings come first (issue 25: every subcommand prints them), then the trailer's line.
    expect(r.err).toMatch(/^warning hydro\.depth_mismatch: /);
    expect(r.err.trimEnd().split('\n').at(-1)).toBe('mooring-curve: interrupted at offset -5 m: 5 of 21 offsets written to stdout; the curve is not complete');
  });

  it('rao stopped after 2 of 4 frequencies (one thread): the first 2 rows as the whole run writes them, then the trailer; exit 143', () => {
    const args = ['rao', '--preset', 'beam-sea', '--heading', '90', '--omega', '0.5,0.7,0.9,1.1', '--jobs', '1'];
    const whole = run(args);
    expect(whole.code).toBe(EXIT_OK);
    // A case now yields every few steps (issue 26: --max-wall and signals inside a long case): the
    // signal comes once two frequencies are written, inside the third, which is dropped.
    const r = interrupted(args, (out) => dataLines(out).length >= 3, 143);
    expect(r.code).toBe(143);
    expect(r.out.trimEnd().split('\n').at(-1)).toBe('# interrupted at omega = 0.9 rad/s: 2 of 4 frequencies written; the sweep is not complete');
    expect(dataLines(r.out)).toEqual(dataLines(whole.out).slice(0, 3));
  });
});
