// tube.geo -- straight circular tube of azimuthal and axial fibres (Section 2.5.2, Fig. 4),
// every point tethered in the fibregen config.
//
// Axis along z, from z = z_start to z = z_start + length. The rim circle is split into
// four quarter arcs and extruded with `Layers` + `Recombine`: a structured all-quad mesh
// whose mesh lines (hence fibres) are exactly azimuthal and axial.
//
// Radius: the paper says "length 16 cm and radius 5.6 cm" in a 64 x 32 x 32 domain; with
// 64 cells over 16 cm (h = 2.5 mm) the 32-cell cross-section is 8 cm wide, so 5.6 cm can
// only be the diameter: default radius 28 mm (see geometry/README.md).
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   radius     [mm]                                              default 28
//   length     [mm]                                              default 160
//   z_start    axial start [mm] (valve at z = 0, 1/4 down the tube) default -40
//   mesh_size  target element edge length [mm]                  default 1.25
//              (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
// Physical groups:
//   surface "tube"       the wall (surface material and tether group in the config)
//   curve   "tube_ends"  the two end circles
// Units: mm (fibregen config: "unit": "mm").

DefineConstant[
  radius    = {28.0, Min 1e-6, Name "Parameters/radius"},
  length    = {160.0, Min 1e-6, Name "Parameters/length"},
  z_start   = {-40.0, Name "Parameters/z_start"},
  mesh_size = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 1.25, Min 1e-6,
               Name "Parameters/mesh_size"}
];

nc = Ceil(0.5 * Pi * radius / mesh_size - 1e-9);    // per quarter arc
nz = Ceil(length / mesh_size - 1e-9);

c = newp; Point(c) = {0, 0, z_start};
For k In {0:3}
  p[k] = newp; Point(p[k]) = {radius * Cos(k * Pi / 2), radius * Sin(k * Pi / 2), z_start};
EndFor
For k In {0:3}
  arc[k] = newl; Circle(arc[k]) = {p[k], c, p[(k + 1) % 4]};
EndFor
Transfinite Curve{arc[]} = nc + 1;

wall[] = {};
top[] = {};
For k In {0:3}
  out[] = Extrude {0, 0, length} { Curve{arc[k]}; Layers{nz}; Recombine; };
  top[] += out[0];
  wall[] += out[1];
EndFor

Physical Surface("tube") = {wall[]};
Physical Curve("tube_ends") = {arc[], top[]};
