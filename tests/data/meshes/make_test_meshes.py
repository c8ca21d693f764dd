#!/usr/bin/env python3
"""Writes the small test inputs of fibregen's importer tests (tests/libfibregen/mesh/).

Run from this folder: python3 make_test_meshes.py  (needs the gmsh command for the .msh 4.1
and STEP files). The hand-written ones are small enough to check by eye.

leaflet_chord_22.msh / leaflet_chord_41.msh: a 2 x 2 mm leaflet of four 1 mm quads (nodes
1..9 at (i, j, 0), id = 1 + i + 3 j), physical surface "leaflet"; curve "annulus" along
y = 0; curve "chord_1" along x = 1 (nodes 2-5-8, leaflet edges) and then off the leaflet
down to the papillary point (node 8 -> node 11 at (1, 2, -1) -> node 10 at (1, 2, -2));
physical point "papillary_1" = node 10.
"""
import subprocess

nodes = {1 + i + 3 * j: (i, j, 0) for j in range(3) for i in range(3)}
nodes[10] = (1, 2, -2)
nodes[11] = (1, 2, -1)
quads = [(1 + i + 3 * j, 2 + i + 3 * j, 5 + i + 3 * j, 4 + i + 3 * j) for j in range(2) for i in range(2)]
names = [(2, 1, "leaflet"), (1, 2, "annulus"), (1, 3, "chord_1"), (0, 4, "papillary_1")]
elements = [(15, 4, (10,))]
elements += [(1, 2, l) for l in [(1, 2), (2, 3)]]
elements += [(1, 3, l) for l in [(2, 5), (5, 8), (8, 11), (11, 10)]]
elements += [(3, 1, q) for q in quads]


def write_msh22(path, nodes, elements, names):
    with open(path, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n%d\n" % len(names))
        for dim, tag, name in names:
            f.write('%d %d "%s"\n' % (dim, tag, name))
        f.write("$EndPhysicalNames\n$Nodes\n%d\n" % len(nodes))
        for n, x in sorted(nodes.items()):
            f.write("%d %g %g %g\n" % ((n,) + tuple(x)))
        f.write("$EndNodes\n$Elements\n%d\n" % len(elements))
        for k, (etype, phys, conn) in enumerate(elements, 1):
            f.write("%d %d 2 %d %d %s\n" % (k, etype, phys, phys, " ".join(map(str, conn))))
        f.write("$EndElements\n")


write_msh22("leaflet_chord_22.msh", nodes, elements, names)
subprocess.run(["gmsh", "-0", "leaflet_chord_22.msh", "-save", "-format", "msh41", "-o", "leaflet_chord_41.msh"],
               check=True, capture_output=True)

# A 2 x 1 rectangle (mesh units) as STEP, through gmsh's OpenCASCADE kernel.
with open("/tmp/fibregen_rect.geo", "w") as f:
    f.write('SetFactory("OpenCASCADE");\nRectangle(1) = {0, 0, 0, 2, 1};\n')
subprocess.run(["gmsh", "-0", "/tmp/fibregen_rect.geo", "-format", "step", "-o", "rectangle.step"], check=True,
               capture_output=True)


def iges_bilinear_patch(path, corners, unit_flag=2, unit_name="MM"):
    """An IGES file (by hand: gmsh cannot write IGES) holding one untrimmed bilinear B-spline
    surface (entity 128) through the four corners P00, P10, P01, P11, in the unit of the global
    section's unit flag (field 14: 2 = MM, 6 = M) and name (field 15). Hollerith strings (nH...)
    must count their characters exactly: a wrong count shifts every later field, and
    OpenCASCADE then reads the unit as the default, inches (the file once said 9Htest.igs)."""
    params = ["128", "1", "1", "1", "1", "0", "0", "1", "0", "0",
              "0", "0", "1", "1", "0", "0", "1", "1", "1", "1", "1", "1"]
    for p in corners:
        params += ["%g" % c for c in p]
    params += ["0", "1", "0", "1"]
    text = ",".join(params) + ";"
    pd_lines = []
    while text:
        pd_lines.append(text[:64])
        text = text[64:]
    start = ["fibregen test patch"]
    def hollerith(text):
        return "%dH%s" % (len(text), text)
    glob = ",," + ",".join([hollerith("test"), hollerith(path), hollerith("fibregen"), hollerith("1.0"),
                            "32,38,6,308,15", hollerith("test"), "1.", str(unit_flag), hollerith(unit_name),
                            "1,1.", hollerith("20260101.0000"), "1E-06,10.", hollerith("test"), hollerith("test"),
                            "11,0", hollerith("20260101.0000")]) + ";"
    glines = [""]  # break lines after a delimiter: a Hollerith string must not be split
    for field in glob.replace(",", ",\n").split("\n"):
        if len(glines[-1]) + len(field) > 72:
            glines.append("")
        glines[-1] += field
    out = []
    for k, s in enumerate(start, 1):
        out.append("%-72sS%07d" % (s, k))
    for k, s in enumerate(glines, 1):
        out.append("%-72sG%07d" % (s, k))
    de1 = "%8d%8d%8d%8d%8d%8d%8d%8d%8s" % (128, 1, 0, 0, 0, 0, 0, 0, "00000000")
    de2 = "%8d%8d%8d%8d%8d%8s%8s%8s%8d" % (128, 0, 0, len(pd_lines), 0, "", "", "", 0)
    out.append("%-72sD%07d" % (de1, 1))
    out.append("%-72sD%07d" % (de2, 2))
    for k, s in enumerate(pd_lines, 1):
        out.append("%-64s%8dP%07d" % (s, 1, k))
    out.append("%-72sT%07d" % ("S%07dG%07dD%07dP%07d" % (len(start), len(glines), 2, len(pd_lines)), 1))
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


iges_bilinear_patch("patch.igs", [(0, 0, 0), (2, 0, 0), (0, 1, 0), (2, 1, 0)])  # 2 x 1 mm
iges_bilinear_patch("patch_m.igs", [(0, 0, 0), (2, 0, 0), (0, 1, 0), (2, 1, 0)], 6, "M")  # 2 x 1 m

# Two triangles of a unit square as ASCII STL: each triangle's vertices written out again.
with open("square.stl", "w") as f:
    f.write("solid square\n")
    for tri in [((0, 0, 0), (1, 0, 0), (1, 1, 0)), ((0, 0, 0), (1, 1, 0), (0, 1, 0))]:
        f.write("facet normal 0 0 1\nouter loop\n")
        for v in tri:
            f.write("vertex %g %g %g\n" % v)
        f.write("endloop\nendfacet\n")
    f.write("endsolid square\n")

# Two named objects of quads as OBJ: "anterior" (2 quads) and "posterior" (1 quad), apart.
with open("two_leaflets.obj", "w") as f:
    f.write("# fibregen test: two objects\n")
    for v in [(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 1, 0), (1, 1, 0), (2, 1, 0),
              (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]:
        f.write("v %g %g %g\n" % v)
    f.write("o anterior\nf 1 2 5 4\nf 2 3 6 5\no posterior\nf 7 8 9 10\n")

# A .geo script: a 2 x 1 rectangle, meshed by fibregen at the config's mesh_size.
with open("rectangle.geo", "w") as f:
    f.write('// fibregen test: a 2 x 1 rectangle with named groups, meshed into quads by fibregen\n'
            'SetFactory("OpenCASCADE");\nRectangle(1) = {0, 0, 0, 2, 1};\n'
            'Physical Surface("membrane") = {1};\nPhysical Curve("rim") = {1, 2, 3, 4};\n')

# The same rectangle meshed by gmsh into .msh files, to compare fibregen's own .msh reader with
# gmsh's: quads in 4.1 and 2.2, and triangles (which fibregen splits) in 2.2.
quads = ["-setnumber", "Mesh.Algorithm", "6", "-setnumber", "Mesh.RecombineAll", "1",
         "-setnumber", "Mesh.RecombinationAlgorithm", "3"]
for out, fmt, extra in [("rectangle_quads_41.msh", "msh41", quads), ("rectangle_quads_22.msh", "msh22", quads),
                        ("rectangle_triangles_22.msh", "msh22", []),
                        ("rectangle_parametric_41.msh", "msh41", ["-setnumber", "Mesh.SaveParametric", "1"])]:
    subprocess.run(["gmsh", "rectangle.geo", "-2", "-clmax", "0.5", "-format", fmt, "-o", out] + extra, check=True,
                   capture_output=True)
