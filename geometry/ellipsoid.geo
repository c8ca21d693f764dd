// ellipsoid.geo -- closed ellipsoid for IB verification (relaxation to a sphere).
//
// An OpenCASCADE unit sphere dilated to semi-axes (ax, ay, az). The cubed-sphere trick of
// sphere.geo does not carry over: the built-in kernel cannot dilate its spherical patches
// non-uniformly (the interior nodes land off the surface), and gmsh 4.8.4's full-quad
// recombination (Blossom) refuses periodic OCC surfaces (shared/TOOLCHAIN.md). So the mesh is
// unstructured: Delaunay triangles (Algorithm 6), simple recombination, then one
// subdivision step that turns every element into quads (each triangle into three, each
// quad into four), followed by smoothing. All quads, nodes exactly on the ellipsoid; the
// final element size is about mesh_size (the pre-subdivision size is 2 x mesh_size).
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   ax, ay, az  semi-axes [mm]                                 default 7.5, 5, 5
//   mesh_size   target element edge length [mm]                default 0.5
//               (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
//   cx,cy,cz    centre [mm]                                     default 0,0,0
// Physical groups:
//   surface "ellipsoid"
// Units: mm (fibregen config: "unit": "mm").

SetFactory("OpenCASCADE");
DefineConstant[
  ax = {7.5, Min 1e-6, Name "Parameters/ax"},
  ay = {5.0, Min 1e-6, Name "Parameters/ay"},
  az = {5.0, Min 1e-6, Name "Parameters/az"},
  mesh_size = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
               Name "Parameters/mesh_size"},
  cx = {0.0, Name "Parameters/cx"},
  cy = {0.0, Name "Parameters/cy"},
  cz = {0.0, Name "Parameters/cz"}
];

Sphere(1) = {0, 0, 0, 1};
Dilate {{0, 0, 0}, {ax, ay, az}} { Volume{1}; }
Translate {cx, cy, cz} { Volume{1}; }

Mesh.MeshSizeMin = 0;
Mesh.MeshSizeMax = 2 * mesh_size;     // halved by the subdivision below
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;                   // Frontal-Delaunay (8 segfaults in 4.8.4)
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;      // simple; Blossom (3) refuses periodic OCC faces
Mesh.SubdivisionAlgorithm = 1;        // all quads
Mesh.Smoothing = 10;

bnd[] = Boundary{ Volume{1}; };
Physical Surface("ellipsoid") = {bnd[]};
