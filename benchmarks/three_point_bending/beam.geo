// Notched three-point-bending beam (Gregoire, Rojas-Solano, Pijaudier-Cabot 2013,
// IJNMAG 37): length 175 mm, depth D = 50 mm, span 125 mm (supports at x = 25 and
// 150 mm), midspan x = 87.5 mm, notch depth a = D/2 = 25 mm, notch width w = 2 mm.
// Units: metres. Mesh size h_fine in a band above the notch tip, h_coarse elsewhere.
// A line from the notch tip to the top at midspan is embedded in the surface, so
// that the mesh has a straight path of edges (joints) along the ligament.
// Make the .msh (committed; CI does not need gmsh):
//   gmsh -2 -format msh22 -setnumber h_fine 0.00125 -o beam_h1.25.msh beam.geo
//   (h_fine 0.0025 for beam_h2.5.msh, 0.000625 for beam_h0.625.msh)
If (!Exists(h_fine))
  h_fine = 0.00125;
EndIf
If (!Exists(h_coarse))
  h_coarse = 4 * h_fine;
EndIf
L = 0.175; D = 0.05; xm = 0.0875; a = 0.025; w = 0.002;
Point(1) = {0, 0, 0, h_coarse};
Point(2) = {xm - w/2, 0, 0, h_fine};
Point(3) = {xm - w/2, a, 0, h_fine};
Point(4) = {xm, a, 0, h_fine};
Point(5) = {xm + w/2, a, 0, h_fine};
Point(6) = {xm + w/2, 0, 0, h_fine};
Point(7) = {L, 0, 0, h_coarse};
Point(8) = {L, D, 0, h_coarse};
Point(9) = {xm, D, 0, h_fine};
Point(10) = {0, D, 0, h_coarse};
// support points (mesh vertices)
Point(11) = {0.025, 0, 0, h_coarse};
Point(12) = {0.150, 0, 0, h_coarse};
Line(1) = {1, 11};
Line(2) = {11, 2};
Line(3) = {2, 3};
Line(4) = {3, 4};
Line(5) = {4, 5};
Line(6) = {5, 6};
Line(7) = {6, 12};
Line(8) = {12, 7};
Line(9) = {7, 8};
Line(10) = {8, 9};
Line(11) = {9, 10};
Line(12) = {10, 1};
Curve Loop(1) = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
Plane Surface(1) = {1};
Line(13) = {4, 9};
Line{13} In Surface{1};
// refinement: h_fine in a band |x - xm| < 7.5 mm from the notch tip to the top
// (and near the notch flanks), growing to h_coarse over 15 mm
Field[1] = Box;
Field[1].VIn = h_fine;
Field[1].VOut = h_coarse;
Field[1].XMin = xm - 0.0075;
Field[1].XMax = xm + 0.0075;
Field[1].YMin = 0.015;
Field[1].YMax = D;
Field[1].Thickness = 0.015;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;
Physical Surface("beam", 1) = {1};
