#!/usr/bin/env python3
"""Mean wave drift data of Seakeep's barge with Capytaine 3.0.0 (issue 25).

Two outputs, from the same mesh as the built-in database (scripts/bem/barge.py make_body):

  builtin    src/physics/hydro/builtin/barge_drift.json: per draft (1.5 ... 3.5 m) and frequency,
             the far-field mean drift force and yaw moment as a Hermitian quadratic form in the
             body's motion, F_d = Re(v^H Q_d v), v = [1, xi_1 .. xi_6] (xi: the motion RAO, per m of
             wave amplitude), d = surge force, sway force, yaw moment. Seakeep evaluates it with
             the run's own RAOs, so the drift follows the scenario's loading and damping.
  reference  tests/reference/bem/barge_drift_T3.json: Capytaine's own far-field mean drift
             (capytaine.post_pro.far_field_mean_drift_force) with Capytaine's own RAO
             (capytaine.post_pro.rao) for a stated loading of the 3 m barge: what the tests compare
             Seakeep's drift with.

The form comes from the Kochin functions H(theta) of the diffraction and radiation potentials
(evaluated here from the solver's source strengths, as capytaine.post_pro.kochin does, with the
theta-derivative taken analytically), H_tot = i (H_diff + sum_j xi_j H_j), and the far-field
(momentum) formulas of Maruo (force) and Newman (yaw moment) in deep water, in Capytaine's
convention (x forward, y port, z up, e^{-i omega t}, beta the direction of propagation):
  F_x = -2 pi rho omega cos(beta) Im H_tot(beta) - 2 pi rho k^2 int |H_tot|^2 cos(theta) dtheta
  F_y = -2 pi rho omega sin(beta) Im H_tot(beta) - 2 pi rho k^2 int |H_tot|^2 sin(theta) dtheta
  M_z = (2 pi rho omega / k) Re H_tot'(beta) - 2 pi rho k int Im(conj(H_tot) H_tot') dtheta
(the same expressions as capytaine.post_pro.far_field_mean_drift_force, written afresh). The
integrals are periodic trapezoid sums over THETA_N points (spectral accuracy).

Stored per frequency: the radiation-radiation block Q_d[1:7, 1:7] (independent of the heading),
and per heading Q_d[0, 0] (real) and Q_d[0, 1:7] (complex); Q_d[1:7, 0] is the conjugate.

Usage (2 shared cores: be nice):
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/drift.py builtin
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/drift.py reference
  python3 scripts/bem/drift.py compact      # re-compact the data file (no solve)
then pack it for the bundles (builtin/barge_drift.pack.json; tests/hydro/driftPack.test.ts fails until then):
  npx tsx scripts/bem/pack-drift.ts
"""
import datetime
import json
import os
import sys
import time

import numpy as np
import xarray as xr
import capytaine as cpt
from capytaine.io.xarray import assemble_dataset, problems_from_dataset
from capytaine.bem.problems_and_results import DiffractionResult, RadiationResult

sys.path.insert(0, os.path.dirname(__file__))
import barge  # noqa: E402  (the mesh, constants and compact JSON writer of the built-in database)
from capytaine_common import rigid_body_inertia  # noqa: E402

ROOT = barge.ROOT
THETA_N = 720  # 0.5 deg; the Kochin functions of the 42 m box have about k L / pi lobes
DOFS = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]


def kochin_with_derivative(result, theta):
    """H(theta) and dH/dtheta of a solved problem (its source strengths), deep water."""
    mesh = result.body.mesh_including_lid
    c, a = mesh.faces_centers, mesh.faces_areas
    k = result.wavenumber
    w = np.exp(k * c[:, 2]) * a * result.sources / (4 * np.pi)
    ct, st = np.cos(theta), np.sin(theta)
    proj = np.outer(c[:, 0], ct) + np.outer(c[:, 1], st)          # x cos + y sin
    dproj = -np.outer(c[:, 0], st) + np.outer(c[:, 1], ct)        # its theta-derivative
    e = np.exp(-1j * k * proj)
    return w @ e, w @ (e * (-1j * k * dproj))


def solve_with_sources(body, omegas, headings_rad):
    tm = xr.Dataset(coords={
        "omega": list(omegas), "wave_direction": list(headings_rad), "radiating_dof": list(body.dofs),
        "water_depth": [np.inf], "rho": [barge.RHO], "g": [barge.G],
    })
    problems = problems_from_dataset(tm, body)
    solver = cpt.BEMSolver()
    results = solver.solve_all(problems, keep_details=True, n_jobs=1, progress_bar=False)
    return results, assemble_dataset(results, hydrostatics=True)


def forms(results, omegas, headings_rad):
    """The quadratic forms per frequency: {omega: (rr[3,6,6], q00[3,nh], q0n[3,nh,6])}."""
    theta = np.arange(THETA_N) * (2 * np.pi / THETA_N)
    dth = 2 * np.pi / THETA_N
    rho = barge.RHO
    out = {}
    for w in omegas:
        rad = {r.radiating_dof: r for r in results if isinstance(r, RadiationResult) and r.omega == w}
        dif = {r.wave_direction: r for r in results if isinstance(r, DiffractionResult) and r.omega == w}
        k = w * w / barge.G
        H = np.zeros((7, THETA_N), complex)
        dH = np.zeros((7, THETA_N), complex)
        for j, name in enumerate(DOFS):
            H[1 + j], dH[1 + j] = kochin_with_derivative(rad[name], theta)
        # The radiation Kochin functions at the headings themselves (exact, not interpolated).
        Hb = np.zeros((7, len(headings_rad)), complex)
        dHb = np.zeros((7, len(headings_rad)), complex)
        for j, name in enumerate(DOFS):
            Hb[1 + j], dHb[1 + j] = kochin_with_derivative(rad[name], np.asarray(headings_rad))
        cos_t, sin_t = np.cos(theta), np.sin(theta)

        def quad(Ha, dHa):
            """The integral parts of Q (7 x 7 each) for Kochin functions Ha (7 x N)."""
            cH = np.conj(Ha)
            qx = -2 * np.pi * rho * k * k * (cH * cos_t) @ Ha.T * dth
            qy = -2 * np.pi * rho * k * k * (cH * sin_t) @ Ha.T * dth
            G = cH @ dHa.T * dth
            qn = -2 * np.pi * rho * k * (G - np.conj(G.T)) / 2j
            return qx, qy, qn

        nh = len(headings_rad)
        q00 = np.zeros((3, nh))
        q0n = np.zeros((3, nh, 6), complex)
        rr = None
        for ih, beta in enumerate(headings_rad):
            H[0], dH[0] = kochin_with_derivative(dif[beta], theta)
            h0b, dh0b = kochin_with_derivative(dif[beta], np.array([beta]))
            Qx, Qy, Qn = quad(H, dH)
            hb = Hb[:, ih].copy(); hb[0] = h0b[0]
            dhb = dHb[:, ih].copy(); dhb[0] = dh0b[0]
            lin = [-2 * np.pi * rho * w * np.cos(beta) * hb,
                   -2 * np.pi * rho * w * np.sin(beta) * hb,
                   (2 * np.pi * rho * w / k) * 1j * dhb]
            for d, Q in enumerate((Qx, Qy, Qn)):
                Q = Q.copy()
                Q[0, 0] += lin[d][0].real
                Q[0, 1:] += lin[d][1:] / 2
                Q[1:, 0] += np.conj(lin[d][1:]) / 2
                q00[d, ih] = Q[0, 0].real
                q0n[d, ih] = Q[0, 1:]
                if rr is None:
                    rr = np.zeros((3, 6, 6), complex)
                rr[d] = Q[1:, 1:]
        out[float(w)] = (rr, q00, q0n)
    return out


def evaluate(form, xi):
    """F_d = Re(v^H Q_d v) for the RAOs xi[nh, 6] (Capytaine convention) at every heading."""
    rr, q00, q0n = form
    nh = xi.shape[0]
    F = np.zeros((3, nh))
    for d in range(3):
        for ih in range(nh):
            x = xi[ih]
            F[d, ih] = q00[d, ih] + 2 * np.real(q0n[d, ih] @ x) + np.real(np.conj(x) @ rr[d] @ x)
    return F


def capytaine_rao(ds):
    """Capytaine's RAO (its inertia_matrix and hydrostatic_stiffness), as [omega, heading, dof]."""
    X = cpt.post_pro.rao(ds)
    return X.transpose("omega", "wave_direction", "radiating_dof")


def cmd_builtin():
    t_start = time.time()
    omegas = list(barge.OMEGA)
    headings = np.radians(barge.HEADINGS_DEG)
    drafts = []
    with open(os.path.join(ROOT, "src", "physics", "hydro", "builtin", "barge.json")) as f:
        builtin = json.load(f)
    for draft in barge.DRAFTS:
        t0 = time.time()
        body, _ = barge.make_body(draft)
        results, ds = solve_with_sources(body, omegas, headings)
        # The same solve as the built-in database's (same mesh and solver): its A, B, X agree.
        ref = next(d for d in builtin["drafts"] if d["draft_m"] == draft)
        am = barge.mat(barge.ordered(ds, "added_mass", ("omega", "influenced_dof", "radiating_dof"))).ravel()
        err = np.max(np.abs(am - np.array(ref["added_mass"]))) / np.max(np.abs(am))
        F = forms(results, omegas, headings)
        rr = np.array([F[w][0] for w in omegas])        # [omega, d, 6, 6]
        q00 = np.array([F[w][1] for w in omegas])       # [omega, d, heading]
        q0n = np.array([F[w][2] for w in omegas])       # [omega, d, heading, 6]
        drafts.append({
            "draft_m": draft,
            "rr_re": [float(v) for v in rr.real.ravel()], "rr_im": [float(v) for v in rr.imag.ravel()],
            "q00": [float(v) for v in q00.ravel()],
            "q0n_re": [float(v) for v in q0n.real.ravel()], "q0n_im": [float(v) for v in q0n.imag.ravel()],
            "added_mass_agreement": float(f"{err:.3g}"),
            "wall_s": round(time.time() - t0, 1),
        })
        print(f"draft {draft}: {time.time() - t0:.0f} s, A vs barge.json {err:.2e}", flush=True)
    out = {
        "provenance": {
            "script": "scripts/bem/drift.py builtin",
            "solver": f"Capytaine {cpt.__version__}, default BEMSolver (indirect, Delhommeau), deep water; the mesh of scripts/bem/barge.py",
            "method": ("far-field mean drift (Maruo force, Newman yaw moment) from the Kochin functions of the "
                       f"diffraction and radiation source distributions, {THETA_N} angles, analytic theta-derivative"),
            "date": datetime.date.today().isoformat(),
            "wall_s": round(time.time() - t_start, 1),
            "threads": os.environ.get("OMP_NUM_THREADS", "unset"),
        },
        "conventions": {
            "axes": "Capytaine: x forward, y to port, z up, e^{-i omega t}; about CO (0, 0, 0)",
            "form": ("F_d = Re(v^H Q_d v), v = [1, xi_Surge .. xi_Yaw] (motion RAO per m of wave amplitude, "
                     "Capytaine convention), d = [surge force N/m^2, sway force N/m^2, yaw moment N m/m^2]; "
                     "Q_d[1:,1:] = rr (per omega), Q_d[0,0] = q00 and Q_d[0,1:] = q0n (per omega and heading), Q_d[1:,0] = conj(q0n)"),
            "layout": "rr: [omega][d][6][6]; q00: [omega][d][heading]; q0n: [omega][d][heading][6]; row-major",
            "headings": "wave_direction (Capytaine, towards, from +x to +y = port) as in barge.json; mirrored for the other half",
        },
        "rho": barge.RHO, "g": barge.G,
        "omega": [float(w) for w in omegas],
        "headings_deg": [float(h) for h in barge.HEADINGS_DEG],
        "drafts": drafts,
    }
    trim_frequencies(out)
    for t in out["drafts"]:
        compact_drift_draft(t, len(out["headings_deg"]))
    out["provenance"]["compaction"] = f"entries below {barge.ZERO_BELOW:g} of the largest of their kind written as 0; 6 significant digits; frequencies up to {DRIFT_OMEGA_MAX} rad/s"
    path = os.path.join(ROOT, "src", "physics", "hydro", "builtin", "barge_drift.json")
    barge.write_json(path, out)
    print("wrote", path, os.path.getsize(path), "bytes;", f"total {time.time() - t_start:.0f} s")


REF_DRAFT = 3.0
REF_KG = 2.0
REF_RADII = (3.2, 10.5, 10.5)   # radii of gyration about the CG (m): roll, pitch, yaw
REF_OMEGA = np.round(np.arange(0.2, 3.2 + 1e-9, 0.1), 6)
REF_HEADINGS_DEG = [0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0, 150.0, 165.0, 180.0]


def cmd_reference():
    """Capytaine's far-field drift with Capytaine's RAO, for a stated loading of the 3 m barge."""
    t0 = time.time()
    body, res = barge.make_body(REF_DRAFT, kg_above_keel=REF_KG)
    m = body.disp_mass(rho=barge.RHO)
    zg = -REF_DRAFT + REF_KG
    # Rigid-body inertia about the rotation centre (0, 0, 0) from the radii about the CG.
    M = rigid_body_inertia(m, REF_RADII, (0.0, 0.0, zg))
    body.inertia_matrix = body.add_dofs_labels_to_matrix(M)
    headings = np.radians(REF_HEADINGS_DEG)
    # A quarter-degree grid (0 and 2 pi on it, one point beyond each end, as Capytaine asks): its
    # yaw moment takes dH/dtheta by finite differences, 2 % off on a 1 deg grid at 3.1 rad/s.
    step = np.pi / 720
    theta = np.concatenate([[-step], np.arange(1441) * step, [2 * np.pi + step]])
    tm = xr.Dataset(coords={
        "omega": list(REF_OMEGA), "wave_direction": list(headings), "radiating_dof": list(body.dofs),
        "water_depth": [np.inf], "rho": [barge.RHO], "g": [barge.G], "theta": theta,
    })
    ds = cpt.BEMSolver().fill_dataset(tm, body, hydrostatics=True, n_jobs=1, progress_bar=False)
    X = cpt.post_pro.rao(ds)
    drift = cpt.post_pro.far_field_mean_drift_force(X, ds)
    wall = time.time() - t0

    def diag(name):
        v = drift[name]
        return np.stack([v.isel(wave_direction_k=i, wave_direction_l=i).values.real for i in range(len(headings))], axis=1)

    out = {
        "provenance": {
            "script": "scripts/bem/drift.py reference",
            "solver": f"Capytaine {cpt.__version__}, default BEMSolver, deep water; mesh of scripts/bem/barge.py at T = {REF_DRAFT} m {res}",
            "method": ("capytaine.post_pro.rao (the body's inertia_matrix below and Capytaine's hydrostatic_stiffness, "
                       "no damping beyond radiation) and capytaine.post_pro.far_field_mean_drift_force "
                       "(Kochin functions on 0.25 deg angles, the unidirectional diagonal wave_direction_k = wave_direction_l)"),
            "date": datetime.date.today().isoformat(),
            "solve_wall_s": round(wall, 1),
        },
        "conventions": {
            "axes": "Capytaine: x forward, y to port, z up; moments about CO (0, 0, 0) at the waterline",
            "heading": "wave_direction (deg): the direction the waves travel towards, from +x towards +y (port)",
            "units": "drift per square of the wave amplitude: N/m^2 (surge, sway), N m/m^2 (yaw)",
            "layout": "[omega][heading]",
        },
        "loading": {
            "draft_m": REF_DRAFT, "kg_above_keel_m": REF_KG, "radii_of_gyration_m": list(REF_RADII),
            "mass_kg": float(m),
            "inertia_matrix": [float(v) for v in M.ravel()],
            "hydrostatic_stiffness": [float(v) for v in np.asarray(ds.hydrostatic_stiffness.values).ravel()],
        },
        "omega": [float(w) for w in REF_OMEGA],
        "headings_deg": REF_HEADINGS_DEG,
        "drift_surge_N_per_m2": [[float(f"{v:.8g}") for v in row] for row in diag("drift_force_surge")],
        "drift_sway_N_per_m2": [[float(f"{v:.8g}") for v in row] for row in diag("drift_force_sway")],
        "drift_yaw_N_m_per_m2": [[float(f"{v:.8g}") for v in row] for row in diag("drift_force_yaw")],
    }
    path = os.path.join(ROOT, "tests", "reference", "bem", "barge_drift_T3.json")
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
    print("wrote", path, f"solve {wall:.0f} s")




def compact_drift_draft(t, nh):
    """Entries below barge.ZERO_BELOW of the largest of their kind (per drift component and the
    units of the motions they multiply: translations or rotations) are written as 0: they vanish
    by the box's symmetry and are solver noise (~1e-9 relative)."""
    rr = np.array(t["rr_re"]) + 1j * np.array(t["rr_im"])
    rr = rr.reshape(-1, 3, 6, 6)
    q0n = (np.array(t["q0n_re"]) + 1j * np.array(t["q0n_im"])).reshape(-1, 3, nh, 6)
    q00 = np.array(t["q00"]).reshape(-1, 3, nh)
    cls = np.array([0, 0, 0, 1, 1, 1])
    for d in range(3):
        for cm in (0, 1):
            for cn in (0, 1):
                block = rr[:, d][:, cls == cm][:, :, cls == cn]
                scale = np.abs(block).max()
                sub = rr[:, d]
                mask = (cls[:, None] == cm) & (cls[None, :] == cn)
                small = (np.abs(sub) < barge.ZERO_BELOW * scale) & mask[None]
                sub[small] = 0
                rr[:, d] = sub
        for cn in (0, 1):
            sub = q0n[:, d][:, :, cls == cn]
            scale = np.abs(sub).max()
            v = q0n[:, d]
            small = (np.abs(v) < barge.ZERO_BELOW * scale) & (cls == cn)[None, None, :]
            v[small] = 0
            q0n[:, d] = v
        v = q00[:, d]
        v[np.abs(v) < barge.ZERO_BELOW * np.abs(v).max()] = 0
        q00[:, d] = v
    t["rr_re"], t["rr_im"] = rr.real.ravel().tolist(), rr.imag.ravel().tolist()
    t["q0n_re"], t["q0n_im"] = q0n.real.ravel().tolist(), q0n.imag.ravel().tolist()
    t["q00"] = q00.ravel().tolist()


# The data file keeps the frequencies the built-in mesh resolves (Capytaine's rule, a panel radius
# at most an eighth of the wavelength: 3.30 rad/s, as builtin.ts meshOmegaMax): above it the
# Kochin functions of 1 m panels are not reliable, and the drift is held at its last value there
# (hydro/drift.ts), the short-wave limit of full reflection.
DRIFT_OMEGA_MAX = 3.3


def cmd_compact():
    path = os.path.join(ROOT, "src", "physics", "hydro", "builtin", "barge_drift.json")
    with open(path) as f:
        out = json.load(f)
    trim_frequencies(out)
    for t in out["drafts"]:
        compact_drift_draft(t, len(out["headings_deg"]))
    out["provenance"]["compaction"] = f"entries below {barge.ZERO_BELOW:g} of the largest of their kind written as 0; 6 significant digits; frequencies up to {DRIFT_OMEGA_MAX} rad/s"
    barge.write_json(path, out)
    print("wrote", path, os.path.getsize(path), "bytes")


def trim_frequencies(out):
    """Keeps the frequencies up to DRIFT_OMEGA_MAX (the arrays' leading axis)."""
    w = np.array(out["omega"])
    keep = int(np.sum(w <= DRIFT_OMEGA_MAX + 1e-9))
    if keep == len(w):
        return
    n = len(w)
    out["omega"] = out["omega"][:keep]
    for t in out["drafts"]:
        for key in ("rr_re", "rr_im", "q00", "q0n_re", "q0n_im"):
            a = np.array(t[key]).reshape(n, -1)
            t[key] = a[:keep].ravel().tolist()


COMMANDS = {"builtin": cmd_builtin, "reference": cmd_reference, "compact": cmd_compact}


if __name__ == "__main__":
    COMMANDS[sys.argv[1]]()
