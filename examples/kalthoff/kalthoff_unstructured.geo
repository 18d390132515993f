// Unstructured quadrilateral mesh of the Kalthoff-Winkler half plate (seed §4.4.1,
// /work/shared/reference/kalthoff.md): [0, 0.1 m]^2 with a zero-width notch from (0, 25 mm) to the
// tip (50 mm, 25 mm). The notch is two coincident curves with their own nodes (points 5 and 6
// coincide, the tip point 7 is shared), so the two faces are free boundaries; the scene labels
// all boundaries by position. Average element size h (m), set on the command line:
//   gmsh -2 -format msh22 -setnumber h 1e-3 kalthoff_unstructured.geo -o kalthoff_h1.msh
// (scripts/kalthoff_study.py --unstructured 1.0,2.0 does this at run time.)
If (!Exists(h))
  h = 1e-3;
EndIf
// The triangulation is made at size 2h, recombined and then split once into quads
// (SubdivisionAlgorithm 1: all quads whatever the parity of the boundary), which roughly halves it.
lc = 2.25 * h; // 2.25 rather than 2: the mean sqrt(cell area) then comes out close to h
Point(1) = {0, 0, 0, lc};
Point(2) = {0.1, 0, 0, lc};
Point(3) = {0.1, 0.025, 0, lc};
Point(4) = {0.1, 0.1, 0, lc};
Point(8) = {0, 0.1, 0, lc};
Point(5) = {0, 0.025, 0, lc}; // lower notch face, start
Point(6) = {0, 0.025, 0, lc}; // upper notch face, start (coincides with 5)
Point(7) = {0.05, 0.025, 0, lc}; // notch tip
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 7};  // ligament ahead of the tip (shared by both surfaces)
Line(4) = {7, 5};  // lower notch face
Line(5) = {5, 1};
Line(6) = {3, 4};
Line(7) = {4, 8};
Line(8) = {8, 6};
Line(9) = {6, 7};  // upper notch face
Curve Loop(1) = {1, 2, 3, 4, 5};
Plane Surface(1) = {1};
Curve Loop(2) = {-3, 6, 7, 8, 9};
Plane Surface(2) = {2};
Physical Surface(1) = {1, 2};
Mesh.Algorithm = 6;              // frontal-Delaunay (8, frontal for quads, crashes gmsh 4.8.4 here)
Mesh.RecombinationAlgorithm = 1; // blossom
Mesh.RecombineAll = 1;
Mesh.SubdivisionAlgorithm = 1;   // all quads
Mesh.Smoothing = 10;
