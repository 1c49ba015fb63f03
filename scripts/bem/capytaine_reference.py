#!/usr/bin/env python3
"""Capytaine 3.0.0 on the very panels Seakeep's BEM solver uses: the reference of
tests/bem/capytaine.test.ts.

The panels come from tests/reference/bem/capytaine/meshes.json, written by
`npx tsx scripts/bem/export-meshes.ts` from the cases of scripts/bem/referenceCases.ts (a sphere, a
box barge with a lid, R/V Gunnerus from its vessels.js specification with a lid; deep and finite
depth). Each case is solved by Capytaine's default BEMSolver (Delhommeau Green function, indirect
method, LU) at the frequencies and headings in that file plus omega = infinity, and written with
cpt.export_dataset to tests/reference/bem/capytaine/<case>.nc; provenance.json records versions,
timings and thread count.

Usage (a shared 2-core machine: be nice):
  npx tsx scripts/bem/export-meshes.ts
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/capytaine_reference.py [CASE ...]
Needs: pip install capytaine==3.0.0 netCDF4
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
from capytaine_common import mesh_of  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DIR = os.path.join(ROOT, "tests", "reference", "bem", "capytaine")
logging.getLogger("capytaine").setLevel(logging.ERROR)


def solve(case, spec):
    hull = mesh_of(case["hull"], case["name"])
    lid = mesh_of(case["lid"], case["name"] + "_lid") if case["lid"] else None
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=(0.0, 0.0, 0.0), name=case["name"])
    depth = np.inf if case["depth"] == "inf" else float(case["depth"])
    omegas = list(spec["omega"]) + [np.inf]
    tm = xr.Dataset(coords={
        "omega": omegas, "wave_direction": list(spec["wave_direction_rad"]),
        "radiating_dof": list(body.dofs), "water_depth": [depth], "rho": [spec["rho"]], "g": [spec["g"]],
    })
    t0 = time.time()
    ds = cpt.BEMSolver().fill_dataset(tm, body, n_jobs=1, progress_bar=False)
    return ds, time.time() - t0


def main():
    with open(os.path.join(DIR, "meshes.json")) as f:
        spec = json.load(f)
    wanted = set(sys.argv[1:])
    prov_path = os.path.join(DIR, "provenance.json")
    prov = json.load(open(prov_path)) if os.path.exists(prov_path) else {}
    prov["generator"] = "scripts/bem/capytaine_reference.py (panels from scripts/bem/export-meshes.ts)"
    prov["capytaine_version"] = cpt.__version__
    prov["threads"] = os.environ.get("OMP_NUM_THREADS", "unset")
    prov.setdefault("cases", {})
    for case in spec["cases"]:
        if wanted and case["name"] not in wanted:
            continue
        ds, seconds = solve(case, spec)
        path = os.path.join(DIR, case["name"] + ".nc")
        cpt.export_dataset(path, ds)
        prov["cases"][case["name"]] = {
            "description": case["description"], "panels_hull": len(case["hull"]), "panels_lid": len(case["lid"]),
            "water_depth": case["depth"], "solve_s": round(seconds, 2),
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
        }
        print(f"{case['name']}: {seconds:.1f} s -> {path}", flush=True)
    with open(prov_path, "w") as f:
        json.dump(prov, f, indent=1)


if __name__ == "__main__":
    main()
