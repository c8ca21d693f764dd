// aortic_valve.geo -- trileaflet aortic valve on a frame, closed position (Section 2.4, Fig. 1a).
//
// Axis z, flow in +z (ventricle below, aorta above). The frame is the cylinder r = radius;
// each leaflet k = 1..3 is attached to it along a scalloped curve (z = commissure_height *
// (psi/psi_c)^2 in the angle psi from the leaflet's centre line) that runs from one
// commissural post down to the nadir (z = 0) and up to the next post. In the closed
// position the free edges are straight lines at the commissure height running from the
// posts to the centre, parallel to the three sector boundaries and set back from them by
// gap/2: the free edges of neighbouring leaflets are `gap` apart everywhere, and at the
// posts the two attachments are `gap` apart on the frame (the paper's leaflets stick
// together and cannot open when their gap is below the fluid grid resolution).
//
// Each leaflet is a curved triangle (attachment, two free-edge halves) split into three
// transfinite quad patches meeting at an interior point C on the leaflet's centre line
// (the standard triangle -> 3 quads split); the patch borders run from the nadir M to C
// and from C to points on the free edges. The belly sags: the centre line follows
// z = tip_height * ((R - u) / (R - u_tip))^belly_exponent (u the distance from the axis).
// All quads, structured, fibres along the mesh lines.
//
// Parameters (override with  gmsh -setnumber NAME VALUE):
//   radius             frame inner radius [mm]                             default 11.2
//   commissure_height  height of the posts above the nadir [mm]            default 10
//   gap                gap between neighbouring free edges [mm]            default 1.5
//   tip_drop           the free edges fall linearly by this much from the
//                      posts to the centre [mm]                            default 0
//   centre_ratio       C's distance from the axis / radius                default 0.45
//   belly_exponent     sag of the centre line (1: straight)                default 2
//   mesh_size          target element edge length [mm]                     default 0.5
//                      (defaults to Mesh.MeshSizeMax when that is set, e.g. by -clmax)
//   normals_upstream   1: element normals (right-hand rule on the node order) point
//                      upstream (-z), 0: downstream                        default 1
// Physical groups:
//   surfaces "leaflet_1", "leaflet_2", "leaflet_3" (leaflet k centred at 90 + 120 (k-1) deg)
//   curve    "frame"       the three attachment curves (tethered in the config)
//   curves   "free_edge_1".."free_edge_3"
// Units: mm. Material (fibregen config): E = 15 MPa, h = 0.125 mm.

DefineConstant[
  radius            = {11.2, Min 1e-6, Name "Parameters/radius"},
  commissure_height = {10.0, Min 1e-6, Name "Parameters/commissure_height"},
  gap               = {1.5, Min 0, Name "Parameters/gap"},
  tip_drop          = {0.0, Name "Parameters/tip_drop"},
  centre_ratio      = {0.45, Min 0.1, Max 0.9, Name "Parameters/centre_ratio"},
  belly_exponent    = {2.0, Min 1, Name "Parameters/belly_exponent"},
  mesh_size         = {(Mesh.MeshSizeMax < 1e10) ? Mesh.MeshSizeMax : 0.5, Min 1e-6,
                       Name "Parameters/mesh_size"},
  normals_upstream  = {1, Choices{0, 1}, Name "Parameters/normals_upstream"}
];

R = radius;
H = commissure_height;
half = gap / 2;
s60 = Sin(Pi / 3);
c60 = Cos(Pi / 3);
// In a leaflet's local frame (u along its centre line, w tangential), the +w free edge is
// q(s) = s (c60, s60) + half (s60, -c60): parallel to the sector boundary at +60 deg.
sT = half * c60 / s60;                    // tip: on the centre line
sB = Sqrt(R * R - half * half);           // commissure: on the frame
uT = half / s60;
zT = H - tip_drop;
psiB = Atan2(sB * s60 - half * c60, sB * c60 + half * s60);   // commissure angle
uC = centre_ratio * R;
zC = zT * ((R - uC) / (R - uT)) ^ belly_exponent;

// Element counts. n1: along each attachment half (and the sides opposite it); n2: from the
// attachment to C and along the outer part of each free edge.
lenAtt = Sqrt((R * psiB) ^ 2 + H ^ 2);
lenFree = sB - sT;
lenMC = Sqrt((R - uC) ^ 2 + zC ^ 2);
n1 = Ceil(lenAtt / mesh_size - 1e-9);
n2 = Ceil(0.5 * (lenMC + lenFree * 0.4) / mesh_size - 1e-9);
If (n2 < 1)
  n2 = 1;
EndIf
// Split each free edge where the spacing of its two parts (n2 and n1 elements) is equal.
fQ = n2 / (n1 + n2);
nSample = 12;                             // points per spline

frame[] = {};
For k In {1:3}
  phi = Pi / 2 + (k - 1) * 2 * Pi / 3;
  er[] = {Cos(phi), Sin(phi)};
  et[] = {-Sin(phi), Cos(phi)};
  // corner points (x, y from local u, w)
  uB = sB * c60 + half * s60;  wB = sB * s60 - half * c60;
  pA = newp; Point(pA) = {uB * er[0] - wB * et[0], uB * er[1] - wB * et[1], H};
  pB = newp; Point(pB) = {uB * er[0] + wB * et[0], uB * er[1] + wB * et[1], H};
  pM = newp; Point(pM) = {R * er[0], R * er[1], 0};
  pT = newp; Point(pT) = {uT * er[0], uT * er[1], zT};
  pC = newp; Point(pC) = {uC * er[0], uC * er[1], zC};
  uQ = (1 - fQ) * uB + fQ * uT;  wQ = (1 - fQ) * wB;  zQ = (1 - fQ) * H + fQ * zT;
  pQ = newp; Point(pQ) = {uQ * er[0] - wQ * et[0], uQ * er[1] - wQ * et[1], zQ};
  pP = newp; Point(pP) = {uQ * er[0] + wQ * et[0], uQ * er[1] + wQ * et[1], zQ};

  // attachment halves on the frame: A -> M and M -> B
  ptsAM[] = {pA};
  ptsMB[] = {pM};
  For j In {1:nSample - 1}
    t = j / nSample;
    psi = -psiB * (1 - t);
    q = newp; Point(q) = {R * Cos(phi + psi), R * Sin(phi + psi), H * (psi / psiB) ^ 2};
    ptsAM[] += q;
    psi = psiB * t;
    q = newp; Point(q) = {R * Cos(phi + psi), R * Sin(phi + psi), H * (psi / psiB) ^ 2};
    ptsMB[] += q;
  EndFor
  ptsAM[] += pM;
  ptsMB[] += pB;
  att1 = newl; Spline(att1) = {ptsAM[]};
  att2 = newl; Spline(att2) = {ptsMB[]};

  // centre line M -> C with the belly sag
  ptsMC[] = {pM};
  For j In {1:nSample - 1}
    u = R + (uC - R) * j / nSample;
    q = newp; Point(q) = {u * er[0], u * er[1], zT * ((R - u) / (R - uT)) ^ belly_exponent};
    ptsMC[] += q;
  EndFor
  ptsMC[] += pC;
  mc = newl; Spline(mc) = {ptsMC[]};

  fe1a = newl; Line(fe1a) = {pA, pQ};
  fe1b = newl; Line(fe1b) = {pQ, pT};
  fe2a = newl; Line(fe2a) = {pB, pP};
  fe2b = newl; Line(fe2b) = {pP, pT};
  cq = newl; Line(cq) = {pC, pQ};
  cp = newl; Line(cp) = {pC, pP};

  // three patches, loops oriented alike (normal +z before the optional reversal)
  l1 = newll; Curve Loop(l1) = {att1, mc, cq, -fe1a};
  s1 = news;  Surface(s1) = {l1};
  l2 = newll; Curve Loop(l2) = {att2, fe2a, -cp, -mc};
  s2 = news;  Surface(s2) = {l2};
  l3 = newll; Curve Loop(l3) = {cp, fe2b, -fe1b, -cq};
  s3 = news;  Surface(s3) = {l3};

  Transfinite Curve{att1, att2, cq, cp, fe1b, fe2b} = n1 + 1;
  Transfinite Curve{mc, fe1a, fe2a} = n2 + 1;
  Transfinite Surface{s1} = {pA, pM, pC, pQ};
  Transfinite Surface{s2} = {pM, pB, pP, pC};
  Transfinite Surface{s3} = {pC, pP, pT, pQ};
  Recombine Surface{s1, s2, s3};
  If (normals_upstream)
    ReverseMesh Surface{s1, s2, s3};
  EndIf

  Physical Surface(Sprintf("leaflet_%g", k)) = {s1, s2, s3};
  Physical Curve(Sprintf("free_edge_%g", k)) = {fe1a, fe1b, fe2a, fe2b};
  frame[] += {att1, att2};
EndFor
Physical Curve("frame") = {frame[]};
