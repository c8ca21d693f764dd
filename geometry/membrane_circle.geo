// membrane_circle.geo -- flat circular membrane clamped along its rim (static validation).
//
// A disc of radius `radius` in the plane z = 0, centred on the origin, meshed as a
// structured "O-grid": a central square patch (corners on the circle of radius
// inner_ratio * radius) and four patches between its sides and the four quarter arcs of the
// rim. All five patches are transfinite + recombined: all quads, no polar singularity
// (a radial/hoop net would need triangles at the centre). The fibres therefore run
// along x/y in the centre and radially/circumferentially near the rim.
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   radius       rim radius [mm]                                      default 5
//   mesh_size    target element edge length [mm] (along the rim)      default 0.5
//                (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
//   inner_ratio  radius of the central square's corners / radius       default 0.55
// Physical groups:
//   surface "leaflet"   the membrane (all five patches)
//   curve   "clamp"     the rim (tethered in the fibregen config)
// Units: mm (fibregen config: "unit": "mm").

DefineConstant[
  radius      = {5.0, Min 1e-6, Name "Parameters/radius"},
  mesh_size   = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
                 Name "Parameters/mesh_size"},
  inner_ratio = {0.55, Min 0.1, Max 0.9, Name "Parameters/inner_ratio"}
];

// Elements along a quarter arc (and along each side of the central square), and radially.
nc = Ceil(0.5 * Pi * radius / mesh_size - 1e-9);
nr = Ceil((1 - inner_ratio) * radius / mesh_size - 1e-9);
If (nr < 1)
  nr = 1;
EndIf

c = newp; Point(c) = {0, 0, 0};
For k In {0:3}
  t = Pi / 4 + k * Pi / 2;
  outer[k] = newp; Point(outer[k]) = {radius * Cos(t), radius * Sin(t), 0};
  inner[k] = newp; Point(inner[k]) = {inner_ratio * radius * Cos(t), inner_ratio * radius * Sin(t), 0};
EndFor
For k In {0:3}
  k1 = (k + 1) % 4;
  rim[k] = newl;   Circle(rim[k]) = {outer[k], c, outer[k1]};
  side[k] = newl;  Line(side[k]) = {inner[k], inner[k1]};
  spoke[k] = newl; Line(spoke[k]) = {inner[k], outer[k]};
EndFor
cl = newll; Curve Loop(cl) = {side[0], side[1], side[2], side[3]};
centre = news; Plane Surface(centre) = {cl};
For k In {0:3}
  k1 = (k + 1) % 4;
  cl = newll; Curve Loop(cl) = {-side[k], spoke[k], rim[k], -spoke[k1]};   // counter-clockwise, as the centre
  ring[k] = news; Plane Surface(ring[k]) = {cl};
EndFor

Transfinite Curve{rim[], side[]} = nc + 1;
Transfinite Curve{spoke[]} = nr + 1;
Transfinite Surface{centre} = {inner[0], inner[1], inner[2], inner[3]};
For k In {0:3}
  k1 = (k + 1) % 4;
  Transfinite Surface{ring[k]} = {inner[k1], inner[k], outer[k], outer[k1]};
EndFor
Recombine Surface{centre, ring[]};

Physical Surface("leaflet") = {centre, ring[]};
Physical Curve("clamp") = {rim[]};
