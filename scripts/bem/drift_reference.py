#!/usr/bin/env python3
"""Capytaine 3.0.0's far-field mean drift on the very panels Seakeep's BEM solver uses: the
reference of tests/bem/drift.test.ts (issue 25: drift for hulls solved by Seakeep's BEM).

Panels from tests/reference/bem/capytaine/meshes.json (scripts/bem/export-meshes.ts, the cases of
scripts/bem/referenceCases.ts): the sphere, the box and the ship in deep water, the sphere and the
box in finite depth. For each case, Capytaine's default BEMSolver solves radiation and diffraction at the file's frequencies and
wave directions with Kochin functions on a quarter-degree theta grid; the body has a stated
loading (mass = displacement, a centre of gravity, radii of gyration: "loading" in the output), its
hydrostatic stiffness from Capytaine; then capytaine.post_pro.rao and
capytaine.post_pro.far_field_mean_drift_force (the unidirectional diagonal). Also written: the RAO
itself and the Kochin functions at a few angles, so a test can check Seakeep's Kochin functions and
its drift with Capytaine's own RAO, apart from its own RAO.

Usage (2 shared cores: be nice):
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/drift_reference.py [CASE ...]
Writes tests/reference/bem/drift/<case>.json.
"""
import datetime
import json
import logging
import os
import sys
import time

import numpy as np
import xarray as xr
import capytaine as cpt

sys.path.insert(0, os.path.dirname(__file__))
from capytaine_common import mesh_of, rigid_body_inertia  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
MESHES = os.path.join(ROOT, "tests", "reference", "bem", "capytaine", "meshes.json")
OUT = os.environ.get("DRIFT_REFERENCE_DIR", os.path.join(ROOT, "tests", "reference", "bem", "drift"))
logging.getLogger("capytaine").setLevel(logging.ERROR)

# Stated loadings (Capytaine axes, z up, about the rotation centre (0, 0, 0) at the waterline).
LOADINGS = {
    "sphere_deep": {"cog_z": -2.0, "radii": (3.5, 3.5, 3.5)},
    "box_deep": {"cog_z": -1.0, "radii": (3.2, 10.5, 10.5)},
    "gunnerus_deep": {"cog_z": 0.5, "radii": (3.6, 9.1, 9.1)},
    "sphere_h12": {"cog_z": -2.0, "radii": (3.5, 3.5, 3.5)},
    "box_h15": {"cog_z": -1.0, "radii": (3.2, 10.5, 10.5)},
}
KOCHIN_ANGLES_DEG = [0.0, 30.0, 90.0, 135.0, 200.0, 300.0]


def cplx(a):
    a = np.asarray(a)
    return {"re": np.real(a).tolist(), "im": np.imag(a).tolist()}


def solve(case, spec):
    load = LOADINGS[case["name"]]
    hull = mesh_of(case["hull"], case["name"])
    lid = mesh_of(case["lid"], case["name"] + "_lid") if case["lid"] else None
    cog = (0.0, 0.0, load["cog_z"])
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=cog, name=case["name"])
    rho, g = spec["rho"], spec["g"]
    depth = np.inf if case["depth"] == "inf" else float(case["depth"])
    m = body.disp_mass(rho=rho)
    M = rigid_body_inertia(m, load["radii"], cog)
    body.inertia_matrix = body.add_dofs_labels_to_matrix(M)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=rho, g=g)
    step = np.pi / 720
    # -pi - step .. 2 pi + step: the wave directions (0 to -pi) lie on it, as does the 0 .. 2 pi the
    # integrals take (capytaine.post_pro.far_field_mean_drift_force asks for both).
    theta = np.arange(-721, 1442) * step
    tm = xr.Dataset(coords={
        "omega": list(spec["omega"]), "wave_direction": list(spec["wave_direction_rad"]),
        "radiating_dof": list(body.dofs), "water_depth": [depth], "rho": [rho], "g": [g], "theta": theta,
    })
    t0 = time.time()
    ds = cpt.BEMSolver().fill_dataset(tm, body, hydrostatics=True, n_jobs=1, progress_bar=False)
    X = cpt.post_pro.rao(ds)
    drift = cpt.post_pro.far_field_mean_drift_force(X, ds)
    wall = time.time() - t0
    nh = ds.sizes["wave_direction"]

    def diag(name):
        v = drift[name]
        return np.stack([v.isel(wave_direction_k=i, wave_direction_l=i).values.real for i in range(nh)], axis=1)

    ang = np.radians(KOCHIN_ANGLES_DEG)
    kr = ds["kochin_radiation"].interp(theta=ang).transpose("omega", "radiating_dof", "theta").values
    kd = ds["kochin_diffraction"].interp(theta=ang).transpose("omega", "wave_direction", "theta").values
    rao = X.transpose("omega", "wave_direction", "radiating_dof").values
    return {
        "provenance": {
            "script": "scripts/bem/drift_reference.py",
            "solver": f"Capytaine {cpt.__version__}, default BEMSolver (Delhommeau, indirect), water depth {case['depth']}; the panels of tests/reference/bem/capytaine/meshes.json ({case['description']})",
            "method": ("capytaine.post_pro.rao (inertia_matrix below, Capytaine's hydrostatic stiffness, no damping beyond radiation) and "
                       "capytaine.post_pro.far_field_mean_drift_force (Kochin functions on 0.25 deg angles; the diagonal wave_direction_k = wave_direction_l)"),
            "date": datetime.date.today().isoformat(),
            "solve_wall_s": round(wall, 1),
            "threads": os.environ.get("OMP_NUM_THREADS", "unset"),
        },
        "conventions": {
            "axes": "Capytaine: x forward, y to port, z up, e^{-i omega t}; rotation centre and moments about (0, 0, 0)",
            "drift": "per square of the wave amplitude: N/m^2 (surge, sway), N m/m^2 (yaw); [omega][wave_direction]",
            "rao": "motion per m of wave amplitude (m, rad), [omega][wave_direction][dof], complex",
            "kochin": "Capytaine's kochin_radiation [omega][dof][angle] and kochin_diffraction [omega][wave_direction][angle], interpolated to kochin_angles_deg",
        },
        "case": case["name"], "water_depth": case["depth"],
        "rho": rho, "g": g,
        # The data set's own coordinates (it sorts wave_direction ascending: -pi .. 0), the order of every array here.
        "omega": [float(w) for w in ds.omega.values], "wave_direction_rad": [float(b) for b in ds.wave_direction.values],
        "loading": {"mass_kg": float(m), "center_of_mass": list(cog), "radii_of_gyration_m": list(load["radii"]),
                    "inertia_matrix": M.ravel().tolist(),
                    "hydrostatic_stiffness": np.asarray(ds.hydrostatic_stiffness.values).ravel().tolist()},
        "drift_surge_N_per_m2": diag("drift_force_surge").tolist(),
        "drift_sway_N_per_m2": diag("drift_force_sway").tolist(),
        "drift_yaw_N_m_per_m2": diag("drift_force_yaw").tolist(),
        "rao": cplx(rao),
        "kochin_angles_deg": KOCHIN_ANGLES_DEG,
        "kochin_radiation": cplx(kr),
        "kochin_diffraction": cplx(kd),
    }


def main():
    with open(MESHES) as f:
        spec = json.load(f)
    wanted = set(sys.argv[1:]) or set(LOADINGS)
    os.makedirs(OUT, exist_ok=True)
    for case in spec["cases"]:
        if case["name"] not in wanted:
            continue
        out = solve(case, spec)
        path = os.path.join(OUT, case["name"] + ".json")
        with open(path, "w") as f:
            json.dump(out, f)
        print(f"{case['name']}: {out['provenance']['solve_wall_s']} s -> {path}", flush=True)


if __name__ == "__main__":
    main()
