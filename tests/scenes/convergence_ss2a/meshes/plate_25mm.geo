// impact plate, 300 x 50 mm, centred on x = 0
// Made by benchmarks/saatci_impact/make_scene.py (symmetric_mesh.py); the .msh beside it with
//   gmsh -2 -format msh22 -o <name>.msh <name>.geo        (Gmsh 4.8.4)
// Unstructured (Delaunay: no preferred edge direction) on the right half; the left half is
// its mirror image about x = 0, so the mesh is mirror-symmetric about its centre line.
h = 0.025;
Mesh.Algorithm = 5;     // Delaunay
Mesh.RandomSeed = 1;    // fixed, so that the mesh is reproducible
Mesh.MshFileVersion = 2.2;
Point(1) = {0, 0, 0, h};
Point(2) = {0.15, 0, 0, h};
Point(3) = {0.15, 0.05, 0, h};
Point(4) = {0, 0.05, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Point(102) = {-0.15, 0, 0, h};
Point(103) = {-0.15, 0.05, 0, h};
Line(101) = {1, 102};
Line(102) = {102, 103};
Line(103) = {103, 4};
Curve Loop(2) = {-4, -103, -102, -101};
Plane Surface(2) = {2};
Periodic Curve{101, 102, 103} = {1, 2, 3} Affine{-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
Periodic Surface{2} = {1} Affine{-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
Physical Surface("body", 1) = {1, 2};
