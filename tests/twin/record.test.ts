/**
 * Measured records in: every format (comma, semicolon, tab, whitespace, OpenFAST .out), comments,
 * units in the names, bad cells counted, bad rows and non-increasing times refused naming the file,
 * line and column; the channel map with every unit and flips; the map guessed from a header.
 */
import { describe, expect, it } from 'vitest';
import { MAX_RECORD_ROWS } from '../../src/physics/scenario/limits.ts';
import { applyMap, guessMap, parseMapArgument, UNIT_FACTORS, type MapEntry } from '../../src/physics/twin/channels.ts';
import { cellValue, parseRecordText, unitOfName, type ParsedRecord } from '../../src/physics/twin/record.ts';

function parsed(text: string, file = 'r.csv'): ParsedRecord {
  const r = parseRecordText(text, file);
  if (!r.ok) throw new Error(r.message);
  return r.value;
}

function refusal(text: string, file = 'r.csv'): string {
  const r = parseRecordText(text, file);
  if (r.ok) throw new Error('accepted');
  return r.message;
}

const entry = (channel: string, column: string, unit: string, flip = false): MapEntry => ({ channel, column, unit, flip });

describe('delimited tables', () => {
  it.each([
    ['comma', 'Time [s],Roll [deg],Heave (m)\n0,1.5,0.1\n0.1,1.25,-0.2\n'],
    ['semicolon', 'Time [s];Roll [deg];Heave (m)\n0;1,5;0,1\n0,1;1,25;-0,2\n'],
    ['tab', 'Time [s]\tRoll [deg]\tHeave (m)\n0\t1.5\t0.1\n0.1\t1.25\t-0.2\n'],
    ['whitespace', 'Time [s]  Roll [deg]  Heave (m)\n0  1.5  0.1\n  0.1 1.25   -0.2\n'],
  ])('%s: header names with units, values (a decimal comma where the separator allows it)', (delimiter, text) => {
    const r = parsed(text);
    expect(r.format).toBe('delimited');
    expect(r.delimiter).toBe(delimiter);
    expect(r.columns.map((c) => c.name)).toEqual(['Time [s]', 'Roll [deg]', 'Heave (m)']);
    expect(r.columns.map((c) => c.unit)).toEqual(['s', 'deg', 'm']);
    expect(Array.from(r.data[1])).toEqual([1.5, 1.25]);
    expect(Array.from(r.data[2])).toEqual([0.1, -0.2]);
    expect(r.badCells).toBe(0);
  });

  it('comments (#) and blank lines anywhere, a BOM, CRLF and a trailing separator', () => {
    const r = parsed('\ufeff# made by a logger\r\n\r\n# units: SI\r\nt_s,roll_deg,\r\n# mid comment\r\n0,1,\r\n\r\n1,2,\r\n');
    expect(r.columns.map((c) => c.name)).toEqual(['t_s', 'roll_deg']);
    expect(r.columns.map((c) => c.unit)).toEqual(['s', 'deg']);
    expect(Array.from(r.data[0])).toEqual([0, 1]);
    expect(r.commentLines).toBe(3);
    expect(Array.from(r.lines)).toEqual([6, 8]);
  });

  it('bad cells (empty, NaN, text) are NaN and counted per column', () => {
    const r = parsed('time,roll,heave\n0,1,\n1,NaN,2\n2,x,3\n3,4,5\n');
    expect(r.badCells).toBe(3);
    expect(r.badCellsByColumn).toEqual([0, 2, 1]);
    expect(Number.isNaN(r.data[1][1])).toBe(true);
  });

  it('refuses a row with the wrong number of cells, naming the file and the line', () => {
    expect(refusal('time,roll\n0,1\n1,2,3\n', 'trial.csv')).toMatch(/^trial\.csv: line 3: 3 cells, the header has 2 columns/);
  });

  it('refuses a first row of numbers (no header), an empty file, duplicate and empty names, NUL bytes, one data row', () => {
    expect(refusal('0,1\n1,2\n')).toMatch(/line 1: the first row is numbers, not a header/);
    expect(refusal('# only a comment\n\n')).toMatch(/no header row/);
    expect(refusal('a,a\n1,2\n3,4\n')).toMatch(/column 'a' appears twice/);
    expect(refusal('a,,b\n1,2,3\n3,4,5\n')).toMatch(/a column without a name/);
    expect(refusal('a,b\n1,2\u0000\n')).toMatch(/NUL bytes/);
    expect(refusal('a,b\n1,2\n')).toMatch(/1 data row under the header; a record needs at least 2/);
  });

  it(`refuses more than ${MAX_RECORD_ROWS} rows`, () => {
    const text = `t,y\n${Array.from({ length: MAX_RECORD_ROWS + 1 }, (_, i) => `${i},0`).join('\n')}\n`;
    expect(refusal(text)).toMatch(new RegExp(`more than ${MAX_RECORD_ROWS} data rows`));
  });

  it('cells: plain decimals with exponents; no hex, no Infinity', () => {
    expect(cellValue('1e3', false)).toBe(1000);
    expect(cellValue(' -.5 ', false)).toBe(-0.5);
    expect(cellValue('0x10', false)).toBeNaN();
    expect(cellValue('Infinity', false)).toBeNaN();
    expect(cellValue('1,5', false)).toBeNaN();
    expect(cellValue('1,5', true)).toBe(1.5);
  });

  it('units in names: brackets, parentheses, Seakeep suffixes, unknown', () => {
    expect(unitOfName('Roll [deg]')).toBe('deg');
    expect(unitOfName('roll (rad)')).toBe('rad');
    expect(unitOfName('FairTen1 [kN]')).toBe('kN');
    expect(unitOfName('bow_port_tension_kN')).toBe('kN');
    expect(unitOfName('t_ms')).toBe('ms');
    expect(unitOfName('Heave [furlong]')).toBeNull();
    expect(unitOfName('Heave')).toBeNull();
  });
});

const OPENFAST = `
Predictions were generated on 01-Jan-2024 at 12:00:00 using OpenFAST, compiled as a 64-bit application
linked with  NWTC Subroutine Library; ElastoDyn; HydroDyn; MoorDyn

Description from the FAST input file: IEA 15 MW decay

Time       PtfmSurge  PtfmSway   PtfmHeave  PtfmRoll   PtfmPitch  PtfmYaw    Wave1Elev  FAIRTEN1
(s)        (m)        (m)        (m)        (deg)      (deg)      (deg)      (m)        (N)
0.0000E+00  1.000E-01  2.000E-02 -3.000E-01  5.000E+00 -1.000E+00  0.000E+00  1.000E-01  1.500E+06
5.0000E-02  1.100E-01  2.100E-02 -3.100E-01  4.900E+00 -1.100E+00  1.000E-02  1.200E-01  1.510E+06
1.0000E-01  1.200E-01  2.200E-02 -3.200E-01  4.800E+00 -1.200E+00  2.000E-02  1.300E-01  1.520E+06
`;

describe('OpenFAST .out text', () => {
  it('a Time header with a units line, after free text', () => {
    const r = parsed(OPENFAST, 'decay.out');
    expect(r.format).toBe('openfast');
    expect(r.columns.map((c) => c.name)).toEqual(['Time', 'PtfmSurge', 'PtfmSway', 'PtfmHeave', 'PtfmRoll', 'PtfmPitch', 'PtfmYaw', 'Wave1Elev', 'FAIRTEN1']);
    expect(r.columns.map((c) => c.unit)).toEqual(['s', 'm', 'm', 'm', 'deg', 'deg', 'deg', 'm', 'N']);
    expect(r.data[0][2]).toBe(0.1);
    expect(r.data[8][1]).toBe(1.51e6);
  });

  it('the guessed map flips OpenFAST\'s sway, heave, pitch and yaw (y to port, z up) and says so', () => {
    const r = parsed(OPENFAST, 'decay.out');
    const g = guessMap(r.columns, r.format, ['fairlead 1']);
    expect(g.map).toEqual([
      entry('time', 'Time', 's'), entry('surge', 'PtfmSurge', 'm'), entry('sway', 'PtfmSway', 'm', true), entry('heave', 'PtfmHeave', 'm', true),
      entry('roll', 'PtfmRoll', 'deg'), entry('pitch', 'PtfmPitch', 'deg', true), entry('yaw', 'PtfmYaw', 'deg', true), entry('eta', 'Wave1Elev', 'm'),
      entry('tension:fairlead 1', 'FAIRTEN1', 'N'),
    ]);
    expect(g.notes.filter((n) => /flipped/.test(n))).toHaveLength(4);
  });

  it('a row with a value missing is refused with its line', () => {
    const broken = OPENFAST.replace('1.0000E-01  1.200E-01', '1.0000E-01');
    expect(refusal(broken, 'decay.out')).toMatch(/^decay\.out: line 11: 8 values, the header has 9 columns/);
  });
});

describe('the channel map', () => {
  const cols = ['Time [ms]', 'Roll [rad]', 'Heave [mm]', 'Sway [cm]', 'Ten [N]'];
  const data = [Float64Array.of(1000, 1100, 1250), Float64Array.of(0.1, 0.2, NaN), Float64Array.of(10, 20, 30), Float64Array.of(1, 2, 3), Float64Array.of(1000, 2000, 3000)];

  it('every unit to s, m, deg, kN, with flips; bad cells stay NaN and are counted; gaps counted', () => {
    const r = applyMap('m.csv', cols, data, [
      entry('time', 'Time [ms]', 'ms'), entry('roll', 'Roll [rad]', 'rad', true), entry('heave', 'Heave [mm]', 'mm', true),
      entry('sway', 'Sway [cm]', 'cm'), entry('tension:a', 'Ten [N]', 'N'),
    ]);
    if (!r.ok) throw new Error(r.message);
    const v = r.value;
    expect(Array.from(v.t)).toEqual([1, 1.1, 1.25]);
    expect(v.channels.get('roll')![0]).toBeCloseTo(-0.1 * 180 / Math.PI, 12);
    expect(Array.from(v.channels.get('heave')!)).toEqual([-0.01, -0.02, -0.03]);
    expect(Array.from(v.channels.get('sway')!)).toEqual([0.01, 0.02, 0.03]);
    expect(Array.from(v.channels.get('tension:a')!)).toEqual([1, 2, 3]);
    expect(v.badCells).toBe(1);
    expect(v.dtMedian).toBeCloseTo(0.125, 12);
    expect(v.evenlySpaced).toBe(false);
    expect(v.gaps).toBe(0);
    expect(UNIT_FACTORS.length.m * UNIT_FACTORS.time.s * UNIT_FACTORS.angle.deg * UNIT_FACTORS.force.kN).toBe(1);
  });

  it('a time that does not increase is refused, naming the file line, the row and the column', () => {
    const r = applyMap('m.csv', ['t', 'y'], [Float64Array.of(0, 1, 1, 2), Float64Array.of(0, 0, 0, 0)], [entry('time', 't', 's'), entry('heave', 'y', 'm')], Int32Array.of(5, 6, 7, 9));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/^m\.csv: line 7 \(row 3\), column 't': the time 1 s does not increase \(the row before: 1 s\)/);
    const nan = applyMap('m.csv', ['t', 'y'], [Float64Array.of(0, NaN, 2), Float64Array.of(0, 0, 0)], [entry('time', 't', 's'), entry('heave', 'y', 'm')]);
    expect(!nan.ok && nan.message).toMatch(/row 2, column 't': the time is not a number/);
  });

  it('refuses an unknown column, an unknown channel, a unit that does not suit, a missing time, a channel twice', () => {
    const check = (map: MapEntry[]) => { const r = applyMap('m.csv', cols, data, map); return r.ok ? '' : r.message; };
    expect(check([entry('time', 'Time [ms]', 'ms'), entry('roll', 'Rol', 'deg')])).toMatch(/no column 'Rol' in the record/);
    expect(check([entry('time', 'Time [ms]', 'ms'), entry('rol', 'Roll [rad]', 'deg')])).toMatch(/unknown channel 'rol'/);
    expect(check([entry('time', 'Time [ms]', 'ms'), entry('roll', 'Roll [rad]', 'm')])).toMatch(/unit 'm' does not suit roll \(deg, rad\)/);
    expect(check([entry('roll', 'Roll [rad]', 'rad')])).toMatch(/no column is mapped to time/);
    expect(check([entry('time', 'Time [ms]', 'ms'), entry('roll', 'Roll [rad]', 'rad'), entry('roll', 'Roll [rad]', 'rad')])).toMatch(/roll is mapped twice/);
  });

  it('--map CHANNEL=COLUMN[:UNIT][:flip]: the header\'s unit, an explicit one, flips, colons in names', () => {
    const columns = [{ name: 'Time [s]', unit: 's' }, { name: 'Roll', unit: null }, { name: 'a:b', unit: 'm' }];
    expect(parseMapArgument('time=Time [s]', columns)).toEqual({ ok: true, value: entry('time', 'Time [s]', 's') });
    expect(parseMapArgument('roll=Roll:rad:flip', columns)).toEqual({ ok: true, value: entry('roll', 'Roll', 'rad', true) });
    expect(parseMapArgument('heave=a:b:flip', columns)).toEqual({ ok: true, value: entry('heave', 'a:b', 'm', true) });
    expect(parseMapArgument('heave=a:b:cm', columns)).toEqual({ ok: true, value: entry('heave', 'a:b', 'cm') });
    const noUnit = parseMapArgument('roll=Roll', columns);
    expect(!noUnit.ok && noUnit.message).toMatch(/the header gives no unit for 'Roll': add it, e.g. roll=Roll:deg/);
    const badUnit = parseMapArgument('roll=Roll:furlong', columns);
    expect(!badUnit.ok && badUnit.message).toMatch(/unknown unit 'furlong'/);
    const noCol = parseMapArgument('roll=Pitch:deg', columns);
    expect(!noCol.ok && noCol.message).toMatch(/no column 'Pitch' in the record/);
  });

  it('the guess reads Seakeep\'s own CSV and common names; a column without a unit gets the output unit, said so', () => {
    const g = guessMap(['t_s', 'x_m', 'y_m', 'z_m', 'roll_deg', 'pitch_deg', 'yaw_deg', 'u_m_s', 'wave_elev_m', 'bow_port_tension_kN'].map((name) => ({ name, unit: unitOfName(name) })), 'delimited', ['bow starboard', 'bow port']);
    expect(g.map.map((e) => `${e.channel}=${e.column}:${e.unit}`)).toEqual([
      'time=t_s:s', 'surge=x_m:m', 'sway=y_m:m', 'heave=z_m:m', 'roll=roll_deg:deg', 'pitch=pitch_deg:deg', 'yaw=yaw_deg:deg', 'eta=wave_elev_m:m', 'tension:bow port=bow_port_tension_kN:kN',
    ]);
    const h = guessMap([{ name: 'Time', unit: null }, { name: 'Roll angle', unit: null }, { name: 'Wave elevation [cm]', unit: 'cm' }], 'delimited');
    expect(h.map).toEqual([entry('time', 'Time', 's'), entry('roll', 'Roll angle', 'deg'), entry('eta', 'Wave elevation [cm]', 'cm')]);
    expect(h.notes).toEqual(['Time: no time unit in the header, taken as s', 'Roll angle: no angle unit in the header, taken as deg']);
  });
});
