// Unstructured quadrilateral mesh of a 0.1 m square, for the gmsh-input regression test.
// gmsh -2 -format msh22 square_quads.geo -o square_quads.msh
h = 0.01;
Point(1) = {0, 0, 0, h};
Point(2) = {0.1, 0, 0, h};
Point(3) = {0.1, 0.1, 0, h};
Point(4) = {0, 0.1, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Physical Curve(10) = {1}; // bottom
Physical Curve(11) = {2}; // right
Physical Curve(12) = {3}; // top
Physical Curve(13) = {4}; // left
Physical Surface(1) = {1};
Recombine Surface {1};
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
