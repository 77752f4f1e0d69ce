#!/usr/bin/env python3
"""Tile a LAMMPS sphere data file NX x NY times side by side in x and y.

    tile_lammps_data.py IN.data NX NY OUT.data

The copies sit at x + i Lx, y + j Ly (Lx, Ly the box's lengths; the box grows
to NX Lx by NY Ly, z unchanged), as bench/dem_throughput's --tile does; the
copies do not overlap since each particle keeps its radius from the walls.
Atom ids of copy k are id + k * (the largest id). bench/compare_peers --tile
hands the one file to LAMMPS and to Scincus, so both step the same bed.
"""
import sys


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    src, nx, ny, dst = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    if nx < 1 or ny < 1:
        sys.exit("tile_lammps_data.py: NX and NY must be at least 1")
    lines = open(src).read().split("\n")
    header, atoms, velocities = [], [], []
    box = {}
    section = None
    for line in lines:
        words = line.split()
        if words and words[0] in ("Atoms", "Velocities"):
            section = words[0]
            continue
        if section is None:
            if len(words) == 4 and words[2:] in (["xlo", "xhi"], ["ylo", "yhi"], ["zlo", "zhi"]):
                box[words[2]] = (float(words[0]), float(words[1]))
            elif len(words) == 2 and words[1] == "atoms":
                pass  # the count is written anew
            elif words:
                header.append(line)  # the title, "2 atom types", ...
        elif words:
            (atoms if section == "Atoms" else velocities).append(words)
    if not atoms or len(velocities) not in (0, len(atoms)) or set(box) != {"xlo", "ylo", "zlo"}:
        sys.exit(f"tile_lammps_data.py: {src}: not a LAMMPS sphere data file with a box, Atoms and Velocities")
    (x0, x1), (y0, y1), (z0, z1) = box["xlo"], box["ylo"], box["zlo"]
    lx, ly = x1 - x0, y1 - y0
    max_id = max(int(a[0]) for a in atoms)
    n = len(atoms) * nx * ny
    out = [header[0], "", f"{n} atoms"] + header[1:]
    out += ["", f"{x0!r} {x0 + nx * lx!r} xlo xhi", f"{y0!r} {y0 + ny * ly!r} ylo yhi", f"{z0!r} {z1!r} zlo zhi",
            "", "Atoms # sphere", ""]
    for i in range(nx):
        for j in range(ny):
            k = i * ny + j
            for a in atoms:
                x, y = float(a[4]) + i * lx, float(a[5]) + j * ly
                out.append(" ".join([str(int(a[0]) + k * max_id), a[1], a[2], a[3], repr(x), repr(y)] + a[6:]))
    if velocities:
        out += ["", "Velocities", ""]
        for k in range(nx * ny):
            for v in velocities:
                out.append(" ".join([str(int(v[0]) + k * max_id)] + v[1:]))
    open(dst, "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
