// membrane_square.geo -- flat square membrane clamped along its edge (static validation).
//
// A square of side `side` in the plane z = 0, centred on the origin, meshed as one
// transfinite patch with n x n quads (n = ceil(side / mesh_size)): a regular net whose fibre
// families run along x and y.
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   side       edge length [mm]                                 default 10
//   mesh_size  target element edge length [mm]                  default 0.5
//              (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
// Physical groups:
//   surface "leaflet"   the membrane
//   curve   "clamp"     its four edges (tethered in the fibregen config)
// Units: mm (fibregen config: "unit": "mm").

DefineConstant[
  side      = {10.0, Min 1e-6, Name "Parameters/side"},
  mesh_size = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
               Name "Parameters/mesh_size"}
];

n = Ceil(side / mesh_size - 1e-9);
a = side / 2;
Point(1) = {-a, -a, 0};
Point(2) = { a, -a, 0};
Point(3) = { a,  a, 0};
Point(4) = {-a,  a, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

Transfinite Curve{1:4} = n + 1;
Transfinite Surface{1} = {1, 2, 3, 4};
Recombine Surface{1};

Physical Surface("leaflet") = {1};
Physical Curve("clamp") = {1:4};
