#!/usr/bin/env python3
"""Reference time series of one lumped-mass mooring line from MoorDyn 2.7.2 (MoorDyn-C, Python
wrapper), for Seakeep's dynamic line (src/physics/connections/dynamicLine.ts).

The line is one of the wave-mooring preset's four (docs/mooring.md section 2): 222 m of 100 mm R4
studless chain (200 kg/m in air, EA = 8.5596e8 N, volume-equivalent diameter so that the
submerged weight is the catenary's 1706 N/m), anchor on the seabed 40 m down, fairlead 1 m above
the waterline 200 m away. The fairlead is a MoorDyn "Coupled" point driven through the API on a
prescribed motion: at rest, slow surge, fast surge and fast heave, each started with a smooth
ramp f = 10 s^3 - 15 s^4 + 6 s^5 over the first period (as MoorDyn's own Lowe & Langley test).

Frames: Seakeep is NED (z down); MoorDyn is z up. A point (x, y, z)_NED is (x, -y, -z) here.
Each case's inputs are written into the output beside the results, so the tests read both from
the file and no number is pasted into code.

MoorDyn's force on a coupled point is the net force of the line's end node (the line's pull plus
the end node's half-segment weight, drag and seabed force; MoorDyn lumps them on the point), and
with RK2 it is the one computed at the last stage of the step, the midpoint of the last sub-step
(t - dtM/2). The series are sampled every 0.05 s.

Usage:  nice -n 10 python3 scripts/moordyn/references.py          # writes tests/reference/moordyn/line_cases.json
        nice -n 10 python3 scripts/moordyn/references.py spread OUT.json [DURATION] [DT] [SCHEME] [COUPLING_DT] [SEGMENTS]
            the bench's four-line spread on a prescribed barge motion (bench/dynamicLines.ts), timed:
            MoorDyn's own step DT (dtM), the API called every COUPLING_DT (default DT: a coarser
            coupling step makes the fairlead velocity jump, see spread()); the Python call is in the
            timed loop (its share: the "overhead" mode, the same loop on one-segment lines)
Needs: pip install moordyn==2.7.2 moorpy==1.3.0 numpy
"""
import datetime
import json
import math
import os
import platform
import sys
import tempfile
import time

import moordyn
import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OUT = os.path.join(ROOT, "tests", "reference", "moordyn", "line_cases.json")

RHO, G, DEPTH = 1025.0, 9.81, 40.0
STEEL = 7850.0
MASS = 200.0  # kg/m in air
DIAMETER = math.sqrt(4.0 * MASS / (math.pi * STEEL))  # volume-equivalent: w_sub = m g (1 - rho/7850)
NOMINAL = math.sqrt(MASS / 20.0e3)  # MoorPy R4 studless chain: m = 20e3 d^2
EA = 85.6e9 * NOMINAL**2 - 3.93e7 * NOMINAL**3
LENGTH = 222.0
# MoorPy's chain coefficients (volume-equivalent diameter); the axial drag divided by pi, since
# MoorDyn's tangential drag acts on the wetted circumference pi d l (MoorPy's on d l).
CD_N, CA_N, CD_T, CA_T = 1.333, 1.0, 0.639 / math.pi, 0.5
DAMPING_RATIO = 1.0  # MoorDyn's BA < 0 input: BA = zeta (L/N) sqrt(EA w)
KBOT, CBOT = 3.0e6, 3.0e5
ANCHOR_NED = (0.0, 0.0, DEPTH)
FAIRLEAD_NED = (200.0, 0.0, -1.0)
SAMPLE_S = 0.05


def line_file(points, lines, dt, scheme, n_seg, thresh=1e-7, tmax=600.0):
    """A MoorDyn v2 input file: points [(kind, ned)], lines [(a, b, length)]."""
    rows = [
        "Seakeep reference (scripts/moordyn/references.py)",
        "----------------------- LINE TYPES ------------------------------------------",
        "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
        "(name) (m) (kg/m) (N) (N-s/-) (N-m^2) (-) (-) (-) (-)",
        f"chain {DIAMETER:.12g} {MASS:.12g} {EA:.12g} {-DAMPING_RATIO:.12g} 0.0 {CD_N:.12g} {CA_N:.12g} {CD_T:.12g} {CA_T:.12g}",
        "---------------------- POINTS --------------------------------",
        "ID Attachment X Y Z Mass Volume CdA Ca",
        "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)",
    ]
    for k, (kind, p) in enumerate(points, 1):
        rows.append(f"{k} {kind} {p[0]:.12g} {-p[1]:.12g} {-p[2]:.12g} 0 0 0 0")
    rows += [
        "---------------------- LINES ----------------------------------------",
        "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
        "(#) (name) (#) (#) (m) (-) (-)",
    ]
    for k, (a, b, length) in enumerate(lines, 1):
        rows.append(f"{k} chain {a} {b} {length:.12g} {n_seg} -")
    rows += [
        "---------------------- OPTIONS -----------------------------------------",
        f"{dt:.12g} dtM",
        f"{KBOT:.12g} kBot",
        f"{CBOT:.12g} cBot",
        f"{DEPTH:.12g} WtrDpth",
        f"{RHO:.12g} rhoW",
        f"{G:.12g} g",
        f"{scheme} tScheme",
        f"{thresh:.12g} threshIC",
        f"{tmax:.12g} TmaxIC",
        "1 disableOutput",
        "1 disableOutTime",
        "------------------------- need this line --------------------------------------",
    ]
    return "\n".join(rows) + "\n"


def ramp(t, t_ramp):
    if t_ramp <= 0 or t >= t_ramp:
        return 1.0
    s = t / t_ramp
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


def motion_offset(motion, t):
    """Displacement (NED) of the fairlead at t for a motion {direction, amplitude_m, period_s, ramp_s}."""
    if motion is None:
        return (0.0, 0.0, 0.0)
    a = motion["amplitude_m"] * ramp(t, motion["ramp_s"]) * math.sin(2.0 * math.pi * t / motion["period_s"])
    e = motion["direction_ned"]
    return (a * e[0], a * e[1], a * e[2])


def to_md(p):
    return [p[0], -p[1], -p[2]]


def run_case(case, dt, scheme):
    n_seg = case["segments"]
    text = line_file([("Fixed", ANCHOR_NED), ("Coupled", FAIRLEAD_NED)], [(1, 2, LENGTH)], dt, scheme, n_seg)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "line.txt")
        with open(path, "w") as f:
            f.write(text)
        system = moordyn.Create(path)
        x0 = to_md(FAIRLEAD_NED)
        moordyn.Init(system, x0, [0.0, 0.0, 0.0])
        line = moordyn.GetLine(system, 1)
        nodes0 = [list(moordyn.GetLineNodePos(line, i)) for i in range(n_seg + 1)]
        duration = case["duration_s"]
        steps = int(round(duration / dt))
        every = int(round(case.get("sample_s", SAMPLE_S) / dt))
        motion = case["motion"]
        times, tension, hf, vf = [], [], [], []
        f = moordyn.Step(system, x0, [0.0, 0.0, 0.0], 0.0, 0.0)

        def record(t, f):
            times.append(round(t, 9))
            tension.append(round(math.sqrt(f[0] ** 2 + f[1] ** 2 + f[2] ** 2), 3))
            hf.append(math.hypot(f[0], f[1]))
            vf.append(-f[2])

        record(0.0, f)
        wall0 = time.process_time()
        for k in range(steps):
            t = k * dt
            p0 = [FAIRLEAD_NED[i] + motion_offset(motion, t)[i] for i in range(3)]
            p1 = [FAIRLEAD_NED[i] + motion_offset(motion, t + dt)[i] for i in range(3)]
            v = [(p1[i] - p0[i]) / dt for i in range(3)]
            f = moordyn.Step(system, to_md(p0), to_md(v), t, dt)
            if (k + 1) % every == 0:
                record((k + 1) * dt, f)
        cpu = time.process_time() - wall0
        moordyn.Close(system)
    return {
        "t_s": times, "fairlead_tension_N": tension,
        "final_fairlead_H_N": hf[-1], "final_fairlead_V_N": vf[-1],
        "initial_nodes_ned_m": [[round(p[0], 6), round(-p[1], 6) + 0.0, round(-p[2], 6)] for p in nodes0],
        "cpu_s": cpu,
    }


def stats(t, y, window):
    sel = [v for tt, v in zip(t, y) if window[0] - 1e-9 <= tt <= window[1] + 1e-9]
    a = np.array(sel)
    return {"max": float(a.max()), "min": float(a.min()), "mean": float(a.mean()), "std": float(a.std()), "samples": len(sel)}


def quasi_static(case, t_list):
    """MoorPy's elastic catenary at the prescribed fairlead positions (an independent quasi-static tension)."""
    from moorpy.Catenary import catenary
    w = MASS * G * (1.0 - RHO / STEEL)
    out = []
    for t in t_list:
        d = motion_offset(case["motion"], t)
        fx = FAIRLEAD_NED[0] + d[0] - ANCHOR_NED[0]
        fy = FAIRLEAD_NED[1] + d[1] - ANCHOR_NED[1]
        zf = ANCHOR_NED[2] - (FAIRLEAD_NED[2] + d[2])
        xf = math.hypot(fx, fy)
        _, _, fxb, fzb, _ = catenary(xf, zf, LENGTH, EA, w, CB=0.0, Tol=1e-10, MaxIter=200)
        out.append(round(math.hypot(fxb, fzb), 3))
    return out


CASES = [
    {"id": "rest-20", "description": "at rest, 20 segments", "segments": 20, "motion": None, "duration_s": 20.0},
    {"id": "rest-40", "description": "at rest, 40 segments", "segments": 40, "motion": None, "duration_s": 10.0},
    {"id": "rest-80", "description": "at rest, 80 segments", "segments": 80, "motion": None, "duration_s": 5.0},
    {"id": "slow-surge", "description": "slow surge along the line, A 5 m, T 100 s (quasi-static)", "segments": 20,
     "motion": {"direction_ned": [1.0, 0.0, 0.0], "amplitude_m": 5.0, "period_s": 100.0, "ramp_s": 100.0}, "duration_s": 400.0,
     "sample_s": 0.5},
    {"id": "fast-surge", "description": "fast surge along the line, A 2 m, T 8 s", "segments": 20,
     "motion": {"direction_ned": [1.0, 0.0, 0.0], "amplitude_m": 2.0, "period_s": 8.0, "ramp_s": 8.0}, "duration_s": 80.0},
    {"id": "fast-heave", "description": "fast heave, A 1 m, T 5 s", "segments": 20,
     "motion": {"direction_ned": [0.0, 0.0, 1.0], "amplitude_m": 1.0, "period_s": 5.0, "ramp_s": 5.0}, "duration_s": 60.0},
]
DT, SCHEME = 0.002, "RK2"
# The time-step error of the reference itself: the fast cases again with RK4 at a quarter of the step.
FINE_DT, FINE_SCHEME = 0.0005, "RK4"


def window_of(case):
    m = case["motion"]
    if m is None:
        return [case["duration_s"] / 2, case["duration_s"]]
    periods = 2 if m["period_s"] >= 50 else 5
    return [case["duration_s"] - periods * m["period_s"], case["duration_s"]]


def references():
    out_cases = []
    for case in CASES:
        # MoorDyn's explicit RK2 needs the step to shrink with the segment length (the highest
        # axial mode, 2 (N/L) sqrt(EA/w), grows with N): 2 ms for 20 segments.
        dt = DT * 20 / case["segments"]
        r = run_case(case, dt, SCHEME)
        window = window_of(case)
        entry = dict(case)
        entry["window_s"] = window
        entry["dt_s"], entry["scheme"] = dt, SCHEME
        entry.update(r)
        entry["stats"] = stats(r["t_s"], r["fairlead_tension_N"], window)
        if case["motion"] is not None:
            qs = quasi_static(case, r["t_s"])
            entry["quasi_static_tension_N"] = qs
            entry["quasi_static_stats"] = stats(r["t_s"], qs, window)
            if case["id"].startswith("fast"):
                fine = run_case(case, FINE_DT, FINE_SCHEME)
                entry["fine"] = {"dt_s": FINE_DT, "scheme": FINE_SCHEME, "stats": stats(fine["t_s"], fine["fairlead_tension_N"], window)}
        else:
            qs = quasi_static(case, [0.0])
            entry["catenary_tension_N"] = qs[0]
        print(case["id"], entry["stats"], "cpu", round(r["cpu_s"], 2), file=sys.stderr)
        out_cases.append(entry)
    doc = {
        "generator": "scripts/moordyn/references.py",
        "moordyn_version": getattr(moordyn, "__version__", "2.7.2"),
        "date": datetime.date.today().isoformat(),
        "python": platform.python_version(),
        "frames": "NED (x north, y east, z down); MoorDyn's z-up frame is (x, -y, -z)",
        "notes": [
            "fairlead force = MoorDyn's force on the coupled point: the net force of the line's end node (line pull plus the end node's half-segment weight, drag and seabed force)",
            "with RK2 that force is the one of the last stage, the midpoint of the last sub-step (t - dtM/2)",
            "the fairlead follows the prescribed motion piecewise linearly between steps (position at each step start, velocity (x(t+dt) - x(t))/dt)",
            "quasi_static_tension_N: MoorPy 1.3.0 elastic catenary at the prescribed position (no seabed penalty, no discretisation)",
            "fine: the same case with RK4 at dt/4, the reference's own time-step error",
        ],
        "environment": {"rho_kg_m3": RHO, "g_m_s2": G, "depth_m": DEPTH, "seabed_stiffness_Pa_m": KBOT, "seabed_damping_Pa_s_m": CBOT, "friction_coefficient": 0.0},
        "line": {
            "anchor_ned_m": list(ANCHOR_NED), "fairlead_ned_m": list(FAIRLEAD_NED), "length_m": LENGTH,
            "mass_kg_m": MASS, "diameter_m": DIAMETER, "ea_N": EA, "internal_damping_ratio": DAMPING_RATIO,
            "cd_normal": CD_N, "ca_normal": CA_N, "cd_tangential": CD_T, "ca_tangential": CA_T,
        },
        "ramp": "amplitude x (10 s^3 - 15 s^4 + 6 s^5), s = t / ramp_s, for t < ramp_s; motion = amplitude sin(2 pi t / period_s) along direction_ned",
        "sample_s": "every 0.05 s (slow-surge: 0.5 s); stats over each case's window_s from these samples",
        "cases": out_cases,
    }
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(doc, f, indent=None, separators=(",", ":"))
        f.write("\n")
    print("wrote", OUT, file=sys.stderr)


# ---------------------------------------------------------------------------------------------
# The bench's spread: the wave-mooring preset's four lines on a prescribed barge motion.

HULL_L, HULL_B, HULL_D, DRAFT = 42.0, 8.0, 4.0, 3.0
RADIAL, SPREAD_DEG = 200.0, 45.0
# Barge motion: surge, heave and pitch at the preset's 11 s wave period, without a ramp (as
# Seakeep's motion.prescribed: the body is on its path from t = 0, the lines start at rest in
# their static shape at the pose of t = 0).
BARGE_MOTION = {"period_s": 11.0, "ramp_s": 0.0, "surge_m": 1.5, "heave_m": 0.4, "pitch_deg": 1.0, "pitch_phase_deg": 90.0}


def spread_geometry():
    z = -(HULL_D - DRAFT)
    c, s = math.cos(math.radians(SPREAD_DEG)), math.sin(math.radians(SPREAD_DEG))
    corners = [(1, 1), (1, -1), (-1, -1), (-1, 1)]
    lines = []
    for sx, sy in corners:
        fx, fy = sx * HULL_L / 2, sy * HULL_B / 2
        lines.append({"fairlead_body_m": [fx, fy, z], "anchor_ned_m": [fx + sx * RADIAL * c, fy + sy * RADIAL * s, DEPTH]})
    return lines


def barge_pose(t):
    m = BARGE_MOTION
    r = ramp(t, m["ramp_s"])
    w = 2 * math.pi / m["period_s"]
    surge = r * m["surge_m"] * math.sin(w * t)
    heave = r * m["heave_m"] * math.sin(w * t)
    pitch = r * math.radians(m["pitch_deg"]) * math.sin(w * t + math.radians(m["pitch_phase_deg"]))
    return surge, heave, pitch


def fairlead_ned(body, t):
    surge, heave, pitch = barge_pose(t)
    x, y, z = body
    # R = Ry(pitch): x' = cos x + sin z, z' = -sin x + cos z (Fossen zyx, roll = yaw = 0)
    c, s = math.cos(pitch), math.sin(pitch)
    return [surge + c * x + s * z, y, heave - s * x + c * z]


def spread(out_path, duration=600.0, dt=0.002, scheme="RK2", coupling_dt=None, n_seg=20):
    # The API called every MoorDyn step by default: a coarser coupling step makes the fairlead
    # velocity jump at each call, and with the internal damping (the damping-ratio form, ~4.6e6 N s
    # here) a jump of 0.024 m/s (1.5 m at 11 s over 0.05 s) is a 10 kN step in the end segment's
    # tension: it raised the bow lines' standard deviation by 18 % when tried.
    coupling_dt = dt if coupling_dt is None else coupling_dt
    lines = spread_geometry()
    points, defs = [], []
    for k, ln in enumerate(lines):
        points.append(("Fixed", ln["anchor_ned_m"]))
        points.append(("Coupled", fairlead_ned(ln["fairlead_body_m"], 0.0)))
        defs.append((2 * k + 1, 2 * k + 2, LENGTH))
    text = line_file(points, defs, dt, scheme, n_seg)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "spread.txt")
        with open(path, "w") as f:
            f.write(text)
        system = moordyn.Create(path)
        x0 = []
        for ln in lines:
            x0 += to_md(fairlead_ned(ln["fairlead_body_m"], 0.0))
        init0 = time.process_time()
        moordyn.Init(system, x0, [0.0] * 12)
        init_cpu = time.process_time() - init0
        steps = int(round(duration / coupling_dt))
        every = max(1, int(round(SAMPLE_S / coupling_dt)))
        times, tensions = [0.0], [[] for _ in lines]
        f = moordyn.Step(system, x0, [0.0] * 12, 0.0, 0.0)
        for i in range(4):
            tensions[i].append(math.sqrt(f[3 * i] ** 2 + f[3 * i + 1] ** 2 + f[3 * i + 2] ** 2))
        # The fairlead path is precomputed (positions at the coupling instants; the velocity over
        # a coupling step is the chord's, so that MoorDyn's linear motion inside a step ends where
        # the next one starts) so that the timed loop is MoorDyn's work and its Python call alone.
        path_x = np.empty((steps + 1, 12))
        for k in range(steps + 1):
            t = k * coupling_dt
            row = []
            for ln in lines:
                row += to_md(fairlead_ned(ln["fairlead_body_m"], t))
            path_x[k] = row
        path_v = np.diff(path_x, axis=0) / coupling_dt
        cpu0 = time.process_time()
        wall0 = time.perf_counter()
        for k in range(steps):
            f = moordyn.Step(system, path_x[k].tolist(), path_v[k].tolist(), k * coupling_dt, coupling_dt)
            if (k + 1) % every == 0:
                times.append(round((k + 1) * coupling_dt, 9))
                for i in range(4):
                    tensions[i].append(math.sqrt(f[3 * i] ** 2 + f[3 * i + 1] ** 2 + f[3 * i + 2] ** 2))
        cpu = time.process_time() - cpu0
        wall = time.perf_counter() - wall0
        moordyn.Close(system)
    with open(out_path, "w") as f:
        json.dump({"duration_s": duration, "dt_s": dt, "coupling_dt_s": coupling_dt, "scheme": scheme, "segments": n_seg, "cpu_s": cpu, "wall_s": wall,
                   "init_cpu_s": init_cpu, "t_s": times, "fairlead_tension_N": tensions, "motion": BARGE_MOTION}, f)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "spread":
        args = sys.argv[2:]
        spread(args[0], float(args[1]) if len(args) > 1 else 600.0, float(args[2]) if len(args) > 2 else 0.002,
               args[3] if len(args) > 3 else "RK2", float(args[4]) if len(args) > 4 else None,
               int(args[5]) if len(args) > 5 else 20)
    else:
        references()
