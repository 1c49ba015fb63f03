"""Pieces the Capytaine reference generators share (scripts/bem/*_reference.py, drift.py)."""
import numpy as np
import capytaine as cpt


def mesh_of(panels, name):
    """A Capytaine mesh from Seakeep's panels (lists of 3 or 4 vertices; a triangle repeats its last)."""
    verts, faces = [], []
    for p in panels:
        b = len(verts)
        verts.extend(p)
        faces.append([b, b + 1, b + 2, b + 3] if len(p) == 4 else [b, b + 1, b + 2, b + 2])
    return cpt.Mesh(vertices=np.array(verts, dtype=float), faces=np.array(faces), name=name)


def rigid_body_inertia(mass, radii, cog):
    """The 6x6 rigid-body mass matrix about the rotation centre (0, 0, 0), from the mass, the radii
    of gyration about the centre of gravity (diagonal inertia there) and the centre of gravity."""
    Ig = np.diag([mass * r * r for r in radii])
    rg = np.asarray(cog, dtype=float)
    S = np.array([[0, -rg[2], rg[1]], [rg[2], 0, -rg[0]], [-rg[1], rg[0], 0]])
    M = np.zeros((6, 6))
    M[:3, :3] = mass * np.eye(3)
    M[:3, 3:] = -mass * S
    M[3:, :3] = mass * S
    M[3:, 3:] = Ig - mass * S @ S
    return M
