#!/usr/bin/env python3
"""Compute the built-in BEM database of Seakeep's default barge with Capytaine 3.0.0.

Box 42 x 8 m, drafts 1.5 ... 3.5 m, deep water, rho = 1025, g = 9.81. Rotation centre (and the
reference point of every matrix and moment) at CO: midships, centreline, calm waterline.
Capytaine's own axes are kept here (x forward, y to port, z up, e^{-i omega t}); the conversion
to Seakeep's conventions happens in exactly one place, src/physics/hydro/readers/convert.ts,
which also reads this script's JSON output.

Usage (2 shared cores: be nice):
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/barge.py time          # one frequency, sizing
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/barge.py builtin       # the built-in data file
  python3 scripts/bem/barge.py compact                                     # re-compact it (no solve)
  OMP_NUM_THREADS=1 nice -n 10 python3 scripts/bem/barge.py reference     # test files, tests/reference/bem/
Needs: pip install capytaine==3.0.0 netCDF4
"""
import datetime
import json
import os
import sys
import time

import numpy as np
import xarray as xr
import capytaine as cpt

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
LENGTH, BEAM = 42.0, 8.0
DRAFTS = [1.5, 2.0, 2.5, 3.0, 3.5]
RHO, G = 1025.0, 9.81
# Panels 1 m horizontally, ~0.5 m vertically on the sides (936 hull panels at T = 3 m); the lid
# (irregular-frequency removal; the first irregular frequency of this box is near 2.1 rad/s) from
# Capytaine's generate_lid. Measured: ~1.7 s per frequency at T = 3 m on one (shared) thread; A22 and A33 at
# 1 and 2 rad/s within 5 % of tests/reference/barge_bem.json (an independent 5724-panel solve).
PANEL_X, PANEL_Y = 1.0, 1.0
PANEL_Z = 0.5
LID_FACE_RADIUS = 0.5
# Frequencies: 0.05 ... 4 rad/s every 0.05 (80 values) plus infinity (radiation only).
OMEGA = np.round(np.arange(0.05, 4.0 + 1e-9, 0.05), 6)
# Headings (Capytaine's wave_direction, propagation towards, from +x towards +y = port):
# 0 ... 180 deg every 15 deg; the box is port-starboard symmetric, so the other half follows by
# mirroring (stated in the data file, applied in builtin.ts).
HEADINGS_DEG = np.arange(0.0, 180.0 + 1e-9, 15.0)


def make_body(draft, kg_above_keel=None):
    """The immersed box (no top face) and a waterplane lid, both with xOz and yOz symmetry."""
    nx, ny = int(round(LENGTH / PANEL_X)), int(round(BEAM / PANEL_Y))
    nx, ny = nx + nx % 2, ny + ny % 2  # even counts for the reflection symmetry
    nz = max(2, int(round(draft / PANEL_Z)))
    mesh = cpt.mesh_parallelepiped(
        size=(LENGTH, BEAM, draft), center=(0.0, 0.0, -draft / 2),
        resolution=(nx, ny, nz), missing_sides={"top"}, reflection_symmetry=True,
        name=f"barge_T{draft}")
    # Capytaine's own lid generator (a hand-made symmetric mesh_rectangle lid was measured to
    # spoil the results: A33 +20 % at 1 rad/s against the lid-free solve). Placed as low as the
    # highest frequency allows (z = -0.56 m here): a lid just under the waterline (z = -0.01 T)
    # was measured to leave spikes in B33, B44, B55 (e.g. B33 = -5.0e6 at T = 2 m, 2.6 rad/s).
    # Its panels no larger than 0.5 m in radius: the default (~1 m, 184 panels) still left spikes
    # (B33 = -4.3e5 N s/m at T = 3 m, 2.75 rad/s); 0.5 m (580 panels) was measured clean.
    lid = mesh.generate_lid(z=mesh.lowest_lid_position(omega_max=float(OMEGA[-1]), g=G), faces_max_radius=LID_FACE_RADIUS)
    if kg_above_keel is None:
        kg_above_keel = draft / 2  # a stated placeholder: only enters C44/C55 and M, not A/B/X
    cog = (0.0, 0.0, -draft + kg_above_keel)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid,
                            dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)),
                            center_of_mass=cog, name=f"barge_T{draft}")
    body.mass = body.disp_mass(rho=RHO)
    body.inertia_matrix = body.compute_rigid_body_inertia(rho=RHO)
    body.hydrostatic_stiffness = body.compute_hydrostatic_stiffness(rho=RHO, g=G)
    return body, (nx, ny, nz)


def solve(body, omegas, headings_rad):
    tm = xr.Dataset(coords={
        "omega": list(omegas),
        "wave_direction": list(headings_rad),
        "radiating_dof": list(body.dofs),
        "water_depth": [np.inf],
        "rho": [RHO],
        "g": [G],
    })
    solver = cpt.BEMSolver()
    return solver.fill_dataset(tm, body, hydrostatics=True, n_jobs=1, progress_bar=False)


def panel_count(body):
    n_hull = body.mesh.nb_faces
    n_lid = body.lid_mesh.nb_faces if body.lid_mesh is not None else 0
    return n_hull, n_lid


def cmd_time():
    body, res = make_body(3.0)
    print("resolution", res, "panels hull/lid", panel_count(body))
    t0 = time.time()
    solve(body, [1.0], np.radians(HEADINGS_DEG))
    print(f"one frequency, {len(HEADINGS_DEG)} headings: {time.time() - t0:.1f} s")


def mat(da):
    return np.asarray(da.values, dtype=float)


def ordered(ds, name, dims):
    """The variable with its axes in the stated order, whatever order the solver used."""
    return ds[name].transpose(*dims)


# Compaction of the data file (it ships in the worker bundle): entries below 1e-6 of their scale
# are written as 0 (they vanish by the box's symmetry and are solver noise: ~1e-9 relative), and
# every number with 6 significant digits in its shortest form.
ZERO_BELOW = 1e-6


def compact_draft(t):
    for key in ("added_mass", "radiation_damping"):
        m = np.array(t[key], dtype=float).reshape(-1, 6, 6)
        diag = np.abs(m[:, range(6), range(6)]).max(axis=0)
        m[np.abs(m) < ZERO_BELOW * np.sqrt(np.outer(diag, diag))[None]] = 0.0
        t[key] = m.ravel().tolist()
    m = np.array(t["added_mass_infinite"], dtype=float).reshape(6, 6)
    d = np.abs(np.diag(m))
    m[np.abs(m) < ZERO_BELOW * np.sqrt(np.outer(d, d))] = 0.0
    t["added_mass_infinite"] = m.ravel().tolist()
    re = np.array(t["excitation_re"], dtype=float).reshape(-1, len(HEADINGS_DEG), 6)
    im = np.array(t["excitation_im"], dtype=float).reshape(-1, len(HEADINGS_DEG), 6)
    scale = np.sqrt(re ** 2 + im ** 2).max(axis=(0, 1))
    re[np.abs(re) < ZERO_BELOW * scale] = 0.0
    im[np.abs(im) < ZERO_BELOW * scale] = 0.0
    t["excitation_re"], t["excitation_im"] = re.ravel().tolist(), im.ravel().tolist()


def short(v):
    """The shortest text of v to 6 significant digits."""
    a = f"{v:.6g}"
    b = repr(float(a))
    b = b[:-2] if b.endswith(".0") else b
    return min(a, b, key=len)


def write_json(path, obj):
    def enc(o):
        if isinstance(o, float):
            return "Infinity" if o == np.inf else short(o)
        if isinstance(o, dict):
            return "{" + ",".join(json.dumps(k) + ":" + enc(v) for k, v in o.items()) + "}"
        if isinstance(o, (list, tuple)):
            return "[" + ",".join(enc(v) for v in o) + "]"
        return json.dumps(o)
    with open(path, "w") as f:
        f.write(enc(obj))


def cmd_compact():
    """Rewrites the data file with the compaction above (idempotent; builtin writes it so too)."""
    path = os.path.join(ROOT, "src", "physics", "hydro", "builtin", "barge.json")
    with open(path) as f:
        out = json.load(f)
    for t in out["drafts"]:
        compact_draft(t)
    out["provenance"]["compaction"] = f"entries below {ZERO_BELOW:g} of their scale written as 0; 6 significant digits"
    write_json(path, out)
    print("wrote", path, os.path.getsize(path), "bytes")


def cmd_builtin():
    t_start = time.time()
    drafts = []
    for draft in DRAFTS:
        t0 = time.time()
        body, res = make_body(draft)
        omegas = list(OMEGA) + [np.inf]
        ds = solve(body, omegas, np.radians(HEADINGS_DEG))
        fin = ds.sel(omega=OMEGA)
        inf = ds.sel(omega=np.inf)
        am = ordered(fin, "added_mass", ("omega", "influenced_dof", "radiating_dof"))
        bd = ordered(fin, "radiation_damping", ("omega", "influenced_dof", "radiating_dof"))
        ex = ordered(fin, "excitation_force", ("omega", "wave_direction", "influenced_dof"))
        am_inf = ordered(inf, "added_mass", ("influenced_dof", "radiating_dof"))
        sig = lambda a: [float(f"{v:.6g}") for v in np.asarray(a).ravel()]
        drafts.append({
            "draft_m": draft,
            "panels_hull": panel_count(body)[0], "panels_lid": panel_count(body)[1],
            "resolution_xyz": list(res),
            "displaced_volume_m3": float(body.volume),
            "added_mass": sig(mat(am)),
            "radiation_damping": sig(mat(bd)),
            "added_mass_infinite": sig(mat(am_inf)),
            "excitation_re": sig(np.real(ex.values)),
            "excitation_im": sig(np.imag(ex.values)),
            "hydrostatic_stiffness": sig(mat(ordered(ds, "hydrostatic_stiffness", ("influenced_dof", "radiating_dof")))),
            "inertia_matrix": sig(mat(ordered(ds, "inertia_matrix", ("influenced_dof", "radiating_dof")))),
            "center_of_mass": sig(body.center_of_mass),
            "wall_s": round(time.time() - t0, 1),
        })
        print(f"draft {draft}: {time.time() - t0:.0f} s", flush=True)
    out = {
        "provenance": {
            "script": "scripts/bem/barge.py builtin",
            "solver": f"Capytaine {cpt.__version__}, default BEMSolver (Delhommeau Green function), deep water",
            "mesh": (f"box {LENGTH} x {BEAM} m, immersed part only, panels {PANEL_X} x {PANEL_Y} m on the bottom, "
                     f"~{PANEL_Z} m high on the sides, xOz and yOz reflection symmetry, waterplane lid "
                     "(irregular-frequency removal, Capytaine generate_lid) at lowest_lid_position(omega_max = 4 rad/s) = -0.56 m, "
                     f"faces_max_radius {LID_FACE_RADIUS} m"),
            "date": datetime.date.today().isoformat(),
            "wall_s": round(time.time() - t_start, 1),
            "threads": os.environ.get("OMP_NUM_THREADS", "unset"),
            "note": ("Mass properties (inertia_matrix, center_of_mass, and so the roll/pitch terms of "
                     "hydrostatic_stiffness) use a placeholder KG = T/2; Seakeep takes mass and "
                     "restoring from its loading model, only A, B, A_inf and X from here."),
        },
        "conventions": {
            "axes": "Capytaine: x forward, y to port, z up; rotation centre (0, 0, 0) = CO (midships, centreline, calm waterline)",
            "time": "e^{-i omega t} (Capytaine); Seakeep conjugates on reading",
            "heading": "wave_direction: propagation direction, from +x towards +y (port), rad here in deg list",
            "symmetry": "headings 0..180 deg only; the box is port-starboard symmetric, the other half is the mirror image",
            "layout": ("added_mass, radiation_damping: [omega][influenced_dof][radiating_dof] row-major; "
                       "excitation_re/im: [omega][heading][influenced_dof]; 6x6 matrices row-major (influenced, radiating)"),
            "dofs": list(cpt.rigid_body_dofs().keys()) if hasattr(cpt.rigid_body_dofs(), "keys") else ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"],
        },
        "rho": RHO, "g": G, "water_depth_m": "Infinity",
        "length_m": LENGTH, "beam_m": BEAM,
        "omega": [float(w) for w in OMEGA],
        "headings_deg": [float(h) for h in HEADINGS_DEG],
        "drafts": drafts,
    }
    path = os.path.join(ROOT, "src", "physics", "hydro", "builtin", "barge.json")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    for t in out["drafts"]:
        compact_draft(t)
    out["provenance"]["compaction"] = f"entries below {ZERO_BELOW:g} of their scale written as 0; 6 significant digits"
    write_json(path, out)
    print("wrote", path, os.path.getsize(path), "bytes;", f"total {time.time() - t_start:.0f} s")


REF_DRAFT = 3.0
REF_KG = 2.0  # m above keel, as in tests/reference/barge_bem.json
REF_OMEGA = np.round(np.arange(0.1, 4.0 + 1e-9, 0.1), 6)
REF_HEADINGS_DEG = [0.0, 45.0, 90.0, 135.0, 180.0]


def cmd_reference():
    """Small files in every format the readers take, all from ONE solve (T = 3 m)."""
    from capytaine.io.xarray import separate_complex_values
    t0 = time.time()
    out_dir = os.path.join(ROOT, "tests", "reference", "bem")
    os.makedirs(out_dir, exist_ok=True)
    body, res = make_body(REF_DRAFT, kg_above_keel=REF_KG)
    ds = solve(body, list(REF_OMEGA) + [np.inf], np.radians(REF_HEADINGS_DEG))
    wall = time.time() - t0

    # (a) NetCDF4/HDF5 as Capytaine 3.0.0 writes it.
    cpt.export_dataset(os.path.join(out_dir, "barge_T3.nc"), ds)
    # (b) WAMIT .1, .3, .hst (length scale 1) from the same dataset.
    cpt.export_dataset(os.path.join(out_dir, "barge_T3"), ds, format="wamit", exports=("1", "3", "hst"))
    # (c) NetCDF3 64-bit offset, as older Capytaine versions wrote: complex split, DOF names as
    # character arrays (xarray's NetCDF3 encoding of strings).
    ds3 = separate_complex_values(ds)
    ds3["radiating_dof"] = ds3["radiating_dof"].astype("S")
    ds3["influenced_dof"] = ds3["influenced_dof"].astype("S")
    for name in list(ds3.variables):
        v = ds3[name]
        if v.dtype.kind in "iub" and v.dtype.itemsize > 4 or v.dtype.kind == "b":
            ds3[name] = v.astype("int32")
        if v.dtype.kind in "UO":
            ds3[name] = v.astype("S")
    ds3.attrs = {k: (str(v) if not isinstance(v, (int, float, str)) else v) for k, v in ds3.attrs.items()}
    ds3.to_netcdf(os.path.join(out_dir, "barge_T3_netcdf3.nc"), format="NETCDF3_64BIT")
    # (d) The axis order of Capytaine 2.3.x files: added_mass(omega, radiating_dof, influenced_dof);
    # the excitation's axes are permuted too (no Capytaine version wrote that; it exercises the
    # readers' resolution of axes by name).
    dsp = ds.copy()
    for name in ("added_mass", "radiation_damping"):
        dsp[name] = ds[name].transpose("omega", "radiating_dof", "influenced_dof")
    for name in ("excitation_force", "diffraction_force", "Froude_Krylov_force"):
        dims = [d for d in ds[name].dims]
        dsp[name] = ds[name].transpose(*reversed(dims))
    cpt.export_dataset(os.path.join(out_dir, "barge_T3_axes_2_3.nc"), dsp)

    sizes = {f: os.path.getsize(os.path.join(out_dir, f)) for f in sorted(os.listdir(out_dir)) if not f.endswith(".md")}
    with open(os.path.join(out_dir, "provenance.json"), "w") as f:
        json.dump({
            "script": "scripts/bem/barge.py reference",
            "solver": f"Capytaine {cpt.__version__}, default BEMSolver, deep water, rho {RHO}, g {G}",
            "body": f"box {LENGTH} x {BEAM} m, draft {REF_DRAFT} m, KG {REF_KG} m above keel, rotation centre (0, 0, 0) at the waterline",
            "mesh": f"resolution {res}, {panel_count(body)[0]} hull panels, {panel_count(body)[1]} lid panels, xOz/yOz symmetry",
            "omega_rad_s": "0.1 ... 4.0 every 0.1, plus infinity",
            "headings_deg": REF_HEADINGS_DEG,
            "date": datetime.date.today().isoformat(),
            "solve_wall_s": round(wall, 1),
            "files": sizes,
        }, f, indent=1)
    print("wrote", sizes, f"solve {wall:.0f} s")


if __name__ == "__main__":
    {"time": cmd_time, "builtin": cmd_builtin, "reference": cmd_reference, "compact": cmd_compact}[sys.argv[1]]()
