// sphere.geo -- closed sphere for IB verification (Laplace law, relaxation).
//
// Built as a "cubed sphere": the six faces of a cube inscribed in the sphere are
// projected onto it, giving six four-sided spherical patches bounded by great-circle
// arcs. Each patch is meshed transfinite + recombined, so the mesh is all quads and
// structured (fibres follow the mesh lines). This avoids gmsh 4.8.4's crash on
// full-quad recombination of a periodic OpenCASCADE sphere (shared/TOOLCHAIN.md).
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   radius     sphere radius [mm]                              default 5
//   mesh_size  target element edge length [mm]                 default 0.5
//              (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
//   cx,cy,cz   centre [mm]                                       default 0,0,0
// Physical groups:
//   surface "sphere"  all six patches
// Units: mm (fibregen config: "unit": "mm").

DefineConstant[
  radius    = {5.0, Min 1e-6, Name "Parameters/radius"},
  mesh_size = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
               Name "Parameters/mesh_size"},
  cx = {0.0, Name "Parameters/cx"},
  cy = {0.0, Name "Parameters/cy"},
  cz = {0.0, Name "Parameters/cz"}
];

// Elements per cube edge: a cube edge subtends the angle acos(1/3) on the sphere.
n = Ceil(radius * Acos(1.0 / 3.0) / mesh_size);
If (n < 1)
  n = 1;
EndIf

c = newp; Point(c) = {cx, cy, cz};
s = radius / Sqrt(3.0);
// Corner k = (sx, sy, sz) with bit pattern of k: bit0 -> x, bit1 -> y, bit2 -> z.
For k In {0:7}
  sx = (k % 2 == 0) ? -1 : 1;
  sy = (Floor(k / 2) % 2 == 0) ? -1 : 1;
  sz = (Floor(k / 4) == 0) ? -1 : 1;
  corner[k] = newp;
  Point(corner[k]) = {cx + sx * s, cy + sy * s, cz + sz * s};
EndFor

// The 12 cube edges as great-circle arcs (pairs of corners differing in one bit).
ea[] = {0,2,4,6, 0,1,4,5, 0,1,2,3};
eb[] = {1,3,5,7, 2,3,6,7, 4,5,6,7};
For e In {0:11}
  arc[e] = newl;
  Circle(arc[e]) = {corner[ea[e]], c, corner[eb[e]]};
EndFor

// Faces: corners in cyclic order, counter-clockwise seen from outside: outward normals.
fa[] = {0,4,6,2,  1,3,7,5,  0,1,5,4,  2,6,7,3,  0,2,3,1,  4,5,7,6};
For f In {0:5}
  For j In {0:3}
    p = fa[4*f + j];
    q = fa[4*f + (j + 1) % 4];
    // find the arc joining corners p and q, with its sign
    For e In {0:11}
      If (ea[e] == p && eb[e] == q)
        lp[j] = arc[e];
      EndIf
      If (ea[e] == q && eb[e] == p)
        lp[j] = -arc[e];
      EndIf
    EndFor
  EndFor
  cl = newll;
  Curve Loop(cl) = {lp[0], lp[1], lp[2], lp[3]};
  patch[f] = news;
  Surface(patch[f]) = {cl} In Sphere {c};
EndFor

Transfinite Curve{arc[]} = n + 1;
Transfinite Surface{patch[]};
Recombine Surface{patch[]};

Physical Surface("sphere") = {patch[]};
