// aortic_housing.geo -- the frame of the aortic valve in the tube (Section 2.5.2): the frame
// wall below the leaflets' scalloped attachment, the commissural posts between
// neighbouring leaflets, and a flat annular plate from the frame to the tube wall, all
// tethered in the fibregen config, so that flow through the tube must pass the leaflets.
//
// Same parameter names and defaults as aortic_valve.geo (radius, commissure_height, gap);
// the frame wall reaches from the attachment curve down to z = -base_depth, where the
// plate (radius .. tube_radius) lies. For each leaflet two wall patches (commissure ->
// nadir, nadir -> commissure) and one post patch up to the commissure height; the plate
// is split at the same polar angles. All transfinite quads.
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   radius, commissure_height, gap    as in aortic_valve.geo     default 11.2, 10, 1.5
//   base_depth    frame wall below the nadir [mm]                default 2
//   tube_radius   plate rim radius [mm] (tube.geo's radius)      default 28
//   mesh_size     target element edge length [mm]                default 1.25
//                 (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
// Physical groups:
//   surface "frame_wall" (wall and posts), surface "housing" (the plate), curve "rim"
// Units: mm.

DefineConstant[
  radius            = {11.2, Min 1e-6, Name "Parameters/radius"},
  commissure_height = {10.0, Min 1e-6, Name "Parameters/commissure_height"},
  gap               = {1.5, Min 1e-6, Name "Parameters/gap"},
  base_depth        = {2.0, Min 1e-6, Name "Parameters/base_depth"},
  tube_radius       = {28.0, Min 1e-6, Name "Parameters/tube_radius"},
  mesh_size         = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 1.25, Min 1e-6,
                       Name "Parameters/mesh_size"}
];

R = radius;
H = commissure_height;
zb = -base_depth;
Rt = tube_radius;
half = gap / 2;
s60 = Sin(Pi / 3);
c60 = Cos(Pi / 3);
sB = Sqrt(R * R - half * half);
psiB = Atan2(sB * s60 - half * c60, sB * c60 + half * s60);   // as in aortic_valve.geo
nSample = 12;
nWall = Ceil((H - zb) / mesh_size - 1e-9);
nAtt = Ceil(Sqrt((R * psiB) ^ 2 + H ^ 2) / mesh_size - 1e-9);
nPost = Ceil(R * (2 * Pi / 3 - 2 * psiB) / mesh_size - 1e-9);
nRad = Ceil((Rt - R) / mesh_size - 1e-9);

c0 = newp; Point(c0) = {0, 0, zb};
cH = newp; Point(cH) = {0, 0, H};
// nine polar angles: per leaflet k, A_k, M_k, B_k (increasing)
For k In {0:2}
  phi = Pi / 2 + k * 2 * Pi / 3;
  angs[3 * k] = phi - psiB;
  angs[3 * k + 1] = phi;
  angs[3 * k + 2] = phi + psiB;
EndFor
For i In {0:8}
  t = angs[i];
  top[i] = newp;
  Point(top[i]) = {R * Cos(t), R * Sin(t), (i % 3 == 1) ? 0 : H};
  bot[i] = newp; Point(bot[i]) = {R * Cos(t), R * Sin(t), zb};
  rim[i] = newp; Point(rim[i]) = {Rt * Cos(t), Rt * Sin(t), zb};
  vert[i] = newl; Line(vert[i]) = {bot[i], top[i]};
  spoke[i] = newl; Line(spoke[i]) = {bot[i], rim[i]};
EndFor
wall[] = {};
plate[] = {};
rims[] = {};
For i In {0:8}
  i1 = (i + 1) % 9;
  // top curve from top[i] to top[i1]: a scallop half (i % 3 = 0, 1) or a post top (i % 3 = 2)
  If (i % 3 == 2)
    tc = newl; Circle(tc) = {top[i], cH, top[i1]};
  EndIf
  If (i % 3 != 2)
    pts[] = {top[i]};
    For j In {1:nSample - 1}
      t = angs[i] + (angs[i1] - angs[i]) * j / nSample;
      psi = (i % 3 == 0) ? (t - angs[i + 1]) : (t - angs[i]);
      q = newp; Point(q) = {R * Cos(t), R * Sin(t), H * (psi / psiB) ^ 2};
      pts[] += q;
    EndFor
    pts[] += top[i1];
    tc = newl; Spline(tc) = {pts[]};
  EndIf
  bc = newl; Circle(bc) = {bot[i], c0, bot[i1]};
  oc = newl; Circle(oc) = {rim[i], c0, rim[i1]};
  nt = (i % 3 == 2) ? nPost : nAtt;
  Transfinite Curve{tc, bc, oc} = nt + 1;
  cl = newll; Curve Loop(cl) = {bc, vert[i1], -tc, -vert[i]};
  s = news; Surface(s) = {cl};
  Transfinite Surface{s} = {bot[i], bot[i1], top[i1], top[i]};
  Recombine Surface{s};
  wall[] += s;
  cl = newll; Curve Loop(cl) = {bc, spoke[i1], -oc, -spoke[i]};
  s = news; Plane Surface(s) = {cl};
  Transfinite Surface{s} = {bot[i], bot[i1], rim[i1], rim[i]};
  Recombine Surface{s};
  plate[] += s;
  rims[] += oc;
EndFor
Transfinite Curve{vert[]} = nWall + 1;
Transfinite Curve{spoke[]} = nRad + 1;

Physical Surface("frame_wall") = {wall[]};
Physical Surface("housing") = {plate[]};
Physical Curve("rim") = {rims[]};
