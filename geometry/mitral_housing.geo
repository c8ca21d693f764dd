// mitral_housing.geo -- the D-shaped housing of the mitral valve in the tube (Section 2.5.2):
// a flat plate in z = 0 between the valve's D-shaped annulus and the tube wall, plus the
// two post strips, all tethered in the fibregen config.
//
// The D is that of mitral_valve.geo (same parameter names and defaults: straight side
// y = ys = -4 depth / (3 pi) from x = -half_width to half_width, half-ellipse arc through
// (0, ys + depth)). The plate is four transfinite patches between the D (split at the
// middle of the straight side, the two corners and the top of the arc) and the rim circle
// (split at the same polar angles), joined by straight spokes. The post strips are the
// rectangles x in [-a, -a + gap] and [a - gap, a] on the straight side, z in [0, post_height],
// between the posterior and the anterior leaflet's edges on each post.
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   half_width, depth, post_height, gap   as in mitral_valve.geo  default 13, 19, 7, 1.5
//   tube_radius   rim radius [mm] (tube.geo's radius)             default 28
//   mesh_size     target element edge length [mm]                 default 1.25
//                 (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
// Physical groups:
//   surface "housing"  the plate; surface "post_strips" the two strips
//   curve   "rim"      the plate's outer circle; curve "d_annulus" its inner D
// Units: mm.

DefineConstant[
  half_width  = {13.0, Min 1e-6, Name "Parameters/half_width"},
  depth       = {19.0, Min 1e-6, Name "Parameters/depth"},
  post_height = {7.0, Min 1e-6, Name "Parameters/post_height"},
  gap         = {1.5, Min 1e-6, Name "Parameters/gap"},
  tube_radius = {28.0, Min 1e-6, Name "Parameters/tube_radius"},
  mesh_size   = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 1.25, Min 1e-6,
                 Name "Parameters/mesh_size"}
];

a = half_width;
b = depth;
ys = -4 * b / (3 * Pi);
Rt = tube_radius;
nSample = 16;

// inner corners: K1 (-a, ys), S0 (0, ys), K2 (a, ys), A0 (0, ys + b)
ix[] = {-a, 0, a, 0};
iy[] = {ys, ys, ys, ys + b};
c = newp; Point(c) = {0, 0, 0};
For k In {0:3}
  pin[k] = newp; Point(pin[k]) = {ix[k], iy[k], 0};
  ang[k] = Atan2(iy[k], ix[k]);
  pout[k] = newp; Point(pout[k]) = {Rt * Cos(ang[k]), Rt * Sin(ang[k]), 0};
EndFor
// ang: K1 ~ -149 deg, S0 = -90, K2 ~ -31, A0 = 90: order around the circle K1, S0, K2, A0
// The straight side is split where the post strips end (P1, P2): the strips' bottom edges
// are these curves, shared with the plate (a conforming mesh, no duplicate nodes).
pP1 = newp; Point(pP1) = {-a + gap, ys, 0};
pP2 = newp; Point(pP2) = {a - gap, ys, 0};
postA = newl; Line(postA) = {pin[0], pP1};
inner[0] = newl; Line(inner[0]) = {pP1, pin[1]};
inner[1] = newl; Line(inner[1]) = {pin[1], pP2};
postB = newl; Line(postB) = {pP2, pin[2]};
ng = Ceil(gap / mesh_size - 1e-9);
Transfinite Curve{postA, postB} = ng + 1;
// arc K2 -> A0 -> K1: t from 0 to pi
pts[] = {};
For j In {1:nSample - 1}
  t = 0.5 * Pi * j / nSample;
  q = newp; Point(q) = {a * Cos(t), ys + b * Sin(t), 0}; pts[] += q;
EndFor
inner[2] = newl; Spline(inner[2]) = {pin[2], pts[], pin[3]};
pts[] = {};
For j In {1:nSample - 1}
  t = 0.5 * Pi + 0.5 * Pi * j / nSample;
  q = newp; Point(q) = {a * Cos(t), ys + b * Sin(t), 0}; pts[] += q;
EndFor
inner[3] = newl; Spline(inner[3]) = {pin[3], pts[], pin[0]};
For k In {0:3}
  outer[k] = newl; Circle(outer[k]) = {pout[k], c, pout[(k + 1) % 4]};
  spoke[k] = newl; Line(spoke[k]) = {pin[k], pout[k]};
EndFor
// element counts: along each patch the larger of its two sides, radially the longest spoke
span[] = {0, 0, 0, 0};
lin[] = {a, a, 0.25 * Pi * Sqrt(2 * (a * a + b * b)) * 0.9, 0.25 * Pi * Sqrt(2 * (a * a + b * b)) * 0.9};
nr = 1;
For k In {0:3}
  k1 = (k + 1) % 4;
  d = ang[k1] - ang[k];
  If (d < 0)
    d += 2 * Pi;
  EndIf
  lout = Rt * d;
  nt = Ceil((lout > lin[k] ? lout : lin[k]) / mesh_size - 1e-9);
  If (k <= 1)   // the straight side halves carry a post strip's edge too
    If (nt < ng + 1)
      nt = ng + 1;
    EndIf
    Transfinite Curve{inner[k]} = nt - ng + 1;
  Else
    Transfinite Curve{inner[k]} = nt + 1;
  EndIf
  Transfinite Curve{outer[k]} = nt + 1;
  ls = Rt - Sqrt(ix[k] ^ 2 + iy[k] ^ 2);
  If (Ceil(ls / mesh_size - 1e-9) > nr)
    nr = Ceil(ls / mesh_size - 1e-9);
  EndIf
EndFor
Transfinite Curve{spoke[]} = nr + 1;
plate[] = {};
For k In {0:3}
  k1 = (k + 1) % 4;
  If (k == 0)
    cl = newll; Curve Loop(cl) = {postA, inner[0], spoke[k1], -outer[k], -spoke[k]};
  ElseIf (k == 1)
    cl = newll; Curve Loop(cl) = {inner[1], postB, spoke[k1], -outer[k], -spoke[k]};
  Else
    cl = newll; Curve Loop(cl) = {inner[k], spoke[k1], -outer[k], -spoke[k]};
  EndIf
  s = news; Plane Surface(s) = {cl};
  Transfinite Surface{s} = {pin[k], pin[k1], pout[k1], pout[k]};
  Recombine Surface{s};
  plate[] += s;
EndFor

// post strips: bottom edge = postA / postB (shared with the plate), up to post_height
strips[] = {};
bottoms[] = {postA, postB};
q1s[] = {pin[0], pP2};
q2s[] = {pP1, pin[2]};
For k In {0:1}
  q1 = q1s[k];
  q2 = q2s[k];
  p1[] = Point{q1};
  p2[] = Point{q2};
  q3 = newp; Point(q3) = {p2[0], p2[1], post_height};
  q4 = newp; Point(q4) = {p1[0], p1[1], post_height};
  e2 = newl; Line(e2) = {q2, q3};
  e3 = newl; Line(e3) = {q3, q4};
  e4 = newl; Line(e4) = {q4, q1};
  Transfinite Curve{e3} = ng + 1;
  Transfinite Curve{e2, e4} = Ceil(post_height / mesh_size - 1e-9) + 1;
  cl = newll; Curve Loop(cl) = {bottoms[k], e2, e3, e4};
  s = news; Plane Surface(s) = {cl};
  Transfinite Surface{s} = {q1, q2, q3, q4};
  Recombine Surface{s};
  strips[] += s;
EndFor

Physical Surface("housing") = {plate[]};
Physical Surface("post_strips") = {strips[]};
Physical Curve("rim") = {outer[]};
Physical Curve("d_annulus") = {inner[], postA, postB};
