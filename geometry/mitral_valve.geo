// mitral_valve.geo -- chorded bileaflet mitral valve, closed position (Section 2.2, 2.4,
// Figs. 1b and 2).
//
// Axis z, flow in +z (atrium below, ventricle above). The D-shaped annulus lies in z = 0:
// a straight side y = y_s (anterior) and a half-ellipse (posterior) x = a cos t,
// y = y_s + b sin t, with y_s = -4 b / (3 pi) so that the D's centroid is on the axis.
// Two support posts of height post_height stand at the two corners of the D; each is a
// strip of width `gap`: the posterior leaflet attaches to its edge at the D's corner, the
// anterior leaflet to its other edge, `gap` along the straight side. In the closed position
// the free edges lie at the post tops (z = post_height), offset by gap/2 on either side of
// the coaptation line, a half-ellipse from post to post: the larger anterior leaflet
// reaches across coaptation_ratio of the D's depth, the smaller posterior leaflet the rest;
// the two free edges are `gap` apart all along.
//
// Each leaflet is the surface S(u, v) = (1 - v) annulus(u) + v free_edge(u)
// - belly sin(pi u) sin(pi v) e_z (u from the x < 0 post to the x > 0 post, v from the
// annulus to the free edge), bulging towards the atrium. The chords of a leaflet are the
// lines u = i / (n + 1), i = 1..n: each starts on the annulus, runs through the leaflet to
// the free edge and then, as a straight free chord, to the papillary point on its side
// (u <= 1/2: papillary_1, u > 1/2: papillary_2; the middle chord of an odd count goes
// to papillary_1). As in
// Fig. 2 of the paper, each leaflet is divided into n + 1 sections bordered by the chords
// and meshed as transfinite quad patches, so every chord is a line of mesh edges shared by
// the two sections beside it (and its fibre points are the leaflet's own).
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   half_width          a: half the intercommissural width of the D [mm]     default 13
//   depth               b: anteroposterior depth of the D [mm]                default 19
//   post_height         support post height [mm] (paper: 7 mm)                 default 7
//   gap                 distance between the two free edges, and between the two
//                       leaflets' edges on a post [mm]                          default 1.5
//   coaptation_ratio    coaptation line depth / b (anterior share)             default 0.62
//   belly               bulge of the leaflets towards the atrium [mm]          default 2
//   scallop_depth       depth d of the leaflets' pleats at the free edge [mm]  default 0
//   scallops            number N of pleats along each leaflet                  default 6
//                       (S gets - d v (2 - v) sin^2(N pi u) e_z: pleats that start at the
//                       annulus and deepen to d at the free edges, the same on both
//                       leaflets, so the closed leaflets still meet all along. Why: with
//                       d = 0 every circumferential line of the posterior leaflet is
//                       shorter than the posterior annulus (the free edge by 21 %: 40 mm
//                       against 51 mm), so that leaflet cannot open without stretching;
//                       with d = 2.5, N = 6 each is 1.00-1.03 x the annulus. The posterior
//                       scallops of a native valve supply the same length.
//                       docs/validation.md, "Why the flow-4 mitral valve does not open".)
//   n_chords_anterior   chords through the anterior leaflet                    default 2
//   n_chords_posterior  chords through the posterior leaflet                   default 2
//   papillary_1_x, _y, _z  papillary point 1 [mm]                   default -8, 0, 25
//   papillary_2_x, _y, _z  papillary point 2 [mm]                   default  8, 0, 25
//   mesh_size           target element edge length [mm]                        default 0.5
//                       (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
//   normals_upstream    1: element normals (right-hand rule on the node order) point
//                       to the atrial side, inside the closed valve; 0: outward  default 1
// Physical groups:
//   surfaces "anterior", "posterior"   (each the union of its sections)
//   curves   "chord_1".."chord_N"      anterior chords first (x increasing), then posterior;
//                                      each the whole path annulus -> free edge -> papillary
//   curve    "annulus"                 the leaflets' attachment to the D (tethered)
//   curve    "posts"                   the leaflets' edges along the posts (tethered)
//   curves   "free_edge_anterior", "free_edge_posterior"
//   points   "papillary_1", "papillary_2" (tethered)
// Units: mm. Materials (fibregen config): leaflets E = 5.4 MPa, h = 0.1 mm;
// chords E = 300 MPa, A = 0.4 mm^2.

DefineConstant[
  half_width         = {13.0, Min 1e-6, Name "Parameters/half_width"},
  depth              = {19.0, Min 1e-6, Name "Parameters/depth"},
  post_height        = {7.0, Min 1e-6, Name "Parameters/post_height"},
  gap                = {1.5, Min 0, Name "Parameters/gap"},
  coaptation_ratio   = {0.62, Min 0.1, Max 0.9, Name "Parameters/coaptation_ratio"},
  belly              = {2.0, Name "Parameters/belly"},
  scallop_depth      = {0.0, Min 0, Name "Parameters/scallop_depth"},
  scallops           = {6, Min 1, Step 1, Name "Parameters/scallops"},
  n_chords_anterior  = {2, Min 0, Step 1, Name "Parameters/n_chords_anterior"},
  n_chords_posterior = {2, Min 0, Step 1, Name "Parameters/n_chords_posterior"},
  papillary_1_x = {-8.0, Name "Parameters/papillary_1_x"},
  papillary_1_y = {0.0, Name "Parameters/papillary_1_y"},
  papillary_1_z = {25.0, Name "Parameters/papillary_1_z"},
  papillary_2_x = {8.0, Name "Parameters/papillary_2_x"},
  papillary_2_y = {0.0, Name "Parameters/papillary_2_y"},
  papillary_2_z = {25.0, Name "Parameters/papillary_2_z"},
  mesh_size = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
               Name "Parameters/mesh_size"},
  normals_upstream = {1, Choices{0, 1}, Name "Parameters/normals_upstream"}
];

a = half_width;
b = depth;
Hp = post_height;
ys = -4 * b / (3 * Pi);
cb = coaptation_ratio * b;
ac = a - gap / 2;
nSample = 10;          // points per spline segment

// Leaflet descriptions, index L = 0 (anterior), 1 (posterior), u in [0, 1]:
//   annulus(u):   anterior  x = -(a - gap) + 2 (a - gap) u, y = ys        (straight side)
//                 posterior x = a cos(pi (1 - u)), y = ys + b sin(pi (1 - u))  (the arc)
//   free_edge(u): C(u) -/+ (gap/2) n(u), z = post_height, where C(u) = (-ac cos(pi u),
//                 ys + cb sin(pi u)) is the coaptation line (ac = a - gap/2) and n(u) its
//                 unit normal towards the posterior side: the two free edges are exactly
//                 `gap` apart everywhere. At the posts (u = 0, 1) the anterior edge stands
//                 `gap` inside the D's corner, the posterior edge at the corner itself.
nch[] = {n_chords_anterior, n_chords_posterior};
names[] = Str("anterior", "posterior");
pap[] = {papillary_1_x, papillary_1_y, papillary_1_z, papillary_2_x, papillary_2_y, papillary_2_z};

pp1 = newp; Point(pp1) = {pap[0], pap[1], pap[2]};
pp2 = newp; Point(pp2) = {pap[3], pap[4], pap[5]};

// S(L, u, v) -> (sx, sy, sz): the .geo language has no functions with arguments, so the
// macro reads L, u, v and sets sx, sy, sz. (gmsh 4.8 runs a Call correctly only when it
// stands alone on its line.)
Macro SurfPoint
  If (L == 0)
    ax_ = -(a - gap) + 2 * (a - gap) * u;
    ay_ = ys;
  Else
    ax_ = a * Cos(Pi * (1 - u));
    ay_ = ys + b * Sin(Pi * (1 - u));
  EndIf
  tx_ = ac * Sin(Pi * u);
  ty_ = cb * Cos(Pi * u);
  tn_ = Sqrt(tx_ * tx_ + ty_ * ty_);
  sgn_ = (L == 0) ? -1 : 1;
  fx_ = -ac * Cos(Pi * u) + sgn_ * 0.5 * gap * (-ty_ / tn_);
  fy_ = ys + cb * Sin(Pi * u) + sgn_ * 0.5 * gap * (tx_ / tn_);
  sx = (1 - v) * ax_ + v * fx_;
  sy = (1 - v) * ay_ + v * fy_;
  sz = v * Hp - belly * Sin(Pi * u) * Sin(Pi * v) - scallop_depth * v * (2 - v) * Sin(scallops * Pi * u) ^ 2;
Return

chord = 0;
annulus[] = {};
posts[] = {};
For L In {0:1}
  n = nch[L];
  // patches: the n + 1 sections between posts and chords, each cut at the pleats' crests and
  // troughs when there are pleats (so that the transfinite patches, which interpolate their
  // boundary curves, follow S inside: a Coons patch between crest lines would lose the
  // pleats' depth away from the free edge); m patches, corners at u = i / m
  m = n + 1;
  If (scallop_depth > 0)
    m = 2 * scallops;
    If (m % (n + 1) != 0)
      Error(StrCat("mitral_valve.geo: 2 x scallops (", Sprintf("%g", 2 * scallops),
                   ") must be a multiple of the ", Str(names[L]), " leaflet's chords + 1 (",
                   Sprintf("%g", n + 1), ")"));
    EndIf
  EndIf
  // grid of patch corners: annulus points ca[i], free-edge points cf[i], i = 0..m
  For i In {0:m}
    u = i / m;
    v = 0;
    Call SurfPoint;
    ca[i] = newp;
    Point(ca[i]) = {sx, sy, sz};
    v = 1;
    Call SurfPoint;
    cf[i] = newp;
    Point(cf[i]) = {sx, sy, sz};
  EndFor
  // "vertical" curves (posts at i = 0 and m, chords and pleat lines in between), with their
  // lengths
  nv = 1;
  For i In {0:m}
    u = i / m;
    pts[] = {ca[i]};
    len = 0;
    px = 0;
    py = 0;
    pz = 0;
    v = 0;
    Call SurfPoint;
    px = sx;
    py = sy;
    pz = sz;
    For j In {1:nSample}
      v = j / nSample;
      Call SurfPoint;
      len += Sqrt((sx - px) ^ 2 + (sy - py) ^ 2 + (sz - pz) ^ 2);
      px = sx; py = sy; pz = sz;
      If (j < nSample)
        q = newp; Point(q) = {sx, sy, sz}; pts[] += q;
      EndIf
    EndFor
    pts[] += cf[i];
    vert[i] = newl;
    If (i == 0 || i == m)
      Line(vert[i]) = {ca[i], cf[i]};   // the posts are straight (S is linear in v there)
    Else
      Spline(vert[i]) = {pts[]};
    EndIf
    If (Ceil(len / mesh_size - 1e-9) > nv)
      nv = Ceil(len / mesh_size - 1e-9);
    EndIf
  EndFor
  // "horizontal" curves: annulus and free-edge segments between neighbouring corners
  For i In {0:m - 1}
    For side In {0:1}
      v = side;
      pts[] = {};
      len = 0;
      u = i / m;
      Call SurfPoint;
      px = sx;
      py = sy;
      pz = sz;
      For j In {1:nSample}
        u = (i + j / nSample) / m;
        Call SurfPoint;
        len += Sqrt((sx - px) ^ 2 + (sy - py) ^ 2 + (sz - pz) ^ 2);
        px = sx; py = sy; pz = sz;
        If (j < nSample)
          q = newp; Point(q) = {sx, sy, sz}; pts[] += q;
        EndIf
      EndFor
      If (side == 0)
        lenA = len;
        hA[i] = newl;
        If (L == 0)
          Line(hA[i]) = {ca[i], ca[i + 1]};
        Else
          Spline(hA[i]) = {ca[i], pts[], ca[i + 1]};
        EndIf
      Else
        lenF = len;
        hF[i] = newl; Spline(hF[i]) = {cf[i], pts[], cf[i + 1]};
      EndIf
    EndFor
    nh = Ceil((lenA > lenF ? lenA : lenF) / mesh_size - 1e-9);
    Transfinite Curve{hA[i], hF[i]} = nh + 1;
  EndFor
  For i In {0:m}
    Transfinite Curve{vert[i]} = nv + 1;
  EndFor
  // sections
  sec[] = {};
  For i In {0:m - 1}
    cl = newll; Curve Loop(cl) = {hA[i], vert[i + 1], -hF[i], -vert[i]};
    s = news; Surface(s) = {cl};
    Transfinite Surface{s} = {ca[i], ca[i + 1], cf[i + 1], cf[i]};
    Recombine Surface{s};
    sec[] += s;
  EndFor
  // u x v points away from the atrial side on the anterior leaflet, towards it on the
  // posterior one (their v directions differ): reverse to the requested convention.
  If ((L == 0 && normals_upstream) || (L == 1 && !normals_upstream))
    ReverseMesh Surface{sec[]};
  EndIf
  Physical Surface(Str(names[L])) = {sec[]};
  Physical Curve(StrCat("free_edge_", names[L])) = {hF[{0:m - 1}]};
  For i In {0:m - 1}
    annulus[] += hA[i];
  EndFor
  posts[] += {vert[0], vert[m]};
  // chords: leaflet part vert[ic] (ic the corner at u = i / (n + 1)) plus the free part to
  // the papillary point
  For i In {1:n}
    chord++;
    u = i / (n + 1);
    ic = i * m / (n + 1);
    target = (u <= 0.5) ? pp1 : pp2;
    tx = (u <= 0.5) ? pap[0] : pap[3];
    ty = (u <= 0.5) ? pap[1] : pap[4];
    tz = (u <= 0.5) ? pap[2] : pap[5];
    v = 1;
    Call SurfPoint;
    free = newl; Line(free) = {cf[ic], target};
    Transfinite Curve{free} = Ceil(Sqrt((tx - sx) ^ 2 + (ty - sy) ^ 2 + (tz - sz) ^ 2) / mesh_size - 1e-9) + 1;
    Physical Curve(Sprintf("chord_%g", chord)) = {vert[ic], free};
  EndFor
EndFor
Physical Curve("annulus") = {annulus[]};
Physical Curve("posts") = {posts[]};
Physical Point("papillary_1") = {pp1};
Physical Point("papillary_2") = {pp2};
